#include "platoon/core/parameters.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>
#include <mutex>
#include <stdexcept>

#include "platoon/core/controller_family.hpp"
#include "platoon/core/names.hpp"
#include "platoon/core/plant_model.hpp"
#include "platoon/core/trigger_policy.hpp"

namespace platoon::core {

std::string ParameterBlock::path(const Parameter& p) const {
  std::string s(section);
  s += '.';
  if (!group.empty()) {
    s += group;
    s += '.';
  }
  s += p.key;
  return s;
}

namespace {

std::vector<DeclaredParameter> collect() {
  std::vector<DeclaredParameter> out;
  std::vector<const ParameterBlock*> seen;
  const auto add = [&](std::string owner, std::span<const ParameterBlock> blocks) {
    for (const ParameterBlock& b : blocks) {
      // One block is one object: a shared one (cacc's and acc's kBlocks) is listed once with
      // its owners; two blocks with the same section and group are two blocks, whose paths
      // must differ.
      const auto same = std::find(seen.begin(), seen.end(), &b);
      if (same != seen.end()) {
        for (DeclaredParameter& d : out)
          if (d.block == *same) d.owners += ", " + owner.substr(owner.rfind(' ') + 1);
        continue;
      }
      seen.push_back(&b);
      for (const Parameter& p : b.parameters) {
        DeclaredParameter d{&b, &p, b.path(p), owner};
        for (const DeclaredParameter& e : out)
          if (e.path == d.path)
            throw std::logic_error("parameter " + d.path + " is declared by " + e.owners +
                                   " and by " + owner);
        out.push_back(std::move(d));
      }
    }
  };
  for (const ControllerFamily* f : controller_families().all())
    add("controller.family " + std::string(f->name()), f->parameter_blocks());
  for (const PlantModel* p : plant_models().all())
    add("plant.kind " + std::string(p->name()), p->parameter_blocks());
  for (const TriggerPolicy* p : trigger_policies().all())
    add("trigger.policy " + std::string(p->name()), p->parameter_blocks());
  return out;
}

[[noreturn]] void undeclared(std::string_view path) {
  throw std::logic_error("no plug-in declares the parameter " + std::string(path));
}

}  // namespace

// Rebuilt whenever a registry has grown since (a plug-in registered after a first use at static
// initialisation is not lost); every list built stays alive, so a reference handed out stays
// valid. After main the registries no longer change and this is one lock and a comparison.
const std::vector<DeclaredParameter>& declared_parameters() {
  static std::mutex mutex;
  static std::vector<std::unique_ptr<const std::vector<DeclaredParameter>>> lists;
  static std::size_t built_for = 0;
  const std::size_t plugins = controller_families().all().size() + plant_models().all().size() +
                              trigger_policies().all().size();
  const std::lock_guard<std::mutex> lock(mutex);
  if (lists.empty() || built_for != plugins) {
    lists.push_back(std::make_unique<const std::vector<DeclaredParameter>>(collect()));
    built_for = plugins;
  }
  return *lists.back();
}

const DeclaredParameter* find_parameter(std::string_view path) {
  for (const DeclaredParameter& d : declared_parameters())
    if (d.path == path) return &d;
  return nullptr;
}

bool Matrix::operator==(const Matrix& o) const noexcept {
  if (rows != o.rows || cols != o.cols || entries.size() != o.entries.size()) return false;
  for (std::size_t k = 0; k < entries.size(); ++k)  // as the pairs: bit for bit, or equal (−0 = 0)
    if (std::memcmp(&entries[k], &o.entries[k], sizeof(double)) != 0 && entries[k] != o.entries[k])
      return false;
  return true;
}

double ParameterValues::number(std::string_view path) const {
  return pair(path)[0];
}

std::array<double, 2> ParameterValues::pair(std::string_view path) const {
  if (const auto it = values_.find(path); it != values_.end()) return it->second;
  const DeclaredParameter* d = find_parameter(path);
  if (!d) undeclared(path);
  return d->parameter->default_value;
}

const Matrix& ParameterValues::matrix(std::string_view path) const {
  if (const auto it = matrices_.find(path); it != matrices_.end()) return it->second;
  if (!find_parameter(path)) undeclared(path);
  static const Matrix none;
  return none;
}

void ParameterValues::set(std::string_view path, std::array<double, 2> value) {
  if (!find_parameter(path)) undeclared(path);
  values_.insert_or_assign(std::string(path), value);
}

void ParameterValues::set_matrix(std::string_view path, Matrix value) {
  if (!find_parameter(path)) undeclared(path);
  // Every reader indexes entries by rows × cols: a matrix whose sizes disagree is a programming
  // error, caught here rather than read past its end.
  if (value.rows < 0 || value.cols < 0 || (value.rows == 0) != (value.cols == 0) ||
      value.entries.size() !=
          static_cast<std::size_t>(value.rows) * static_cast<std::size_t>(value.cols))
    throw std::logic_error("parameter " + std::string(path) + ": a matrix of " +
                           std::to_string(value.rows) + " x " + std::to_string(value.cols) +
                           " needs as many entries, got " + std::to_string(value.entries.size()));
  matrices_.insert_or_assign(std::string(path), std::move(value));
}

std::array<double, 2>& ParameterValues::slot(const DeclaredParameter& d) {
  return values_.try_emplace(d.path, d.parameter->default_value).first->second;
}

Matrix& ParameterValues::matrix_slot(const DeclaredParameter& d) {
  return matrices_.try_emplace(d.path).first->second;
}

bool ParameterValues::is_default(const DeclaredParameter& d) const {
  if (d.parameter->kind == ParameterKind::matrix) return matrix(d.path).empty();
  return pair(d.path) == d.parameter->default_value;
}

bool ParameterValues::operator==(const ParameterValues& o) const {
  for (const DeclaredParameter& d : declared_parameters()) {
    if (d.parameter->kind == ParameterKind::matrix) {
      if (!(matrix(d.path) == o.matrix(d.path))) return false;
      continue;
    }
    const std::array<double, 2> a = pair(d.path), b = o.pair(d.path);
    // Bit for bit where NaN is involved too: a scenario with a NaN gain equals itself.
    if (std::memcmp(a.data(), b.data(), sizeof a) != 0 && a != b) return false;
  }
  return true;
}

void check_parameter_value(const std::string& path, const Parameter& p, std::array<double, 2> v,
                           std::vector<std::string>& errors) {
  const int n = p.kind == ParameterKind::pair ? 2 : 1;
  std::string unit;
  if (!p.unit.empty()) (unit = " ") += p.unit;
  for (int k = 0; k < n; ++k) {
    std::string f = path;
    if (n == 2) {  // appended piecewise: GCC 12's -Wrestrict misfires on "[" + std::string
      f += '[';
      f += std::to_string(k);
      f += ']';
    }
    if (!std::isfinite(v[k])) {
      errors.push_back(f + ": must be a finite number" + unit + ", got " + number_text(v[k]));
      continue;
    }
    const bool ok =
        (p.lo_open ? v[k] > p.lo : v[k] >= p.lo) && (p.hi_open ? v[k] < p.hi : v[k] <= p.hi);
    if (!ok)
      errors.push_back(f + ": must be in " + (p.lo_open ? "(" : "[") + number_text(p.lo) + ", " +
                       number_text(p.hi) + (p.hi_open ? ")" : "]") + unit + ", got " +
                       number_text(v[k]));
    else if (p.kind == ParameterKind::integer && v[k] != std::floor(v[k]))
      errors.push_back(f + ": must be a whole number, got " + number_text(v[k]));
  }
}

void check_matrix_value(const std::string& path, const Parameter& p, const Matrix& m,
                        std::vector<std::string>& errors) {
  std::vector<std::string> bad;
  for (int r = 0; r < m.rows && bad.size() < 20; ++r)
    for (int c = 0; c < m.cols && bad.size() < 20; ++c) {
      Parameter entry = p;
      entry.kind = ParameterKind::number;
      std::string f = path;  // appended piecewise (GCC 12's -Wrestrict, as above)
      f += '[';
      f += std::to_string(r);
      f += "][";
      f += std::to_string(c);
      f += ']';
      check_parameter_value(f, entry, {m(r, c), 0.0}, bad);
    }
  errors.insert(errors.end(), bad.begin(), bad.end());
}

void check_declared_parameters(const ParameterValues& values, std::vector<std::string>& errors) {
  for (const DeclaredParameter& d : declared_parameters()) {
    if (d.parameter->kind == ParameterKind::matrix)
      check_matrix_value(d.path, *d.parameter, values.matrix(d.path), errors);
    else
      check_parameter_value(d.path, *d.parameter, values.pair(d.path), errors);
  }
}

}  // namespace platoon::core
