// standin_snapshot: renders the stand-in's world to PNG files without ROS (for docs,
// checks and offline tools). Views: any world camera (head_camera, chest_camera, ...),
// "front" (the robot and its face screen, from in front and to its right) and "room"
// (from a corner).
//   standin_snapshot [--urdf FILE] [--world FILE] [--seed N] [--settle S] [--face IMAGE]
//                    [--size WxH] VIEW:OUT.png ...
// Chest depth: "chest_depth:OUT.png" writes depth as 16-bit millimetres.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "bala/standin/world.h"

namespace {
int usage() {
  std::fprintf(stderr,
               "usage: standin_snapshot [--urdf FILE] [--world FILE] [--seed N] [--settle SECONDS] [--face IMAGE]\n"
               "                        [--size WxH] VIEW:OUT.png ...\n"
               "  VIEW: a world camera (head_camera, left_hand_camera, right_hand_camera, chest_camera),\n"
               "        chest_depth (16-bit PNG, millimetres), front (the robot and its face) or room (a corner view)\n");
  return 2;
}
}  // namespace

int main(int argc, char** argv) {
  using namespace bala::standin;
  std::string urdf = std::string(BALA_SOURCE_DIR) + "/urdf/baxter_standin.urdf";
  std::string world_file = std::string(BALA_SOURCE_DIR) + "/config/standin_world.yaml";
  std::string face;
  long seed = -1;
  double settle = 0.0;
  int width = 0, height = 0;
  std::vector<std::pair<std::string, std::string>> views;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto value = [&]() -> std::string { return i + 1 < argc ? argv[++i] : ""; };
    if (arg == "--urdf") urdf = value();
    else if (arg == "--world") world_file = value();
    else if (arg == "--seed") seed = std::atol(value().c_str());
    else if (arg == "--settle") settle = std::atof(value().c_str());
    else if (arg == "--face") face = value();
    else if (arg == "--size") {
      if (std::sscanf(value().c_str(), "%dx%d", &width, &height) != 2 || width < 8 || height < 8) return usage();
    } else if (arg.find(':') != std::string::npos) {
      views.emplace_back(arg.substr(0, arg.find(':')), arg.substr(arg.find(':') + 1));
    } else {
      return usage();
    }
  }
  if (views.empty()) return usage();
  try {
    WorldSettings settings = loadWorldSettings(world_file);
    if (seed >= 0) settings.seed = static_cast<std::uint64_t>(seed);
    World world(settings, RobotModel::fromUrdfFile(urdf));
    if (!face.empty()) {
      cv::Mat bgr = cv::imread(face, cv::IMREAD_COLOR);
      if (bgr.empty()) throw std::runtime_error("cannot read face image '" + face + "'");
      cv::Mat rgb;
      cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
      world.setFaceImage(rgb.cols, rgb.rows, rgb.data, rgb.step);
    }
    world.advance(settle);
    RenderTarget target;
    for (const auto& view : views) {
      RenderOptions options = world.renderOptions(view.first == "chest_depth" ? "chest_camera" : view.first);
      CameraIntrinsics intrinsics;
      Eigen::Isometry3d pose;
      if (view.first == "front" || view.first == "room") {
        intrinsics = CameraIntrinsics::fromHorizontalFov(width ? width : 640, height ? height : 480, view.first == "front" ? 1.0 : 1.2);
        pose = view.first == "front" ? lookAt({1.7, -0.55, 1.8}, {0.1, 0.0, 1.3})
                                     : lookAt({3.5, -2.3, 2.3}, {0.9, 0.2, 0.8});
      } else {
        const std::string camera = view.first == "chest_depth" ? "chest_camera" : view.first;
        const CameraSettingsSpec& spec = world.cameraSpec(camera);
        intrinsics = world.cameraIntrinsics(camera, width ? width : spec.width, height ? height : spec.height);
        pose = world.cameraPose(camera);
        options.depth = view.first == "chest_depth";
      }
      world.renderView(intrinsics, pose, options, &target);
      cv::Mat out;
      if (view.first == "chest_depth") {
        cv::Mat depth(target.height, target.width, CV_32FC1, target.depth.data());
        cv::Mat clean = depth.clone();
        cv::patchNaNs(clean, 0.0);
        clean.convertTo(out, CV_16UC1, 1000.0);
      } else {
        cv::Mat rgb(target.height, target.width, CV_8UC3, target.rgb.data());
        cv::cvtColor(rgb, out, cv::COLOR_RGB2BGR);
      }
      if (!cv::imwrite(view.second, out)) throw std::runtime_error("cannot write '" + view.second + "'");
      std::printf("%s -> %s (%dx%d)\n", view.first.c_str(), view.second.c_str(), target.width, target.height);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "standin_snapshot: %s\n", e.what());
    return 1;
  }
  return 0;
}
