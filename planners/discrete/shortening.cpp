#include "planners/discrete/shortening.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <unordered_map>

namespace footlab::planners::discrete {

namespace {

// The tube's order counts a move over a hole this many times its length (a half-swing may pass
// over a hole, no foot lands in it): the order follows the floor beside a hole, and still
// crosses one that a stride spans.
constexpr double kOverHoleWeight = 4;

struct State {
  scene::Footprint f;
  double height = 0;  // of the swing in the air
  double turn = 0;    // the turns of the transitions from the start (TransitionModel::turn, rad)
  std::int64_t parent = -1;
  std::uint32_t transition = 0, g = 0;
};

// An edge waiting to be checked: transition `transition` from state `from`.
struct Edge {
  double key, turn;  // turn: the state's it leads to
  std::uint32_t g, from, transition;
  std::int32_t plan_step = -1;  // an edge of the plan itself: the index of the footprint it lands
  // Smallest key first; ties: deeper first, then by state and transition (a total order, so the
  // search is deterministic).
  bool operator>(const Edge& o) const {
    if (key != o.key) return key > o.key;
    if (g != o.g) return g < o.g;
    if (from != o.from) return from > o.from;
    return transition > o.transition;
  }
};

double segment_distance(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - a - t * ab).norm();
}

}  // namespace

// The distance to the goal disk inside the tube, on a grid of `cell` (8-connected Dijkstra from
// the cells whose centre is in the disk, through the cells whose centre is in the tube, each
// move costing its length times the weight of the cell it enters, `weight(x, y)` at the cell's
// centre, 0 for a cell the path cannot enter): the order of the tube's search, which follows the
// corridor instead of being lured into its dead ends by the straight-line distance (the pruning
// keeps the Euclidean bound, which is admissible).
class TubeField {
 public:
  template <class Weight>
  TubeField(const std::vector<Eigen::Vector2d>& polyline, double tube, const scene::Goal& goal, Weight weight) {
    lo_ = hi_ = polyline.front();
    for (const auto& p : polyline) lo_ = lo_.cwiseMin(p), hi_ = hi_.cwiseMax(p);
    lo_.array() -= tube + kCell;
    hi_.array() += tube + kCell;
    nx_ = static_cast<int>(std::ceil((hi_.x() - lo_.x()) / kCell));
    ny_ = static_cast<int>(std::ceil((hi_.y() - lo_.y()) / kCell));
    d_.assign(static_cast<std::size_t>(nx_) * ny_, kInf);
    std::vector<double> w(d_.size(), 0);
    using Item = std::pair<double, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
    for (int j = 0; j < ny_; ++j)
      for (int i = 0; i < nx_; ++i) {
        const Eigen::Vector2d c = centre(i, j);
        const int k = j * nx_ + i;
        w[k] = weight(c.x(), c.y());
        if (w[k] > 0 && std::hypot(c.x() - goal.x, c.y() - goal.y) <= goal.radius + kCell) queue.push({d_[k] = 0, k});
      }
    while (!queue.empty()) {
      const auto [d, k] = queue.top();
      queue.pop();
      if (d > d_[k]) continue;
      const int i = k % nx_, j = k / nx_;
      for (int dj = -1; dj <= 1; ++dj)
        for (int di = -1; di <= 1; ++di) {
          const int a = i + di, b = j + dj;
          if ((di == 0 && dj == 0) || a < 0 || b < 0 || a >= nx_ || b >= ny_) continue;
          const int n = b * nx_ + a;
          const double through = d + kCell * std::hypot(di, dj) * w[n];
          if (w[n] > 0 && through < d_[n]) queue.push({d_[n] = through, n});
        }
    }
  }
  // The field at the cell of (x, y) (infinite outside the tube or where the goal is not reached).
  double at(double x, double y) const {
    const int i = static_cast<int>(std::floor((x - lo_.x()) / kCell)), j = static_cast<int>(std::floor((y - lo_.y()) / kCell));
    if (i < 0 || j < 0 || i >= nx_ || j >= ny_) return kInf;
    return d_[static_cast<std::size_t>(j) * nx_ + i];
  }

 private:
  static constexpr double kCell = 0.05;  // m
  static constexpr double kInf = std::numeric_limits<double>::infinity();
  Eigen::Vector2d centre(int i, int j) const { return lo_ + Eigen::Vector2d(i + 0.5, j + 0.5) * kCell; }
  Eigen::Vector2d lo_, hi_;
  int nx_ = 0, ny_ = 0;
  std::vector<double> d_;
};

struct PlanShortener::Search {
  std::optional<TubeField> field;
  std::vector<State> states;
  std::vector<char> plan_closed;  // by footprint index of the plan
  std::size_t pops = 0;
  std::unordered_map<std::uint64_t, std::uint32_t> closed;
  std::priority_queue<Edge, std::vector<Edge>, std::greater<>> open;
};

PlanShortener::PlanShortener(const ProblemDefinition& problem, std::vector<std::size_t> plan, ShorteningOptions options)
    : problem_(problem), options_(std::move(options)), best_(std::move(plan)), tube_(options_.tube),
      floor_(options_.floor ? options_.floor
                            : std::make_shared<const DistanceField>(*problem.scene, *problem.robot, problem.model())) {
  begin_round();
}

PlanShortener::~PlanShortener() = default;

bool PlanShortener::in_tube(double x, double y) const {
  const Eigen::Vector2d p{x, y};
  for (std::size_t i = 0; i + 1 < polyline_.size(); ++i)
    if (segment_distance(p, polyline_[i], polyline_[i + 1]) <= tube_) return true;
  return polyline_.size() == 1 && (p - polyline_[0]).norm() <= tube_;
}

double PlanShortener::tube_weight(double x, double y) const {
  if (!in_tube(x, y) || !problem_.scene->bounds.contains(x, y) || floor_->blocked(x, y)) return 0;
  return floor_->in_hole(x, y) ? kOverHoleWeight : 1;
}

void PlanShortener::begin_round() {
  ++rounds_;
  const TransitionModel& model = problem_.model();
  best_turn_ = model.turn(best_);
  polyline_.clear();
  scene::Footprint at = problem_.scene->start;
  polyline_.push_back({at.x, at.y});
  for (std::size_t t : best_) {
    at = model.landing(at, t);
    polyline_.push_back({at.x, at.y});
  }
  search_ = std::make_unique<Search>();
  search_->field.emplace(polyline_, tube_, problem_.scene->goal, [this](double x, double y) { return tube_weight(x, y); });
  State start;
  start.f = problem_.scene->start;
  start.height = model.start_height;
  search_->states.push_back(start);
  search_->closed.emplace(options_.cells.key(start.f, model.height_index(start.height)), 0);
  search_->plan_closed.assign(best_.size() + 1, 0);
  search_->plan_closed[0] = 1;
  expand(0, 0);
}

void PlanShortener::expand(std::uint32_t id, std::int32_t plan_step) {
  Search& s = *search_;
  const TransitionModel& model = problem_.model();
  const scene::Scene& scene = *problem_.scene;
  const State at = s.states[id];
  const double reach = model.reach();
  // The plan to find costs at most this much: one step less, or (straightening) the best plan's
  // steps and turn less the least gain.
  const double w = straightening_ ? options_.turn_weight : 0;
  const double limit = straightening_ ? static_cast<double>(best_.size()) + w * (best_turn_ - options_.min_turn_gain)
                                      : static_cast<double>(best_.size()) - 1;
  auto push = [&](std::uint32_t t, std::int32_t on_plan) {
    const scene::Footprint next = model.landing(at.f, t);
    const double h = std::max(0.0, std::hypot(next.x - scene.goal.x, next.y - scene.goal.y) - scene.goal.radius) / reach;
    const double turn = at.turn + model.turn(t);
    if (at.g + 1 + h + w * turn > limit + 1e-9) return;  // h never overestimates, turns only add up
    if (straightening_ && on_plan < 0 && model.turn(t) > options_.straightening_max_turn + 1e-9) return;
    if (on_plan < 0 && s.closed.count(options_.cells.key(next, model.height_index(model.height_after(t))))) return;
    const double order = s.field->at(next.x, next.y) / reach;
    if (std::isfinite(order)) s.open.push({at.g + 1 + w * turn + options_.inflation * order, turn, at.g + 1, id, t, on_plan});
  };
  for (std::uint32_t t : model.followers(at.height)) push(t, -1);
  // The plan's own next step: its states are kept apart from the lattice's cells, so that the
  // search can always follow the plan through a passage where the cells' footprints cannot pass.
  if (plan_step >= 0 && static_cast<std::size_t>(plan_step) < best_.size())
    push(static_cast<std::uint32_t>(best_[plan_step]), plan_step + 1);
}

bool PlanShortener::finish_round(std::optional<std::vector<std::size_t>> found) {
  if (found) {
    if (const auto k = first_invalid_step(problem_, *found)) {
      // The edge that failed is now refused by the checker, and by the remembered verdicts: the
      // same tube again.
      const TransitionModel& model = problem_.model();
      scene::Footprint at = problem_.scene->start;
      for (std::size_t i = 0; i < *k; ++i) at = model.landing(at, (*found)[i]);
      checked_[ExactEdge::of(at, (*found)[*k])] = false;
      begin_round();
      return true;
    }
    best_ = std::move(*found);
    improved_ = true;
    begin_round();
    return true;
  }
  // The straightening searches the first tube only.
  if (straightening_ || tube_ * 2 > options_.max_tube + 1e-12) {
    // No fewer steps in the widest tube: then a lower cost with the turn, if it can.
    if (!straightening_ && options_.turn_weight > 0 && best_turn_ >= options_.min_turn_gain) {
      straightening_ = true;
      tube_ = options_.tube;
      begin_round();
      return true;
    }
    done_ = true;
    search_.reset();
    return false;
  }
  tube_ *= 2;
  begin_round();
  return true;
}

bool PlanShortener::step() {
  improved_ = false;
  if (done_) return false;
  Search& s = *search_;
  const TransitionModel& model = problem_.model();
  const scene::Scene& scene = *problem_.scene;
  const std::size_t pops = straightening_ ? options_.straightening_pops_per_step : options_.pops_per_step;
  while (!s.open.empty() && s.pops < pops * best_.size()) {
    const Edge e = s.open.top();
    s.open.pop();
    const State from = s.states[e.from];
    const scene::Footprint to = model.landing(from.f, e.transition);
    const double height = model.height_after(e.transition);
    const std::uint64_t key = options_.cells.key(to, model.height_index(height));
    // Reached already (by a key no larger).
    if (e.plan_step >= 0 ? s.plan_closed[e.plan_step] != 0 : s.closed.count(key) != 0) continue;
    ++s.pops;
    // One unit of work; a check, unless an earlier round checked this edge.
    const auto [verdict, unchecked] = checked_.try_emplace(ExactEdge::of(from.f, e.transition), false);
    if (unchecked) verdict->second = problem_.checker->free(from.f, e.transition);
    if (!verdict->second) return true;
    const auto id = static_cast<std::uint32_t>(s.states.size());
    if (e.plan_step >= 0) s.plan_closed[e.plan_step] = 1;
    s.closed.try_emplace(key, id);
    s.states.push_back({to, height, e.turn, e.from, e.transition, e.g});
    if (scene.reaches_goal(to.x, to.y)) {
      std::vector<std::size_t> plan;
      for (std::int64_t n = id; s.states[n].parent >= 0; n = s.states[n].parent) plan.push_back(s.states[n].transition);
      std::reverse(plan.begin(), plan.end());
      return finish_round(std::move(plan));
    }
    expand(id, e.plan_step);
    return true;
  }
  return finish_round(std::nullopt);
}

}  // namespace footlab::planners::discrete
