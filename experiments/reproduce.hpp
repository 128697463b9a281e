#pragma once
// `footlab reproduce`: runs claims and writes the report (index.html, claims.json, one folder
// of artifacts per claim).
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "support/claim.hpp"
#include "support/parallel.hpp"

namespace footlab::experiments {

struct ReproduceOptions {
  support::Scale scale = support::Scale::quick;
  std::vector<std::string> only;  // claim ids; empty: all
  std::filesystem::path out = "report";
  int jobs = 1;
  std::uint64_t seed = 1;
  bool progress = true;
  support::Replicas replicas;  // the ranks under mpirun (ClaimContext::replicas); unset: this process
};

struct ClaimRecord {
  support::Claim claim;
  support::ClaimResult result;
  double seconds = 0;
};

struct ReproduceSummary {
  std::vector<ClaimRecord> records;
  int count(support::Verdict verdict) const;
};

// The claims named by `only` (all when empty), in catalogue order; InputError for an unknown id.
std::vector<support::Claim> select_claims(const std::vector<support::Claim>& catalogue,
                                          const std::vector<std::string>& only);

// Runs each claim (an exception becomes verdict `failed` with its message), writing
// out/<claim id>/ as it goes, then out/claims.json and out/index.html.
ReproduceSummary reproduce(const std::vector<support::Claim>& claims, const ReproduceOptions& options);

// The report as a self-contained, well-formed XHTML document.
std::string render_report_html(const ReproduceSummary& summary, const ReproduceOptions& options);
// claims.json: every record with its measured values.
support::Json report_json(const ReproduceSummary& summary, const ReproduceOptions& options);

}  // namespace footlab::experiments
