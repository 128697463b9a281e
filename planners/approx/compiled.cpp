#include "planners/approx/compiled.hpp"

#include <algorithm>
#include <climits>
#include <cstring>
#include <deque>

#include "planners/approx/leaf_function.hpp"
#include "support/error.hpp"

namespace footlab::planners::approx {

CompiledApproximation::CompiledApproximation(ApproximationData data, const std::string& where)
    : data_(std::move(data)), m_(data_.box.dimension()), affine_(data_.basis.is_affine()) {
  const std::size_t m = m_;
  if (m < 1 || m > 32) throw InputError(where, "dimension " + std::to_string(m) + " outside 1..32");
  if (data_.basis.dimension() != m) throw InputError(where, "basis dimension differs from the box's");
  if (data_.box.hi.size() != m) throw InputError(where, "malformed box");
  for (std::size_t i = 0; i < m; ++i)
    if (!(data_.box.lo[i] < data_.box.hi[i])) throw InputError(where, "empty box in dimension " + std::to_string(i + 1));
  if (data_.components < 1 || data_.components > 64)
    throw InputError(where, "components " + std::to_string(data_.components) + " outside 1..64");
  if (data_.nodes.empty()) throw InputError(where, "no tree node");
  const std::size_t K = data_.basis.size();
  if (data_.leaf_blocks.empty()) {
    if (data_.leaves.size() % data_.leaf_stride() != 0) throw InputError(where, "leaf array of wrong length");
  } else {
    std::size_t size = 0;
    for (std::size_t l = 0; l < data_.leaf_blocks.size(); ++l) {
      const std::size_t b = data_.leaf_blocks[l];
      if (b < 1 || b > data_.components)
        throw InputError(where, "leaf " + std::to_string(l) + ": " + std::to_string(b) + " blocks outside 1..T");
      size += 2 * m + b * K;
    }
    if (data_.leaves.size() != size) throw InputError(where, "leaf array of wrong length for the leaves' blocks");
  }
  if (data_.sample_points.size() != data_.sample_values.size() * m)
    throw InputError(where, "sample arrays of different lengths");
  check_structure(where);
  build_records(where);
  if (m <= 4) build_wide_nodes();
  quadratic4_ = m == 4 && data_.basis.exponents() == Basis::quadratic(4).exponents();
  degree2_ = !affine_ && data_.basis.size() <= 64;
  for (const auto& row : data_.basis.exponents()) {
    std::vector<std::int8_t> factors;
    for (std::size_t i = 0; i < m; ++i)
      for (std::uint8_t p = 0; p < row[i]; ++p) factors.push_back(static_cast<std::int8_t>(i));
    degree2_ = degree2_ && factors.size() <= 2;
    factors.resize(2, -1);
    first_.push_back(factors[0]);
    second_.push_back(factors[1]);
  }
}

void CompiledApproximation::build_records(const std::string& where) {
  const std::size_t m = m_, K = data_.basis.size(), leaves = data_.leaf_count();
  if (affine_) {
    // Every leaf gets P blocks, P the most a leaf has (T without leaf_blocks): a leaf of fewer
    // repeats its first block, which leaves the minimum unchanged to the bit, so that the
    // query is the fixed-size loop over P blocks, without a branch on the leaf's count.
    for (std::size_t l = 0; l < leaves; ++l) t_ = std::max(t_, data_.blocks_of(l));
  }
  const std::size_t block_stride = t_ * (m + 1);
  record_start_.resize(leaves);
  LeafFunction f;
  // The leaves' fields lie one after the other in data_.leaves, 2m + blocks * K doubles each.
  for (std::size_t l = 0, at = 0; l < leaves; ++l) {
    const double* p = &data_.leaves[at];
    const std::size_t blocks = data_.blocks_of(l);
    at += 2 * m + blocks * K;
    record_start_[l] = records_.size();
    const std::int32_t head[2] = {static_cast<std::int32_t>(l), static_cast<std::int32_t>(blocks)};
    double packed;
    static_assert(sizeof head == sizeof packed);
    std::memcpy(&packed, head, sizeof packed);
    records_.push_back(packed);
    if (!affine_) {
      records_.insert(records_.end(), p, p + 2 * m + blocks * K);  // the fields as stored
      continue;
    }
    f.centre.assign(p, p + m);
    f.inv_half.assign(p + m, p + 2 * m);
    f.coefficients.assign(p + 2 * m, p + 2 * m + blocks * K);
    records_.resize(records_.size() + block_stride);
    double* c = &records_[records_.size() - block_stride];
    for (std::size_t t = 0; t < t_; ++t) affine_global_coefficients(f, m, c + t * (m + 1), t < blocks ? t : 0);
  }
  // The wide nodes store ~start as int32.
  if (records_.size() > static_cast<std::size_t>(INT32_MAX))
    throw InputError(where, "too many leaf fields for the compiled layout");
}

double CompiledApproximation::evaluate_degree2(std::size_t record, const double* x) const {
  const std::size_t m = m_, K = data_.basis.size();
  const double* p = record_fields(record);
  double u[32], phi[64];
  for (std::size_t i = 0; i < m; ++i) u[i] = (x[i] - p[i]) * p[m + i];
  for (std::size_t k = 0; k < K; ++k) {
    // Basis::evaluate: v = 1, then v *= u_i for each factor (1 * u_i is u_i exactly).
    const double a = first_[k] < 0 ? 1.0 : u[first_[k]];
    phi[k] = second_[k] < 0 ? a : a * u[second_[k]];
  }
  return min_of_fits(p + 2 * m, phi, K, record_blocks(record));
}

void CompiledApproximation::check_structure(const std::string& where) const {
  const std::size_t m = m_, leaves = data_.leaf_count();
  // Children after their parent (so every descent ends) and in range; each leaf used once;
  // splits cyclic and at the midpoint of the node's box (§3.3.3), which the wide nodes rely on.
  std::vector<char> leaf_used(leaves, 0);
  std::vector<Box> box(data_.nodes.size());
  std::vector<std::size_t> depth(data_.nodes.size(), 0);
  box[0] = data_.box;
  for (std::size_t i = 0; i < data_.nodes.size(); ++i) {
    const FlatNode& n = data_.nodes[i];
    const std::string at = "node " + std::to_string(i);
    if (n.dim >= 0) {
      if (static_cast<std::size_t>(n.dim) != depth[i] % m)
        throw InputError(where, at + ": split dimension breaks the cyclic order");
      if (n.child <= static_cast<std::int64_t>(i) || static_cast<std::size_t>(n.child) + 1 >= data_.nodes.size())
        throw InputError(where, at + ": child index out of range");
      const auto d = static_cast<std::size_t>(n.dim);
      if (n.split != box[i].centre(d)) throw InputError(where, at + ": split is not the midpoint of its box");
      box[n.child] = box[i].left_half(d);
      box[n.child + 1] = box[i].right_half(d);
      depth[n.child] = depth[n.child + 1] = depth[i] + 1;
    } else {
      if (n.dim != -1 || n.child < 0 || static_cast<std::size_t>(n.child) >= leaves)
        throw InputError(where, at + ": leaf index out of range");
      if (leaf_used[n.child]++) throw InputError(where, at + ": leaf used twice");
    }
  }
  for (std::size_t l = 0; l < leaves; ++l)
    if (!leaf_used[l]) throw InputError(where, "leaf " + std::to_string(l) + " is not in the tree");
}

void CompiledApproximation::build_wide_nodes() {
  const std::size_t m = m_, fan = std::size_t{1} << m;
  const auto& nodes = data_.nodes;
  // One wide node per binary node at a depth that is a multiple of m (the root first).
  std::vector<std::int32_t> pending{0};
  std::vector<std::int32_t> wide_of(nodes.size(), -1);
  wide_of[0] = 0;
  const std::size_t stride = m + fan / 2;  // wide_stride<m>(): m splits, 2^m int32 children
  wide_nodes_.clear();
  for (std::size_t w = 0; w < pending.size(); ++w) {
    const std::int32_t top = pending[w];
    std::vector<double> splits(m, 0.0);
    std::vector<std::int32_t> slots(fan);
    for (std::size_t slot = 0; slot < fan; ++slot) {
      std::int32_t b = top;
      for (std::size_t level = 0; level < m && nodes[b].dim >= 0; ++level) {
        splits[level] = nodes[b].split;  // the same for every path (cyclic midpoints)
        b = nodes[b].child + static_cast<std::int32_t>((slot >> level) & 1);
      }
      if (nodes[b].dim < 0) {
        slots[slot] = ~static_cast<std::int32_t>(record_start_[static_cast<std::size_t>(nodes[b].child)]);
      } else {
        if (wide_of[b] < 0) {
          wide_of[b] = static_cast<std::int32_t>(pending.size());
          pending.push_back(b);
        }
        slots[slot] = wide_of[b];
      }
    }
    wide_nodes_.resize(wide_nodes_.size() + stride);
    double* record = &wide_nodes_[wide_nodes_.size() - stride];
    std::copy(splits.begin(), splits.end(), record);
    std::memcpy(record + m, slots.data(), fan * sizeof(std::int32_t));
  }
  wide_ = true;
}

double CompiledApproximation::evaluate_general(std::size_t record, const double* x) const {
  const std::size_t m = m_, K = data_.basis.size();
  const double* p = record_fields(record);
  double u[32], phi[1024];
  ensure(K <= 1024, "basis too large");
  for (std::size_t i = 0; i < m; ++i) u[i] = (x[i] - p[i]) * p[m + i];
  data_.basis.evaluate(u, phi);
  return min_of_fits(p + 2 * m, phi, K, record_blocks(record));
}

std::size_t CompiledApproximation::depth() const {
  std::vector<std::size_t> d(data_.nodes.size(), 0);
  std::size_t best = 0;
  for (std::size_t i = 0; i < data_.nodes.size(); ++i) {
    best = std::max(best, d[i]);
    if (data_.nodes[i].dim >= 0) d[data_.nodes[i].child] = d[data_.nodes[i].child + 1] = d[i] + 1;
  }
  return best;
}

CompiledApproximation compile(const Approximator& a, Provenance provenance) {
  ApproximationData data;
  const std::size_t m = a.box().dimension();
  data.box = a.box();
  data.basis = a.basis();
  data.components = a.components();
  provenance.seed = a.parameters().seed;
  provenance.variant = to_string(a.parameters().variant);
  provenance.samples_per_visit = a.parameters().samples_per_visit;
  provenance.max_samples_per_fit = a.parameters().max_samples_per_fit;
  provenance.frontier_probability = a.parameters().frontier_probability;
  provenance.positive_probability = a.parameters().positive_probability;
  provenance.iterations = a.iterations();
  data.provenance = std::move(provenance);
  // Breadth-first layout: the two children of a split node get adjacent slots.
  const auto& nodes = a.nodes();
  std::deque<std::pair<int, std::size_t>> queue{{0, 0}};  // (tree node, flat slot)
  std::vector<std::uint8_t> blocks;  // per leaf
  data.nodes.resize(1);
  while (!queue.empty()) {
    auto [id, slot] = queue.front();
    queue.pop_front();
    const Node& n = nodes[id];
    FlatNode flat;
    if (n.is_leaf()) {
      flat.dim = -1;
      flat.child = static_cast<std::int32_t>(blocks.size());
      const LeafFunction& f = n.function;
      blocks.push_back(static_cast<std::uint8_t>(f.components(a.basis())));
      data.leaves.insert(data.leaves.end(), f.centre.begin(), f.centre.end());
      data.leaves.insert(data.leaves.end(), f.inv_half.begin(), f.inv_half.end());
      data.leaves.insert(data.leaves.end(), f.coefficients.begin(), f.coefficients.end());
    } else {
      const std::size_t dim = static_cast<std::size_t>(n.depth) % m;
      flat.dim = static_cast<std::int32_t>(dim);
      flat.split = n.box.centre(dim);
      flat.child = static_cast<std::int32_t>(data.nodes.size());
      data.nodes.resize(data.nodes.size() + 2);
      queue.push_back({n.left, static_cast<std::size_t>(flat.child)});
      queue.push_back({n.right, static_cast<std::size_t>(flat.child) + 1});
    }
    data.nodes[slot] = flat;
  }
  // Version 3 only when some leaf has fewer than T blocks (drop_positive_blocks).
  if (std::any_of(blocks.begin(), blocks.end(), [&](std::uint8_t b) { return b != data.components; }))
    data.leaf_blocks = std::move(blocks);
  data.sample_points = a.sample_points();
  data.sample_values = a.sample_values();
  return CompiledApproximation(std::move(data));
}

}  // namespace footlab::planners::approx
