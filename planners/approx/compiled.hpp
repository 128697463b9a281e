#pragma once
// The compiled evaluator: the final tree flattened into contiguous arrays, split nodes in
// breadth-first order (the two children of a node are adjacent) and one coefficient block per
// leaf. An affine basis is compiled to global affine coefficients, so a query is a descent
// of comparisons and one dot product of length m+1.
//
// Since splits are cyclic and at midpoints (§3.3.3), m consecutive levels of the binary tree
// cut each dimension once at a value that depends only on that dimension's path: they form
// one 2^m-way node (a quadtree or octree node, as §3.3.3 suggests for 2 and 3 dimensions).
// In up to 4 dimensions queries descend these wide nodes: m independent comparisons and one
// load per m levels. A binary leaf above the bottom of a wide node fills all its slots.
#include <algorithm>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "planners/approx/approximator.hpp"
#include "planners/approx/basis.hpp"
#include "planners/approx/box.hpp"

namespace footlab::planners::approx {

struct FlatNode {
  double split = 0;        // midpoint of the node's box along `dim`
  std::int32_t dim = -1;   // split dimension; -1 for a leaf
  std::int32_t child = 0;  // split node: index of the left child (right = child + 1); leaf: leaf index
};

// Where an approximation comes from: recorded in the file header and in --json outputs.
struct Provenance {
  std::string function;  // the expression or the built-in function's name
  std::uint64_t seed = 0;
  std::string variant = "uniform";
  std::uint64_t samples_per_visit = 0, max_samples_per_fit = 0;
  double frontier_probability = 0, positive_probability = 0;
  std::uint64_t iterations = 0;
};

// Everything the binary format stores (docs/formats-approx.md).
struct ApproximationData {
  Box box;
  Basis basis = Basis::affine(1);
  Provenance provenance;
  std::size_t components = 1;  // T: coefficient blocks per leaf, the value is their minimum
  std::vector<FlatNode> nodes;
  // Per leaf: centre (m), inv_half (m), T blocks of coefficients (basis size), the
  // LeafFunction's fields.
  std::vector<double> leaves;
  // Version 3: the number of blocks of each leaf, 1..T (LeafFunction::drop_positive_blocks);
  // empty when every leaf has T (versions 1 and 2).
  std::vector<std::uint8_t> leaf_blocks;
  std::vector<double> sample_points, sample_values;  // the training samples (for render)

  std::size_t leaf_stride() const { return 2 * box.dimension() + components * basis.size(); }  // T blocks
  std::size_t leaf_count() const { return leaf_blocks.empty() ? leaves.size() / leaf_stride() : leaf_blocks.size(); }
  std::size_t blocks_of(std::size_t leaf) const { return leaf_blocks.empty() ? components : leaf_blocks[leaf]; }
  std::size_t sample_count() const { return sample_values.size(); }
};

class CompiledApproximation {
 public:
  // Checks the structure (InputError naming `where` if malformed) and prepares the fast arrays.
  explicit CompiledApproximation(ApproximationData data, const std::string& where = "approximation");

  std::size_t dimension() const { return m_; }
  const ApproximationData& data() const { return data_; }
  std::size_t depth() const;  // longest root-to-leaf path

  int leaf_of(const double* x) const { return record_leaf(record_of(x)); }
  // Where leaf l's record starts in the record array (tests compare it with the leaf arrays).
  std::size_t record_start(std::size_t leaf) const { return record_start_[leaf]; }
  // The record's header: the leaf's index and its number of coefficient blocks.
  int record_leaf(std::size_t record) const { return header(record, 0); }
  std::size_t record_blocks(std::size_t record) const { return static_cast<std::size_t>(header(record, 1)); }
  // The query's fields of the record: non-affine, the leaf's fields as in data().leaves (centre,
  // inv_half, blocks_of(leaf) blocks of coefficients); affine, t_ blocks of m+1 global ones.
  const double* record_fields(std::size_t record) const { return &records_[record + 1]; }
  // The same leaf by descending the binary tree (the reference for leaf_of).
  int binary_leaf(const double* x) const {
    const FlatNode* n = data_.nodes.data();
    std::int32_t i = 0;
    while (n[i].dim >= 0) i = n[i].child + (x[n[i].dim] >= n[i].split ? 1 : 0);
    return n[i].child;
  }

  double evaluate(const double* x) const {
    const std::size_t r = record_of(x);
    if (!affine_) {
      if (quadratic4_) return evaluate_quadratic<4>(r, x);
      return degree2_ ? evaluate_degree2(r, x) : evaluate_general(r, x);
    }
    const double* c = record_fields(r);
    switch (t_) {  // blocks a leaf: T, or the most a leaf has (version 3, the others padded)
      case 1: return affine_value(c, x, m_);
      case 2: return m_ == 4 ? min_affine_fixed<4, 2>(c, x) : min_affine<2>(c, x);
      case 3: return m_ == 4 ? min_affine_fixed<4, 3>(c, x) : min_affine<3>(c, x);
      case 4:  // the four terms of f_sigma (feasibility --target terms), in its 4 dimensions
        return m_ == 4 ? min_affine_fixed<4, 4>(c, x) : min_affine<4>(c, x);
      default: {
        double v = affine_value(c, x, m_);
        for (std::size_t t = 1; t < t_; ++t) v = std::min(v, affine_value(c + t * (m_ + 1), x, m_));
        return v;
      }
    }
  }

 private:
  template <std::size_t T>
  double min_affine(const double* c, const double* x) const {  // the order of LeafFunction::evaluate
    double v = affine_value(c, x, m_);
    for (std::size_t t = 1; t < T; ++t) v = std::min(v, affine_value(c + t * (m_ + 1), x, m_));
    return v;
  }
  // The same sums in the same order with the dimension known at compile time (unrolled).
  template <std::size_t M, std::size_t T>
  static double min_affine_fixed(const double* c, const double* x) {
    double v = 0;
    for (std::size_t t = 0; t < T; ++t) {
      const double* b = c + t * (M + 1);
      double g = b[M];
      for (std::size_t j = 0; j < M; ++j) g += b[j] * x[j];
      v = t == 0 ? g : std::min(v, g);
    }
    return v;
  }
  // The record of the leaf that contains x: by the wide nodes in up to 4 dimensions, else by
  // the binary tree.
  std::size_t record_of(const double* x) const {
    switch (wide_ ? m_ : 0) {
      case 1: return wide_record<1>(x);
      case 2: return wide_record<2>(x);
      case 3: return wide_record<3>(x);
      case 4: return wide_record<4>(x);
      default: return record_start_[static_cast<std::size_t>(binary_leaf(x))];
    }
  }
  // A wide node is one record of wide_stride<M>() doubles in wide_nodes_: its M splits, then
  // its 2^M children as int32 (a wide node's index, or ~ the start of a leaf's record), so
  // that a level of the descent reads one record (one cache miss and the adjacent line).
  template <int M>
  static constexpr std::size_t wide_stride() { return M + (std::size_t{1} << M) / 2; }
  template <int M>
  std::size_t wide_record(const double* x) const {
    const double* nodes = wide_nodes_.data();
    std::int32_t c = 0;
    for (;;) {
      const double* s = nodes + static_cast<std::size_t>(c) * wide_stride<M>();
      unsigned slot = 0;
      for (int d = 0; d < M; ++d) slot |= static_cast<unsigned>(x[d] >= s[d]) << d;
      std::memcpy(&c, reinterpret_cast<const char*>(s + M) + slot * sizeof(std::int32_t), sizeof c);
      if (c < 0) return static_cast<std::size_t>(~c);
    }
  }
  std::int32_t header(std::size_t record, int field) const {  // the two int32 of records_[record]
    std::int32_t v;
    std::memcpy(&v, reinterpret_cast<const char*>(&records_[record]) + field * sizeof v, sizeof v);
    return v;
  }
  // Basis::quadratic(M) with M known at compile time (the step feasibility's 4 dimensions): the
  // monomials 1, u_i, u_i u_j (i <= j) in the basis's order, the same products as
  // Basis::evaluate, the fits by min_of_fits<K>: the bits of LeafFunction::evaluate.
  template <std::size_t M>
  double evaluate_quadratic(std::size_t record, const double* x) const {
    constexpr std::size_t K = (M + 1) * (M + 2) / 2;
    const double* p = record_fields(record);
    double u[M], phi[K];
    phi[0] = 1;
    for (std::size_t i = 0; i < M; ++i) phi[i + 1] = u[i] = (x[i] - p[i]) * p[M + i];
    std::size_t k = M + 1;
    for (std::size_t i = 0; i < M; ++i)
      for (std::size_t j = i; j < M; ++j) phi[k++] = u[i] * u[j];
    return min_of_fits<K>(p + 2 * M, phi, record_blocks(record));
  }
  void check_structure(const std::string& where) const;
  void build_records(const std::string& where);
  void build_wide_nodes();
  double evaluate_general(std::size_t record, const double* x) const;
  // Bases of monomials of degree <= 2 (the quadratic one): each monomial is 1, u_i or u_i u_j,
  // read from two index arrays instead of the exponent loops; the same products and sums in
  // the same order as Basis::evaluate and LeafFunction::evaluate, hence the same value.
  double evaluate_degree2(std::size_t record, const double* x) const;
  bool degree2_ = false, quadratic4_ = false;
  std::vector<std::int8_t> first_, second_;  // per monomial: u index or -1 (for 1), second or -1
  ApproximationData data_;
  std::size_t m_;
  bool affine_;
  std::size_t t_ = 1;  // blocks a leaf (affine)
  // One record a leaf, in leaf order: a header (two int32 in one double: the leaf's index and
  // its number of blocks), then the fields the query reads (record_fields). The wide tree's
  // leaf entries point at the records, so a query reads no other per-leaf array.
  std::vector<double> records_;
  std::vector<std::size_t> record_start_;  // per leaf: where its record starts in records_
  bool wide_ = false;
  std::vector<double> wide_nodes_;  // wide_stride<m>() doubles per wide node, the root first
};

CompiledApproximation compile(const Approximator& approximator, Provenance provenance);

}  // namespace footlab::planners::approx
