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

}  // namespace footlab::support
