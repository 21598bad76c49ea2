#include "bala/standin/clip_renderer.h"

#include <stdexcept>

namespace bala {
namespace standin {

ClipRenderer::ClipRenderer(const WorldSettings& settings, std::shared_ptr<const RobotModel> robot,
                           const person::SceneLibrary& library, const std::string& scene, std::uint32_t seed,
                           const person::ClipVariation& variation, const ClipRenderOptions& options)
    : options_(options) {
  if (options_.width <= 0 || options_.height <= 0 || !(options_.rate_hz > 0.0))
    throw std::invalid_argument("ClipRenderer: size and rate must be positive");
  world_ = std::make_unique<World>(settings, std::move(robot));
  if (!world_->hasCamera(options_.camera)) throw std::invalid_argument("ClipRenderer: unknown camera '" + options_.camera + "'");
  variation_ = variation;
  person_world_ = std::make_unique<PersonWorld>(*world_);  // the world's nominal state; the player applies the variation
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
  VariedCameraView view = variedCameraView(*world_, options_.camera, options_.width, options_.height, variation_, frames_);
  view.options.object_ids = true;
  renderVariedView(*world_, view, &target_);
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
