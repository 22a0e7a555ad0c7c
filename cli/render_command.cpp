// bowconnect render PROBLEM.json|MAP --out FILE.png [--trajectory T.json]
#include <algorithm>
#include <cmath>
#include <iostream>

#include "args.hpp"
#include "commands.hpp"
#include "io/json_text.hpp"
#include "io/dynobench_problem.hpp"
#include "io/problem.hpp"
#include "core/trajectory.hpp"
#include "io/trajectory_json.hpp"
#include "model/model_registry.hpp"
#include "render/map_render.hpp"
#include "util/input_error.hpp"
#include "io/map_loader.hpp"

namespace bowc::cli {

namespace {
// The footprint's rectangles at state s.
void add_boxes(RenderScene& scene, const Footprint& f, const State& s, SceneBox::Role role) {
  for (std::size_t i = 0; i < f.parts().size(); ++i) scene.boxes.push_back({role, f.box(i, s).corners()});
}

// A file is a problem when it names a map and a start; otherwise it is a map.
bool looks_like_problem(const std::filesystem::path& path) {
  if (path.extension() == ".yaml" || path.extension() == ".yml") return is_dynobench_problem(path);  // else a ROS map
  const auto j = read_json_file(path);
  return j.is_object() && (j.contains("problems") || (j.contains("map") && j.contains("start")));
}
}  // namespace

int render_command(const std::vector<std::string>& argv) {
  const Args args(argv, {"--out", "--trajectory", "--model", "--size"});
  if (args.positional().size() != 1 || !args.value("--out"))
    throw UsageError("usage: bowconnect render PROBLEM.json|MAP --out FILE.png [--trajectory T.json]");
  const std::filesystem::path input = args.positional()[0];
  RenderOptions options;
  options.max_pixels = static_cast<int>(args.integer("--size", 1000));
  if (options.max_pixels < 16 || options.max_pixels > 8000) throw UsageError("--size must be between 16 and 8000 pixels");

  RenderScene scene;
  std::shared_ptr<const World> world;
  if (looks_like_problem(input)) {
    ProblemOptions po;
    po.model = args.value("--model");
    po.model_flag = "--model";
    LoadedProblems loaded = load_problems(input, po);
    if (loaded.is_set) throw UsageError("render draws one problem; give a single problem file, not a set");
    const Problem& p = loaded.problems.front();
    world = p.world;
    const int d = p.world->dimension();
    scene.start = Vec3(p.start[0], p.start[1], d == 3 ? p.start[2] : 0.0);
    scene.start_heading = p.start[static_cast<std::size_t>(d)];
    scene.goal = p.goal;
    scene.goal_radius = p.goal_radius;
    scene.robot_radius = p.robot_radius;
    if (p.footprint) {
      add_boxes(scene, *p.footprint, p.start_state(), SceneBox::Role::Start);
      if (p.goal_state) add_boxes(scene, *p.footprint, p.goal_state->state, SceneBox::Role::Goal);
    }
    if (auto tpath = args.value("--trajectory")) {
      const Trajectory t = trajectory_from_json(read_json_file(*tpath, "--trajectory"), *p.model);
      const auto vel = p.model->velocity_indices();
      // The footprint some eight times along the way, and where it ends.
      const std::size_t every = std::max<std::size_t>(1, t.states.size() / 8);
      for (std::size_t k = 0; k < t.states.size(); ++k) {
        const State& s = t.states[k];
        scene.path.push_back(p.model->position(s));
        // Speed: the norm of the translational velocity components; a model with no speed in
        // its state (Dynobench's kinematic ones) by the step to the next position (the last
        // state: from the one before).
        double v2 = 0.0;
        if (vel.empty()) {
          if (t.states.size() > 1) {
            const std::size_t a = k + 1 < t.states.size() ? k : k - 1;
            v2 = (p.model->position(t.states[a + 1]) - p.model->position(t.states[a])).squaredNorm() / (t.dt * t.dt);
          }
        } else if (d == 3) {
          v2 = s[4] * s[4] + s[5] * s[5] + s[6] * s[6];
        } else {
          v2 = s[vel[0]] * s[vel[0]];
        }
        scene.speeds.push_back(std::sqrt(v2));
        if (p.footprint && k > 0 && (k % every == 0 || k + 1 == t.states.size()))
          add_boxes(scene, *p.footprint, s, SceneBox::Role::Path);
      }
      scene.max_speed = std::max(1e-9, *std::max_element(scene.speeds.begin(), scene.speeds.end()));
    }
  } else {
    if (args.value("--trajectory")) throw UsageError("--trajectory needs a problem file (it holds the model and start)");
    world = std::make_shared<const World>(load_map_file(input));
  }
  const Image img = render_world(*world, scene, options);
  img.write_png(*args.value("--out"));
  std::cerr << "wrote " << *args.value("--out") << " (" << img.width() << "x" << img.height() << ")\n";
  return 0;
}

}  // namespace bowc::cli
