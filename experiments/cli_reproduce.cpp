// footlab reproduce [--scale quick|full] [--only ID...] [--out DIR] [--jobs N] [--seed S] [--list]
// (also as `mpirun -np N footlab reproduce ...`)
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include "experiments/catalog.hpp"
#include "experiments/cli_common.hpp"
#include "experiments/commands.hpp"
#include "experiments/mpi_items.hpp"
#include "experiments/reproduce.hpp"
#include "support/parallel.hpp"

namespace footlab::experiments {

namespace {
struct ReproduceFlags {
  std::string scale = "quick";
  std::vector<std::string> only;
  std::string out = "report";
  int jobs = support::hardware_jobs();
  std::uint64_t seed = kDefaultSeed;
  bool list = false;
  bool quiet = false;
};
}  // namespace

void add_reproduce_command(CLI::App& root) {
  auto flags = std::make_shared<ReproduceFlags>();
  CLI::App* cmd = root.add_subcommand("reproduce", "Run the thesis's claims and write the report (index.html, claims.json)");
  cmd->add_option("--scale", flags->scale, "quick (minutes) or full (the thesis's scale)")
      ->check(CLI::IsMember({"quick", "full"}))
      ->capture_default_str();
  cmd->add_option("--only", flags->only, "Run only these claim ids");
  cmd->add_option("--out", flags->out, "Report folder")->capture_default_str();
  cmd->add_option("--jobs", flags->jobs, "Worker threads")->check(CLI::Range(1, 256))->capture_default_str();
  add_seed_flag(*cmd, flags->seed);
  cmd->add_flag("--list", flags->list, "List the claims and exit");
  cmd->add_flag("--quiet", flags->quiet, "No progress on the terminal");
  cmd->callback([flags] {
    const auto catalogue = all_claims();
    const auto claims = select_claims(catalogue, flags->only);
    if (flags->list) {
      for (const auto& c : claims) std::cout << c.id << "\t" << c.reference << "\t" << c.title << "\n";
      return;
    }
    ReproduceOptions options;
    options.scale = support::parse_scale(flags->scale, "--scale");
    options.only = flags->only;
    options.out = flags->out;
    options.jobs = flags->jobs;
    options.seed = flags->seed;
    options.progress = !flags->quiet;
    // Under mpirun every rank runs every claim and the claims share their independent items
    // (support::share_items); rank 0 writes the report, the others work in a scratch folder.
    std::unique_ptr<MpiSession> mpi;
    if (launched_by_mpi()) mpi = std::make_unique<MpiSession>();
    if (mpi) options.replicas = mpi->replicas(options.jobs);
    if (mpi && !mpi->root()) {
      options.out = std::filesystem::temp_directory_path() /
                    ("footlab-reproduce-rank" + std::to_string(mpi->rank()) + "-" + std::to_string(::getpid()));
      options.progress = false;
      reproduce(claims, options);
      std::filesystem::remove_all(options.out);
      return;
    }
    const ReproduceSummary summary = reproduce(claims, options);
    std::cout << "footlab reproduce: " << summary.count(support::Verdict::reproduced) << " reproduced, "
              << summary.count(support::Verdict::deviates) << " deviate, " << summary.count(support::Verdict::failed)
              << " failed; report: " << (std::filesystem::absolute(options.out) / "index.html").string() << "\n";
    if (summary.count(support::Verdict::failed) > 0) throw CLI::RuntimeError(1);
  });
}

}  // namespace footlab::experiments
