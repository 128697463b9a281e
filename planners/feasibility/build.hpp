#pragma once
// The offline approximation of §3.5.1: Algorithms 1-2 (planners/approx) on f_sigma as a bounded
// margin (BuildTarget::margin), the same with its four terms fitted separately (BuildTarget::terms,
// the default: the min of the four fits makes the margin's kinks exact), or on its sign (the thesis's form) over the
// 4-parameter box, affine local fits, the samples of each visit evaluated on `jobs` threads
// or over the ranks of an MPI job (the same values whatever the thread or rank count, hence the
// same approximation), resumable through an evaluation journal.
#include <cstdint>
#include <filesystem>
#include <string>

#include "planners/approx/compiled.hpp"
#include "planners/feasibility/isolated_step.hpp"
#include "planners/feasibility/parameter_space.hpp"
#include "support/json.hpp"
#include "support/parallel.hpp"

namespace footlab::planners::feasibility {

struct BuildOptions {
  std::size_t samples = 20000;
  std::uint64_t seed = 1;
  BuildTarget target = BuildTarget::terms;
  std::size_t samples_per_visit = 10, max_samples_per_fit = 50;  // N, N_max (planners/approx defaults)
  // The local fits of §3.3.4: affine (3.6) or quadratic. Quadratic by default: on 40,000
  // validation points of our own seed at 1,000,000 samples it leaves 8 false negatives where
  // affine leaves 14 (docs/feasibility.md), the difference between meeting the "infeasible"
  // rate's 99.95 % and not; its query costs about 1.5x the affine one.
  std::string basis = "quadratic";
  // BuildTarget::terms only: the leaves whose samples all have one sign get the fits of the four
  // components too (approx::Parameters::fit_one_signed) instead of a constant, so that a leaf
  // whose samples all lie on one side still follows the slope of its active term towards the
  // frontier. The samples asked for, and hence the journal, are the same either way.
  bool fit_one_signed = true;
  // BuildTarget::terms only: each leaf keeps the fits that can be a negative minimum in it
  // (approx::Parameters::drop_positive_blocks): the same answers, fewer fits a query; FEAS.bin
  // of version 3. The samples asked for are the same either way.
  bool drop_positive_blocks = true;
  int jobs = 1;
  std::filesystem::path journal;  // empty: none (under replicas: kept by the root alone)
  bool progress = true;
  // The copies of the build (the ranks under mpirun): every copy runs Algorithms 1-2, the
  // samples of each visit are shared among them. Unset: this process on `jobs` threads.
  support::Replicas replicas;
};

struct BuildStats {
  std::size_t samples = 0, evaluated = 0, replayed = 0;  // evaluated now; replayed from the journal
  std::uint64_t iterations = 0;
  std::size_t positive_leaves = 0, negative_leaves = 0, frontier_leaves = 0;
  double seconds = 0;       // wall time of this run
  double cpu_seconds = 0;   // CPU time of this process (all its threads) during the run
  double positive_share = 0;  // of the samples
  support::Json to_json() const;
};

struct BuildResult {
  approx::CompiledApproximation approximation;
  BuildStats stats;
};

BuildResult build_approximation(const StepEvaluator& evaluator, const BuildOptions& options);

}  // namespace footlab::planners::feasibility
