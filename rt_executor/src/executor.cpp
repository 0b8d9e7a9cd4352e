#include "platoon/rt_executor/executor.hpp"

#include <time.h>

#include <algorithm>
#include <cassert>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "platoon/core/noise.hpp"

namespace platoon::rt {

namespace {

std::int64_t to_ticks(double seconds) {
  return static_cast<std::int64_t>(std::llround(seconds * 1e9));
}

std::size_t total_links(const core::PlatoonModel& pm) {
  std::size_t n = 0;
  for (const auto& o : pm.out) n += o.size();
  return n;
}

std::int64_t monotonic_ns() {
  timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1000000000LL + ts.tv_nsec;
}

void sleep_until_ns(std::int64_t deadline) {
  timespec ts{static_cast<time_t>(deadline / 1000000000LL),
              static_cast<long>(deadline % 1000000000LL)};
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) != 0) {
  }
}

LatencySummary summarise(std::vector<double>& v) {
  LatencySummary s;
  s.count = v.size();
  if (v.empty()) return s;
  auto pct = [&](double q) {
    const std::size_t k = std::min(
        v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5));
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
    return v[k];
  };
  s.p50 = pct(0.5);
  s.p99 = pct(0.99);
  s.max = *std::max_element(v.begin(), v.end());
  return s;
}

}  // namespace

Executor::Executor(const core::Scenario& s, ExecutorOptions o)
    : scenario_(s),
      options_(std::move(o)),
      model_(core::build_platoon(s)),
      queue_(make_queue(options_.queue)),
      channel_(s.channel, s.seed, total_links(model_)),
      T_ticks_(to_ticks(s.measurement.T)),
      Tp_ticks_(to_ticks(s.trigger.T_p)),
      duration_ticks_(to_ticks(s.duration)),
      record_ticks_(to_ticks(s.metrics.record_interval)) {
  const std::size_t n = model_.vehicles.size();
  vehicles_.resize(n);  // never resized again: CVODE wraps each x in place
  for (std::size_t i = 0; i < n; ++i) {
    vehicles_[i].held = core::initial_held(model_, s, static_cast<int>(i));
    vehicles_[i].x = core::initial_state(model_, s, static_cast<int>(i), vehicles_[i].held);
  }
  // Links in (sender, receiver) order; each knows the slot of its sender in the receiver's table.
  link_offset_.resize(n + 1, 0);
  for (std::size_t j = 0; j < n; ++j) {
    link_offset_[j] = static_cast<std::uint32_t>(links_.size());
    for (int r : model_.out[j]) {
      const auto& in = model_.vehicles[static_cast<std::size_t>(r - 1)].in;
      const auto it = std::find_if(in.begin(), in.end(), [&](const core::NeighbourLink& l) {
        return l.j == static_cast<int>(j + 1);
      });
      links_.push_back(
          {static_cast<std::uint32_t>(r - 1), static_cast<std::uint32_t>(it - in.begin())});
    }
  }
  link_offset_[n] = static_cast<std::uint32_t>(links_.size());
  if (s.integrator.kind == core::IntegratorKind::cvode)
    integrator_ = make_cvode(model_, vehicles_, s.integrator, s.integrator.h_max);
  else
    integrator_ = make_rk4(model_.reference, s.integrator.h_max, vehicles_.size());
  queue_->reserve(4 * n + 4 * links_.size() + 16);
  packets_.reserve(links_.size() + 16);
}

Executor::~Executor() = default;

void Executor::advance(std::size_t i, std::int64_t tick) {
  VehicleRuntime& v = vehicles_[i];
  if (v.tick == tick) return;
  assert(tick > v.tick);
  integrator_->advance(i, model_.vehicles[i], v, seconds(v.tick), seconds(tick));
  v.tick = tick;
}

void Executor::on_sample(std::int64_t tick) {
  const std::int64_t k = tick / T_ticks_;
  const bool checks = model_.trigger.policy == core::TriggerPolicy::event ||
                      model_.trigger.policy == core::TriggerPolicy::self_guard;
  for (std::size_t i = 0; i < vehicles_.size(); ++i) {
    advance(i, tick);
    VehicleRuntime& v = vehicles_[i];
    const int stride = model_.vehicles[i].axis_stride();
    for (int a = 0; a < core::kAxes; ++a)
      v.held.p_meas[a] =
          v.x[static_cast<std::size_t>(a * stride + core::slot::p)] +
          core::measurement_noise(scenario_.seed, model_.vehicles[i].id, a, k, model_.zeta_bar);
    v.dirty = true;
    if (checks) queue_->insert(tick, Phase::trigger, static_cast<std::uint32_t>(i + 1), kCheck, 0);
  }
  // Observers see the sample instant after its packets and triggers (the record phase), so
  // the hold error they measure is the one the policy leaves in place at that instant.
  if (observe_samples_) queue_->insert(tick, Phase::record, 0, kObserve, 0);
  if (tick + T_ticks_ < duration_ticks_)
    queue_->insert(tick + T_ticks_, Phase::sample, 0, kSample, 0);
}

void Executor::on_trigger(std::size_t i, std::int64_t tick, core::TriggerTerm ended_by,
                          Sink& sink) {
  advance(i, tick);
  const core::VehicleModel& m = model_.vehicles[i];
  VehicleRuntime& v = vehicles_[i];
  const core::TriggerParams& tp = model_.trigger;
  const double t = seconds(tick);

  TriggerRecord rec;
  rec.t = t;
  rec.vehicle = m.id;
  rec.ended_by = ended_by;
  if (v.last_trigger_tick >= 0) rec.since_last = seconds(tick - v.last_trigger_tick);

  core::AxisTerms terms[2];
  core::ideal_control(m, model_.reference, v.held, t, v.x.data(), terms);
  for (int a = 0; a < core::kAxes; ++a)
    v.held.u[a] = rec.u[a] = core::saturate_input(m.plant, a, terms[a].u_bar);
  v.dirty = true;

  std::int64_t next = -1;
  switch (tp.policy) {
    case core::TriggerPolicy::self:
    case core::TriggerPolicy::self_guard: {
      core::control_derivative(m, model_.reference, v.held, t, v.x.data(), terms, model_.udot_step,
                               rec.u_dot);
      const core::TriggerDecision d = core::self_trigger_interval(tp, v.held.u, rec.u_dot);
      rec.next_term = d.term;
      next =
          tp.timing == core::TriggerTiming::sampled
              ? tick + core::sampled_steps(d.interval, model_.T) * T_ticks_
              : tick + std::max<std::int64_t>(1, to_ticks(d.interval));  // real time, ns resolution
      break;
    }
    case core::TriggerPolicy::periodic:
      rec.next_term = core::TriggerTerm::periodic;
      next = tick + Tp_ticks_;
      break;
    case core::TriggerPolicy::event:
      rec.next_term = core::TriggerTerm::event;
      break;
  }
  v.next_trigger = {};
  if (next >= 0) {
    rec.next_interval = seconds(next - tick);
    v.pending_term = rec.next_term;
    if (next < duration_ticks_)
      v.next_trigger =
          queue_->insert(next, Phase::trigger, static_cast<std::uint32_t>(i + 1), kTrigger, 0);
  }
  v.last_trigger_tick = tick;
  ++v.triggers;

  // Broadcast (t_s, p̂, v̂, u) to every out-neighbour (MODEL.md §5).
  core::Packet pk;
  pk.t_s = t;
  pk.seq = ++v.packets_sent;
  const int stride = m.axis_stride();
  for (int a = 0; a < core::kAxes; ++a) {
    pk.p_hat[a] = v.x[static_cast<std::size_t>(a * stride + core::slot::p_hat)];
    pk.v_hat[a] = v.x[static_cast<std::size_t>(a * stride + core::slot::v_hat)];
    pk.u[a] = v.held.u[a];
  }
  for (std::uint32_t l = link_offset_[i]; l < link_offset_[i + 1]; ++l) {
    const Transmission tx = channel_.transmit(l, pk.seq);
    if (tx.dropped) continue;
    if (tx.delay_ticks == 0) {
      deliver(l, pk, tick, sink);
      continue;
    }
    if (tick + tx.delay_ticks >= duration_ticks_) continue;  // would arrive after the run
    std::uint32_t slot;
    if (!free_packets_.empty()) {
      slot = free_packets_.back();
      free_packets_.pop_back();
      packets_[slot] = {l, pk};
    } else {
      slot = static_cast<std::uint32_t>(packets_.size());
      packets_.push_back({l, pk});
    }
    queue_->insert(tick + tx.delay_ticks, Phase::packet, links_[l].receiver + 1, kPacket, slot);
  }
  sink.on_trigger(rec, view(tick));
}

void Executor::deliver(std::uint32_t link, const core::Packet& pk, std::int64_t tick, Sink& sink) {
  const Link& l = links_[link];
  advance(l.receiver, tick);  // the old prediction governs the receiver up to now
  core::Packet& held = vehicles_[l.receiver].held.neighbours[l.slot];
  if (pk.seq > held.seq) {
    held = pk;
    vehicles_[l.receiver].dirty = true;
    channel_.count_delivered();
    sink.on_packet(static_cast<int>(l.receiver + 1), pk, seconds(tick), true);
  } else {
    channel_.count_stale();  // out of order: older than the newest one received
    sink.on_packet(static_cast<int>(l.receiver + 1), pk, seconds(tick), false);
  }
}

void Executor::on_check(std::size_t i, std::int64_t tick, Sink& sink) {
  advance(i, tick);
  VehicleRuntime& v = vehicles_[i];
  double u_bar[2];
  core::ideal_control(model_.vehicles[i], model_.reference, v.held, seconds(tick), v.x.data(),
                      u_bar);
  if (!core::hold_error_reached(model_.trigger, v.held.u, u_bar)) return;
  const bool guard = model_.trigger.policy == core::TriggerPolicy::self_guard;
  if (guard) queue_->cancel(v.next_trigger);
  on_trigger(i, tick, guard ? core::TriggerTerm::guard : core::TriggerTerm::event, sink);
}

RunResult Executor::run(Sink& sink) {
  if (ran_) throw std::logic_error("Executor::run called twice");
  ran_ = true;
  const auto wall_start = std::chrono::steady_clock::now();
  const std::size_t n = vehicles_.size();
  RunResult res;
  res.duration = scenario_.duration;
  res.total_samples = duration_ticks_ / T_ticks_;

  queue_->insert(0, Phase::sample, 0, kSample, 0);
  for (std::size_t i = 0; i < n; ++i)
    vehicles_[i].next_trigger =
        queue_->insert(0, Phase::trigger, static_cast<std::uint32_t>(i + 1), kTrigger, 0);
  observe_samples_ = sink.wants_samples();
  const bool records = sink.wants_records();
  if (records) queue_->insert(0, Phase::record, 0, kRecord, 0);
  sink.on_start(view(0));

  const bool rt = options_.realtime_speed > 0.0;
  std::vector<double> lateness, compute;
  if (rt) {
    res.realtime.enabled = true;
    res.realtime.speed = options_.realtime_speed;
  }
  const std::int64_t wall0 = rt ? monotonic_ns() : 0;
  const std::int64_t progress_every = to_ticks(1.0);
  std::int64_t next_progress = progress_every;

  Fingerprint fp;
  while (!queue_->empty()) {
    const Event e = queue_->pop();
    if (e.key.tick >= duration_ticks_) break;  // events at exactly t = duration are not run
    // Kept in release builds: one compare per event, and a broken queue must not go unnoticed.
    if (e.key.tick < now_) throw std::logic_error("event queue returned an event in the past");
    now_ = e.key.tick;
    if (e.key.phase != Phase::record) {  // records observe; they do not change the simulation
      fp.add(static_cast<std::uint64_t>(e.key.tick));
      fp.add((static_cast<std::uint64_t>(e.key.phase) << 32) | e.key.vehicle);
      ++res.events;
    }

    std::int64_t started = 0, deadline = 0;
    if (rt) {
      deadline =
          wall0 + static_cast<std::int64_t>(static_cast<double>(now_) / options_.realtime_speed);
      if (monotonic_ns() < deadline) sleep_until_ns(deadline);
      started = monotonic_ns();
      lateness.push_back(static_cast<double>(started - deadline));
    }
    switch (e.kind) {
      case kSample:
        on_sample(now_);
        break;
      case kTrigger: {
        const std::size_t i = e.key.vehicle - 1;
        on_trigger(i, now_, now_ == 0 ? core::TriggerTerm::start : vehicles_[i].pending_term, sink);
        break;
      }
      case kCheck:
        on_check(e.key.vehicle - 1, now_, sink);
        break;
      case kPacket: {
        const PendingPacket pp = packets_[e.payload];
        free_packets_.push_back(e.payload);
        deliver(pp.link, pp.packet, now_, sink);
        break;
      }
      case kObserve:
        sink.on_sample(view(now_));
        break;
      case kRecord:
        for (std::size_t i = 0; i < n; ++i) advance(i, now_);
        sink.on_record(view(now_));
        if (now_ + record_ticks_ < duration_ticks_)
          queue_->insert(now_ + record_ticks_, Phase::record, 0, kRecord, 0);
        break;
    }
    if (rt) {
      const std::int64_t finished = monotonic_ns();
      if (e.kind == kTrigger || e.kind == kCheck)
        compute.push_back(static_cast<double>(finished - started));
      const std::int64_t next_sample = (now_ / T_ticks_ + 1) * T_ticks_;
      if (finished > wall0 + static_cast<std::int64_t>(static_cast<double>(next_sample) /
                                                       options_.realtime_speed))
        ++res.realtime.deadline_misses;
    }
    if (options_.progress && now_ >= next_progress) {
      options_.progress(seconds(now_), scenario_.duration);
      next_progress += progress_every;
    }
  }

  for (std::size_t i = 0; i < n; ++i) advance(i, duration_ticks_);
  now_ = duration_ticks_;
  for (const VehicleRuntime& v : vehicles_) {
    for (int j = 0; j < model_.vehicles.front().state_size(); ++j)
      fp.add_double(v.x[static_cast<std::size_t>(j)]);
    res.triggers.push_back(v.triggers);
  }
  res.fingerprint = fp.value();
  res.channel = channel_.counters();
  res.integrator = integrator_->stats();
  if (rt) {
    res.realtime.lateness_ns = summarise(lateness);
    res.realtime.compute_ns = summarise(compute);
  }
  sink.on_finish(view(duration_ticks_));
  res.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return res;
}

}  // namespace platoon::rt
