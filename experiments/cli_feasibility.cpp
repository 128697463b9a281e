// footlab feasibility step|check|build|region|steer: step feasibility regions of Ch. 3 (§3.4-3.5).
#include <charconv>
#include <fstream>
#include <iostream>
#include <limits>
#include <numbers>

#include "experiments/cli_common.hpp"
#include "experiments/commands.hpp"
#include "planners/feasibility/parameter_space.hpp"
#include "support/csv.hpp"
#include "support/error.hpp"
#include "support/files.hpp"
#include "support/parallel.hpp"

namespace footlab::experiments {

namespace {

using namespace planners;
constexpr double kDeg = std::numbers::pi / 180;

preview::Placement parse_placement(const std::string& text, const std::string& flag) {
  const std::vector<double> v = parse_number_list(text, flag);
  if (v.size() != 3) throw InputError(flag, "expected x,y,theta_deg");
  if (!(std::abs(v[2]) < 180)) throw InputError(flag, "theta_deg must lie in (-180, 180)");
  return {v[0], v[1], v[2] * kDeg};
}

std::string f_text(double f) {
  return std::isfinite(f) ? support::format_number(f) : std::string(f > 0 ? "inf" : "-inf");
}

void add_step(CLI::App& group) {
  auto* cmd = group.add_subcommand("step", "f_sigma of an isolated step (§3.4.1): the left foot from --from to --to");
  struct Options {
    std::string robot = robot::default_robot_path().string(), from, to;
    bool json = false;
  };
  auto o = std::make_shared<Options>();
  cmd->add_option("--robot", o->robot, "Robot and gait file (YAML)")->capture_default_str();
  cmd->add_option("--from", o->from, "xi,yi,thetai_deg: the swing foot's start in the stable foot's frame")->required();
  cmd->add_option("--to", o->to, "xf,yf,thetaf_deg: its landing")->required();
  cmd->add_flag("--json", o->json, "print JSON");
  cmd->callback([o] {
    const feasibility::StepGeometry step{parse_placement(o->from, "--from"), parse_placement(o->to, "--to")};
    const robot::Robot r = robot::load_robot(o->robot);
    const feasibility::StepEvaluator evaluator(r);
    const wpg::Feasibility f = evaluator.evaluate(step);
    if (o->json) {
      support::Json doc = f.to_json();
      doc["from"] = {{"x", step.from.x}, {"y", step.from.y}, {"theta_deg", step.from.yaw / kDeg}};
      doc["to"] = {{"x", step.to.x}, {"y", step.to.y}, {"theta_deg", step.to.yaw / kDeg}};
      doc["feasible"] = f.f_sigma > 0;
      const wpg::Margins& m = evaluator.margins();
      doc["margins"] = {{"sigma_sc_m", m.sc}, {"sigma_jl_rad", m.jl}, {"sigma_zd_m", m.zd}, {"sigma_vz_m2", m.vz}};
      doc["robot"] = r.to_json();
      return print_json(doc);
    }
    std::cout << "f_sigma = " << (f.reachable ? support::format_number(f.f_sigma) : std::string("-inf (unreachable)"))
              << (f.f_sigma > 0 ? "  (feasible)\n" : "  (infeasible)\n")
              << "  self-collision:  min distance " << f.min_self_distance << " m - sigma_SC -> " << f.sc_term << "\n"
              << "  joint limits:    min margin " << f.min_joint_margin << " rad - sigma_JL -> " << f.jl_term << "\n"
              << "  ZMP deviation:   sigma_ZD - max " << f.max_zmp_deviation << " m -> " << f.zd_term << "\n"
              << "  ZMP variance:    sigma_VZ - mean square " << f.mean_square_deviation << " m^2 -> " << f.vz_term
              << "\n";
  });
}

// Lines "xi yi xf yf" (blank lines and lines starting with # skipped).
std::vector<double> read_points(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "cannot open");
  std::vector<double> out;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    const std::size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    const std::string where = path + ": line " + std::to_string(number);
    std::size_t pos = first, count = 0;
    while (pos != std::string::npos && pos < line.size()) {
      const std::size_t end = std::min(line.find_first_of(" \t\r", pos), line.size());
      double v = 0;
      const auto [ptr, ec] = std::from_chars(line.data() + pos, line.data() + end, v);
      if (ec != std::errc() || ptr != line.data() + end || !std::isfinite(v))
        throw InputError(where, "'" + line.substr(pos, end - pos) + "' is not a number");
      out.push_back(v);
      ++count;
      pos = line.find_first_not_of(" \t\r", end);
    }
    if (count != 4) throw InputError(where, "expected 4 numbers \"xi yi xf yf\", found " + std::to_string(count));
  }
  return out;
}

void add_check(CLI::App& group) {
  auto* cmd = group.add_subcommand("check", "f_sigma of the steps of a file of lines \"xi yi xf yf\" (orientations 0, §3.4.2)");
  struct Options {
    std::string robot = robot::default_robot_path().string(), points;
    int jobs = support::hardware_jobs();
    bool json = false;
  };
  auto o = std::make_shared<Options>();
  cmd->add_option("--robot", o->robot, "Robot and gait file (YAML)")->capture_default_str();
  cmd->add_option("--points", o->points, "the steps, one \"xi yi xf yf\" a line")->required();
  cmd->add_option("--jobs", o->jobs, "worker threads")->capture_default_str();
  cmd->add_flag("--json", o->json, "print JSON (one object per step)");
  cmd->callback([o] {
    const std::vector<double> pts = read_points(o->points);
    const robot::Robot r = robot::load_robot(o->robot);
    const feasibility::StepEvaluator evaluator(r);
    const std::size_t n = pts.size() / 4;
    std::vector<wpg::Feasibility> f(n);
    support::parallel_for(n, o->jobs, [&](std::size_t i) { f[i] = evaluator.evaluate(feasibility::step_of(&pts[4 * i])); });
    if (o->json) {
      support::Json list = support::Json::array();
      for (std::size_t i = 0; i < n; ++i) {
        support::Json item = f[i].to_json();
        item["point"] = {pts[4 * i], pts[4 * i + 1], pts[4 * i + 2], pts[4 * i + 3]};
        list.push_back(item);
      }
      return print_json({{"points", o->points}, {"steps", list}});
    }
    std::string out;
    for (const wpg::Feasibility& x : f) out += f_text(x.f_sigma) + "\n";
    std::cout << out;
  });
}

}  // namespace

void add_feasibility_commands(CLI::App& root) {
  auto* cmd = root.add_subcommand("feasibility", "feasibility of isolated steps and its approximation (Ch. 3, §3.4-3.5)");
  cmd->require_subcommand(1);
  add_step(*cmd);
  add_check(*cmd);
}

}  // namespace footlab::experiments
