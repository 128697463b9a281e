#include "planners/discrete/search.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <queue>
#include <unordered_map>

#include "planners/discrete/lattice_cell.hpp"
#include "support/error.hpp"

namespace footlab::planners::discrete {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct State {
  scene::Footprint f;
  double g = kInf;
  std::int64_t parent = -1;
  std::size_t transition = 0;
  double height = 0;  // the via-point height of the raised swing (the model's start_height at the start)
  int closed_round = -1;
  bool open = false, in_incons = false, successors_valid = false;
  // Per follower of `height` (model().followers order), the check from f: 0 not yet made,
  // 1 free, 2 blocked (valid while f is unchanged).
  std::vector<std::uint8_t> checked;
};

struct Entry {
  double key, g;
  std::uint32_t id;
  bool operator>(const Entry& o) const { return key != o.key ? key > o.key : g < o.g; }  // ties: deeper first
};

bool same_footprint(const scene::Footprint& a, const scene::Footprint& b) {
  return a.foot == b.foot && a.x == b.x && a.y == b.y && a.theta_deg == b.theta_deg;
}

}  // namespace

struct LatticeSearch::Data {
  std::vector<State> states;
  std::unordered_map<std::uint64_t, std::uint32_t> cells;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  std::vector<std::uint32_t> incons;
  std::size_t round = 0;
  std::optional<std::uint32_t> best_goal;
  std::vector<std::size_t> solution;
  bool has_solution = false;
  double solution_cost = kInf;
  double reach = 1;
  bool restart = false;  // a candidate failed the exact check
  std::shared_ptr<const DistanceField> field;  // with Heuristic::distance_field
};

LatticeSearch::LatticeSearch(std::string name, SearchOptions options)
    : name_(std::move(name)), options_(std::move(options)) {}
LatticeSearch::~LatticeSearch() = default;

SearchOptions astar_options(std::optional<double> stop_cost) {
  SearchOptions o;
  o.stop_cost = stop_cost;
  return o;
}

SearchOptions arastar_options() {
  SearchOptions o;
  o.inflations = {3.0, 2.5, 2.0, 1.5, 1.2, 1.0};
  return o;
}

const char* to_string(Heuristic heuristic) {
  return heuristic == Heuristic::euclidean ? "euclidean" : "distance-field";
}

Heuristic parse_heuristic(const std::string& text, const std::string& where) {
  if (text == "euclidean") return Heuristic::euclidean;
  if (text == "distance-field") return Heuristic::distance_field;
  throw InputError(where, "expected euclidean or distance-field, got '" + text + "'");
}

namespace {
// A state is its footprint's cell and the height of the swing in the air (states with another
// height have other successors).
std::uint64_t cell_key(const scene::Footprint& f, std::size_t height_index, const SearchOptions& o) {
  return LatticeCells{o.cell_xy, o.cell_theta_deg}.key(f, height_index);
}
}  // namespace

std::uint64_t LatticeSearch::stored_states() const { return d_ ? d_->states.size() : 0; }

void LatticeSearch::reset() {
  d_ = std::make_unique<Data>();
  published_.clear();
  d_->reach = problem().model().reach();
  if (options_.heuristic == Heuristic::distance_field)
    d_->field = options_.field ? options_.field
                               : std::make_shared<const DistanceField>(*problem().scene, *problem().robot, problem().model());
  State start;
  start.f = problem().scene->start;
  start.g = 0;
  start.height = problem().model().start_height;
  start.open = true;
  d_->states.push_back(start);
  d_->cells.emplace(cell_key(start.f, problem().model().height_index(start.height), options_), 0);
  begin_inflation();
}

double LatticeSearch::heuristic(const scene::Footprint& f) const {
  const scene::Goal& goal = problem().scene->goal;
  const double euclidean = std::max(0.0, std::hypot(f.x - goal.x, f.y - goal.y) - goal.radius) / d_->reach;
  return d_->field ? std::max(euclidean, d_->field->steps_lower_bound(f)) : euclidean;
}

void LatticeSearch::begin_inflation() {
  Data& d = *d_;
  const double eps = options_.inflations[d.round];
  d.open = {};
  for (std::uint32_t id = 0; id < d.states.size(); ++id) {
    State& s = d.states[id];
    if (!(s.open || s.in_incons)) continue;
    const double h = heuristic(s.f);
    s.open = true;
    s.in_incons = false;
    d.open.push({s.g + eps * h, s.g, id});
  }
  d.incons.clear();
}

bool LatticeSearch::publish_if_valid(std::size_t goal_state) {
  Data& d = *d_;
  std::vector<std::size_t> transitions;
  for (std::int64_t n = static_cast<std::int64_t>(goal_state); d.states[n].parent >= 0; n = d.states[n].parent) {
    transitions.push_back(d.states[n].transition);
  }
  std::reverse(transitions.begin(), transitions.end());
  // Replay from the start, checking every transition again (a reparented cell moves its
  // footprint, so a branch below it may have been checked from another footprint).
  scene::Footprint at = problem().scene->start;
  for (std::size_t t : transitions) {
    if (!problem().checker->free(at, t)) return false;
    at = problem().model().landing(at, t);
  }
  if (!problem().scene->reaches_goal(at.x, at.y)) return false;
  const double cost = static_cast<double>(transitions.size());
  if (cost >= d.solution_cost) return false;
  // The exact check (step_verifier.hpp); a transition that fails is refused by the checker from
  // then on, and this inflation's search starts again without it.
  if (first_invalid_step(problem(), transitions)) {
    d.restart = true;
    return false;
  }
  d.solution = transitions;
  d.solution_cost = cost;
  d.has_solution = true;
  published_.push_back({elapsed(), cost, options_.inflations[d.round]});
  record_solution(transitions.size());
  return true;
}

void LatticeSearch::restart() {
  // Everything but the solutions published and the inflation reached.
  const auto published = published_;
  const std::size_t round = d_->round;
  auto solution = d_->solution;
  const bool has_solution = d_->has_solution;
  const double cost = d_->solution_cost;
  reset();
  published_ = published;
  d_->solution = std::move(solution);
  d_->has_solution = has_solution;
  d_->solution_cost = cost;
  d_->round = round;
  begin_inflation();
}

bool LatticeSearch::step() {
  if (d_->restart) {
    restart();
    return true;
  }
  Data& d = *d_;
  const scene::Scene& scene = *problem().scene;
  const double eps = options_.inflations[d.round];
  const double goal_g = d.best_goal ? d.states[*d.best_goal].g : kInf;
  // Pop the next valid entry.
  while (!d.open.empty()) {
    const Entry e = d.open.top();
    const State& s = d.states[e.id];
    if (s.open && s.g == e.g) break;
    d.open.pop();
  }
  if (d.open.empty() || d.open.top().key >= goal_g) {
    // The end of this inflation: publish, then go on with the next one.
    if (d.best_goal) publish_if_valid(*d.best_goal);
    if (d.round + 1 < options_.inflations.size()) {
      ++d.round;
      begin_inflation();
      return true;
    }
    return false;  // done: the solution of the last inflation, or infeasible
  }
  const std::uint32_t id = d.open.top().id;
  d.open.pop();
  d.states[id].open = false;
  d.states[id].closed_round = static_cast<int>(d.round);
  if (scene.reaches_goal(d.states[id].f.x, d.states[id].f.y)) return true;  // goal states are not expanded
  const std::vector<std::uint32_t>& followers = problem().model().followers(d.states[id].height);
  if (!d.states[id].successors_valid) {
    d.states[id].checked.assign(followers.size(), 0);
    d.states[id].successors_valid = true;
  }
  const scene::Footprint from = d.states[id].f;
  const double g = d.states[id].g + 1;  // fixed cost per transition
  for (std::size_t k = 0; k < followers.size(); ++k) {
    const std::uint32_t t = followers[k];
    const scene::Footprint to = problem().model().landing(from, t);
    const double height = problem().model().height_after(t);
    const std::uint64_t key = cell_key(to, problem().model().height_index(height), options_);
    // A successor that would not improve its cell is skipped before its check: the same search
    // as checking every successor first, with fewer checks.
    auto found = d.cells.find(key);
    if (found != d.cells.end() && !(g < d.states[found->second].g)) continue;
    std::uint8_t& verdict = d.states[id].checked[k];
    if (verdict == 0) verdict = problem().checker->free(from, t) ? 1 : 2;
    if (verdict == 2) continue;
    if (found == d.cells.end()) {
      found = d.cells.emplace(key, static_cast<std::uint32_t>(d.states.size())).first;
      d.states.emplace_back();
    }
    const std::uint32_t c = found->second;
    State& child = d.states[c];
    child.g = g;
    child.parent = id;
    child.transition = t;
    child.height = height;
    if (!same_footprint(child.f, to)) child.successors_valid = false;
    child.f = to;
    if (scene.reaches_goal(to.x, to.y)) {
      if (!d.best_goal || g < d.states[*d.best_goal].g) d.best_goal = c;
      if (options_.stop_cost && g <= *options_.stop_cost && publish_if_valid(c)) return false;
    }
    if (child.closed_round == static_cast<int>(d.round)) {
      if (!child.in_incons) d.incons.push_back(c), child.in_incons = true;
    } else {
      const double h = heuristic(to);
      child.open = true;
      d.open.push({g + eps * h, g, c});
    }
  }
  return true;
}

std::optional<std::vector<std::size_t>> LatticeSearch::solution() const {
  if (!d_ || !d_->has_solution) return std::nullopt;
  return d_->solution;
}

}  // namespace footlab::planners::discrete
