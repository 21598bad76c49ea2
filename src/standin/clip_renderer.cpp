#include "bala/standin/clip_renderer.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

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
void recolour(World& world, std::uint16_t id, const person::AppearanceSample& a) {
  Eigen::Vector3f base;
  if (id && mainColour(world.body(id), &base)) world.setBodyColour(id, fromPerson(a.apply(toPerson(base))));
}
void move(World& world, std::uint16_t id, const person::AppearanceSample& a) {
  if (!id) return;
  Eigen::Isometry3d pose = world.bodyPose(id);
  pose.translation().head<2>() += a.offset_m;
  pose.linear() = Eigen::AngleAxisd(a.yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix() * pose.linear();
  world.setBodyPose(id, pose);
}
}  // namespace

void applyWorldVariation(World& world, const person::ClipVariation& v) {
  // Lighting: the nominal ambient of variations.yaml is 0.35 of white.
  Lighting& light = world.lighting();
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
  for (const ObjectPlacement& o : world.settings().objects) {
    const std::uint16_t id = world.findBody(o.name);
    if (!id) continue;
    const bool furniture = o.kind == "plant" || o.kind == "lamp";
    const person::AppearanceSample a = furniture ? v.furniture(o.kind) : v.object(o.name);
    recolour(world, id, a);
    if (o.kind != "lamp" && o.kind != "broom") move(world, id, a);  // the lamp stays on its cabinet, the broom at its wall
  }
  const std::pair<const char*, std::uint16_t> furniture[] = {
      {"table", world.tableId()}, {"chair", world.chairId()}, {"cabinet", world.cabinetId()}};
  for (const auto& f : furniture) recolour(world, f.second, v.furniture(f.first));
  move(world, world.chairId(), v.furniture("chair"));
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

RenderOptions imageOptions(const RenderOptions& base, const person::ImageSample& image, std::uint64_t frame) {
  RenderOptions o = base;
  o.noise_stddev = static_cast<float>(image.noise_sigma);
  o.blur_sigma = image.blur_sigma_px < 0.3 ? 0.0f : static_cast<float>(image.blur_sigma_px);
  o.noise_seed = image.noise_seed ^ (0x9E3779B97F4A7C15ull * (frame + 1));
  return o;
}

void applyExposure(double scale, std::vector<std::uint8_t>* rgb) {
  if (scale == 1.0) return;
  std::uint8_t table[256];
  for (int i = 0; i < 256; ++i) table[i] = static_cast<std::uint8_t>(std::min(255.0, std::round(i * scale)));
  for (std::uint8_t& p : *rgb) p = table[p];
}

ClipRenderer::ClipRenderer(const WorldSettings& settings, std::shared_ptr<const RobotModel> robot,
                           const person::SceneLibrary& library, const std::string& scene, std::uint32_t seed,
                           const person::ClipVariation& variation, const ClipRenderOptions& options)
    : options_(options) {
  if (options_.width <= 0 || options_.height <= 0 || !(options_.rate_hz > 0.0))
    throw std::invalid_argument("ClipRenderer: size and rate must be positive");
  world_ = std::make_unique<World>(settings, std::move(robot));
  if (!world_->hasCamera(options_.camera)) throw std::invalid_argument("ClipRenderer: unknown camera '" + options_.camera + "'");
  variation_ = variation;
  applyWorldVariation(*world_, variation_);
  person_world_ = std::make_unique<PersonWorld>(*world_);
  player_ = std::make_unique<person::ClipPlayer>(library, scene, seed, variation, *person_world_, *person_world_);
  stepping_ = std::make_unique<PersonEngineAttachment>(*world_, *player_);
}

bool ClipRenderer::next(std::vector<std::uint8_t>* rgb, ClipFrame* frame) {
  if (done_) return false;
  // Physics steps (each steps the person first) up to this frame's time.
  const double t = static_cast<double>(frames_) / options_.rate_hz;
  const double dt = world_->stepSize();
  while (player_->time() + 0.5 * dt < t) {
    if (player_->finished() || player_->time() >= options_.max_duration) {
      done_ = true;
      return false;
    }
    world_->step();
  }
  RenderOptions render = imageOptions(world_->renderOptions(options_.camera), variation_.image, frames_);
  render.object_ids = true;
  CameraIntrinsics intrinsics = world_->cameraIntrinsics(options_.camera, options_.width, options_.height);
  intrinsics.fx *= variation_.camera.focal_scale;
  intrinsics.fy *= variation_.camera.focal_scale;
  world_->renderView(intrinsics, perturbedCameraPose(world_->cameraPose(options_.camera), variation_.camera), render,
                     &target_);
  applyExposure(variation_.image.exposure_scale, &target_.rgb);
  if (rgb) *rgb = target_.rgb;
  if (frame) {
    frame->t = t;
    frame->phase = player_->groundTruth().phase;
    frame->visible = person_world_->visibleLabels(target_, 1.0 / (options_.width * options_.height));
  }
  ++frames_;
  return true;
}

}  // namespace standin
}  // namespace bala
