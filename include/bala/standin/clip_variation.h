// The world and camera part of a clip's variation (config/variations.yaml, person::ClipVariation)
// in the Bullet stand-in: one implementation for the offline exporter's clips (ClipRenderer)
// and the live node's performances (PersonWorld::beginClip, baxter_standin's head camera), so
// that the live performance of (scene, seed) looks like the exported clip of that seed.
// ROS-free.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "bala/person/variations.h"
#include "bala/standin/renderer.h"
#include "bala/standin/world.h"

namespace bala {
namespace standin {

// The world's look and placement under a clip's variation, always applied from the world's
// nominal state (saved once, when this is made), so that variations never accumulate over the
// performances of a stream. What varies: lighting intensity, ambient, direction and tint; the
// main colours of the small objects and of the furniture (table, chair, cabinet, plant, lamp);
// the placement (x, y, yaw) of the small objects, the chair and the plant. The table, the
// cabinet, the lamp and the broom keep their places; walls and floor keep their colours.
class WorldVariation {
 public:
  // Saves the nominal state of `world` (which must outlive this): make it before anything
  // moves or recolours the world (right after building it).
  explicit WorldVariation(World& world);

  // Restores the nominal lighting and colours and applies the variation's. Every object and
  // the chair go to their pose under the variation (nominal for those that keep their place),
  // except bodies held by a grasp (World::isHeld), which stay where they are; placements()
  // still gives their pose under the variation (where the person puts them back).
  void apply(const person::ClipVariation& variation);
  // Pose of every object and of the chair under the last apply() (nominal before the first):
  // their homes for the clip. Keyed by body id.
  const std::map<std::uint16_t, Eigen::Isometry3d>& placements() const { return placements_; }

 private:
  struct Entry {
    std::uint16_t id = 0;
    std::string name;     // draw key: the object's name, or the furniture kind ("plant", "chair")
    bool furniture = false;
    bool moves = false;   // placement varies
    bool has_colour = false;
    Eigen::Vector3f colour = Eigen::Vector3f::Zero();           // nominal main colour
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();     // nominal pose
    bool placed = false;  // has a home (objects and the chair; not the table and the cabinet)
  };
  World& world_;
  Lighting nominal_lighting_;
  std::vector<Entry> entries_;  // in the order the variation is applied
  std::map<std::uint16_t, Eigen::Isometry3d> placements_;
};

// How a camera films frame `frame` of a clip under its variation: the optical frame's pose
// perturbed (the mounting error), the focal length scaled, the clip's noise (seeded per frame)
// and blur, and the exposure scale to apply to the rendered pixels. pixel_scale converts the
// variation's noise and blur, given in pixels of the exported frames, to this image (1 for the
// exporter; the live head camera at 640 x 400, whose frames frame_capture centre-crops to
// 400 x 400 and resizes to 227 x 227, passes 400 / 227).
struct VariedCameraView {
  CameraIntrinsics intrinsics;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  RenderOptions options;
  double exposure_scale = 1.0;
};
VariedCameraView variedCameraView(const World& world, const std::string& camera, int width, int height,
                                  const person::ClipVariation& variation, std::uint64_t frame, double pixel_scale = 1.0);
// Renders the view (World::renderView) and applies its exposure to the pixels.
void renderVariedView(World& world, const VariedCameraView& view, RenderTarget* target);

// The parts of variedCameraView: the optical frame's pose perturbed; the render options with
// the clip's noise and blur for frame `frame` (noise and blur times pixel_scale).
Eigen::Isometry3d perturbedCameraPose(const Eigen::Isometry3d& pose, const person::CameraPerturbation& camera);
RenderOptions imageOptions(const RenderOptions& base, const person::ImageSample& image, std::uint64_t frame,
                           double pixel_scale = 1.0);
// Multiplies 8-bit pixel values by the exposure scale (rounded, saturated).
void applyExposure(double scale, std::vector<std::uint8_t>* rgb);

}  // namespace standin
}  // namespace bala
