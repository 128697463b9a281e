// footlab env render: a scene (ENV.json) from above, optionally with a plan's footprints.
#include "experiments/cli_common.hpp"
#include "experiments/commands.hpp"
#include "planners/scene/plan.hpp"
#include "planners/scene/plan_on_scene.hpp"
#include "planners/scene/render.hpp"
#include "support/error.hpp"

namespace footlab::experiments {

namespace {

void add_render(CLI::App& env) {
  auto* cmd = env.add_subcommand("render", "draw ENV.json from above (holes, boxes by height, start, goal, a plan)");
  struct Options {
    std::string env, plan, output, robot = planners::robot::default_robot_path().string();
  };
  auto o = std::make_shared<Options>();
  cmd->add_option("env", o->env, "ENV.json")->required();
  cmd->add_option("--plan", o->plan, "PLAN.json whose footprints to draw");
  cmd->add_option("-o,--output", o->output, "ENV.svg or ENV.png to write")->required();
  cmd->add_option("--robot", o->robot, "Robot and gait file (YAML): the sole size")->capture_default_str();
  cmd->callback([o] {
    const std::string ext = std::filesystem::path(o->output).extension().string();
    if (ext != ".svg" && ext != ".png") throw InputError("--output", "expected a .svg or .png file");
    const planners::robot::Robot robot = planners::robot::load_robot(o->robot);
    const planners::scene::Scene scene = planners::scene::read_scene(o->env, robot);
    std::optional<planners::scene::Plan> plan;
    if (!o->plan.empty()) {
      plan = planners::scene::read_plan(o->plan);
      planners::scene::check_plan_on_scene(*plan, scene, o->plan);
    }
    planners::scene::render_scene(o->output, scene, robot, plan ? &*plan : nullptr);
  });
}

}  // namespace

void add_env_commands(CLI::App& root) {
  auto* env = root.add_subcommand("env", "scenes of the footstep planners (ENV.json, docs/formats-scene.md)");
  env->require_subcommand(1);
  add_render(*env);
}

}  // namespace footlab::experiments
