// Benchmark of the stand-in's core (not a test; run by `make bench`): renders the head
// camera at 640x400 and 227x227 and steps the physics, one thread, and prints one JSON
// object. Times are per-frame / per-step CPU time of this thread (one core), median over
// the runs, so that other processes on the machine do not inflate them.
//   bench_standin [URDF] [WORLD_FILE] [FRAMES]
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>
#include <vector>

#include "bala/standin/world.h"

namespace {
double threadSeconds() {
  timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}
double median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}
}  // namespace

int main(int argc, char** argv) {
  using namespace bala::standin;
  const std::string source = BALA_SOURCE_DIR;
  const std::string urdf = argc > 1 ? argv[1] : source + "/urdf/baxter_standin.urdf";
  const std::string world_file = argc > 2 ? argv[2] : source + "/config/standin_world.yaml";
  const int frames = argc > 3 ? std::max(5, std::atoi(argv[3])) : 200;
  try {
    const auto robot = RobotModel::fromUrdfFile(urdf);
    const WorldSettings settings = loadWorldSettings(world_file);
    double t0 = threadSeconds();
    World world(settings, robot);
    const double build_ms = (threadSeconds() - t0) * 1e3;

    RenderTarget target;
    auto time_render = [&](const std::string& camera, int w, int h, bool depth, bool ids) {
      RenderOptions options = world.renderOptions(camera);
      options.depth = depth;
      options.object_ids = ids;
      for (int i = 0; i < 5; ++i) world.render(camera, w, h, options, &target);  // warm caches
      std::vector<double> ms;
      for (int i = 0; i < frames; ++i) {
        const double s = threadSeconds();
        world.render(camera, w, h, options, &target);
        ms.push_back((threadSeconds() - s) * 1e3);
      }
      return median(ms);
    };
    const double head_640 = time_render("head_camera", 640, 400, false, false);
    const unsigned triangles = target.triangles_drawn;
    const double head_227 = time_render("head_camera", 227, 227, false, false);
    const double head_640_ids = time_render("head_camera", 640, 400, false, true);
    const double chest = time_render("chest_camera", 640, 480, true, false);

    // Physics: 2 s with things moving (a rolling ball, a swinging door, a pushed chair),
    // then 2 s of a resting room.
    world.applyImpulse(world.findBody("ball"), Eigen::Vector3d(-0.8, -0.3, 0.0), world.bodyPose(world.findBody("ball")).translation());
    world.applyImpulse(world.doorId(), Eigen::Vector3d(-6.0, 0.0, 0.0), world.bodyPose(world.doorId()).translation());
    world.applyImpulse(world.chairId(), Eigen::Vector3d(3.0, 2.0, 0.0), world.bodyPose(world.chairId()).translation());
    const int steps = static_cast<int>(2.0 / world.stepSize());
    std::vector<double> active, idle;
    for (int i = 0; i < steps; ++i) {
      const double s = threadSeconds();
      world.step();
      active.push_back((threadSeconds() - s) * 1e3);
    }
    world.advance(5.0);
    for (int i = 0; i < steps; ++i) {
      const double s = threadSeconds();
      world.step();
      idle.push_back((threadSeconds() - s) * 1e3);
    }
    double active_mean = 0.0;
    for (double v : active) active_mean += v;
    active_mean /= active.size();

    std::printf(
        "{\"render_640x400_ms\": %.3f, \"render_227_ms\": %.3f, \"physics_step_ms\": %.4f, "
        "\"render_640x400_with_ids_ms\": %.3f, \"render_chest_rgbd_640x480_ms\": %.3f, "
        "\"physics_step_resting_ms\": %.4f, \"physics_step_s\": %.6f, \"standin_world_build_ms\": %.1f, "
        "\"standin_triangles_drawn_640x400\": %u, \"standin_bodies\": %zu}\n",
        head_640, head_227, active_mean, head_640_ids, chest, median(idle), world.stepSize(), build_ms, triangles,
        world.bodyCount());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_standin: %s\n", e.what());
    return 1;
  }
  return 0;
}
