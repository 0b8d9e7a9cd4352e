// The `platoon._platoon` extension (docs/python.md): scenarios, run, verify and sweep bound
// over the C++ libraries. The Pythonic surface (Result, verdict lists, the iterator's
// docstrings) is python/platoon/__init__.py; type hints are in python/platoon/_platoon.pyi.
#include <pybind11/operators.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>
#include <memory>
#include <thread>
#include <type_traits>

#include "columns.hpp"
#include "convert.hpp"
#include "initialised.hpp"
#include "off_gil.hpp"
#include "platoon/core/controller_family.hpp"
#include "platoon/core/error.hpp"
#include "platoon/core/plant_model.hpp"
#include "platoon/core/scenario.hpp"
#include "platoon/core/trigger_policy.hpp"
#include "platoon/io/report.hpp"
#include "platoon/io/scenario_io.hpp"
#include "platoon/proofs_numeric/verification.hpp"
#include "platoon/rt_executor/executor.hpp"
#include "platoon/rt_executor/interrupt.hpp"
#include "platoon/rt_executor/metrics.hpp"
#include "platoon/sweep/certify.hpp"
#include "platoon/sweep/falsify.hpp"
#include "platoon/sweep/runner.hpp"
#include "platoon/sweep/stream.hpp"

PLATOON_PYTHON_INITIALISED(platoon::core::Scenario);

namespace py = pybind11;
using namespace platoon;

namespace {

// `key=value` texts from a dict of key paths (and, from keyword arguments, `a__b` for `a.b`).
std::vector<std::string> override_texts(const py::object& overrides, const py::kwargs& kw) {
  std::vector<std::string> out;
  auto add = [&](std::string key, const py::handle& value) {
    python::without_nul(key, "overrides");
    out.push_back(key + "=" + python::override_text(key, value));
  };
  if (!overrides.is_none()) {
    if (!py::isinstance<py::dict>(overrides))
      throw core::InputError("overrides",
                             "expected a dict of key paths, e.g. "
                             "{\"trigger.s_sigma\": 0.2}");
    for (const auto& [k, v] : overrides.cast<py::dict>()) add(py::str(k).cast<std::string>(), v);
  }
  for (const auto& [k, v] : kw) {
    const std::string name = py::str(k).cast<std::string>();
    std::string key;
    for (std::size_t i = 0; i < name.size(); ++i) {
      const bool dot = name[i] == '_' && i + 1 < name.size() && name[i + 1] == '_';
      key += dot ? '.' : name[i];
      i += dot ? 1 : 0;
    }
    add(key, v);
  }
  return out;
}

// `value` as T, or an InputError naming `field` and what it expects (not pybind11's
// RuntimeError for a str where a number belongs).
template <class T>
T typed(const py::handle& value, const std::string& field, const char* expected) {
  const bool is_bool = py::isinstance<py::bool_>(value);
  bool ok;
  if constexpr (std::is_same_v<T, bool>)
    ok = is_bool;
  else if constexpr (std::is_integral_v<T>)
    ok = !is_bool && py::hasattr(value, "__index__");  // int, NumPy integers
  else
    ok = !is_bool && !py::isinstance<py::str>(value) && py::hasattr(value, "__float__");
  if (!ok)
    throw core::InputError(field, std::string("expected ") + expected + ", got " +
                                      py::repr(value).cast<std::string>());
  if constexpr (std::is_same_v<T, bool>) {
    return value.cast<bool>();
  } else if constexpr (std::is_integral_v<T>) {
    // Within T's range (10**30 jobs is an InputError, not pybind11's cast error).
    PyObject* i = PyNumber_Index(value.ptr());
    int overflow = 0;
    const long long v = i ? PyLong_AsLongLongAndOverflow(i, &overflow) : 0;
    Py_XDECREF(i);
    if (i == nullptr || overflow != 0 || (v == -1 && PyErr_Occurred()) ||
        v < static_cast<long long>(std::numeric_limits<T>::min()) ||
        (v > 0 && static_cast<unsigned long long>(v) > std::numeric_limits<T>::max())) {
      PyErr_Clear();
      throw core::InputError(field, std::string("expected ") + expected + " in [" +
                                        std::to_string(std::numeric_limits<T>::min()) + ", " +
                                        std::to_string(std::numeric_limits<T>::max()) + "], got " +
                                        py::repr(value).cast<std::string>());
    }
    return static_cast<T>(v);
  } else {
    PyObject* f = PyNumber_Float(value.ptr());  // 10**400 overflows a double
    if (f == nullptr) {
      PyErr_Clear();
      throw core::InputError(field, std::string("expected ") + expected + ", got " +
                                        py::repr(value).cast<std::string>() + " (out of range)");
    }
    return static_cast<T>(py::reinterpret_steal<py::float_>(f).cast<double>());
  }
}

rt::RealtimeOptions realtime_options(const py::object& realtime) {
  rt::RealtimeOptions o;
  if (realtime.is_none()) return o;
  auto positive_speed = [](double speed) {
    if (!(speed > 0 && speed <= 1e6))
      throw core::InputError("realtime", fmt::format("speed must be in (0, 1e6], got {}", speed));
    return speed;
  };
  if (!py::isinstance<py::dict>(realtime)) {
    o.speed = positive_speed(typed<double>(realtime, "realtime", "None, a speed factor or a dict"));
    return o;
  }
  const py::dict d = realtime.cast<py::dict>();
  const int cpus = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  for (const auto& [k, v] : d) {
    const std::string key = py::str(k).cast<std::string>();
    if (key == "speed") {
      o.speed = positive_speed(typed<double>(v, "realtime.speed", "a number"));
    } else if (key == "rt_priority") {
      o.priority = typed<int>(v, "realtime.rt_priority", "an integer");
      if (o.priority < 1 || o.priority > 99)
        throw core::InputError("realtime.rt_priority", "must be in [1, 99] (SCHED_FIFO)");
    } else if (key == "mlock") {
      o.lock_memory = typed<bool>(v, "realtime.mlock", "True or False");
    } else if (key == "cpu") {
      o.cpu = typed<int>(v, "realtime.cpu", "an integer");
      if (o.cpu < 0 || o.cpu >= cpus)
        throw core::InputError("realtime.cpu", fmt::format("must be in [0, {}]", cpus - 1));
    } else if (key == "spin_us") {
      o.spin_us = typed<double>(v, "realtime.spin_us", "a number");
      if (!(o.spin_us >= 0 && o.spin_us <= 10000))
        throw core::InputError("realtime.spin_us", "must be in [0, 10000] µs");
    } else {
      throw core::InputError("realtime." + key,
                             "unknown option (known: speed, rt_priority, mlock, cpu, spin_us)");
    }
  }
  if (o.speed <= 0) throw core::InputError("realtime.speed", "missing (e.g. {\"speed\": 1.0})");
  return o;
}

// A Python callable(t, duration) as the executor's progress callback: called from the run's
// thread about once per simulated second, with the GIL taken for the call. The callable is held
// by a shared_ptr, so the executor's copies of the callback never touch its reference count
// off the GIL; the last reference goes with `opts`, on the calling thread.
void set_progress(rt::ExecutorOptions& opts, const py::object& progress) {
  if (progress.is_none()) return;
  if (!PyCallable_Check(progress.ptr()))
    throw core::InputError("progress", "must be None or a callable(t, duration)");
  auto fn = std::make_shared<py::object>(progress);
  opts.progress = [fn](double t, double duration) {
    py::gil_scoped_acquire gil;
    (*fn)(t, duration);
  };
}

// platoon.run: the same run, summary and fingerprint as `platoon run`; with `record`, the
// three tables as NumPy columns.
py::dict run(const core::Scenario& s, bool record, const py::object& realtime,
             const py::object& progress) {
  rt::ExecutorOptions opts;
  opts.realtime = realtime_options(realtime);
  set_progress(opts, progress);
  struct Out {
    rt::RunResult result;
    nlohmann::json summary;
  };
  python::ColumnSink columns;
  const Out out = python::off_gil([&] {
    rt::MetricsSink metrics;
    rt::SinkList sinks;
    sinks.add(metrics);
    if (record) sinks.add(columns);
    rt::Executor ex(s, opts);
    Out o{ex.run(sinks), {}};
    o.summary = io::summary_json(s, io::to_yaml_string(s), o.result, metrics.metrics());
    return o;
  });
  py::dict d;
  d["summary"] = python::to_python(out.summary);
  d["fingerprint"] = io::hex64(out.result.fingerprint);
  d["diverged"] = out.result.divergence.has_value();
  d["divergence"] = out.result.divergence ? py::object(py::str(out.result.divergence->message()))
                                          : py::object(py::none());
  d["wall_seconds"] = out.result.wall_seconds;
  d["realtime"] = out.result.realtime.enabled
                      ? python::to_python(io::realtime_json(out.result.realtime))
                      : py::object(py::none());
  if (record) d.attr("update")(columns.take());
  return d;
}

py::object finite_or_none(double v) {
  return std::isfinite(v) ? py::object(py::float_(v)) : py::object(py::none());
}

py::dict verify(const core::Scenario& base, const std::string& policy,
                const std::vector<std::string>& also, const std::vector<double>& omegas,
                double certify_step, const py::object& progress) {
  rt::ExecutorOptions opts;
  set_progress(opts, progress);
  core::Scenario s = base;
  if (!policy.empty())
    s.trigger.policy = std::string(core::trigger_policies().get(policy, "policy").name());
  const proofs::Report rep =
      python::off_gil([&] { return proofs::verify_scenario(s, opts, also, omegas, certify_step); });
  py::list verdicts;
  for (const proofs::Verdict& v : rep.verdicts) {
    py::dict d;
    d["claim"] = v.claim;
    d["quantity"] = v.what;
    d["vehicle"] = v.vehicle ? py::object(py::int_(v.vehicle)) : py::object(py::none());
    d["axis"] = v.axis < 0 ? py::object(py::none()) : py::object(py::str(v.axis == 0 ? "x" : "y"));
    d["measured"] = finite_or_none(v.measured);
    d["bound"] = finite_or_none(v.bound);
    d["margin"] = finite_or_none(v.margin);
    d["passed"] = v.pass;
    d["asserted"] = v.asserted;
    d["kind"] = proofs::verdict_kind(v);
    d["time"] = finite_or_none(v.time);
    d["detail"] = v.detail;
    if (std::isfinite(v.certified_value)) d["certified_value"] = v.certified_value;
    verdicts.append(d);
  }
  py::dict out;
  out["verdicts"] = verdicts;
  out["fingerprint"] = io::hex64(rep.result.fingerprint);
  out["all_asserted_pass"] = rep.all_asserted_pass();
  return out;
}

// A spec from a file path, YAML text, or a dict (as JSON, which YAML reads): a sweep's or a
// falsification's, by `parse` (text) and `load` (a file).
template <class Parse, class Load>
auto any_spec(const py::object& spec, const Parse& parse, const Load& load) {
  if (py::isinstance<py::dict>(spec))
    return parse(py::module_::import("json").attr("dumps")(spec).cast<std::string>(), "<dict>");
  if (!py::isinstance<py::str>(spec) && !py::hasattr(spec, "__fspath__"))
    throw core::InputError("spec", "expected a file path, YAML text or a dict");
  const std::string text = python::without_nul(
      py::str(py::module_::import("os").attr("fspath")(spec)).cast<std::string>(), "spec");
  if (text.find('\n') != std::string::npos) return parse(text, "<string>");
  return load(text);
}

sweep::SweepSpec spec_of(const py::object& spec) {
  return any_spec(
      spec, [](const std::string& t, const char* o) { return sweep::parse_spec(t, o); },
      [](const std::string& path) { return sweep::load_spec(path); });
}

int jobs_of(const py::object& jobs) {
  if (jobs.is_none()) return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  const std::string range = "must be None or an integer in [1, " + std::to_string(sweep::kMaxJobs) +
                            "], got " + py::repr(jobs).cast<std::string>();
  long long j = 0;
  try {
    j = typed<long long>(jobs, "jobs", "None or an integer");
  } catch (const core::InputError&) {
    throw core::InputError("jobs", range);  // beyond a long long (10**30)
  }
  if (j < 1 || j > sweep::kMaxJobs) throw core::InputError("jobs", range);
  return static_cast<int>(j);
}

// platoon.sweep's iterator: the cases' records in index order while `jobs` threads run ahead.
class SweepIterator {
 public:
  SweepIterator(sweep::SweepSpec spec, int jobs)
      : cases_(spec.cases), stream_(std::make_unique<sweep::CaseStream>(std::move(spec), jobs)) {}
  py::object next() {
    if (!stream_) throw py::stop_iteration();
    sweep::Outcome oc;
    auto st = sweep::CaseStream::Status::waiting;
    python::wait_checking_signals(
        [&] {
          st = stream_->next(oc, std::chrono::milliseconds(20));
          return st != sweep::CaseStream::Status::waiting;
        },
        [&] { stop(); });  // the running cases abandon their runs
    if (st == sweep::CaseStream::Status::ready) return python::to_python(oc.line);
    close();
    throw py::stop_iteration();
  }
  void close() {
    py::gil_scoped_release nogil;
    stop();
  }
  std::uint64_t cases() const noexcept { return cases_; }

 private:
  void stop() {  // without the GIL
    if (!stream_) return;
    stream_->stop();
    stream_.reset();  // joins the workers
  }

  std::uint64_t cases_;
  std::unique_ptr<sweep::CaseStream> stream_;
};

py::dict sweep_to(const std::string& dir, const py::object& spec_arg, const py::object& jobs,
                  bool resume, bool progress) {
  const sweep::SweepSpec spec = spec_of(spec_arg);
  sweep::RunOptions o;
  o.out = python::without_nul(dir, "dir");
  o.jobs = jobs_of(jobs);
  o.resume = resume;
  o.progress = progress;
  const sweep::SweepResult r = python::off_gil([&] { return sweep::run_sweep(spec, o); });
  if (r.interrupted) {
    PyErr_SetString(PyExc_KeyboardInterrupt,
                    ("sweep interrupted; continue it with resume=True (" + dir + ")").c_str());
    throw py::error_already_set();
  }
  py::dict d;
  d["cases"] = r.cases;
  d["done_before"] = r.done_before;
  d["failed"] = r.failed;
  d["summary_text"] = r.summary_text;
  return d;
}

// platoon.certify: certified bounds on a linear system's outputs, as `platoon certify SPEC
// --json F` writes them (docs/certification.md).
py::object certify(const py::object& spec_arg) {
  const proofs::LinearReachProblem p = any_spec(
      spec_arg, [](const std::string& t, const char*) { return sweep::parse_certify_spec(t); },
      [](const std::string& path) { return sweep::load_certify_spec(path); });
  const proofs::LinearReachResult r =
      python::off_gil([&] { return proofs::certify_linear_reach(p); });
  return python::to_python(sweep::certify_json(p, r));
}

// platoon.falsify: the falsifier into `dir`, as `platoon falsify SPEC --out DIR`.
py::dict falsify_to(const py::object& spec_arg, const std::string& dir, const py::object& jobs,
                    bool resume, bool progress) {
  const sweep::FalsifySpec spec = any_spec(
      spec_arg, [](const std::string& t, const char* o) { return sweep::parse_falsify_spec(t, o); },
      [](const std::string& path) { return sweep::load_falsify_spec(path); });
  sweep::FalsifyOptions o;
  o.out = python::without_nul(dir, "dir");
  o.jobs = jobs_of(jobs);
  o.resume = resume;
  o.progress = progress;
  const sweep::FalsifyResult r = python::off_gil([&] { return sweep::run_falsify(spec, o); });
  if (r.interrupted) {
    PyErr_SetString(
        PyExc_KeyboardInterrupt,
        ("falsification interrupted; continue it with resume=True (" + dir + ")").c_str());
    throw py::error_already_set();
  }
  py::dict x;
  for (std::size_t d = 0; d < r.worst.x.size(); ++d)
    x[py::str(spec.coordinate_name(d))] = r.worst.x[d];
  py::dict out;
  out["margin"] = r.worst.margin;
  out["falsified"] = r.worst.margin < 0;
  out["status"] = r.worst.status;
  out["what"] = r.worst.what;
  out["vehicle"] = r.worst.vehicle;
  out["time"] = r.worst.time;
  out["x"] = x;
  out["evaluations"] = r.evaluations;
  out["reused"] = r.reused;
  out["summary_text"] = r.summary_text;
  return out;
}

template <class T>
std::vector<std::string> names_of(const core::Registry<T>& r) {
  std::vector<std::string> out;
  for (std::string_view n : r.names()) out.emplace_back(n);
  return out;
}

}  // namespace

PLATOON_PYTHON_INITIALISED(SweepIterator);

PYBIND11_MODULE(_platoon, m) {
  m.doc() = "platoon's C++ core (docs/python.md); use the `platoon` package, not this module.";

  // InputError: a ValueError whose message names the field and its allowed range, as the CLI
  // prints it; `.field` is the field alone.
  static py::exception<core::InputError> input_error(m, "InputError", PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const core::InputError& e) {
      py::object err = py::reinterpret_borrow<py::object>(input_error)(e.what());
      err.attr("field") = e.field();
      PyErr_SetObject(input_error.ptr(), err.ptr());
    } catch (const rt::Interrupted& e) {
      PyErr_SetString(PyExc_KeyboardInterrupt, e.what());
    }
  });

  py::class_<core::Scenario>(m, "Scenario")
      .def_static(
          "from_yaml",
          [](const std::string& text, const std::string& origin) {
            return io::parse_scenario(python::without_nul(text, "text"), origin);
          },
          py::arg("text"), py::arg("origin") = "<string>")
      .def("to_yaml", [](const core::Scenario& s) { return io::to_yaml_string(s); })
      .def("to_dict",
           [](const core::Scenario& s) { return python::yaml_to_python(io::to_yaml_string(s)); })
      .def(
          "set",
          [](core::Scenario& s, const std::string& key, const py::handle& value) {
            python::without_nul(key, "key");
            s = io::with_overrides(s, {key + "=" + python::override_text(key, value)});
          },
          py::arg("key"), py::arg("value"))
      .def(
          "with_",
          [](const core::Scenario& s, const py::object& overrides, const py::kwargs& kw) {
            return io::with_overrides(s, override_texts(overrides, kw));
          },
          py::arg("overrides") = py::none())
      .def("copy", [](const core::Scenario& s) { return s; })
      .def("__copy__", [](const core::Scenario& s) { return s; })
      .def("__deepcopy__", [](const core::Scenario& s, const py::dict&) { return s; })
      .def(py::self == py::self)
      .def(py::pickle([](const core::Scenario& s) { return io::to_yaml_string(s); },
                      [](const std::string& yaml) { return io::parse_scenario(yaml, "<pickle>"); }))
      .def_property_readonly("name", [](const core::Scenario& s) { return s.name; })
      .def_property_readonly("duration", [](const core::Scenario& s) { return s.duration; })
      .def_property_readonly("seed", [](const core::Scenario& s) { return s.seed; })
      .def_property_readonly("vehicles", [](const core::Scenario& s) { return s.vehicles.size(); })
      .def_property_readonly("policy", [](const core::Scenario& s) { return s.trigger.policy; })
      .def_property_readonly("controller",
                             [](const core::Scenario& s) { return s.controller.family; })
      .def_property_readonly("plant", [](const core::Scenario& s) { return s.plant.kind; })
      // What the CLI prints as "platoon: warning: ..." (core::scenario_warnings).
      .def("warnings", [](const core::Scenario& s) { return core::scenario_warnings(s); })
      .def("__repr__", [](const core::Scenario& s) {
        return fmt::format("<platoon.Scenario '{}': {} vehicles, {} s, controller {}, policy {}>",
                           s.name, s.vehicles.size(), s.duration, s.controller.family,
                           s.trigger.policy);
      });

  m.def(
      "scenario",
      [](const std::string& name, const py::object& overrides, const py::kwargs& kw) {
        return io::load_scenario(python::without_nul(name, "scenario"),
                                 override_texts(overrides, kw));
      },
      py::arg("name_or_path") = "linear", py::arg("overrides") = py::none());
  // As `platoon scenarios` lists them: the built-ins, then the family cacc-string-N.
  m.def("scenarios", [] {
    std::vector<std::string> names = core::builtin_scenario_names();
    names.emplace_back("cacc-string-N");
    return names;
  });
  m.attr("__built_for__") = PLATOON_PYTHON_BUILT_FOR;
  m.def("policies", [] { return names_of(core::trigger_policies()); });
  m.def("claims", [] { return names_of(proofs::claims()); });
  m.def("controllers", [] { return names_of(core::controller_families()); });
  m.def("plants", [] { return names_of(core::plant_models()); });
  m.def("trigger_terms", [] {
    // Indexed by the codes of events["term"] and events["next_term"].
    std::vector<std::string> out(std::size(core::EnumNames<core::TriggerTerm>::values));
    for (const auto& [term, name] : core::EnumNames<core::TriggerTerm>::values)
      out.at(static_cast<std::size_t>(term)) = name;
    return out;
  });

  m.def("run", &run, py::arg("scenario"), py::arg("record") = true,
        py::arg("realtime") = py::none(), py::arg("progress") = py::none());
  m.def("verify", &verify, py::arg("scenario"), py::arg("policy") = "",
        py::arg("also") = std::vector<std::string>{}, py::arg("omegas") = std::vector<double>{},
        py::arg("certify_step") = 0.0, py::arg("progress") = py::none());

  py::class_<SweepIterator>(m, "SweepIterator")
      .def("__iter__", [](SweepIterator& it) -> SweepIterator& { return it; })
      .def("__next__", &SweepIterator::next)
      .def("close", &SweepIterator::close)
      .def_property_readonly("cases", &SweepIterator::cases);
  m.def(
      "sweep",
      [](const py::object& spec, const py::object& jobs) {
        return std::make_unique<SweepIterator>(spec_of(spec), jobs_of(jobs));
      },
      py::arg("spec"), py::arg("jobs") = py::none());
  m.def("sweep_to", &sweep_to, py::arg("dir"), py::arg("spec"), py::arg("jobs") = py::none(),
        py::arg("resume") = false, py::arg("progress") = false);
  m.def("certify", &certify, py::arg("spec"));
  m.def("falsify", &falsify_to, py::arg("spec"), py::arg("dir"), py::arg("jobs") = py::none(),
        py::arg("resume") = false, py::arg("progress") = false);
}
