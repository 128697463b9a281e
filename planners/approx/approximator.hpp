#pragma once
// Algorithm 1 (§3.3) with the leaf picking of Algorithm 2 (§3.3.1), the sampling variants of
// §3.3.2, cyclic splitting (§3.3.3) and the local fits of §3.3.4.
#include <cstdint>
#include <functional>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "planners/approx/basis.hpp"
#include "planners/approx/box.hpp"
#include "planners/approx/leaf_function.hpp"
#include "support/rng.hpp"

namespace footlab::planners::approx {

// C: B0 -> R, called with a pointer to m coordinates.
using Function = std::function<double(const double* x)>;

// §3.3.2: N uniform samples per visit; the farthest-point-like choice of N among
// candidate_factor * N uniform candidates; or uniform samples in the box grown by
// spill_fraction of its width on each side (clipped to B0), which land in neighbouring leaves.
enum class SamplingVariant { uniform, farthest, spill };
std::string to_string(SamplingVariant v);
SamplingVariant parse_variant(const std::string& text, const std::string& where);

struct Parameters {
  std::size_t samples_per_visit = 10;   // N
  std::size_t max_samples_per_fit = 50; // N_max > N: more mixed samples than this -> split
  double frontier_probability = 0.5;    // first coin of Algorithm 2
  double positive_probability = 0.5;    // second coin of Algorithm 2
  SamplingVariant variant = SamplingVariant::uniform;
  std::size_t candidate_factor = 10;    // farthest variant: 10N candidates
  double spill_fraction = 0.1;          // spill variant
  double margin_factor = 1e-3;          // eps of the local QP, relative to max |C| in the box
  // With components (set_component_function) only: fit_one_signed_leaves() gives a leaf whose
  // samples all have one sign the fit of its components as a mixed leaf has
  // (fit_local_components, which keeps the sign of every sample), instead of the constant min C
  // or max C of §3.3.4 (kept when that fit fails). Done once, after the last iteration: the leaf
  // sets, co(B) and the splits do not depend on it (only on the samples' signs), so the samples
  // asked for are the same, and a fit made at every visit would be replaced at the next one.
  bool fit_one_signed = false;
  // With components only: every leaf keeps only the fits that can be a negative minimum in its
  // box (LeafFunction::drop_positive_blocks; a constant leaf keeps one block). The signs, hence
  // the tree and the samples asked for, are unchanged; a query evaluates fewer fits.
  bool drop_positive_blocks = false;
  std::uint64_t seed = 1;
};
// InputError naming `where` for a parameter out of range.
void validate(const Parameters& p, const std::string& where);

enum class LeafKind { positive, negative, frontier };  // the three leaf sets of §3.3.1

struct Node {
  Box box;
  int depth = 0;  // splits orthogonally to dimension depth mod m (§3.3.3)
  int parent = -1, left = -1, right = -1;
  std::vector<std::uint32_t> samples;  // leaves only: indices into the sample store
  double sum_abs = 0;                  // sum of |C(s_i)| over the samples
  LeafFunction function;
  LeafKind kind = LeafKind::frontier;
  double co_empty = 0;        // co(B) while the leaf has no sample: (3.5), or 1/volume(B0)
  std::uint64_t picks = 0;    // times chosen by Algorithm 2
  std::uint64_t last_pick = 0;  // iteration of the last pick (0: never)
  bool is_leaf() const { return left < 0; }
};

class Approximator {
 public:
  Approximator(Box box, Function function, Basis basis, Parameters parameters);

  void iterate();                              // one pass of the while loop of Algorithm 1
  void run_until(std::size_t total_samples);   // iterates until at least that many samples
  // Parameters::fit_one_signed: the one-signed leaves get the fits of their components (once,
  // after the last iteration; nothing without components or without the parameter). The leaves
  // an iteration touches afterwards get their constants back until the next call.
  void fit_one_signed_leaves();
  // Called after every iteration (tests check invariants there).
  void set_observer(std::function<void(const Approximator&)> observer) { observer_ = std::move(observer); }
  // C of the samples of one visit at once, out[s] = C(&xs[s * m]), in place of the Function
  // (e.g. on several threads when C is costly); the same values give the same approximation.
  using BatchFunction = std::function<void(const double* xs, std::size_t count, double* out)>;
  void set_batch_function(BatchFunction batch) { batch_ = std::move(batch); }
  // C as the minimum of T >= 2 components, given by out[s * T + k] = c_k(&xs[s * m]) for the
  // samples of one visit, in place of the Function and the BatchFunction. Everything of
  // Algorithm 1 uses C = min_k c_k (leaf sets, co(B), the constant leaves); a mixed leaf gets
  // one fit per component (fit_local_components) and its value is their minimum. Before the
  // first iteration only.
  void set_component_function(std::size_t components, BatchFunction batch);
  std::size_t components() const { return components_; }
  // c_k of sample i (components() values each); empty unless set_component_function was used.
  const std::vector<double>& sample_components() const { return component_values_; }

  std::uint64_t iterations() const { return iterations_; }
  std::size_t sample_count() const { return values_.size(); }
  const double* sample(std::size_t i) const { return &points_[i * box_.dimension()]; }
  double sample_value(std::size_t i) const { return values_[i]; }
  const std::vector<double>& sample_points() const { return points_; }
  const std::vector<double>& sample_values() const { return values_; }
  double max_value() const { return max_value_; }

  const Box& box() const { return box_; }
  const Basis& basis() const { return basis_; }
  const Parameters& parameters() const { return parameters_; }
  const std::vector<Node>& nodes() const { return nodes_; }
  std::vector<int> leaves() const;
  std::size_t leaf_count(LeafKind kind) const { return sets_[static_cast<int>(kind)].size(); }

  double co(int node) const;        // (3.4) with at least one sample, else co_empty (3.5)
  int locate(const double* x) const;  // the leaf containing x (x[dim] >= midpoint: right)
  double evaluate(const double* x) const;  // f_n(x)

 private:
  using LeafSet = std::set<std::pair<double, int>>;
  int pick_leaf();                                  // Algorithm 2
  std::vector<double> draw_samples(int leaf);       // §3.3.2
  void add_sample(const double* x, double value, const double* parts, int leaf);  // parts: T components or null
  void remove_from_set(int leaf);
  void insert_in_set(int leaf);
  void rebuild_sets();
  void process(int leaf);                 // lines 6-20 of Algorithm 1
  bool locally_approximate(int node);     // §3.3.4
  std::optional<LeafFunction> fit_components(const Node& n) const;  // fit_local_components on n's samples
  void split(int node);                   // §3.3.3

  Box box_;
  Function function_;
  Basis basis_;
  Parameters parameters_;
  support::Rng flips_, sampler_;
  std::vector<Node> nodes_;
  std::vector<double> points_, values_;
  double max_value_ = 0;  // max |C| over all samples so far
  LeafSet sets_[3];
  std::vector<double> key_;      // co(B) under which a leaf is stored in its set
  std::vector<char> in_set_;
  std::vector<int> fresh_leaves_;  // leaves produced by the current iteration
  std::uint64_t iterations_ = 0;
  std::function<void(const Approximator&)> observer_;
  BatchFunction batch_;
  std::size_t components_ = 1;
  BatchFunction component_batch_;
  std::vector<double> component_values_;  // components_ per sample when components_ > 1
};

}  // namespace footlab::planners::approx
