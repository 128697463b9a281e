// The HTML report of `footlab reproduce`: one self-contained XHTML file (inline CSS, figures
// as data URIs), a summary table claim x thesis x ours x verdict, then a section per claim.
#include <charconv>
#include <ctime>
#include <fstream>
#include <sstream>

#include "experiments/reproduce.hpp"
#include "support/base64.hpp"
#include "support/files.hpp"
#include "support/text.hpp"

namespace footlab::experiments {

namespace {

std::string escape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default:
        // Control characters are not allowed in XML; show them as spaces.
        out += (static_cast<unsigned char>(c) < 0x20 && c != '\n' && c != '\t') ? ' ' : c;
    }
  }
  return out;
}

std::string verdict_badge(support::Verdict v) {
  const std::string name = support::to_string(v);
  return "<span class=\"verdict " + name + "\">" + name + "</span>";
}

// One cell of a CSV preview. The file keeps every digit; the table shows a decimal number to 4
// significant figures (unless the file's text is shorter), with the file's text on hover.
std::string table_cell(const std::string& text) {
  double value = 0;
  const char* end = text.data() + text.size();
  const auto parsed = std::from_chars(text.data(), end, value);
  const bool decimal = text.find_first_of(".eE") != std::string::npos;
  if (text.empty() || parsed.ec != std::errc() || parsed.ptr != end || !decimal) return "<td>" + escape(text) + "</td>";
  const std::string shown = support::format_measured(value, 4);
  if (shown.size() >= text.size()) return "<td>" + escape(text) + "</td>";  // already short: as written
  return "<td title=\"" + escape(text) + "\">" + escape(shown) + "</td>";
}

// A CSV artifact shown as a table: its first rows, with a link to the whole file.
std::string csv_preview(const std::filesystem::path& file, const std::string& link, size_t max_rows = 15) {
  std::ifstream in(file);
  std::string line, html = "<div class=\"scroll\"><table class=\"csv\">";
  size_t row = 0, total = 0;
  std::vector<std::string> lines;
  while (std::getline(in, line)) {
    ++total;
    if (lines.size() <= max_rows) lines.push_back(line);
  }
  for (const auto& l : lines) {
    html += "<tr>";
    std::string cell;
    bool quoted = false;
    auto emit = [&] {
      if (row == 0) html += "<th>" + escape(cell) + "</th>";
      else html += table_cell(cell);
      cell.clear();
    };
    for (char c : l) {
      if (c == '"') quoted = !quoted;
      else if (c == ',' && !quoted) emit();
      else cell += c;
    }
    emit();
    html += "</tr>";
    ++row;
  }
  html += "</table></div>";
  html += "<p class=\"small\"><a href=\"" + escape(link) + "\">" + escape(link) + "</a> (" +
          std::to_string(total > 0 ? total - 1 : 0) + " rows" + (total > max_rows + 1 ? ", first " + std::to_string(max_rows) + " shown" : "") + ")</p>";
  return html;
}

std::string artifact_html(const std::filesystem::path& dir, const std::string& claim_id, const std::string& name) {
  const std::filesystem::path file = dir / claim_id / name;
  const std::string link = claim_id + "/" + name;
  const std::string ext = file.extension().string();
  if (!std::filesystem::exists(file)) return "<p>" + escape(name) + " (missing)</p>";
  if (ext == ".svg" || ext == ".png") {
    const std::string mime = ext == ".svg" ? "image/svg+xml" : "image/png";
    return "<figure><img alt=\"" + escape(name) + "\" src=\"data:" + mime + ";base64," +
           support::base64(support::read_file(file)) + "\"/><figcaption><a href=\"" + escape(link) + "\">" + escape(name) +
           "</a></figcaption></figure>";
  }
  if (ext == ".csv") return csv_preview(file, link);
  return "<p><a href=\"" + escape(link) + "\">" + escape(name) + "</a></p>";
}

std::string paragraphs(const std::string& text) {
  std::string html;
  std::istringstream in(text);
  std::string line, para;
  auto flush = [&] {
    if (!para.empty()) html += "<p>" + escape(para) + "</p>";
    para.clear();
  };
  while (std::getline(in, line)) {
    if (line.empty()) flush();
    else para += (para.empty() ? "" : " ") + line;
  }
  flush();
  return html;
}

const char* kStyle = R"(
body { font-family: sans-serif; max-width: 1100px; margin: 2em auto; padding: 0 1em; color: #222; }
h1 { font-size: 1.6em; } h2 { font-size: 1.25em; margin-top: 2em; border-bottom: 1px solid #ccc; }
table { border-collapse: collapse; margin: 0.6em 0; }
td, th { border: 1px solid #ccc; padding: 0.25em 0.6em; text-align: left; vertical-align: top; }
th { background: #f3f3f3; }
table.csv td, table.csv th { font-size: 0.8em; font-family: monospace; }
.verdict { font-weight: bold; padding: 0.1em 0.5em; border-radius: 0.3em; }
.reproduced { background: #d8f5d8; color: #185c18; }
.deviates { background: #fbefc9; color: #6b5200; }
.failed { background: #f8d4d4; color: #7a1313; }
figure { display: inline-block; margin: 0.5em; max-width: 100%; } figure img { max-width: 100%; height: auto; border: 1px solid #eee; }
.scroll { overflow-x: auto; max-width: 100%; }
td { overflow-wrap: anywhere; }
.small { font-size: 0.8em; color: #555; }
)";

}  // namespace

std::string render_report_html(const ReproduceSummary& summary, const ReproduceOptions& options) {
  std::string h;
  h += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<!DOCTYPE html>\n";
  h += "<html xmlns=\"http://www.w3.org/1999/xhtml\" lang=\"en\"><head><meta charset=\"UTF-8\"/>";
  h += "<title>footlab report</title><style>" + std::string(kStyle) + "</style></head><body>";
  h += "<h1>footlab: the thesis's claims beside our measurements</h1>";
  h += "<p>Scale <b>" + support::to_string(options.scale) + "</b>, seed " + std::to_string(options.seed) + ", " +
       std::to_string(options.jobs) + " worker thread(s). " + std::to_string(summary.records.size()) + " claims: " +
       std::to_string(summary.count(support::Verdict::reproduced)) + " reproduced, " +
       std::to_string(summary.count(support::Verdict::deviates)) + " deviate, " +
       std::to_string(summary.count(support::Verdict::failed)) + " failed. Machine-readable: " +
       "<a href=\"claims.json\">claims.json</a>.</p>";
  h += "<div class=\"scroll\"><table><tr><th>claim</th><th>thesis</th><th>the thesis states</th><th>ours</th><th>verdict</th><th>time</th></tr>";
  for (const auto& r : summary.records) {
    char seconds[32];
    std::snprintf(seconds, sizeof seconds, "%.1f s", r.seconds);
    h += "<tr><td><a href=\"#" + escape(r.claim.id) + "\">" + escape(r.claim.id) + "</a></td><td>" +
         escape(r.claim.reference) + "</td><td>" + escape(r.claim.thesis) + "</td><td>" + escape(r.result.ours) +
         "</td><td>" + verdict_badge(r.result.verdict) + "</td><td>" + seconds + "</td></tr>";
  }
  h += "</table></div>";
  for (const auto& r : summary.records) {
    h += "<h2 id=\"" + escape(r.claim.id) + "\">" + escape(r.claim.id) + ": " + escape(r.claim.title) + "</h2>";
    h += "<p><b>Thesis</b> (" + escape(r.claim.reference) + "): " + escape(r.claim.thesis) + "</p>";
    h += "<p><b>Verdict</b>: " + verdict_badge(r.result.verdict) +
         (r.result.reason.empty() ? "" : " " + escape(r.result.reason)) + "</p>";
    if (!r.result.ours.empty()) h += "<p><b>Ours</b>: " + escape(r.result.ours) + "</p>";
    if (!r.result.comparisons.empty()) {
      h += "<div class=\"scroll\"><table><tr><th>quantity</th><th>thesis</th><th>ours</th></tr>";
      for (const auto& c : r.result.comparisons)
        h += "<tr><td>" + escape(c.quantity) + "</td><td>" + escape(c.thesis) + "</td><td>" + escape(c.ours) + "</td></tr>";
      h += "</table></div>";
    }
    h += paragraphs(r.result.details);
    for (const auto& a : r.result.artifacts) h += artifact_html(options.out, r.claim.id, a);
  }
  h += "</body></html>\n";
  return h;
}

}  // namespace footlab::experiments
