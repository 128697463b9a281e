#include "planners/discrete/rrt.hpp"

#include <array>
#include <cmath>

// nanoflann 1.4's dynamic index copies a bounding box that GCC cannot see initialised.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <nanoflann.hpp>
#pragma GCC diagnostic pop

namespace footlab::planners::discrete {

namespace {

// The (x, y) of some nodes, for nanoflann, stored beside their ids (the tree reads them at
// every step of its searches and rebuilds).
struct Cloud {
  std::vector<std::array<double, 2>> xy;
  std::vector<std::uint32_t> ids;  // indices into the planner's nodes
  std::size_t kdtree_get_point_count() const { return ids.size(); }
  double kdtree_get_pt(std::size_t i, std::size_t dim) const { return xy[i][dim]; }
  template <class BBox>
  bool kdtree_get_bbox(BBox&) const {
    return false;
  }
};

using KdTree = nanoflann::KDTreeSingleIndexDynamicAdaptor<nanoflann::L2_Simple_Adaptor<double, Cloud>, Cloud, 2,
                                                          std::uint32_t>;

}  // namespace

struct Rrt::Trees {
  // [0]: right-support states, [1]: left-support ones (alternating); [0] alone (global).
  std::array<Cloud, 2> clouds;
  std::array<std::unique_ptr<KdTree>, 2> trees;
  Trees() {
    for (int k = 0; k < 2; ++k)
      trees[k] = std::make_unique<KdTree>(2, clouds[k], nanoflann::KDTreeSingleIndexAdaptorParams(10));
  }
};

Rrt::Rrt(RrtOptions options) : options_(options) { seed_ = options.seed; }
Rrt::~Rrt() = default;

void Rrt::add(const Node& node) {
  const std::uint32_t id = static_cast<std::uint32_t>(nodes_.size());
  nodes_.push_back(node);
  children_.emplace_back();
  if (node.parent >= 0) children_[node.parent].push_back(id);
  const int k = options_.alternate ? static_cast<int>(node.state.foot) : 0;
  Cloud& cloud = trees_->clouds[k];
  nodes_[id].cloud_index = static_cast<std::uint32_t>(cloud.ids.size());
  cloud.xy.push_back({node.state.x, node.state.y});
  cloud.ids.push_back(id);
  trees_->trees[k]->addPoints(cloud.ids.size() - 1, cloud.ids.size() - 1);
  const scene::Scene& scene = *problem().scene;
  if (scene.reaches_goal(node.state.x, node.state.y) && (!best_goal_ || node.depth < nodes_[*best_goal_].depth) &&
      verify_branch(id)) {
    best_goal_ = id;
    record_solution(node.depth);
  }
}

std::vector<std::size_t> Rrt::branch(std::uint32_t id) const {
  std::vector<std::size_t> transitions;
  for (std::int64_t n = id; nodes_[n].parent >= 0; n = nodes_[n].parent) transitions.push_back(nodes_[n].transition);
  return std::vector<std::size_t>(transitions.rbegin(), transitions.rend());
}

bool Rrt::verify_branch(std::uint32_t id) {
  std::vector<std::uint32_t> path;  // the nodes not yet verified, from the goal node up
  for (std::int64_t n = id; n >= 0 && !nodes_[n].verified && nodes_[n].parent >= 0; n = nodes_[n].parent)
    path.push_back(static_cast<std::uint32_t>(n));
  for (auto it = path.rbegin(); it != path.rend(); ++it) {
    Node& node = nodes_[*it];
    if (!problem().checker->verified(nodes_[node.parent].state, node.transition)) {
      remove_subtree(*it);
      return false;
    }
    node.verified = true;
  }
  return true;
}

void Rrt::remove_subtree(std::uint32_t id) {
  std::vector<std::uint32_t> stack{id};
  while (!stack.empty()) {
    const std::uint32_t n = stack.back();
    stack.pop_back();
    Node& node = nodes_[n];
    if (node.removed) continue;
    node.removed = true;
    const int k = options_.alternate ? static_cast<int>(node.state.foot) : 0;
    trees_->trees[k]->removePoint(node.cloud_index);
    stack.insert(stack.end(), children_[n].begin(), children_[n].end());
  }
}

void Rrt::reset() {
  nodes_.clear();
  children_.clear();
  shortener_.reset();
  trees_ = std::make_unique<Trees>();
  rng_.emplace(options_.seed);
  best_goal_.reset();
  const scene::Scene& scene = *problem().scene;
  step_bound_ = discrete::step_bound(scene, problem().model(), options_.path_factor);
  add({scene.start, -1, 0, 0});
}

bool Rrt::step() {
  if (shortener_) return shortener_->step();
  const scene::Scene& scene = *problem().scene;
  support::Rng& rng = *rng_;
  const double query[2] = {rng.uniform(scene.bounds.xmin, scene.bounds.xmax),
                           rng.uniform(scene.bounds.ymin, scene.bounds.ymax)};
  // Algorithm 3, lines 7-12: left support at even iterations, right support at odd ones.
  const int k = options_.alternate ? (iterations() % 2 == 0 ? 1 : 0) : 0;
  if (trees_->clouds[k].ids.empty()) return true;
  std::uint32_t nearest = 0;
  double distance = 0;
  nanoflann::KNNResultSet<double, std::uint32_t> result(1);
  result.init(&nearest, &distance);
  trees_->trees[k]->findNeighbors(result, query, nanoflann::SearchParams());
  const std::uint32_t near_id = trees_->clouds[k].ids[nearest];
  const Node near = nodes_[near_id];
  // A transition that brings down the swing the state's own transition raised (the start: the
  // start posture's); a model of one height offers every transition.
  const TransitionModel& model = problem().model();
  const std::vector<std::uint32_t>& options =
      model.followers(near.parent < 0 ? model.start_height : model.height_after(near.transition));
  if (options.empty()) return true;
  const std::size_t transition = options[rng.below(options.size())];
  if (!problem().checker->free(near.state, transition)) return true;
  add({problem().model().landing(near.state, transition), near_id, transition, near.depth + 1});
  if (!best_goal_) return true;
  if (options_.shorten) {  // the strict stop rule: shorten the first verified plan
    ShorteningOptions shortening;
    shortening.floor = options_.floor;
    shortening.turn_weight = options_.turn_weight;
    shortener_ = std::make_unique<PlanShortener>(problem(), branch(static_cast<std::uint32_t>(*best_goal_)), shortening);
    return true;
  }
  return nodes_[*best_goal_].depth > step_bound_;
}

std::optional<std::vector<std::size_t>> Rrt::solution() const {
  if (shortener_) return shortener_->best();
  if (!best_goal_) return std::nullopt;
  return branch(static_cast<std::uint32_t>(*best_goal_));
}

}  // namespace footlab::planners::discrete
