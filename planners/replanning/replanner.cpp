#include "planners/replanning/replanner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "planners/discrete/plan_motion.hpp"
#include "planners/robot/body.hpp"
#include "support/rng.hpp"

namespace footlab::planners::replanning {

Work& Work::operator+=(const Work& o) {
  transition_checks += o.transition_checks, search_checks += o.search_checks, point_tests += o.point_tests, motion_samples += o.motion_samples, setups += o.setups;
  wall_s += o.wall_s;
  return *this;
}

std::optional<std::size_t> transition_index(const discrete::TransitionModel& model, Side support,
                                            const scene::Step& step) {
  for (std::size_t i = 0; i < model.size(); ++i) {
    const scene::Step m = model.step(i, support);
    if (m.x == step.x && m.y == step.y && m.theta_deg == step.theta_deg) return i;
  }
  return std::nullopt;
}

namespace {

// Measures a job's wall-clock time into work.wall_s.
struct WallTimer {
  Work& work;
  std::chrono::steady_clock::time_point t0 = std::chrono::steady_clock::now();
  ~WallTimer() { work.wall_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); }
};

double wrap_degrees(double a) {
  a = std::fmod(a, 360.0);
  if (a > 180) a -= 360;
  if (a <= -180) a += 360;
  return a;
}

// The first half-step where `next` differs from `old` (their overlaps and steps compared).
std::optional<std::size_t> first_changed_half_step(const Motion& old, const Motion& next) {
  std::optional<std::size_t> d;
  const std::size_t n = std::min(old.steps.size(), next.steps.size());
  for (std::size_t k = 0; k < n && !d; ++k) {
    const scene::Step &a = old.steps[k], &b = next.steps[k];
    if (a.x != b.x || a.y != b.y || a.theta_deg != b.theta_deg) d = 2 * k;
  }
  if (!d && old.steps.size() != next.steps.size()) d = 2 * n;
  const auto &oa = old.seq.overlaps(), &ob = next.seq.overlaps();
  for (std::size_t j = 0; j < std::min(oa.size(), ob.size()); ++j)
    if (oa[j] != ob[j]) {
      if (!d || j + 1 < *d) d = j + 1;
      break;
    }
  return d;
}

}  // namespace

Replanner::Replanner(const discrete::SimpleSetup& base, RepairSettings settings, std::uint64_t seed)
    : base_(base), settings_(std::move(settings)), seed_(seed) {}

std::optional<scene::Plan> Replanner::plan_from(const discrete::SimpleSetup& setup, const scene::Scene& world,
                                                const scene::Footprint& from, const scene::Goal& goal, Work& work,
                                                bool improver, std::uint64_t* iterations,
                                                std::optional<std::uint64_t> max_iterations,
                                                std::optional<std::uint64_t> query_index) {
  scene::Scene s = world;
  s.start = from;
  s.goal = goal;
  const discrete::SimpleSetup query(setup, s);
  ++work.setups;
  discrete::Termination termination;
  const std::string& name = improver ? settings_.improver : settings_.planner;
  termination.max_iterations = max_iterations ? *max_iterations
                                 : improver  ? settings_.improver_iterations
                                             : settings_.iterations;
  // A repair must take over within the step the robot is making: the RRT's first plan (the
  // thesis's stop rule) and no shortening; the improver, in idle time, shortens.
  discrete::PlannerSettings planner_settings;
  planner_settings.shorten = improver;
  const discrete::SolveResult r =
      query.solve(name, support::derive_seed(seed_, query_index ? *query_index : queries_++), termination, planner_settings);
  (name == "astar" || name == "arastar" ? work.search_checks : work.transition_checks) += r.counts.checks;
  work.point_tests += query.point_tests();
  if (iterations) *iterations = r.iterations;
  if (!r.plan.found) return std::nullopt;
  return r.plan;
}

bool Replanner::transitions_free(const discrete::SimpleSetup& setup, const std::vector<scene::Footprint>& footprints,
                                 const std::vector<scene::Step>& steps, std::size_t from, Work& work) {
  const auto checker = setup.make_checker();
  const std::uint64_t tests_before = setup.point_tests();
  bool free = true;
  for (std::size_t k = from; k < steps.size() && free; ++k) {
    const auto i = transition_index(setup.model(), footprints[k].foot, steps[k]);
    free = i && checker->free(footprints[k], *i);
  }
  work.transition_checks += checker->counts().checks;
  work.point_tests += setup.point_tests() - tests_before;
  return free;
}

void Replanner::resmooth(Motion& m, const scene::Scene& world, std::size_t first, std::size_t last, double commit,
                         Work& work) {
  const robot::Robot& robot = base_.robot();
  const robot::SelfCollision self(robot);
  const scene::Scene clear = discrete::clearance_scene(world);  // the planners' margin from the boxes
  const scene::RobotBoxCollision boxes(robot, clear);
  ++work.setups;
  const double dt = robot.gait.sample_dt;
  const wpg::TrajectoryCheck check = [&](const wpg::Sequence& s, double a, double b) {
    work.motion_samples += static_cast<std::uint64_t>(std::max(0.0, (b - a) / dt)) + 1;
    return discrete::motion_free(robot, clear, boxes, s, a, b, &self);  // and the kinematic check
  };
  last = std::min(last, m.seq.overlaps().size());
  for (std::size_t j = first; j < last; ++j) {
    // Delta_j moves half-step j + 1 to s_j + T - Delta_j, which must stay after `commit`.
    const double max_delta = m.seq.start(j) + m.seq.half_step(j).duration() - commit;
    wpg::smooth_overlap(robot, m.seq, j, check, {}, max_delta);
    m.searched_overlaps = std::max(m.searched_overlaps, j + 1);
  }
}

std::optional<Motion> Replanner::initial(const scene::Scene& world, Work& work) {
  const WallTimer timer{work};
  auto plan = plan_from(base_, world, world.start, world.goal, work, true);
  if (!plan) plan = plan_from(base_, world, world.start, world.goal, work);
  if (!plan) return std::nullopt;
  Motion m = raw_motion(base_.robot(), world.start, plan->steps);
  resmooth(m, world, 0, m.seq.overlaps().size(), -std::numeric_limits<double>::infinity(), work);
  return m;
}

bool Replanner::still_valid(const Motion& motion, const scene::Scene& world, double t, Work& work) {
  const WallTimer timer{work};
  const scene::Footprint& last = motion.footprints.back();
  if (!world.reaches_goal(last.x, last.y)) return false;
  return motion_free_after(motion, world, t, work);
}

bool Replanner::motion_free_after(const Motion& motion, const scene::Scene& world, double t, Work& work) {
  // The real bodies along the motion still to be played (§5.4: "the localization information is
  // read to check for potential collisions" along the planned trajectory): the obstacle points of
  // the planners' checks are a sampling of the boxes' surfaces that a foot can slip between.
  const robot::Robot& robot = base_.robot();
  // With the planners' margin, as the motion was planned and smoothed: a box moved within 1 cm
  // of the motion asks for a repair.
  scene::Scene ws = discrete::clearance_scene(world);
  ws.start = motion.start;
  const scene::RobotBoxCollision boxes(robot, ws);
  ++work.setups;
  const double end = motion.duration();
  if (end < t) return true;
  work.motion_samples += static_cast<std::uint64_t>((end - t) / robot.gait.sample_dt) + 1;
  return discrete::motion_free(robot, ws, boxes, motion.seq, t, end);
}

namespace {

// The first step whose landing half-step starts at `commit` or later (steps.size() + 1 if none:
// even the closing half-step has started); the steps before it are kept as they are.
std::size_t first_changeable(const Motion& motion, double commit) {
  std::size_t keep = 0;
  while (keep <= motion.steps.size() && motion.seq.start(motion.landing(keep)) < commit) ++keep;
  return keep;
}

}  // namespace

std::optional<Handover> Replanner::repair(const Motion& motion, const scene::Scene& world, double t, Work& work) {
  const WallTimer timer{work};
  const double commit = t + settings_.commit_s;
  const std::size_t n = motion.steps.size();
  const std::size_t keep = first_changeable(motion, commit);
  if (keep > n) return std::nullopt;  // even the closing half-step has started
  scene::Scene ws = world;
  ws.start = motion.start;
  const discrete::SimpleSetup setup(base_, ws);
  ++work.setups;
  const scene::Footprint& from = motion.footprints[keep];
  const scene::Footprint& last = motion.footprints.back();
  const bool reaches = world.reaches_goal(last.x, last.y);

  // The old steps from `keep` that collide in the new scene.
  std::optional<std::size_t> last_bad;
  {
    const auto checker = setup.make_checker();
    const std::uint64_t tests_before = setup.point_tests();
    for (std::size_t k = keep; k < n; ++k) {
      const auto i = transition_index(setup.model(), motion.footprints[k].foot, motion.steps[k]);
      if (!i || !checker->free(motion.footprints[k], *i)) last_bad = k;
    }
    work.transition_checks += checker->counts().checks;
    work.point_tests += setup.point_tests() - tests_before;
  }
  struct Option {
    std::string kind;
    std::vector<scene::Step> tail;
  };
  std::vector<Option> options;
  const std::vector<scene::Step> old_tail(motion.steps.begin() + static_cast<std::ptrdiff_t>(keep), motion.steps.end());
  if (reaches && !last_bad) options.push_back({"resmooth", old_tail});
  // To the goal first: its effort bounds the rejoin query's, and its length tells whether a
  // rejoin can still win. The queries keep their seeds (the rejoin's first when it is possible).
  const bool rejoin_possible = reaches && last_bad && *last_bad + 2 <= n;
  const std::uint64_t rejoin_query = rejoin_possible ? queries_++ : 0;
  std::uint64_t goal_iterations = 0;
  const std::optional<scene::Plan> to_goal = plan_from(setup, ws, from, world.goal, work, false, &goal_iterations);
  // Back onto the old plan after the collision: one footprint past the last colliding step. It
  // gets at most the iterations the goal query used (all of them when that one failed): the two
  // queries of §5.4 with the same effort, the latency of the repair bounded by twice the goal
  // query's.
  auto rejoin = [&]() -> std::optional<Option> {
    const std::size_t m = *last_bad + 2;
    const scene::Footprint& target = motion.footprints[m];
    const std::uint64_t budget = to_goal ? goal_iterations : settings_.iterations;
    const auto p = plan_from(setup, ws, from, {target.x, target.y, settings_.rejoin_radius}, work, false, nullptr,
                             budget, rejoin_query);
    if (!p) return std::nullopt;
    const scene::Footprint& g = p->footprints.back();
    if (g.foot != target.foot || std::abs(wrap_degrees(g.theta_deg - target.theta_deg)) > settings_.rejoin_yaw_deg)
      return std::nullopt;
    std::vector<scene::Step> tail = p->steps;
    tail.insert(tail.end(), motion.steps.begin() + static_cast<std::ptrdiff_t>(m), motion.steps.end());
    // The old steps from the rejoining footprint, checked again where they now land.
    const std::vector<scene::Step> rest(tail.begin() + static_cast<std::ptrdiff_t>(p->steps.size()), tail.end());
    const std::vector<scene::Footprint> fps = scene::footprints_of(g, rest);
    if (!world.reaches_goal(fps.back().x, fps.back().y) || !transitions_free(setup, fps, rest, 0, work))
      return std::nullopt;
    return Option{"rejoin", std::move(tail)};
  };
  // A rejoin keeps at least the n - m old steps after its footprint and wins only with no more
  // steps than the goal plan (ties go to it): when they alone outnumber the goal plan's steps it
  // can only be the fallback of a goal plan that fails the real-body check, and is planned then.
  const bool rejoin_first = rejoin_possible && (!to_goal || n - (*last_bad + 2) <= to_goal->steps.size());
  if (rejoin_first)
    if (auto o = rejoin()) options.push_back(std::move(*o));
  if (to_goal) options.push_back({"goal", to_goal->steps});
  std::stable_sort(options.begin(), options.end(),
                   [](const Option& a, const Option& b) { return a.tail.size() < b.tail.size(); });
  for (const Option& option : options)
    if (auto h = splice(motion, ws, keep, option.tail, option.kind, commit, true, work)) return h;
  if (rejoin_possible && !rejoin_first)
    if (const auto o = rejoin())
      if (auto h = splice(motion, ws, keep, o->tail, o->kind, commit, true, work)) return h;
  return splice(motion, ws, keep, {}, "stop", commit, false, work);  // always accepted
}

std::optional<Handover> Replanner::splice(const Motion& motion, const scene::Scene& ws, std::size_t keep,
                                          const std::vector<scene::Step>& tail, const std::string& kind,
                                          double commit, bool check, Work& work) {
  const robot::Robot& robot = base_.robot();
  Motion next = replace_steps(robot, motion, keep, tail);
  const std::size_t horizon = keep == 0 ? 0 : 2 * keep - 1;
  resmooth(next, ws, next.searched_overlaps, horizon + 2 * settings_.smooth_steps, commit, work);
  // The real bodies along everything that may have changed (the closing half-step is no
  // transition of the model, and the planner's obstacle points sample the boxes' surfaces).
  if (check && !motion_free_after(next, ws, commit, work)) return std::nullopt;
  const auto d = first_changed_half_step(motion, next);
  Handover h;
  h.splice_t = d ? splice_time(motion, next, *d) : std::numeric_limits<double>::infinity();
  h.kind = kind;
  h.first_step = keep;
  h.replaced_steps = motion.steps.size() - keep;
  h.new_steps = tail.size();
  h.motion = std::move(next);
  return h;
}

std::optional<Handover> Replanner::improve(const Motion& motion, const scene::Scene& world, double t, Work& work) {
  const WallTimer timer{work};
  const double commit = t + settings_.improve_commit_s;
  const std::size_t n = motion.steps.size();
  const std::size_t keep = first_changeable(motion, commit);
  if (keep >= n) return std::nullopt;  // nothing left to shorten
  scene::Scene ws = world;
  ws.start = motion.start;
  const auto p = plan_from(base_, ws, motion.footprints[keep], world.goal, work, true);
  if (!p || p->steps.size() >= n - keep) return std::nullopt;
  auto h = splice(motion, ws, keep, p->steps, "improve", commit, true, work);
  if (h) h->motion.improvement_tried = true;
  return h;
}

std::optional<Handover> Replanner::smooth_next(const Motion& motion, const scene::Scene& world, double t, Work& work) {
  if (motion.searched_overlaps >= motion.seq.overlaps().size()) return std::nullopt;
  const WallTimer timer{work};
  scene::Scene ws = world;
  ws.start = motion.start;
  Handover h;
  h.kind = "smooth";
  h.motion = motion;
  const std::size_t j = motion.searched_overlaps;
  resmooth(h.motion, ws, j, j + 1, t + settings_.commit_s, work);
  const auto d = first_changed_half_step(motion, h.motion);
  h.splice_t = d ? splice_time(motion, h.motion, *d) : std::numeric_limits<double>::infinity();
  h.first_step = j / 2;
  return h;
}

}  // namespace footlab::planners::replanning
