// One clip of a scene, performed by the person in its own Bullet world and filmed by the
// robot's head camera: the offline exporter's unit of work (and the tests'). ROS-free.
// Everything is deterministic in (world settings, scene, seed, variation): two renderers
// built alike give the same frames, bit for bit.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "bala/person/scene_spec.h"
#include "bala/person/stream_scheduler.h"
#include "bala/person/variations.h"
#include "bala/standin/clip_variation.h"
#include "bala/standin/person_stream.h"
#include "bala/standin/person_world.h"
#include "bala/standin/world.h"

namespace bala {
namespace standin {

struct ClipFrame {
  double t = 0.0;                    // s since the clip's start
  std::string phase;                 // the script's phase
  std::map<std::string, double> visible;  // fraction of the image per body label in view
};

struct ClipRenderOptions {
  std::string camera = "head_camera";
  int width = 227, height = 227;  // pixels (the camera's field of view, scaled like frame_capture)
  double rate_hz = 10.0;          // frames per second of clip time
  double max_duration = 30.0;     // s: a clip longer than this is cut (a script that never ends)
};

class ClipRenderer {
 public:
  // Builds the clip's world (settings as given), applies the variation's world part (through
  // the PersonWorld, as the live node does: clip_variation.h) and places the person at the
  // scene's start. Frames are filmed as variedCameraView() says.
  ClipRenderer(const WorldSettings& settings, std::shared_ptr<const RobotModel> robot,
               const person::SceneLibrary& library, const std::string& scene, std::uint32_t seed,
               const person::ClipVariation& variation, const ClipRenderOptions& options = ClipRenderOptions());
  // Renders the next frame (the first at t = 0) into rgb (width * height * 3, RGB) and
  // returns its ground truth; false once the performance has finished.
  bool next(std::vector<std::uint8_t>* rgb, ClipFrame* frame);
  double duration() const { return player_->duration(); }  // planned, s
  const person::ClipPlayer& player() const { return *player_; }
  World& world() { return *world_; }
  PersonWorld& personWorld() { return *person_world_; }
  const std::vector<person::ScriptError>& errors() const { return player_->actor().errors(); }

 private:
  ClipRenderOptions options_;
  std::unique_ptr<World> world_;
  std::unique_ptr<PersonWorld> person_world_;
  std::unique_ptr<person::ClipPlayer> player_;
  std::unique_ptr<PersonEngineAttachment> stepping_;  // the player steps with the physics
  person::ClipVariation variation_;
  RenderTarget target_;
  std::uint64_t frames_ = 0;
  bool done_ = false;
};

}  // namespace standin
}  // namespace bala
