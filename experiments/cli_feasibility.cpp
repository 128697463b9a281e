// footlab feasibility step|check|build|region|steer: step feasibility regions of Ch. 3 (§3.4-3.5).
#include <charconv>
#include <fstream>
#include <iostream>
#include <limits>
#include <memory>
#include <numbers>

#include "experiments/cli_common.hpp"
#include "experiments/commands.hpp"
#include "experiments/mpi_items.hpp"
#include "planners/approx/format.hpp"
#include "planners/feasibility/build.hpp"
#include "planners/feasibility/executed_walk.hpp"
#include "planners/feasibility/figures.hpp"
#include "planners/feasibility/parameter_space.hpp"
#include "planners/feasibility/region.hpp"
#include "planners/feasibility/steer.hpp"
#include "planners/preview/trajectory_io.hpp"
#include "support/csv.hpp"
#include "support/error.hpp"
#include "support/files.hpp"
#include "support/output_paths.hpp"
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
    const std::vector<double> pts = read_points(o->points, 4);  // "xi yi xf yf" a line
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

void add_build(CLI::App& group) {
  auto* cmd = group.add_subcommand("build", "Algorithms 1-2 on f_sigma as a bounded margin (or its sign, --target sign) over the 4-parameter box (§3.5.1), resumable");
  struct Options {
    feasibility::BuildOptions b;  // the defaults: the two texts below name b's
    std::string robot = robot::default_robot_path().string(), output, journal, target = feasibility::to_string(b.target),
                one_signed = b.fit_one_signed ? "fit" : "constant";
    bool json = false, no_journal = false, all_terms = false;
  };
  auto o = std::make_shared<Options>();
  o->b.jobs = support::hardware_jobs();
  o->b.seed = kDefaultSeed;
  cmd->add_option("--robot", o->robot, "Robot and gait file (YAML)")->capture_default_str();
  cmd->add_option("-o,--output", o->output, "FEAS.bin to write (the format of approx eval/test)")->required();
  cmd->add_option("--samples", o->b.samples, "total samples of f_sigma")->capture_default_str();
  cmd->add_option("--target", o->target,
                  "what is learnt: margin (f_sigma's terms in units of their margins, their min clamped to [-1, 1]), terms (the same, each term fitted separately, the min taken at query time) or sign (sign(f_sigma), the thesis's)")
      ->capture_default_str();
  cmd->add_option("--basis", o->b.basis, "local fits (§3.3.4): affine or quadratic")->capture_default_str();
  cmd->add_option("--one-signed", o->one_signed,
                  "with --target terms, the leaves whose samples have one sign: fit (the four terms fitted as in a mixed leaf) or constant (min or max C, §3.3.4)")
      ->capture_default_str();
  cmd->add_flag("--all-terms", o->all_terms,
                "with --target terms, keep the four fits in every leaf (version 2), not only those that can be a negative minimum in it (version 3, the same answers)");
  cmd->add_option("--jobs", o->b.jobs, "worker threads for the samples of a visit")->capture_default_str();
  cmd->add_option("--journal", o->journal, "evaluation journal (default: OUTPUT.journal); a rerun resumes from it");
  cmd->add_flag("--no-journal", o->no_journal, "do not keep a journal");
  add_seed_flag(*cmd, o->b.seed);
  cmd->add_flag("--json", o->json, "print the build's statistics as JSON");
  cmd->callback([o] {
    if (o->b.samples < 1 || o->b.samples > 100'000'000) throw InputError("--samples", "must lie in 1..10^8");
    if (o->b.jobs < 1) throw InputError("--jobs", "must be at least 1");
    o->b.target = feasibility::parse_target(o->target, "--target");
    if (o->one_signed != "fit" && o->one_signed != "constant")
      throw InputError("--one-signed", "unknown value '" + o->one_signed + "' (expected fit or constant)");
    o->b.fit_one_signed = o->one_signed == "fit";
    o->b.drop_positive_blocks = !o->all_terms;
    if (!o->no_journal) o->b.journal = o->journal.empty() ? o->output + ".journal" : o->journal;
    support::ensure_outputs_writable({{"-o", o->output}, {"--journal", o->b.journal}});
    // Under mpirun every rank runs the algorithm and the samples of each visit are shared over
    // the ranks (experiments/mpi_items.hpp); rank 0 keeps the journal, prints and writes the file.
    std::unique_ptr<MpiSession> mpi;
    if (launched_by_mpi()) mpi = std::make_unique<MpiSession>();
    const bool root = !mpi || mpi->root();
    if (mpi) o->b.replicas = mpi->replicas(o->b.jobs);
    o->b.progress = !o->json && root;
    const robot::Robot r = robot::load_robot(o->robot);
    const feasibility::StepEvaluator evaluator(r);
    const feasibility::BuildResult b = feasibility::build_approximation(evaluator, o->b);
    if (!root) return;
    approx::save(b.approximation, o->output);
    support::Json doc = b.stats.to_json();
    doc["output"] = o->output;
    doc["journal"] = o->b.journal.string();
    doc["seed"] = o->b.seed;
    doc["target"] = feasibility::function_name(o->b.target);
    doc["mpi_ranks"] = mpi ? mpi->ranks() : 0;
    doc["box"] = approx::format_box(feasibility::parameter_box());
    doc["leaves"] = b.approximation.data().leaf_count();
    doc["depth"] = b.approximation.depth();
    if (o->json) return print_json(doc);
    std::cout << b.stats.samples << " samples (" << b.stats.evaluated << " evaluated, " << b.stats.replayed
              << " replayed from the journal) in " << b.stats.seconds << " s, " << b.approximation.data().leaf_count()
              << " leaves -> " << o->output << "\n";
  });
}

void add_region(CLI::App& group) {
  auto* cmd = group.add_subcommand("region", "the linear region of Fig. 3.7 (A x <= b, symmetric about the y-axis) from FEAS.bin");
  struct Options {
    std::string file, output, figure;
    feasibility::RegionSearch s;
    bool json = false;
  };
  auto o = std::make_shared<Options>();
  cmd->add_option("file", o->file, "FEAS.bin (feasibility build)")->required();
  cmd->add_option("-o,--output", o->output, "REGION.json to write")->required();
  cmd->add_option("--margin", o->s.margin, "growth (m) under which the region must stay positive")->capture_default_str();
  cmd->add_option("--figure", o->figure, "also draw Fig. 3.7 (SVG or PNG)");
  cmd->add_flag("--json", o->json, "print REGION.json");
  cmd->callback([o] {
    if (!(o->s.margin >= 0 && o->s.margin <= 0.05)) throw InputError("--margin", "must lie in [0, 0.05] m");
    support::ensure_outputs_writable({{"-o", o->output}, {"--figure", o->figure}});
    const approx::CompiledApproximation c = approx::load(o->file);
    if (c.dimension() != 4) throw InputError(o->file, "not a 4-parameter feasibility approximation");
    const feasibility::RegionResult r = feasibility::find_region(c, o->s);
    if (!r.found) throw InputError(o->file, "no symmetric region on which the approximation is positive");
    support::Json doc = r.region.to_json();
    doc["source"] = o->file;
    doc["margin_m"] = o->s.margin;
    doc["candidates_tested"] = r.candidates_tested;
    support::write_file_atomic(o->output, doc.dump(1) + "\n");
    if (!o->figure.empty()) feasibility::draw_region(c, r.region, o->figure);
    if (o->json) return print_json(doc);
    std::cout << "region of " << r.region.vertices.size() << " vertices, area " << r.region.area() << " m^2 -> "
              << o->output << "\n";
  });
}

void add_steer(CLI::App& group) {
  auto* cmd = group.add_subcommand("steer", "the gamepad experiment of §3.5.3: requests filtered by FEAS.bin, the walk by preview control");
  struct Options {
    std::string robot = robot::default_robot_path().string(), stream, output, approximation, mechanism = "verified";
    long long budget = static_cast<long long>(feasibility::SteerOptions{}.budget);
    int jobs = support::hardware_jobs();
    bool json = false;
  };
  auto o = std::make_shared<Options>();
  cmd->add_option("--robot", o->robot, "Robot and gait file (YAML)")->capture_default_str();
  cmd->add_option("stream", o->stream, "STREAM.json: {period_s, step_period_s, requests: [[x, y, theta_deg], ...]}")->required();
  cmd->add_option("--approximation", o->approximation, "FEAS.bin (feasibility build)")->required();
  cmd->add_option("-o,--output", o->output, "WALK.csv to write (the columns of wpg preview; WALK.json beside it)")->required();
  cmd->add_option("--mechanism", o->mechanism,
                  "verified: the candidate verified by f_sigma at the boundary, else earlier requests, else stand; "
                  "thesis: the last request judged feasible (Fig. 3.9)")
      ->capture_default_str();
  cmd->add_option("--budget", o->budget, "verified: f_sigma evaluations per step boundary")->capture_default_str();
  cmd->add_option("--jobs", o->jobs, "worker threads for the f_sigma checks")->capture_default_str();
  cmd->add_flag("--json", o->json, "print the summary as JSON");
  cmd->callback([o] {
    feasibility::SteerOptions options;
    options.mechanism = feasibility::parse_mechanism(o->mechanism, "--mechanism");
    if (o->budget < 1 || o->budget > static_cast<long long>(feasibility::kMaxBudget))
      throw InputError("--budget", "must lie in 1.." + std::to_string(feasibility::kMaxBudget));
    if (o->jobs < 1) throw InputError("--jobs", "must be at least 1");
    const std::filesystem::path json_path = support::beside(o->output, ".json");
    support::ensure_outputs_writable({{"-o", o->output}, {"-o's WALK.json", json_path}});
    options.budget = static_cast<std::size_t>(o->budget);
    options.jobs = o->jobs;
    const feasibility::Stream stream = feasibility::read_stream(o->stream);
    const approx::CompiledApproximation c = approx::load(o->approximation);
    if (c.dimension() != 4) throw InputError(o->approximation, "not a 4-parameter feasibility approximation");
    const robot::Robot r = robot::load_robot(o->robot);
    const feasibility::StepEvaluator evaluator(r);
    const feasibility::SteerResult s = feasibility::steer(c, evaluator, stream, options);
    if (s.steps.empty()) throw InputError(o->stream, "no step was executed: no walk to write");
    const preview::PreviewGenerator generator(r);
    const preview::PreviewWalk walk = feasibility::executed_walk(r, generator, s);
    preview::write_trajectory_csv(o->output, r, walk);
    // The independent check: the steps read back from the walk's samples, f_sigma again.
    const feasibility::WalkCheck walked = feasibility::check_walk(evaluator, walk.samples, o->jobs);
    support::Json doc = s.to_json();
    doc["as_walked"] = walked.to_json();
    doc["as_walked"]["largest_difference_from_executed"] = feasibility::largest_difference(walked.steps, s.steps);
    doc["walk"] = preview::trajectory_json(r, generator, feasibility::executed_steps(s), walk);
    doc["walk"]["csv"] = o->output;
    doc["walk"]["f_sigma_of_the_whole_walk"] =
        wpg::evaluate_feasibility(r, robot::SelfCollision(r), preview::with_reference_zmp(walk), evaluator.margins()).to_json();
    support::write_file_atomic(json_path, doc.dump(1) + "\n");
    if (o->json) {
      doc.erase("steps");
      return print_json(doc);
    }
    std::cout << feasibility::mechanism_name(s.mechanism) << " mechanism: " << s.requests << " requests, "
              << s.judged_feasible << " judged feasible, " << s.steps.size() << " steps executed ("
              << walked.infeasible << " of the " << walked.steps.size() << " walked infeasible by f_sigma), "
              << s.idle_periods << " idle step periods";
    if (s.mechanism == feasibility::Mechanism::verified)
      std::cout << " (" << s.verification.vetoed_candidates << " candidates vetoed, " << s.verification.fallbacks_used
                << " fallbacks, at most " << s.verification.max_evaluations << " f_sigma per boundary)";
    std::cout << " -> " << o->output << ", " << json_path.string() << "\n";
  });
}

}  // namespace

void add_feasibility_commands(CLI::App& root) {
  auto* cmd = root.add_subcommand("feasibility", "feasibility of isolated steps and its approximation (Ch. 3, §3.4-3.5)");
  cmd->require_subcommand(1);
  add_step(*cmd);
  add_check(*cmd);
  add_build(*cmd);
  add_region(*cmd);
  add_steer(*cmd);
}

}  // namespace footlab::experiments
