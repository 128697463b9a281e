#include "planners/replanning/loop.hpp"

#include <chrono>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <thread>

namespace footlab::planners::replanning {

namespace {

constexpr int kAttempts = 4;  // a repair that comes too late is tried again from then

// The events applied up to t, and what the planner sees.
struct WorldClock {
  const Scenario& scenario;
  std::size_t applied = 0;
  scene::Scene scene;
  explicit WorldClock(const Scenario& s) : scenario(s), scene(scene_of(s, world_after(s, 0))) {}
  // Applies the events due at t; returns their indices.
  std::vector<std::size_t> advance(double t) {
    std::vector<std::size_t> due;
    while (applied < scenario.events.size() && scenario.events[applied].t <= t) due.push_back(applied++);
    if (!due.empty()) scene = scene_of(scenario, world_after(scenario, applied));
    return due;
  }
};

void record_repair(EventRecord& r, const Handover& h, const Motion& current) {
  r.repair = h.kind;
  r.first_step = h.first_step;
  r.replaced_steps = h.replaced_steps;
  r.new_steps = h.new_steps;
  r.splice_t = h.splice_t;
  const std::size_t executing = current.step_at(r.t);
  r.steps_after_current = h.first_step >= executing ? h.first_step - executing : 0;
}

Run prepare(const Scenario& scenario, Replanner& planner, const robot::Robot& robot) {
  Run run;
  for (const Event& e : scenario.events) {
    EventRecord r;
    r.t = e.t;
    r.kind = e.kind;
    run.events.push_back(r);
  }
  const scene::Scene at_start = scene_of(scenario, world_after(scenario, 0));
  auto initial = planner.initial(at_start, run.initial_work);
  run.planned = initial.has_value();
  run.final_motion = initial ? std::move(*initial) : raw_motion(robot, scenario.scene.start, {});
  return run;
}

void finish(Run& run, const Scenario& scenario) {
  const scene::Goal goal = world_after(scenario, scenario.events.size()).goal;
  const scene::Footprint& last = run.final_motion.footprints.back();
  run.reached_goal = run.planned && std::hypot(last.x - goal.x, last.y - goal.y) <= goal.radius;
  run.duration_s = run.executed.empty() ? 0 : run.executed.back().t;
}

Run simulate(const Scenario& scenario, const discrete::SimpleSetup& base, const RunOptions& options) {
  const robot::Robot& robot = base.robot();
  const double dt = robot.gait.sample_dt;
  Replanner planner(base, scenario.settings, options.seed);
  Run run = prepare(scenario, planner, robot);
  Motion& current = run.final_motion;
  WorldClock world(scenario);
  std::deque<std::size_t> pending;
  struct InFlight {
    Handover h;
    double ready = 0;
    std::optional<std::size_t> event;
  };
  std::optional<InFlight> flight;
  double planner_free = 0;
  bool idle_job = false;  // the planner's current job is idle-time work, which an event interrupts
  for (std::size_t i = 0;; ++i) {
    const double t = static_cast<double>(i) * dt;
    if (t > options.max_time_s) break;
    for (std::size_t e : world.advance(t)) pending.push_back(e);
    // An event stops idle-time work (the planners' termination flag): its result is dropped.
    if (idle_job && !pending.empty() && planner_free > t) {
      if (flight && !flight->event) flight.reset();
      planner_free = t;
      idle_job = false;
    }
    if (flight && flight->ready <= t) {
      current = std::move(flight->h.motion);
      run.splices.push_back({flight->h.splice_t, flight->ready, flight->h.kind, flight->event.value_or(0)});
      if (flight->event) run.events[*flight->event].ready_t = flight->ready;
      flight.reset();
    }
    // The planner takes its next job when it is free: the next event, or else idle smoothing.
    while (!flight && planner_free <= t) {
      idle_job = pending.empty();
      if (!pending.empty()) {
        const std::size_t e = pending.front();
        pending.pop_front();
        EventRecord& r = run.events[e];
        Work w;
        const bool valid = planner.still_valid(current, world.scene, t, w);
        double now = t + options.cost.seconds(w);
        if (!valid) {
          r.detected_t = now;
          r.repair = "too late";
          for (int attempt = 0; attempt < kAttempts; ++attempt) {
            Work wr;
            auto h = planner.repair(current, world.scene, now, wr);
            w += wr;
            now += options.cost.seconds(wr);
            if (!h) break;
            if (h->splice_t >= now) {
              record_repair(r, *h, current);
              flight = InFlight{std::move(*h), now, e};
              break;
            }
          }
        }
        r.work = w;
        planner_free = now;
      } else {
        // Idle: first try to shorten the rest of the path (once per set of steps: a repair
        // brings new ones), then smooth the overlaps left raw.
        Work w;
        std::optional<Handover> h;
        if (!current.improvement_tried) {
          h = planner.improve(current, world.scene, t, w);
          run.idle_work += w;
          current.improvement_tried = true;
          if (!h) {
            planner_free = t + options.cost.seconds(w);
            break;
          }
        } else {
          h = planner.smooth_next(current, world.scene, t, w);
          run.idle_work += w;
        }
        if (!h) {
          planner_free = t + dt;
          break;
        }
        const double ready = t + options.cost.seconds(w);
        if (h->splice_t >= ready) flight = InFlight{std::move(*h), ready, std::nullopt};
        planner_free = ready;
      }
    }
    if (t > current.duration()) break;  // at rest in double support
    run.executed.push_back(sample_at(robot, current, t));
    run.events_applied.push_back(world.applied);
  }
  finish(run, scenario);
  return run;
}

// The wall clock: the planner on its own thread, the controller ticking every 5 ms.
Run realtime(const Scenario& scenario, const discrete::SimpleSetup& base, const RunOptions& options) {
  const robot::Robot& robot = base.robot();
  const double dt = robot.gait.sample_dt;
  Replanner planner(base, scenario.settings, options.seed);
  Run run = prepare(scenario, planner, robot);
  WorldClock world(scenario);
  std::mutex mutex;
  std::condition_variable wake;
  std::deque<std::size_t> pending;
  std::optional<std::pair<Handover, std::optional<std::size_t>>> slot;  // the planner's hand-over
  bool done = false;
  const auto t0 = std::chrono::steady_clock::now();
  auto now = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };

  std::thread planner_thread([&] {
    std::unique_lock lock(mutex);
    while (!done) {
      wake.wait_for(lock, std::chrono::milliseconds(5));
      if (done || slot) continue;  // one hand-over at a time
      const Motion current = run.final_motion;
      const scene::Scene scene = world.scene;
      std::optional<std::size_t> e;
      if (!pending.empty()) e = pending.front(), pending.pop_front();
      lock.unlock();
      Work w;
      std::optional<Handover> h;
      bool valid = true;
      std::optional<double> detected;
      if (e) {
        valid = planner.still_valid(current, scene, now(), w);
        if (!valid) {
          detected = now();
          h = planner.repair(current, scene, now(), w);
        }
      } else {
        if (current.improvement_tried) {
          h = planner.smooth_next(current, scene, now(), w);
        } else {
          h = planner.improve(current, scene, now(), w);
          lock.lock();
          // Tried on these steps, unless a hand-over changed them meanwhile.
          if (run.final_motion.steps.size() == current.steps.size() && run.final_motion.duration() == current.duration())
            run.final_motion.improvement_tried = true;
          lock.unlock();
        }
      }
      lock.lock();
      if (!e) run.idle_work += w;
      if (e) {
        EventRecord& r = run.events[*e];
        r.work += w;
        if (detected && !r.detected_t) r.detected_t = detected;
        if (h) record_repair(r, *h, current);
        else if (!valid) r.repair = "too late";
      }
      if (h) slot.emplace(std::move(*h), e);
      else if (!e && !h) {  // nothing to smooth: wait for an event
        lock.unlock();
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
        lock.lock();
      }
    }
  });

  for (std::size_t i = 0;; ++i) {
    const double t = static_cast<double>(i) * dt;
    std::this_thread::sleep_until(t0 + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                           std::chrono::duration<double>(t)));
    std::unique_lock lock(mutex);
    for (std::size_t e : world.advance(t)) pending.push_back(e);
    if (slot) {
      auto& [h, e] = *slot;
      if (h.splice_t >= t) {  // the samples it changes are not played yet
        run.final_motion = std::move(h.motion);
        run.splices.push_back({h.splice_t, t, h.kind, e.value_or(0)});
        if (e) run.events[*e].ready_t = t;
      } else if (e) {
        run.events[*e].repair = "too late";
        pending.push_front(*e);  // planned again from the motion as it is
      }
      slot.reset();
    }
    wake.notify_all();
    const bool over = t > run.final_motion.duration() || t > options.max_time_s;
    if (!over) {
      run.executed.push_back(sample_at(robot, run.final_motion, t));
      run.events_applied.push_back(world.applied);
    }
    if (over) {
      done = true;
      lock.unlock();
      wake.notify_all();
      break;
    }
  }
  planner_thread.join();
  finish(run, scenario);
  return run;
}

}  // namespace

Run run_scenario(const Scenario& scenario, const discrete::SimpleSetup& base, const RunOptions& options) {
  return options.realtime ? realtime(scenario, base, options) : simulate(scenario, base, options);
}

}  // namespace footlab::planners::replanning
