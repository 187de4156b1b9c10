// asu_sim_bench: speed of the simulator core on a seeded house (Release build, one thread).
//   asu_sim_bench [--seed N] [--area M2] [--frames N] [--sim-seconds S] [--json FILE]
// render_fps: RGB + depth + label + instance frames (640x480, Gaussian noise) per second from
//   seeded free poses with random yaw and pan.
// core_real_time_factor: simulated seconds per wall second of the Simulator loop (physics at its
//   step, odometry, camera rendered at 30 Hz) under a scripted drive-and-pan command.
#include <cstdio>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <random>
#include <stdexcept>
#include <string>

#include "asu_core/timing.h"
#include "asu_sim/navigability.h"
#include "asu_sim/scene_source.h"
#include "asu_sim/simulator.h"

namespace {

using namespace asu;
using namespace asu::sim;

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  std::uint32_t seed = 3;
  double area_m2 = 150.0, sim_seconds = 60.0;
  int frames = 600;
  std::string json_path;
  constexpr char kUsage[] =
      "usage: asu_sim_bench [--seed N] [--area M2] [--frames N] [--sim-seconds S] [--json FILE]\n"
      "Times the simulator on a generated house: generation, rendering per frame, physics per\n"
      "simulated second (defaults: seed 3, 150 m^2, 600 frames, 60 s).\n";
  for (int i = 1; i < argc; ++i) {
    const std::string k = argv[i];
    if (k == "-h" || k == "--help") {
      std::cout << kUsage;
      return 0;
    }
    if (i + 1 >= argc) {
      std::cerr << "asu_sim_bench: " << k << ": missing value or unknown option\n" << kUsage;
      return 2;
    }
    const std::string v = argv[++i];
    try {
      std::size_t used = 0;
      if (k == "--seed") seed = static_cast<std::uint32_t>(std::stoul(v, &used));
      else if (k == "--area") area_m2 = std::stod(v, &used);
      else if (k == "--frames") frames = std::stoi(v, &used);
      else if (k == "--sim-seconds") sim_seconds = std::stod(v, &used);
      else if (k == "--json") json_path = v, used = v.size();
      else {
        std::cerr << "asu_sim_bench: unknown option " << k << "\n" << kUsage;
        return 2;
      }
      if (used != v.size()) throw std::invalid_argument(v);
    } catch (const std::exception&) {
      std::cerr << "asu_sim_bench: " << k << ": bad value '" << v << "'\n" << kUsage;
      return 2;
    }
  }
  if (frames <= 0 || !(sim_seconds > 0.0) || !(area_m2 >= 0.0)) {
    std::cerr << "asu_sim_bench: --frames and --sim-seconds must be > 0, --area >= 0\n";
    return 2;
  }
  SceneRequest request;
  request.seed = seed;
  request.house.target_floor_area_m2 = area_m2;
  Scene scene;
  std::vector<std::string> report;
  Stopwatch gen_watch;
  if (Status s = LoadSceneFromRequest(request, &scene, &report); !s.ok()) {
    std::cerr << s.message() << "\n";
    return 1;
  }
  const double generate_ms = gen_watch.elapsedMs();
  const std::size_t triangles = SceneTriangles(scene).size();

  // Render benchmark: free poses drawn with a fixed seed.
  SimulatorConfig config;
  const FreeSpaceGrid grid = BuildFreeSpaceGrid(scene, config.robot.body_radius_m);
  std::vector<Eigen::Vector2d> free_cells;
  for (int y = 0; y < grid.height; ++y) {
    for (int x = 0; x < grid.width; ++x) {
      if (grid.free[y * grid.width + x]) {
        free_cells.push_back(grid.origin_m + Eigen::Vector2d(x + 0.5, y + 0.5) * grid.cell_size_m);
      }
    }
  }
  if (free_cells.empty()) {
    std::cerr << "no free cell in the scene\n";
    return 1;
  }
  std::mt19937 rng(seed);
  std::uniform_int_distribution<std::size_t> pick(0, free_cells.size() - 1);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  std::vector<Isometry3d> poses;
  for (int i = 0; i < frames; ++i) {
    const Eigen::Vector2d p = free_cells[pick(rng)];
    poses.push_back(IsometryFromPose2d({p.x(), p.y(), angle(rng)}) * T_base_pan(config.robot, angle(rng)) *
                    T_pan_optical());
  }
  Renderer renderer(scene, config.render);
  RenderedFrame frame;
  renderer.render(poses[0], &frame);  // warm-up: buffers allocated once
  std::vector<double> frame_ms;
  Stopwatch render_watch;
  for (const Isometry3d& T : poses) {
    Stopwatch w;
    renderer.render(T, &frame);
    frame_ms.push_back(w.elapsedMs());
  }
  const double render_total_ms = render_watch.elapsedMs();
  const double render_fps = 1000.0 * frames / render_total_ms;

  // Full core loop: physics + odometry + camera at 30 Hz, scripted drive, turn and pan.
  Simulator sim(scene, config);
  const double dt_s = 0.01;
  int camera_frames = 0;
  Stopwatch loop_watch;
  for (double t = 0.0; t < sim_seconds; t += dt_s) {
    const double phase = std::fmod(t, 8.0);
    sim.robot().setCommand(phase < 5.0 ? 0.3 : 0.0, phase < 5.0 ? 0.1 : 0.6);
    sim.robot().setPanTarget(std::sin(0.5 * t) * 1.5);
    if (sim.step(dt_s)) ++camera_frames;
  }
  const double loop_wall_s = loop_watch.elapsedMs() / 1000.0;
  const double core_rtf = sim.timeS() / loop_wall_s;

  nlohmann::json j;
  j["seed"] = seed;
  j["scene_area_m2"] = scene.floor_area_m2;
  j["scene_objects"] = scene.objects.size();
  j["scene_triangles"] = triangles;
  j["generate_ms"] = generate_ms;
  j["render_frames"] = frames;
  j["render_fps"] = render_fps;
  j["render_ms_median"] = Median(frame_ms);
  j["core_real_time_factor"] = core_rtf;
  j["core_sim_seconds"] = sim.timeS();
  j["core_camera_frames"] = camera_frames;
  j["core_collisions"] = sim.robot().totalCollisions();
  j["width_px"] = config.render.camera.width_px;
  j["height_px"] = config.render.camera.height_px;
  std::printf("scene: seed %u, %.1f m2, %zu objects, %zu triangles (generated in %.1f ms)\n", seed,
              scene.floor_area_m2, scene.objects.size(), triangles, generate_ms);
  std::printf("render: %d frames 640x480 rgb+depth+label+instance: %.1f fps (median %.2f ms)\n", frames,
              render_fps, Median(frame_ms));
  std::printf("core loop: %.1f sim s in %.2f wall s: real time factor %.1f (%d camera frames, %u collisions)\n",
              sim.timeS(), loop_wall_s, core_rtf, camera_frames, sim.robot().totalCollisions());
  if (!json_path.empty()) {
    std::ofstream out(json_path);
    out << j.dump(2) << "\n";
    if (!out) {
      std::cerr << json_path << ": cannot write\n";
      return 1;
    }
  }
  return 0;
}
