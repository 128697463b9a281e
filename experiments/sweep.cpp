#include "experiments/sweep.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstring>
#include <map>
#include <mutex>
#include <set>
#include <sstream>

#include "support/csv.hpp"
#include "support/error.hpp"
#include "support/files.hpp"
#include "support/parallel.hpp"
#include "support/progress.hpp"
#include "support/yaml.hpp"

namespace footlab::experiments {

using support::Json;
using support::JsonField;

namespace {

std::string fnv1a_hex(const std::string& text) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : text) h = (h ^ c) * 0x100000001b3ULL;
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

std::string run_key(const std::string& experiment, const Json& params, std::uint64_t seed) {
  // nlohmann::json orders object keys, so the dump is canonical.
  return fnv1a_hex(Json{{"experiment", experiment}, {"params", params}, {"seed", seed}}.dump());
}

// A configured value, given the type of the parameter's default.
Json coerce(const JsonField& value, const Json& default_value) {
  const Json& v = value.json();
  if (default_value.is_number_float()) return value.as_double();
  if (default_value.is_number_integer()) {
    // YAML may write 1e6 for an integer; whole numbers within 64 bits are taken as integers.
    const double d = v.is_number_float() ? v.get<double>() : 0.5;
    if (std::floor(d) == d && std::fabs(d) < 9.2e18) return static_cast<long long>(d);
    return value.as_int64();
  }
  if (default_value.is_boolean()) return value.as_bool();
  if (default_value.is_string()) {
    if (v.is_number()) return v.dump();
    return value.as_string();
  }
  return v;
}

}  // namespace

SweepPlan plan_sweep(const std::filesystem::path& config, const std::vector<support::Experiment>& experiments) {
  const Json doc = support::read_yaml_file(config);
  const JsonField root(doc, config.string());
  root.expect_keys({"experiment", "seeds", "grid", "params", "description"});
  SweepPlan plan;
  const JsonField name = root["experiment"];
  plan.experiment = name.as_string();
  const support::Experiment* experiment = nullptr;
  for (const auto& e : experiments)
    if (e.name == plan.experiment) experiment = &e;
  if (!experiment) {
    std::string known;
    for (const auto& e : experiments) known += (known.empty() ? "" : ", ") + e.name;
    name.fail("unknown experiment '" + plan.experiment + "' (known: " + known + ")");
  }

  std::vector<std::uint64_t> seeds{1};
  if (auto s = root.find("seeds")) {
    seeds.clear();
    if (s->json().is_array()) {
      for (size_t i = 0; i < s->size(); ++i) {
        const auto v = (*s)[i].as_int64();
        if (v < 0) (*s)[i].fail("seeds are non-negative");
        seeds.push_back(static_cast<std::uint64_t>(v));
      }
    } else {
      const auto n = s->as_int64();
      if (n < 1 || n > 1000000) s->fail("expected a count of seeds between 1 and 1000000, or a list of seeds");
      for (std::int64_t i = 1; i <= n; ++i) seeds.push_back(static_cast<std::uint64_t>(i));
    }
    if (seeds.empty()) s->fail("no seeds");
  }

  auto check_param = [&](const JsonField& field, const std::string& key) {
    if (!experiment->defaults.contains(key)) {
      std::string known;
      for (auto it = experiment->defaults.begin(); it != experiment->defaults.end(); ++it)
        known += (known.empty() ? "" : ", ") + it.key();
      throw InputError(field.where() + "." + key, "unknown parameter of " + plan.experiment + " (known: " + known + ")");
    }
  };

  Json base = experiment->defaults;
  if (auto p = root.find("params")) {
    p->expect_object();
    for (auto it = p->json().begin(); it != p->json().end(); ++it) {
      check_param(*p, it.key());
      base[it.key()] = coerce((*p)[it.key()], experiment->defaults[it.key()]);
    }
  }

  std::vector<std::vector<Json>> axes;
  if (auto g = root.find("grid")) {
    g->expect_object();
    for (auto it = g->json().begin(); it != g->json().end(); ++it) {
      check_param(*g, it.key());
      const JsonField values = (*g)[it.key()];
      values.expect_array(1);
      std::vector<Json> axis;
      for (size_t i = 0; i < values.size(); ++i) axis.push_back(coerce(values[i], experiment->defaults[it.key()]));
      plan.grid_keys.push_back(it.key());
      axes.push_back(std::move(axis));
    }
  }

  // Cartesian product, the last grid key varying fastest, then seeds; at most kMaxRuns runs.
  constexpr std::size_t kMaxRuns = 1'000'000;
  std::size_t count = seeds.size();
  for (const auto& axis : axes) {
    if (count > kMaxRuns / axis.size()) throw InputError(root["grid"].where(), "the grid times the seeds has more than 1,000,000 runs");
    count *= axis.size();
  }
  if (count > kMaxRuns) throw InputError(config.string(), "the grid times the seeds has more than 1,000,000 runs");
  std::vector<size_t> at(axes.size(), 0);
  for (;;) {
    Json params = base;
    for (size_t k = 0; k < axes.size(); ++k) params[plan.grid_keys[k]] = axes[k][at[k]];
    for (auto seed : seeds)
      plan.runs.push_back({plan.runs.size(), params, seed, run_key(plan.experiment, params, seed)});
    size_t k = axes.size();
    while (k > 0 && ++at[k - 1] == axes[k - 1].size()) at[--k] = 0;
    if (k == 0) break;
  }
  return plan;
}

std::pair<std::size_t, std::size_t> parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  long long i = 0, n = 0;
  bool ok = slash != std::string::npos;
  if (ok) {
    auto r1 = std::from_chars(text.data(), text.data() + slash, i);
    auto r2 = std::from_chars(text.data() + slash + 1, text.data() + text.size(), n);
    ok = r1.ec == std::errc() && r1.ptr == text.data() + slash && r2.ec == std::errc() &&
         r2.ptr == text.data() + text.size() && n >= 1 && i >= 1 && i <= n;
  }
  if (!ok) throw InputError("--shard", "expected i/n with 1 <= i <= n, found '" + text + "'");
  return {static_cast<std::size_t>(i - 1), static_cast<std::size_t>(n)};
}

std::string slurm_array_shard(const std::function<const char*(const char*)>& getenv) {
  const char* id_text = getenv("SLURM_ARRAY_TASK_ID");
  if (!id_text) return "";
  auto number = [&](const char* name, long long fallback) {
    const char* text = getenv(name);
    if (!text) {
      if (fallback < 0) throw InputError(name, "not set, but SLURM_ARRAY_TASK_ID is");
      return fallback;
    }
    long long v = 0;
    const auto r = std::from_chars(text, text + std::strlen(text), v);
    if (r.ec != std::errc() || *r.ptr != '\0' || v < 0) throw InputError(name, "expected a non-negative integer, found '" + std::string(text) + "'");
    return v;
  };
  const long long id = number("SLURM_ARRAY_TASK_ID", -1), count = number("SLURM_ARRAY_TASK_COUNT", -1);
  const long long min = number("SLURM_ARRAY_TASK_MIN", 0), step = number("SLURM_ARRAY_TASK_STEP", 1);
  if (step < 1) throw InputError("SLURM_ARRAY_TASK_STEP", "expected a step of at least 1");
  const long long index = (id - min) / step;
  if (id < min || (id - min) % step != 0 || index >= count)
    throw InputError("SLURM_ARRAY_TASK_ID", std::to_string(id) + " is not one of the " + std::to_string(count) +
                                                " tasks from " + std::to_string(min) + " by " + std::to_string(step));
  return std::to_string(index + 1) + "/" + std::to_string(count);
}

std::vector<Json> read_runs(const std::filesystem::path& dir) {
  const auto path = dir / "runs.jsonl";
  std::vector<Json> runs;
  if (!std::filesystem::exists(path)) return runs;
  std::istringstream in(support::read_file(path));
  std::string line;
  size_t number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty()) continue;
    Json record;
    try {
      record = Json::parse(line);
    } catch (const Json::exception&) {  // parse_error, or out_of_range for a number like 1e999
      // Only the last line can be torn (a kill during the write); anything else is corruption.
      if (!in.eof() && in.peek() != EOF)
        throw InputError(path.string() + ": line " + std::to_string(number), "not a JSON run record");
      continue;
    }
    const bool well_formed = record.is_object() && record.contains("key") && record["key"].is_string() &&
                             record.contains("index") && record["index"].is_number_unsigned() &&
                             record.contains("params") && record["params"].is_object() &&
                             record.contains("metrics") && record["metrics"].is_object();
    if (!well_formed)
      throw InputError(path.string() + ": line " + std::to_string(number),
                       "not a run record (an object with a string key, an index, params and metrics)");
    runs.push_back(std::move(record));
  }
  return runs;
}

namespace {

// Drops a torn last line left by a killed sweep, so that appending starts on a fresh line.
void repair_torn_tail(const std::filesystem::path& path) {
  if (!std::filesystem::exists(path)) return;
  const std::string text = support::read_file(path);
  if (text.empty() || text.back() == '\n') return;
  const auto last_newline = text.rfind('\n');
  std::filesystem::resize_file(path, last_newline == std::string::npos ? 0 : last_newline + 1);
}

}  // namespace

SweepLog::SweepLog(const SweepPlan& plan, const SweepOptions& options) : plan_(plan), out_(options.out) {
  support::make_directories(options.out);
  const auto log_path = options.out / "runs.jsonl";
  std::set<std::string> done;
  if (std::filesystem::exists(log_path) && std::filesystem::file_size(log_path) > 0) {
    if (!options.resume)
      throw InputError(log_path.string(), "a sweep was already run here (use --resume to continue it, or another --out)");
    repair_torn_tail(log_path);
    for (const auto& r : read_runs(options.out))
      if (r.contains("key")) done.insert(r["key"].get<std::string>());
  }
  for (const auto& run : plan.runs) {
    if (run.index % options.shard_count != options.shard_index) continue;
    ++outcome_.planned;
    if (done.count(run.key))
      ++outcome_.skipped;
    else
      todo_.push_back(&run);
  }
  fd_ = ::open(log_path.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  if (fd_ < 0) throw InputError(log_path.string(), "cannot open for appending");
}

SweepLog::~SweepLog() { ::close(fd_); }

void SweepLog::record(const SweepPlan::Run& run, const Json& metrics, double seconds) {
  const Json record = {{"index", run.index}, {"key", run.key},       {"experiment", plan_.experiment},
                       {"params", run.params}, {"seed", run.seed},   {"metrics", metrics},
                       {"seconds", seconds}};
  const std::string line = record.dump() + "\n";
  std::lock_guard lock(mutex_);
  for (std::size_t done = 0; done < line.size();) {
    const ssize_t n = ::write(fd_, line.data() + done, line.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw InputError((out_ / "runs.jsonl").string(), std::string("cannot append a run: ") + std::strerror(errno));
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(fd_) != 0) throw InputError((out_ / "runs.jsonl").string(), std::string("cannot flush a run: ") + std::strerror(errno));
  ++outcome_.ran;
}

SweepOutcome SweepLog::finish() {
  write_summary(read_runs(out_), out_ / "summary.csv");
  return outcome_;
}

Json run_one(const support::Experiment& experiment, const SweepPlan::Run& run, double& seconds) {
  const auto t0 = std::chrono::steady_clock::now();
  Json metrics = experiment.run(JsonField(run.params, "run " + std::to_string(run.index) + " params"), run.seed);
  seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return metrics;
}

SweepOutcome run_sweep(const SweepPlan& plan, const support::Experiment& experiment, const SweepOptions& options) {
  SweepLog log(plan, options);
  const auto& todo = log.todo();
  support::Progress progress("sweep " + plan.experiment, todo.size(), options.progress);
  support::parallel_for(todo.size(), options.jobs, [&](size_t i) {
    double seconds = 0;
    const Json metrics = run_one(experiment, *todo[i], seconds);
    log.record(*todo[i], metrics, seconds);
    progress.advance();
  });
  progress.finish();
  return log.finish();
}

std::size_t merge_sweeps(const std::vector<std::filesystem::path>& dirs, const std::filesystem::path& out) {
  std::map<std::string, Json> by_key;
  for (const auto& dir : dirs) {
    if (!std::filesystem::exists(dir / "runs.jsonl")) throw InputError(dir.string(), "no runs.jsonl in this folder");
    for (auto& r : read_runs(dir)) {
      const std::string key = r.value("key", "");
      auto [it, inserted] = by_key.emplace(key, r);
      if (!inserted && it->second["metrics"] != r["metrics"])
        throw InputError(dir.string(), "run " + key + " has other results than in an earlier folder");
    }
  }
  std::vector<Json> runs;
  for (auto& [key, r] : by_key) runs.push_back(r);
  std::sort(runs.begin(), runs.end(), [](const Json& a, const Json& b) { return a.value("index", 0) < b.value("index", 0); });
  support::make_directories(out);
  std::string text;
  for (const auto& r : runs) text += r.dump() + "\n";
  support::write_file_atomic(out / "runs.jsonl", text);
  write_summary(runs, out / "summary.csv");
  return runs.size();
}

namespace {

// A parameter of a run (read_runs made params an object), null if the run has no such key: a
// record of another sweep, or edited by hand. Such a parameter varies and shows an empty cell.
const Json& parameter(const Json& run, const std::string& key) {
  static const Json missing;
  const Json& params = run["params"];
  const auto it = params.find(key);
  return it == params.end() ? missing : *it;
}

}  // namespace

void write_summary(const std::vector<Json>& runs_in, const std::filesystem::path& path) {
  std::vector<Json> runs = runs_in;
  std::sort(runs.begin(), runs.end(), [](const Json& a, const Json& b) { return a.value("index", 0) < b.value("index", 0); });
  // The parameters that vary between runs name the grid points.
  std::vector<std::string> varying;
  if (!runs.empty())
    for (auto it = runs[0]["params"].begin(); it != runs[0]["params"].end(); ++it)
      for (const auto& r : runs)
        if (parameter(r, it.key()) != it.value()) {
          varying.push_back(it.key());
          break;
        }
  std::vector<std::string> metrics;
  for (const auto& r : runs)
    for (auto it = r["metrics"].begin(); it != r["metrics"].end(); ++it)
      if (it.value().is_number() && std::find(metrics.begin(), metrics.end(), it.key()) == metrics.end())
        metrics.push_back(it.key());
  std::vector<std::string> header = varying;
  header.push_back("runs");
  for (const auto& m : metrics)
    for (const char* stat : {"median", "min", "max"}) header.push_back(m + "_" + stat);
  support::CsvTable table(header);
  std::vector<std::string> order;
  std::map<std::string, std::vector<const Json*>> groups;
  for (const auto& r : runs) {
    const std::string point = r["params"].dump();
    if (!groups.count(point)) order.push_back(point);
    groups[point].push_back(&r);
  }
  for (const auto& point : order) {
    const auto& members = groups[point];
    std::vector<support::CsvTable::Cell> row;
    for (const auto& k : varying) {
      const Json& v = parameter(*members[0], k);
      if (v.is_number())
        row.push_back(v.get<double>());
      else
        row.push_back(v.is_string() ? v.get<std::string>() : v.is_null() ? std::string() : v.dump());
    }
    row.push_back(static_cast<long long>(members.size()));
    for (const auto& m : metrics) {
      std::vector<double> values;
      for (const Json* r : members)
        if ((*r)["metrics"].contains(m) && (*r)["metrics"][m].is_number()) values.push_back((*r)["metrics"][m].get<double>());
      std::sort(values.begin(), values.end());
      if (values.empty()) {
        row.insert(row.end(), {std::string(), std::string(), std::string()});
        continue;
      }
      const size_t n = values.size();
      const double median = n % 2 ? values[n / 2] : (values[n / 2 - 1] + values[n / 2]) / 2;
      row.insert(row.end(), {median, values.front(), values.back()});
    }
    table.add_row(std::move(row));
  }
  table.write(path);
}

}  // namespace footlab::experiments
