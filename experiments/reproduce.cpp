#include "experiments/reproduce.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <set>

#include "support/error.hpp"
#include "support/files.hpp"

namespace footlab::experiments {

using support::Verdict;

int ReproduceSummary::count(Verdict verdict) const {
  int n = 0;
  for (const auto& r : records) n += r.result.verdict == verdict;
  return n;
}

std::vector<support::Claim> select_claims(const std::vector<support::Claim>& catalogue,
                                          const std::vector<std::string>& only) {
  std::set<std::string> ids;
  for (const auto& c : catalogue) ids.insert(c.id);
  for (const auto& id : only)
    if (!ids.count(id)) {
      std::string known;
      for (const auto& k : ids) known += (known.empty() ? "" : ", ") + k;
      throw InputError("--only", "unknown claim '" + id + "' (known: " + known + ")");
    }
  std::vector<support::Claim> selected;
  for (const auto& c : catalogue)
    if (only.empty() || std::find(only.begin(), only.end(), c.id) != only.end()) selected.push_back(c);
  return selected;
}

namespace {

support::ClaimResult run_one(const support::Claim& claim, const support::ClaimContext& ctx) {
  try {
    support::ClaimResult result = claim.run(ctx);
    if (result.verdict != Verdict::reproduced && result.reason.empty())
      result.reason = "the claim gave no reason for its verdict";
    for (const auto& artifact : result.artifacts)
      if (!std::filesystem::exists(ctx.dir / artifact)) {
        result.verdict = Verdict::failed;
        result.reason = "artifact " + artifact + " was announced but not written";
      }
    return result;
  } catch (const std::exception& e) {
    support::ClaimResult failed;
    failed.verdict = Verdict::failed;
    failed.reason = std::string("the claim stopped with an error: ") + e.what();
    failed.ours = "(no measurement)";
    return failed;
  }
}

}  // namespace

ReproduceSummary reproduce(const std::vector<support::Claim>& claims, const ReproduceOptions& options) {
  support::make_directories(options.out);
  // The previous report goes first: a run killed half-way must not leave a report that points at
  // claim folders it has already replaced.
  for (const char* name : {"claims.json", "index.html"}) std::filesystem::remove(options.out / name);
  ReproduceSummary summary;
  const auto start = std::chrono::steady_clock::now();
  for (size_t i = 0; i < claims.size(); ++i) {
    const support::Claim& claim = claims[i];
    support::ClaimContext ctx;
    ctx.scale = options.scale;
    ctx.dir = options.out / claim.id;
    ctx.seed = options.seed;
    ctx.jobs = options.jobs;
    ctx.progress = options.progress;
    ctx.replicas = options.replicas;
    std::error_code ec;
    std::filesystem::remove_all(ctx.dir, ec);  // no stale artifact survives a new run
    support::make_directories(ctx.dir);
    if (options.progress) {
      std::fprintf(stderr, "[%zu/%zu] %s (%s) ...\n", i + 1, claims.size(), claim.id.c_str(), claim.reference.c_str());
      std::fflush(stderr);
    }
    const auto t0 = std::chrono::steady_clock::now();
    ClaimRecord record{claim, run_one(claim, ctx), 0};
    record.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (options.progress) {
      const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      std::fprintf(stderr, "[%zu/%zu] %s: %s in %.1f s (total %.1f s)%s%s\n", i + 1, claims.size(), claim.id.c_str(),
                   support::to_string(record.result.verdict).c_str(), record.seconds, total,
                   record.result.reason.empty() ? "" : " - ", record.result.reason.c_str());
      std::fflush(stderr);
    }
    summary.records.push_back(std::move(record));
  }
  support::write_file_atomic(options.out / "claims.json", report_json(summary, options).dump(2) + "\n");
  support::write_file_atomic(options.out / "index.html", render_report_html(summary, options));
  return summary;
}

support::Json report_json(const ReproduceSummary& summary, const ReproduceOptions& options) {
  support::Json claims = support::Json::array();
  for (const auto& r : summary.records) {
    support::Json comparisons = support::Json::array();
    for (const auto& c : r.result.comparisons)
      comparisons.push_back({{"quantity", c.quantity}, {"thesis", c.thesis}, {"ours", c.ours}});
    claims.push_back({{"id", r.claim.id},
                      {"reference", r.claim.reference},
                      {"title", r.claim.title},
                      {"thesis", r.claim.thesis},
                      {"verdict", support::to_string(r.result.verdict)},
                      {"reason", r.result.reason},
                      {"ours", r.result.ours},
                      {"comparisons", comparisons},
                      {"measured", r.result.measured},
                      {"artifacts", r.result.artifacts},
                      {"seconds", r.seconds}});
  }
  return {{"scale", support::to_string(options.scale)},
          {"seed", options.seed},
          {"jobs", options.jobs},
          {"counts",
           {{"reproduced", summary.count(Verdict::reproduced)},
            {"deviates", summary.count(Verdict::deviates)},
            {"failed", summary.count(Verdict::failed)}}},
          {"claims", claims}};
}

}  // namespace footlab::experiments
