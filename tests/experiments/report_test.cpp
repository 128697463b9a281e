#include <gtest/gtest.h>
#include <libxml/parser.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <set>

#include "experiments/catalog.hpp"
#include "experiments/cli_common.hpp"
#include "experiments/reproduce.hpp"
#include "support/error.hpp"
#include "support/figure.hpp"
#include "support/files.hpp"

namespace fs = std::filesystem;
using namespace footlab;
using namespace footlab::experiments;

namespace {

bool well_formed_xml(const std::string& text) {
  xmlDocPtr doc = xmlReadMemory(text.data(), static_cast<int>(text.size()), "index.html", nullptr,
                                XML_PARSE_NONET | XML_PARSE_NOERROR | XML_PARSE_NOWARNING);
  if (!doc) return false;
  xmlFreeDoc(doc);
  return true;
}

fs::path fresh(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("footlab-report-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  return dir;
}

support::Claim plotting_claim() {
  support::Claim c;
  c.id = "test-plot";
  c.reference = "§0 <test> & co";
  c.title = "a claim that draws";
  c.thesis = "x < 1";
  c.run = [](const support::ClaimContext& ctx) {
    support::LinePlot plot;
    plot.add("y", {1, 2, 3}, {1, 4, 9});
    plot.save(ctx.artifact("plot.svg"));
    support::write_file_atomic(ctx.artifact("data.csv"), "x,y\n1,1\n2,4\n");
    support::ClaimResult r;
    r.verdict = support::Verdict::reproduced;
    r.ours = "x = 0.5";
    r.comparisons = {{"x", "< 1", "0.5"}};
    r.artifacts = {"plot.svg", "data.csv"};
    r.measured = {{"x", 0.5}};
    return r;
  };
  return c;
}

support::Claim throwing_claim() {
  support::Claim c = plotting_claim();
  c.id = "test-throws";
  c.run = [](const support::ClaimContext&) -> support::ClaimResult { throw InputError("x.json", "broken"); };
  return c;
}

}  // namespace

TEST(Report, EveryRegisteredClaimAppearsInAWellFormedReport) {
  const auto catalogue = all_claims();
  ASSERT_FALSE(catalogue.empty());
  ReproduceSummary summary;
  for (const auto& c : catalogue) {
    support::ClaimResult r;
    r.verdict = support::Verdict::deviates;
    r.reason = "synthetic <result> & \"quotes\"";
    r.ours = "n/a";
    summary.records.push_back({c, r, 0.0});
  }
  const std::string html = render_report_html(summary, ReproduceOptions{});
  EXPECT_TRUE(well_formed_xml(html));
  for (const auto& c : catalogue) {
    EXPECT_NE(html.find("<h2 id=\"" + c.id + "\">"), std::string::npos) << c.id;
    EXPECT_NE(html.find("href=\"#" + c.id + "\""), std::string::npos) << c.id;
  }
  std::set<std::string> ids;
  for (const auto& c : catalogue) EXPECT_TRUE(ids.insert(c.id).second) << "duplicate claim id " << c.id;
}

TEST(Report, ReproduceWritesReportJsonAndArtifactsAndReportsFailures) {
  ReproduceOptions options;
  options.out = fresh("run");
  options.progress = false;
  const auto summary = reproduce({plotting_claim(), throwing_claim()}, options);
  ASSERT_EQ(summary.records.size(), 2u);
  EXPECT_EQ(summary.records[0].result.verdict, support::Verdict::reproduced);
  EXPECT_EQ(summary.records[1].result.verdict, support::Verdict::failed);
  EXPECT_NE(summary.records[1].result.reason.find("x.json: broken"), std::string::npos);
  EXPECT_TRUE(fs::exists(options.out / "test-plot" / "plot.svg"));
  const std::string html = support::read_file(options.out / "index.html");
  EXPECT_TRUE(well_formed_xml(html));
  EXPECT_NE(html.find("data:image/svg+xml;base64,"), std::string::npos);  // figure inlined
  EXPECT_NE(html.find("<td>2</td>"), std::string::npos);                   // CSV previewed
  const auto json = support::parse_json(support::read_file(options.out / "claims.json"), "claims.json");
  EXPECT_EQ(json["counts"]["failed"], 1);
  EXPECT_EQ(json["claims"][0]["measured"]["x"], 0.5);
  fs::remove_all(options.out);
}

TEST(Report, AnnouncedButMissingArtifactFailsTheClaim) {
  support::Claim c = plotting_claim();
  c.run = [](const support::ClaimContext&) {
    support::ClaimResult r;
    r.verdict = support::Verdict::reproduced;
    r.artifacts = {"never-written.svg"};
    return r;
  };
  ReproduceOptions options;
  options.out = fresh("missing");
  options.progress = false;
  const auto summary = reproduce({c}, options);
  EXPECT_EQ(summary.records[0].result.verdict, support::Verdict::failed);
  EXPECT_TRUE(well_formed_xml(support::read_file(options.out / "index.html")));
  fs::remove_all(options.out);
}

TEST(Report, SelectingAnUnknownClaimIsAnInputError) {
  EXPECT_THROW(select_claims(all_claims(), {"no-such-claim"}), InputError);
  EXPECT_EQ(select_claims({plotting_claim(), throwing_claim()}, {"test-throws"}).size(), 1u);
}

namespace {

// Quick claims whose texts state our own targets (where a reader could meet the word).
const std::vector<std::string> kQuickClaimsWithTargets = {"reach-scaling", "app-a-linear"};

// Whether `html` speaks of an "issue" (any case): a reader of the report has no issues.
std::size_t issue_at(const std::string& html) {
  std::string lower = html;
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
  return lower.find("issue");
}

}  // namespace

TEST(Report, NoClaimTextSpeaksOfAnIssue) {
  // Every registered claim's own texts (title, reference, the thesis's statement).
  ReproduceSummary registry;
  for (const auto& c : all_claims()) registry.records.push_back({c, support::ClaimResult{}, 0.0});
  const std::string texts = render_report_html(registry, ReproduceOptions{});
  const std::size_t at = issue_at(texts);
  EXPECT_EQ(at, std::string::npos) << texts.substr(at == std::string::npos ? 0 : at - std::min<std::size_t>(at, 200), 300);
  // The report of claims run at the quick scale: their comparison rows, reasons and details too.
  ReproduceOptions options;
  options.out = fresh("no-issue");
  options.progress = false;
  options.jobs = 2;
  options.seed = kDefaultSeed;  // the instances of `footlab reproduce`, which run in a second
  const auto summary = reproduce(select_claims(all_claims(), kQuickClaimsWithTargets), options);
  for (const auto& r : summary.records) EXPECT_NE(r.result.verdict, support::Verdict::failed) << r.claim.id << ": " << r.result.reason;
  const std::string html = support::read_file(options.out / "index.html");
  const std::size_t run_at = issue_at(html);
  EXPECT_EQ(run_at, std::string::npos) << html.substr(run_at == std::string::npos ? 0 : run_at - std::min<std::size_t>(run_at, 200), 300);
  fs::remove_all(options.out);
}
