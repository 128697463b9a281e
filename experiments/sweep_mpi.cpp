#include "experiments/sweep_mpi.hpp"

#include <memory>
#include <string>

#include "experiments/mpi_items.hpp"
#include "support/error.hpp"
#include "support/progress.hpp"

namespace footlab::experiments {

SweepOutcome run_sweep_mpi(const SweepPlan& plan, const support::Experiment& experiment, const SweepOptions& options,
                           bool& is_root) {
  MpiSession mpi;
  is_root = mpi.root();
  if (mpi.ranks() == 1) return run_sweep(plan, experiment, options);
  const support::ItemDistributor distribute = mpi.distributor();
  // A run travels as its index in the plan, which is the same on every rank (a function of the
  // config alone); its result as "seconds\tmetrics".
  const auto compute = [&](std::size_t index) {
    double seconds = 0;
    const support::Json metrics = run_one(experiment, plan.runs.at(index), seconds);
    return std::to_string(seconds) + "\t" + metrics.dump();
  };
  if (!mpi.root()) {
    distribute({}, compute, {});
    return {};
  }
  // Rank 0 plans, skips the finished runs and appends each result to runs.jsonl as it arrives.
  std::unique_ptr<SweepLog> log;
  try {
    log = std::make_unique<SweepLog>(plan, options);
  } catch (const InputError&) {
    distribute({}, compute, {});  // releases the workers
    throw;
  }
  std::vector<std::size_t> todo;
  for (const auto* run : log->todo()) todo.push_back(run->index);
  support::Progress progress("sweep " + plan.experiment + " on " + std::to_string(mpi.ranks() - 1) + " ranks", todo.size(),
                             options.progress);
  distribute(todo, compute, [&](std::size_t index, const std::string& text) {
    const auto tab = text.find('\t');
    log->record(plan.runs.at(index), support::Json::parse(text.substr(tab + 1)), std::stod(text.substr(0, tab)));
    progress.advance();
  });
  progress.finish();
  return log->finish();
}

}  // namespace footlab::experiments
