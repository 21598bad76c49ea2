#include "bala/standin/clip_variation.h"

#include <algorithm>
#include <cmath>

namespace bala {
namespace standin {

namespace {
Eigen::Vector3f scaled(const Eigen::Vector3f& c, double k) { return (c * static_cast<float>(k)).eval(); }
person::Colour toPerson(const Eigen::Vector3f& c) { return {c.x(), c.y(), c.z()}; }
Eigen::Vector3f fromPerson(const person::Colour& c) {
  return Eigen::Vector3f(static_cast<float>(c.r), static_cast<float>(c.g), static_cast<float>(c.b)).cwiseMax(0.0f).cwiseMin(1.0f);
}
// The body's main colour (what setBodyColour replaces), if it has one.
bool mainColour(const Body& body, Eigen::Vector3f* colour) {
  for (const Visual& v : body.visuals)
    if (v.main_colour) {
      *colour = v.surface.colour;
      return true;
    }
  return false;
}
bool samePose(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) { return a.matrix() == b.matrix(); }
}  // namespace

WorldVariation::WorldVariation(World& world) : world_(world), nominal_lighting_(world.lighting()) {
  auto add = [this](std::uint16_t id, const std::string& name, bool furniture, bool moves, bool placed) {
    if (!id) return;
    Entry e{id, name, furniture, moves, false, Eigen::Vector3f::Zero(), world_.bodyPose(id), placed};
    e.has_colour = mainColour(world_.body(id), &e.colour);
    entries_.push_back(e);
    if (placed) placements_[id] = e.pose;
  };
  for (const ObjectPlacement& o : world_.settings().objects) {
    const bool furniture = o.kind == "plant" || o.kind == "lamp";
    // The lamp stays on its cabinet, the broom at its wall.
    add(world_.findBody(o.name), furniture ? o.kind : o.name, furniture, o.kind != "lamp" && o.kind != "broom", true);
  }
  add(world_.tableId(), "table", true, false, false);
  add(world_.chairId(), "chair", true, true, true);
  add(world_.cabinetId(), "cabinet", true, false, false);
}

void WorldVariation::apply(const person::ClipVariation& v) {
  // Lighting: the nominal ambient of variations.yaml is 0.35 of white.
  Lighting& light = world_.lighting();
  light = nominal_lighting_;
  const double ambient = v.lighting.ambient / 0.35;
  light.ambient_up = scaled(light.ambient_up, ambient);
  light.ambient_down = scaled(light.ambient_down, ambient);
  const Eigen::Vector3f tint(static_cast<float>(1.0 + v.lighting.warmth), 1.0f, static_cast<float>(1.0 - v.lighting.warmth));
  bool directional_done = false;
  for (Light& l : light.lights) {
    l.colour = scaled(l.colour, v.lighting.intensity).cwiseProduct(tint);
    if (l.type == Light::Type::kDirectional && !directional_done) {
      l.direction = (-v.lighting.direction()).cast<float>().normalized();
      directional_done = true;
    }
  }
  for (const Entry& e : entries_) {
    const person::AppearanceSample a = e.furniture ? v.furniture(e.name) : v.object(e.name);
    if (e.has_colour) world_.setBodyColour(e.id, fromPerson(a.apply(toPerson(e.colour))));
    if (!e.placed) continue;
    Eigen::Isometry3d pose = e.pose;
    if (e.moves) {
      pose.translation().head<2>() += a.offset_m;
      pose.linear() = Eigen::AngleAxisd(a.yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix() * pose.linear();
    }
    placements_[e.id] = pose;
    // A held object stays in the hand (the person puts it back at its new home); one that keeps
    // its place is only put back when something moved it, so that a resting body is not woken.
    if (world_.isHeld(e.id) || (!e.moves && samePose(world_.bodyPose(e.id), pose))) continue;
    world_.setBodyPose(e.id, pose);
  }
}

Eigen::Isometry3d perturbedCameraPose(const Eigen::Isometry3d& pose, const person::CameraPerturbation& c) {
  // rpy_rad are roll, pitch, yaw of the camera (REP 103 body axes: x forward, y left, z up);
  // in the optical frame (z forward, x right, y down) they turn about z, -x and -y.
  const Eigen::Matrix3d turn = (Eigen::AngleAxisd(c.rpy_rad.x(), Eigen::Vector3d::UnitZ()) *
                                Eigen::AngleAxisd(-c.rpy_rad.y(), Eigen::Vector3d::UnitX()) *
                                Eigen::AngleAxisd(-c.rpy_rad.z(), Eigen::Vector3d::UnitY()))
                                   .toRotationMatrix();
  Eigen::Isometry3d out = pose;
  out.translation() += pose.linear() * Eigen::Vector3d(-c.offset_m.y(), -c.offset_m.z(), c.offset_m.x());
  out.linear() = pose.linear() * turn;
  return out;
}

RenderOptions imageOptions(const RenderOptions& base, const person::ImageSample& image, std::uint64_t frame,
                           double pixel_scale) {
  RenderOptions o = base;
  o.noise_stddev = static_cast<float>(image.noise_sigma * pixel_scale);
  o.blur_sigma = image.blur_sigma_px < 0.3 ? 0.0f : static_cast<float>(image.blur_sigma_px * pixel_scale);
  o.noise_seed = image.noise_seed ^ (0x9E3779B97F4A7C15ull * (frame + 1));
  return o;
}

void applyExposure(double scale, std::vector<std::uint8_t>* rgb) {
  if (scale == 1.0) return;
  std::uint8_t table[256];
  for (int i = 0; i < 256; ++i) table[i] = static_cast<std::uint8_t>(std::min(255.0, std::round(i * scale)));
  for (std::uint8_t& p : *rgb) p = table[p];
}

VariedCameraView variedCameraView(const World& world, const std::string& camera, int width, int height,
                                  const person::ClipVariation& v, std::uint64_t frame, double pixel_scale) {
  VariedCameraView view;
  view.intrinsics = world.cameraIntrinsics(camera, width, height);
  view.intrinsics.fx *= v.camera.focal_scale;
  view.intrinsics.fy *= v.camera.focal_scale;
  view.pose = perturbedCameraPose(world.cameraPose(camera), v.camera);
  view.options = imageOptions(world.renderOptions(camera), v.image, frame, pixel_scale);
  view.exposure_scale = v.image.exposure_scale;
  return view;
}

void renderVariedView(World& world, const VariedCameraView& view, RenderTarget* target) {
  world.renderView(view.intrinsics, view.pose, view.options, target);
  applyExposure(view.exposure_scale, &target->rgb);
}

}  // namespace standin
}  // namespace bala
