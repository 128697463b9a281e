#pragma once
// Claims of the thesis that a module reproduces. A module exposes
//   std::vector<support::Claim> <module>::claims();
// and `footlab reproduce` runs them all and writes the report (experiments/report.cpp).
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "support/json.hpp"
#include "support/parallel.hpp"

namespace footlab::support {

enum class Scale { quick, full };
enum class Verdict { reproduced, deviates, failed };

std::string to_string(Scale scale);
std::string to_string(Verdict verdict);
Scale parse_scale(const std::string& text, const std::string& where);  // InputError if unknown

struct ClaimContext {
  Scale scale = Scale::quick;
  std::filesystem::path dir;  // the claim's own folder (exists): artifacts go here
  std::uint64_t seed = 1;     // every random choice of the claim derives from it
  int jobs = 1;               // worker threads the claim may use (results must not depend on it)
  bool progress = true;       // show live progress bars on stderr
  // The copies of this run that share items (share_items): under mpirun, the ranks; unset
  // (empty functions), this process on `jobs` threads.
  Replicas replicas;

  bool quick() const { return scale == Scale::quick; }
  std::filesystem::path artifact(const std::string& name) const { return dir / name; }
};

// One row of the report's comparison: a quantity, the thesis's value and ours.
struct Comparison {
  std::string quantity;
  std::string thesis;
  std::string ours;
};

struct ClaimResult {
  Verdict verdict = Verdict::failed;
  std::string reason;                   // required unless reproduced
  std::string ours;                     // one line for the summary table
  std::vector<Comparison> comparisons;  // thesis beside ours, row by row
  Json measured = Json::object();       // machine-readable measurements (claims.json)
  std::vector<std::string> artifacts;   // file names inside ClaimContext::dir: CSV, SVG, PNG
  std::string details;                  // paragraphs of plain text for the report
};

struct Claim {
  std::string id;         // "table-4.1", "thm-2.2.2"
  std::string reference;  // "§4.3.5, Table 4.1"
  std::string title;      // a few words
  std::string thesis;     // what the thesis states (a number or a statement)
  std::function<ClaimResult(const ClaimContext&)> run;
};

// Runs body(i) for every work item i in [0, count) on ctx.jobs threads, with a progress bar
// named `label`. Items draw their randomness from derive_seed(ctx.seed, i) (support/rng.hpp),
// so the results do not depend on the thread count.
void for_each_item(const ClaimContext& ctx, const std::string& label, std::size_t count,
                   const std::function<void(std::size_t)>& body);

// for_each_item for items whose results every copy of the run needs (ctx.replicas; under mpirun
// the items are spread over the ranks): compute(i) returns item i's result, and accept(i, result)
// receives it on every copy, one call at a time. Results always travel as CBOR, with threads
// too, so that a one-process run exercises the encoding the ranks depend on. An item that
// throws does not stop the others; afterwards the error of the lowest failing index is thrown
// (as std::runtime_error with its text) on every copy.
void share_items(const ClaimContext& ctx, const std::string& label, std::size_t count,
                 const std::function<Json(std::size_t)>& compute,
                 const std::function<void(std::size_t, const Json&)>& accept);

// The distributor of ctx's copies for builds that take one (a swept-volume build): items
// shared as by share_items, under `label`, every copy holding every result.
ItemDistributor shared_distributor(const ClaimContext& ctx, const std::string& label);

// share_items with results of a type that converts to and from Json (to_json and from_json
// found by argument-dependent lookup), collected in index order.
template <class T, class F>
std::vector<T> map_items(const ClaimContext& ctx, const std::string& label, std::size_t count, F&& item) {
  std::vector<T> results(count);
  share_items(
      ctx, label, count, [&](std::size_t i) { return Json(item(i)); },
      [&](std::size_t i, const Json& j) { results[i] = j.template get<T>(); });
  return results;
}

}  // namespace footlab::support
