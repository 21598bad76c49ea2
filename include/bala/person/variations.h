// Randomisation ranges of the stand-in (config/variations.yaml) and the values drawn from
// them for one clip seed. The node and the offline exporter both load the file through
// loadVariationRanges() and draw through sampleClipVariation(): the same file and seed give
// the same values, bit for bit (bala::person::Rng, independent streams per section).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "bala/person/body_model.h"
#include "bala/person/rng.h"

namespace bala {
namespace person {

// A closed range; values are drawn uniformly. min == max means no variation.
struct Range {
  double min = 0.0;
  double max = 0.0;
  double sample(Rng& rng) const { return rng.uniform(min, max); }
  double mid() const { return 0.5 * (min + max); }
};

struct VariationRanges {
  std::string source;  // the file it came from ("" for built-in defaults)
  struct Camera {      // perturbation of the camera's mounting pose and intrinsics
    Range x_m{-0.03, 0.03}, y_m{-0.03, 0.03}, z_m{-0.02, 0.02};
    Range roll_rad{-0.02, 0.02}, pitch_rad{-0.03, 0.03}, yaw_rad{-0.04, 0.04};
    Range focal_scale{0.96, 1.04};
  } camera;
  struct Lighting {
    Range intensity{0.7, 1.15};         // directional light, x nominal
    Range ambient{0.25, 0.45};          // ambient term, fraction of white
    Range azimuth_rad{-2.4, 2.4};       // light direction about world z
    Range elevation_rad{0.6, 1.35};     // light direction above the horizon
    Range warmth{-0.08, 0.08};          // colour tint: + warmer (red up, blue down)
  } lighting;
  struct Person {
    Range height_m{1.55, 1.95};
    Range shoulder_width_scale{0.9, 1.1}, arm_length_scale{0.95, 1.05}, leg_length_scale{0.95, 1.05};
    Range girth_scale{0.85, 1.3}, head_scale{0.93, 1.07};
    double feminine_probability = 0.5;
    double long_hair_probability_feminine = 0.7;
    double long_hair_probability_masculine = 0.1;
    double long_sleeves_probability = 0.6;
    std::vector<Colour> skin_tones{{0.95, 0.80, 0.70}, {0.87, 0.68, 0.55}, {0.74, 0.54, 0.40},
                                   {0.55, 0.38, 0.26}, {0.36, 0.24, 0.16}};
    Range skin_value_scale{0.92, 1.05};
    std::vector<Colour> hair_colours{{0.08, 0.06, 0.05}, {0.25, 0.16, 0.09}, {0.50, 0.35, 0.18},
                                     {0.80, 0.68, 0.42}, {0.55, 0.55, 0.55}};
    Range shirt_hue{0.0, 1.0}, shirt_saturation{0.15, 0.9}, shirt_value{0.2, 0.95};
    Range trousers_hue{0.0, 1.0}, trousers_saturation{0.0, 0.6}, trousers_value{0.1, 0.6};
    Range shoes_value{0.05, 0.5};
    Range speed_scale{0.85, 1.15};
    Range start_x_m{-0.25, 0.25}, start_y_m{-0.25, 0.25}, start_yaw_rad{-0.35, 0.35};
    Range sway_m{0.003, 0.015};
  } person;
  struct Timing {
    Range tempo_scale{0.9, 1.1};            // all phases of a clip, x nominal duration
    Range phase_duration_scale{0.88, 1.12}; // each phase on top of the tempo
    Range amplitude_scale{0.8, 1.2};        // oscillation amplitudes (wiping, sawing, waving)
    Range cycles_scale{0.85, 1.15};         // oscillation counts
    Range offset_m{-0.015, 0.015};          // each hand keyframe offset, per axis
  } timing;
  struct Objects {  // small objects (phone, cup, ...)
    Range hue_shift{-0.06, 0.06}, saturation_scale{0.75, 1.25}, value_scale{0.8, 1.2};
    Range x_m{-0.04, 0.04}, y_m{-0.04, 0.04}, yaw_rad{-0.5, 0.5};
  } objects;
  struct Furniture {  // table, chair, cabinet, plant, lamp
    Range x_m{-0.08, 0.08}, y_m{-0.08, 0.08}, yaw_rad{-0.06, 0.06};
    Range hue_shift{-0.04, 0.04}, value_scale{0.85, 1.15};
  } furniture;
  struct Room {
    Range wall_hue_shift{-0.05, 0.05}, wall_value_scale{0.8, 1.1};
    Range floor_hue_shift{-0.04, 0.04}, floor_value_scale{0.75, 1.15};
  } room;
  struct Image {
    Range noise_sigma{0.0, 5.0};       // additive Gaussian noise, 8-bit levels
    Range blur_sigma_px{0.0, 1.0};     // Gaussian blur, pixels (< 0.3: none)
    Range exposure_scale{0.88, 1.12};  // x pixel values
  } image;

  // Every range collapsed to its middle (probabilities kept): the "no variation" set.
  VariationRanges nominal() const;
};

// Loads a variations file. Unknown keys, wrong types, min > max and probabilities outside
// [0, 1] are errors (std::runtime_error naming the file, the key and the line); missing keys
// keep the built-in defaults above.
VariationRanges loadVariationRanges(const std::string& path);

// Values drawn for one clip.
struct CameraPerturbation {
  Eigen::Vector3d offset_m = Eigen::Vector3d::Zero();  // added to the camera position (camera frame axes)
  Eigen::Vector3d rpy_rad = Eigen::Vector3d::Zero();   // extra roll, pitch, yaw of the camera
  double focal_scale = 1.0;
};
struct LightingSample {
  double intensity = 1.0, ambient = 0.35, azimuth_rad = 0.0, elevation_rad = 1.0, warmth = 0.0;
  Eigen::Vector3d direction() const;  // unit vector from the scene towards the light, world
};
// A colour and placement change for one object or piece of furniture.
struct AppearanceSample {
  double hue_shift = 0.0, saturation_scale = 1.0, value_scale = 1.0;
  Eigen::Vector2d offset_m = Eigen::Vector2d::Zero();  // added to the home position, world x, y
  double yaw_rad = 0.0;                                // added to the home heading
  Colour apply(const Colour& base) const;
};
struct RoomSample {
  double wall_hue_shift = 0.0, wall_value_scale = 1.0, floor_hue_shift = 0.0, floor_value_scale = 1.0;
};
struct ImageSample {
  double noise_sigma = 0.0, blur_sigma_px = 0.0, exposure_scale = 1.0;
  std::uint64_t noise_seed = 0;  // seed of the per-frame noise: Rng(noise_seed, "image_noise", frame)
};
struct PersonSample {
  BodyParams body;
  double speed_scale = 1.0;
  Eigen::Vector2d start_offset_m = Eigen::Vector2d::Zero();
  double start_yaw_rad = 0.0;
  double sway_m = 0.0;
};

struct ClipVariation {
  std::uint64_t seed = 0;
  CameraPerturbation camera;
  LightingSample lighting;
  PersonSample person;
  RoomSample room;
  ImageSample image;
  VariationRanges::Timing timing;  // ranges, drawn per phase by the scene engine
  // Per-object draws: deterministic in (seed, name), independent of the order of the calls.
  AppearanceSample object(const std::string& name) const;
  AppearanceSample furniture(const std::string& name) const;

 private:
  friend ClipVariation sampleClipVariation(const VariationRanges&, std::uint64_t);
  VariationRanges::Objects objects_;
  VariationRanges::Furniture furniture_;
};

ClipVariation sampleClipVariation(const VariationRanges& ranges, std::uint64_t seed);
// The person section alone (a stream keeps one person for many performances).
PersonSample samplePerson(const VariationRanges::Person& ranges, std::uint64_t seed);

}  // namespace person
}  // namespace bala
