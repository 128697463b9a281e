#include "planners/continuous/online.hpp"

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <thread>

#include "support/cpu_time.hpp"

namespace footlab::planners::continuous {

namespace {
using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// The builder's results, shared with the executor.
struct Board {
  std::mutex mutex;
  std::condition_variable changed;
  std::vector<double> ready_at, duration;  // per final step
  bool finished = false;
};

// The executor takes the next final step (ready at `ready`, lasting `duration` in real time):
// it needs it when the previous one ends (at once for the first), plays it from when it has it,
// `speed` times faster than real time; returns when it ends.
double play(std::vector<OnlineStep>& steps, double ready, double duration, double speed, double free_at) {
  OnlineStep step;
  step.ready_at_s = ready;
  step.needed_at_s = free_at < 0 ? ready : free_at;
  step.duration_s = duration;
  steps.push_back(step);
  return std::max(ready, step.needed_at_s) + duration / speed;
}
}  // namespace

OnlineResult run_online(const robot::Robot& raw, const Validity& v, const PathFunction& path, const GoalDisk& goal,
                        const Footprint& start, const wpg::TrajectoryCheck& check, const OnlineOptions& options,
                        const StepsOptions& steps) {
  OnlineResult r;
  Board board;
  const Clock::time_point t0 = Clock::now();
  const double cpu0 = support::thread_cpu_seconds();  // of the builder's thread when simulated
  auto now = [&] { return options.realtime ? since(t0) : support::thread_cpu_seconds() - cpu0; };
  std::vector<double> build_s;

  auto build = [&] {
    StepSetter setter(v, path, goal, start, steps);
    std::vector<wpg::HalfStep> half_steps;
    std::vector<double> overlaps;
    wpg::Sequence seq;
    r.footprints.push_back(start);
    auto publish = [&](std::size_t k) {  // transition k is final
      const double d = seq.start(2 * k + 2 < seq.size() ? 2 * k + 2 : seq.size() - 1) +
                       (2 * k + 2 < seq.size() ? 0 : seq.half_step(seq.size() - 1).duration()) - seq.start(2 * k);
      std::lock_guard<std::mutex> lock(board.mutex);
      board.ready_at.push_back(now());
      board.duration.push_back(d);
      board.changed.notify_all();
    };
    for (;;) {
      const double s0 = now();
      const std::optional<Footprint> f = setter.next();
      if (!f) break;
      for (wpg::HalfStep& h : transition_half_steps(raw, r.footprints.back(), *f)) half_steps.push_back(std::move(h));
      r.footprints.push_back(*f);
      seq = wpg::Sequence(half_steps);
      for (std::size_t j = 0; j < overlaps.size(); ++j) seq.set_overlap(j, overlaps[j]);
      const std::size_t m = half_steps.size() / 2 - 1;  // the new transition
      for (std::size_t j = overlaps.size(); j < 2 * m + 1; ++j)
        overlaps.push_back(options.smooth ? smooth_overlap(raw, seq, j, check, options.max_evaluations).delta : 0);
      build_s.push_back(now() - s0);
      if (m >= 1) publish(m - 1);
    }
    r.complete = setter.done();
    r.failure = setter.failure();
    r.replaced_phi_steps = setter.replaced();
    if (!half_steps.empty()) publish(half_steps.size() / 2 - 1);
    r.motion = seq;
    std::lock_guard<std::mutex> lock(board.mutex);
    board.finished = true;
    board.changed.notify_all();
  };

  if (options.realtime) {
    std::thread builder(build);
    std::thread executor([&] {
      double free_at = -1;  // when the executor finishes the step it plays (-1: not started)
      for (std::size_t k = 0;; ++k) {
        double ready, duration;
        {
          std::unique_lock<std::mutex> lock(board.mutex);
          board.changed.wait(lock, [&] { return board.ready_at.size() > k || board.finished; });
          if (board.ready_at.size() <= k) break;
          ready = board.ready_at[k], duration = board.duration[k];
        }
        free_at = play(r.steps, ready, duration, options.playback_speed, free_at);
        std::this_thread::sleep_for(std::chrono::duration<double>(std::max(0.0, free_at - since(t0))));
      }
    });
    builder.join();
    executor.join();
  } else {
    build();  // the simulated clock: the builder alone, then the executor's schedule from its times
    double free_at = -1;
    for (std::size_t k = 0; k < board.ready_at.size(); ++k)
      free_at = play(r.steps, board.ready_at[k], board.duration[k], options.playback_speed, free_at);
  }

  for (std::size_t k = 0; k < r.steps.size() && k < build_s.size(); ++k) r.steps[k].build_s = build_s[k];
  if (!r.steps.empty()) r.first_step_ready_s = r.steps.front().ready_at_s;
  for (const OnlineStep& s : r.steps) r.all_ready_in_time = r.all_ready_in_time && s.ready_at_s <= s.needed_at_s + 1e-9;
  if (r.motion.size() > 0) {
    r.final_duration_s = r.motion.duration();
    for (std::size_t k = 0; k < r.motion.size(); ++k) r.raw_duration_s += r.motion.half_step(k).duration();
  }
  return r;
}

}  // namespace footlab::planners::continuous
