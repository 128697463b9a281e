#include "planners/approx/approximator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "planners/approx/local_fit.hpp"
#include "support/error.hpp"

namespace footlab::planners::approx {

std::string to_string(SamplingVariant v) {
  switch (v) {
    case SamplingVariant::uniform: return "uniform";
    case SamplingVariant::farthest: return "farthest";
    case SamplingVariant::spill: return "spill";
  }
  return "?";
}

SamplingVariant parse_variant(const std::string& text, const std::string& where) {
  if (text == "uniform") return SamplingVariant::uniform;
  if (text == "farthest") return SamplingVariant::farthest;
  if (text == "spill") return SamplingVariant::spill;
  throw InputError(where, "unknown sampling variant '" + text + "' (expected uniform, farthest or spill)");
}

void validate(const Parameters& p, const std::string& where) {
  if (p.samples_per_visit < 1) throw InputError(where, "N (samples per visit) must be at least 1");
  if (p.max_samples_per_fit <= p.samples_per_visit)
    throw InputError(where, "N_max must be greater than N (§3.3.4)");
  if (!(p.frontier_probability > 0 && p.frontier_probability < 1) ||
      !(p.positive_probability > 0 && p.positive_probability < 1))
    throw InputError(where, "the coin probabilities must lie strictly between 0 and 1");
  if (p.candidate_factor < 1) throw InputError(where, "the candidate factor must be at least 1");
  if (!(p.spill_fraction >= 0 && p.spill_fraction <= 1))
    throw InputError(where, "the spill fraction must lie in [0, 1]");
  if (!(p.margin_factor > 0 && p.margin_factor < 1)) throw InputError(where, "the margin factor must lie in (0, 1)");
}

Approximator::Approximator(Box box, Function function, Basis basis, Parameters parameters)
    : box_(std::move(box)),
      function_(std::move(function)),
      basis_(std::move(basis)),
      parameters_(parameters),
      flips_(support::derive_seed(parameters.seed, 0)),
      sampler_(support::derive_seed(parameters.seed, 1)) {
  validate(parameters_, "parameters");
  if (box_.dimension() < 1 || box_.dimension() > 32)
    throw InputError("box", "the dimension must lie between 1 and 32");
  if (basis_.dimension() != box_.dimension()) throw InputError("basis", "dimension differs from the box's");
  // Line 1 of Algorithm 1: f = 0; line 2: the leaves are {B0}, with co(B0) = 1/volume(B0).
  Node root;
  root.box = box_;
  root.function = LeafFunction::constant(box_, basis_, 0.0);
  root.co_empty = 1.0 / box_.volume();
  nodes_.push_back(std::move(root));
  key_.push_back(0);
  in_set_.push_back(0);
  insert_in_set(0);
}

void Approximator::set_component_function(std::size_t components, BatchFunction batch) {
  ensure(iterations_ == 0, "Approximator::set_component_function after the first iteration");
  if (components < 2 || components > 64) throw InputError("components", "T must lie between 2 and 64");
  components_ = components;
  component_batch_ = std::move(batch);
  nodes_[0].function = LeafFunction::constant(box_, basis_, 0.0, components_);
}

std::vector<int> Approximator::leaves() const {
  std::vector<int> out;
  for (int i = 0; i < static_cast<int>(nodes_.size()); ++i)
    if (nodes_[i].is_leaf()) out.push_back(i);
  return out;
}

double Approximator::co(int node) const {
  const Node& n = nodes_[node];
  if (n.samples.empty()) return n.co_empty;
  const double volume = n.box.volume();
  const double k = static_cast<double>(n.samples.size());
  // co(B) = k / volume(B) + (1 / max_value) * sum |C(s_i)| / volume(B), eq. (3.4).
  return k / volume + (max_value_ > 0 ? n.sum_abs / max_value_ : 0.0) / volume;
}

int Approximator::locate(const double* x) const {
  int i = 0;
  const std::size_t m = box_.dimension();
  while (!nodes_[i].is_leaf()) {
    const std::size_t dim = static_cast<std::size_t>(nodes_[i].depth) % m;
    i = x[dim] >= nodes_[i].box.centre(dim) ? nodes_[i].right : nodes_[i].left;
  }
  return i;
}

double Approximator::evaluate(const double* x) const {
  return nodes_[locate(x)].function.evaluate(basis_, x);
}

void Approximator::insert_in_set(int leaf) {
  key_[leaf] = co(leaf);
  sets_[static_cast<int>(nodes_[leaf].kind)].insert({key_[leaf], leaf});
  in_set_[leaf] = 1;
}

void Approximator::remove_from_set(int leaf) {
  if (!in_set_[leaf]) return;
  sets_[static_cast<int>(nodes_[leaf].kind)].erase({key_[leaf], leaf});
  in_set_[leaf] = 0;
}

void Approximator::rebuild_sets() {
  for (auto& s : sets_) s.clear();
  for (int i = 0; i < static_cast<int>(nodes_.size()); ++i)
    if (nodes_[i].is_leaf()) insert_in_set(i);
}

int Approximator::pick_leaf() {
  auto& frontier = sets_[static_cast<int>(LeafKind::frontier)];
  auto& positive = sets_[static_cast<int>(LeafKind::positive)];
  auto& negative = sets_[static_cast<int>(LeafKind::negative)];
  // Algorithm 2; a set of lowest co(B) ties broken by the smaller node index. When the set a
  // coin designates is empty, the next non-empty one is used.
  if (flips_.coin(parameters_.frontier_probability) && !frontier.empty()) return frontier.begin()->second;
  if (flips_.coin(parameters_.positive_probability) && !positive.empty()) return positive.begin()->second;
  if (!negative.empty()) return negative.begin()->second;
  if (!positive.empty()) return positive.begin()->second;
  ensure(!frontier.empty(), "Algorithm 2: no leaf to pick");
  return frontier.begin()->second;
}

std::vector<double> Approximator::draw_samples(int leaf) {
  const std::size_t m = box_.dimension(), N = parameters_.samples_per_visit;
  const Box& B = nodes_[leaf].box;
  std::vector<double> out(N * m);
  switch (parameters_.variant) {
    case SamplingVariant::uniform:
      for (std::size_t s = 0; s < N; ++s)
        for (std::size_t i = 0; i < m; ++i) out[s * m + i] = sampler_.uniform(B.lo[i], B.hi[i]);
      break;
    case SamplingVariant::spill: {
      Box grown = B;
      for (std::size_t i = 0; i < m; ++i) {
        const double pad = parameters_.spill_fraction * B.width(i);
        grown.lo[i] = std::max(box_.lo[i], B.lo[i] - pad);
        grown.hi[i] = std::min(box_.hi[i], B.hi[i] + pad);
      }
      for (std::size_t s = 0; s < N; ++s)
        for (std::size_t i = 0; i < m; ++i) out[s * m + i] = sampler_.uniform(grown.lo[i], grown.hi[i]);
      break;
    }
    case SamplingVariant::farthest: {
      // Greedy farthest-point choice among candidate_factor * N uniform candidates, distances
      // measured in the box's own unit cube, from the samples already in B and those chosen.
      const std::size_t count = N * parameters_.candidate_factor;
      std::vector<double> cand(count * m), nearest(count, std::numeric_limits<double>::infinity());
      for (std::size_t c = 0; c < count; ++c)
        for (std::size_t i = 0; i < m; ++i) cand[c * m + i] = sampler_.uniform(B.lo[i], B.hi[i]);
      auto update = [&](const double* p) {
        for (std::size_t c = 0; c < count; ++c) {
          double d = 0;
          for (std::size_t i = 0; i < m; ++i) {
            const double t = (cand[c * m + i] - p[i]) / B.width(i);
            d += t * t;
          }
          nearest[c] = std::min(nearest[c], d);
        }
      };
      for (std::uint32_t s : nodes_[leaf].samples) update(sample(s));
      std::vector<char> taken(count, 0);
      for (std::size_t s = 0; s < N; ++s) {
        std::size_t best = count;
        for (std::size_t c = 0; c < count; ++c)
          if (!taken[c] && (best == count || nearest[c] > nearest[best])) best = c;
        taken[best] = 1;
        std::copy_n(&cand[best * m], m, &out[s * m]);
        update(&cand[best * m]);
      }
      break;
    }
  }
  return out;
}

void Approximator::add_sample(const double* x, double value, const double* parts, int leaf) {
  const std::size_t m = box_.dimension();
  points_.insert(points_.end(), x, x + m);
  values_.push_back(value);
  if (parts) component_values_.insert(component_values_.end(), parts, parts + components_);
  Node& n = nodes_[leaf];
  n.samples.push_back(static_cast<std::uint32_t>(values_.size() - 1));
  n.sum_abs += std::abs(value);
}

void Approximator::iterate() {
  ++iterations_;
  // Line 4: pick a leaf and take it out of the leaf sets.
  const int picked = pick_leaf();
  remove_from_set(picked);
  nodes_[picked].picks += 1;
  nodes_[picked].last_pick = iterations_;
  // Line 5: new samples. Spilled samples join the leaf that contains them, which is then
  // re-processed as well.
  const std::size_t m = box_.dimension();
  const std::vector<double> xs = draw_samples(picked);
  std::vector<int> touched{picked};
  const double old_max = max_value_;
  const std::size_t count = xs.size() / m;
  std::vector<double> batch_values, parts;
  if (component_batch_) {
    parts.resize(count * components_);
    component_batch_(xs.data(), count, parts.data());
    batch_values.resize(count);
    for (std::size_t s = 0; s < count; ++s)
      batch_values[s] = *std::min_element(&parts[s * components_], &parts[s * components_] + components_);
  } else if (batch_) {
    batch_values.resize(count);
    batch_(xs.data(), count, batch_values.data());
  }
  for (std::size_t s = 0; s < count; ++s) {
    const double* x = &xs[s * m];
    const double value = batch_values.empty() ? function_(x) : batch_values[s];
    for (std::size_t k = 0; k < parts.size() / count; ++k)
      if (!std::isfinite(parts[s * components_ + k]))
        throw InputError("function", "a component of C is not finite at a sample");
    if (!std::isfinite(value))
      throw InputError("function", "C is not finite at a sample (value " + std::to_string(value) + ")");
    const int leaf = locate(x);
    if (std::find(touched.begin(), touched.end(), leaf) == touched.end()) {
      remove_from_set(leaf);
      touched.push_back(leaf);
    }
    add_sample(x, value, parts.empty() ? nullptr : &parts[s * components_], leaf);
    max_value_ = std::max(max_value_, std::abs(value));
  }
  // Lines 6-20 for every leaf that received samples.
  fresh_leaves_.clear();
  for (int leaf : touched) process(leaf);
  if (max_value_ != old_max) {
    rebuild_sets();  // co(B) of every sampled leaf depends on max_value
  } else {
    for (int leaf : fresh_leaves_) insert_in_set(leaf);
  }
  if (observer_) observer_(*this);
}

void Approximator::run_until(std::size_t total_samples) {
  while (sample_count() < total_samples) iterate();
}

void Approximator::process(int leaf) {
  std::vector<int> stack{leaf};  // Temporary_Stack
  while (!stack.empty()) {
    const int current = stack.back();
    stack.pop_back();
    if (locally_approximate(current)) {
      fresh_leaves_.push_back(current);
    } else {
      split(current);
      stack.push_back(nodes_[current].right);
      stack.push_back(nodes_[current].left);
    }
  }
}

bool Approximator::locally_approximate(int id) {
  Node& n = nodes_[id];
  if (n.samples.empty()) {  // f|B is kept (the parent's function)
    n.kind = LeafKind::frontier;
    return true;
  }
  bool any_positive = false, any_negative = false;
  double min_value = std::numeric_limits<double>::infinity(), max_value = -min_value;
  for (std::uint32_t s : n.samples) {
    (values_[s] > 0 ? any_positive : any_negative) = true;
    min_value = std::min(min_value, values_[s]);
    max_value = std::max(max_value, values_[s]);
  }
  if (!any_negative || !any_positive) {
    // A positive leaf gets the constant min C, a non-positive one the constant max C (with
    // fit_one_signed, fit_one_signed_leaves replaces it at the end).
    n.kind = any_negative ? LeafKind::negative : LeafKind::positive;
    n.function = LeafFunction::constant(n.box, basis_, any_negative ? max_value : min_value,
                                        parameters_.drop_positive_blocks ? 1 : components_);
    return true;
  }
  n.kind = LeafKind::frontier;
  if (n.samples.size() > parameters_.max_samples_per_fit) return false;
  std::optional<LeafFunction> fit;
  if (components_ > 1) {
    fit = fit_components(n);
  } else {
    std::vector<const double*> pts;
    std::vector<double> vals;
    for (std::uint32_t s : n.samples) {
      pts.push_back(sample(s));
      vals.push_back(values_[s]);
    }
    fit = fit_local(basis_, n.box, pts, vals, parameters_.margin_factor);
  }
  if (!fit) return false;
  n.function = std::move(*fit);
  return true;
}

void Approximator::fit_one_signed_leaves() {
  if (components_ < 2 || !parameters_.fit_one_signed) return;
  for (Node& n : nodes_)
    if (n.is_leaf() && n.kind != LeafKind::frontier && !n.samples.empty())
      if (std::optional<LeafFunction> fit = fit_components(n)) n.function = std::move(*fit);
}

std::optional<LeafFunction> Approximator::fit_components(const Node& n) const {
  std::vector<const double*> pts;
  std::vector<double> vals, parts;
  for (std::uint32_t s : n.samples) {
    pts.push_back(sample(s));
    vals.push_back(values_[s]);
    parts.insert(parts.end(), &component_values_[s * components_], &component_values_[s * components_] + components_);
  }
  return fit_local_components(basis_, n.box, pts, parts, vals, parameters_.margin_factor,
                              parameters_.drop_positive_blocks);
}

void Approximator::split(int id) {
  const std::size_t m = box_.dimension();
  if (static_cast<std::size_t>(nodes_[id].depth) >= 64 * m + 64)
    throw InternalError("approximation: a box was split " + std::to_string(nodes_[id].depth) +
                        " times; samples of opposite signs are closer than double precision (is C discontinuous?)");
  const std::size_t dim = static_cast<std::size_t>(nodes_[id].depth) % m;
  const double co_before = co(id);  // co(B') just before the split, for (3.5)
  Node left, right;
  left.box = nodes_[id].box.left_half(dim);
  right.box = nodes_[id].box.right_half(dim);
  for (Node* child : {&left, &right}) {
    child->depth = nodes_[id].depth + 1;
    child->parent = id;
    child->function = nodes_[id].function;
    child->co_empty = co_before / 2;
  }
  const double mid = nodes_[id].box.centre(dim);
  for (std::uint32_t s : nodes_[id].samples) {
    Node& to = sample(s)[dim] >= mid ? right : left;
    to.samples.push_back(s);
    to.sum_abs += std::abs(values_[s]);
  }
  const int l = static_cast<int>(nodes_.size());
  nodes_.push_back(std::move(left));
  nodes_.push_back(std::move(right));
  key_.resize(nodes_.size(), 0);
  in_set_.resize(nodes_.size(), 0);
  Node& n = nodes_[id];
  n.left = l;
  n.right = l + 1;
  n.samples.clear();
  n.samples.shrink_to_fit();
}

}  // namespace footlab::planners::approx
