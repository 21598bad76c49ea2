#include "bala/person/variations.h"

#include <cmath>
#include <functional>
#include <map>
#include <sstream>
#include <stdexcept>

#include <yaml-cpp/yaml.h>

namespace bala {
namespace person {

namespace {

struct Field {
  enum Kind { kRange, kProbability, kColours } kind;
  Range* range = nullptr;
  double* probability = nullptr;
  std::vector<Colour>* colours = nullptr;
};

std::map<std::string, Field> fieldTable(VariationRanges& v) {
  std::map<std::string, Field> t;
  auto range = [&t](const std::string& key, Range& r) { t[key] = Field{Field::kRange, &r, nullptr, nullptr}; };
  auto prob = [&t](const std::string& key, double& p) { t[key] = Field{Field::kProbability, nullptr, &p, nullptr}; };
  auto colours = [&t](const std::string& key, std::vector<Colour>& c) {
    t[key] = Field{Field::kColours, nullptr, nullptr, &c};
  };
  range("camera.x_m", v.camera.x_m);
  range("camera.y_m", v.camera.y_m);
  range("camera.z_m", v.camera.z_m);
  range("camera.roll_rad", v.camera.roll_rad);
  range("camera.pitch_rad", v.camera.pitch_rad);
  range("camera.yaw_rad", v.camera.yaw_rad);
  range("camera.focal_scale", v.camera.focal_scale);
  range("lighting.intensity", v.lighting.intensity);
  range("lighting.ambient", v.lighting.ambient);
  range("lighting.azimuth_rad", v.lighting.azimuth_rad);
  range("lighting.elevation_rad", v.lighting.elevation_rad);
  range("lighting.warmth", v.lighting.warmth);
  auto& p = v.person;
  range("person.height_m", p.height_m);
  range("person.shoulder_width_scale", p.shoulder_width_scale);
  range("person.arm_length_scale", p.arm_length_scale);
  range("person.leg_length_scale", p.leg_length_scale);
  range("person.girth_scale", p.girth_scale);
  range("person.head_scale", p.head_scale);
  prob("person.feminine_probability", p.feminine_probability);
  prob("person.long_hair_probability_feminine", p.long_hair_probability_feminine);
  prob("person.long_hair_probability_masculine", p.long_hair_probability_masculine);
  prob("person.long_sleeves_probability", p.long_sleeves_probability);
  colours("person.skin_tones", p.skin_tones);
  range("person.skin_value_scale", p.skin_value_scale);
  colours("person.hair_colours", p.hair_colours);
  range("person.shirt_hue", p.shirt_hue);
  range("person.shirt_saturation", p.shirt_saturation);
  range("person.shirt_value", p.shirt_value);
  range("person.trousers_hue", p.trousers_hue);
  range("person.trousers_saturation", p.trousers_saturation);
  range("person.trousers_value", p.trousers_value);
  range("person.shoes_value", p.shoes_value);
  range("person.speed_scale", p.speed_scale);
  range("person.start_x_m", p.start_x_m);
  range("person.start_y_m", p.start_y_m);
  range("person.start_yaw_rad", p.start_yaw_rad);
  range("person.sway_m", p.sway_m);
  range("timing.tempo_scale", v.timing.tempo_scale);
  range("timing.phase_duration_scale", v.timing.phase_duration_scale);
  range("timing.amplitude_scale", v.timing.amplitude_scale);
  range("timing.cycles_scale", v.timing.cycles_scale);
  range("timing.offset_m", v.timing.offset_m);
  range("objects.hue_shift", v.objects.hue_shift);
  range("objects.saturation_scale", v.objects.saturation_scale);
  range("objects.value_scale", v.objects.value_scale);
  range("objects.x_m", v.objects.x_m);
  range("objects.y_m", v.objects.y_m);
  range("objects.yaw_rad", v.objects.yaw_rad);
  range("furniture.x_m", v.furniture.x_m);
  range("furniture.y_m", v.furniture.y_m);
  range("furniture.yaw_rad", v.furniture.yaw_rad);
  range("furniture.hue_shift", v.furniture.hue_shift);
  range("furniture.value_scale", v.furniture.value_scale);
  range("room.wall_hue_shift", v.room.wall_hue_shift);
  range("room.wall_value_scale", v.room.wall_value_scale);
  range("room.floor_hue_shift", v.room.floor_hue_shift);
  range("room.floor_value_scale", v.room.floor_value_scale);
  range("image.noise_sigma", v.image.noise_sigma);
  range("image.blur_sigma_px", v.image.blur_sigma_px);
  range("image.exposure_scale", v.image.exposure_scale);
  return t;
}

[[noreturn]] void fail(const std::string& path, const YAML::Node& node, const std::string& what) {
  std::ostringstream s;
  s << path;
  if (node.Mark().line >= 0) s << ":" << node.Mark().line + 1;
  s << ": " << what;
  throw std::runtime_error(s.str());
}

double number(const std::string& path, const std::string& key, const YAML::Node& node) {
  if (!node.IsScalar()) fail(path, node, key + ": expected a number");
  try {
    const double x = node.as<double>();
    if (!std::isfinite(x)) fail(path, node, key + ": not a finite number");
    return x;
  } catch (const YAML::Exception&) {
    fail(path, node, key + ": '" + node.Scalar() + "' is not a number");
  }
}

void readField(const std::string& path, const std::string& key, const YAML::Node& node, const Field& f) {
  switch (f.kind) {
    case Field::kRange: {
      if (!node.IsSequence() || node.size() != 2) fail(path, node, key + ": expected [min, max]");
      const double lo = number(path, key, node[0]);
      const double hi = number(path, key, node[1]);
      if (lo > hi) fail(path, node, key + ": min " + std::to_string(lo) + " > max " + std::to_string(hi));
      *f.range = Range{lo, hi};
      break;
    }
    case Field::kProbability: {
      const double x = number(path, key, node);
      if (x < 0.0 || x > 1.0) fail(path, node, key + ": a probability must lie in [0, 1]");
      *f.probability = x;
      break;
    }
    case Field::kColours: {
      if (!node.IsSequence() || node.size() == 0) fail(path, node, key + ": expected a non-empty list of [r, g, b]");
      std::vector<Colour> colours;
      for (const YAML::Node& c : node) {
        if (!c.IsSequence() || c.size() != 3) fail(path, c, key + ": each colour is [r, g, b] in [0, 1]");
        Colour col{number(path, key, c[0]), number(path, key, c[1]), number(path, key, c[2])};
        for (double x : {col.r, col.g, col.b})
          if (x < 0.0 || x > 1.0) fail(path, c, key + ": colour components must lie in [0, 1]");
        colours.push_back(col);
      }
      *f.colours = colours;
      break;
    }
  }
}

void readMap(const std::string& path, const std::string& prefix, const YAML::Node& node,
             const std::map<std::string, Field>& table) {
  if (!node.IsMap()) fail(path, node, (prefix.empty() ? std::string("file") : prefix) + ": expected a mapping");
  for (const auto& item : node) {
    const std::string name = item.first.as<std::string>();
    const std::string key = prefix.empty() ? name : prefix + "." + name;
    auto it = table.find(key);
    if (it != table.end()) {
      readField(path, key, item.second, it->second);
      continue;
    }
    bool is_section = false;
    for (const auto& entry : table)
      if (entry.first.compare(0, key.size() + 1, key + ".") == 0) is_section = true;
    if (!is_section) fail(path, item.first, "unknown key '" + key + "'");
    readMap(path, key, item.second, table);
  }
}

Colour scaleValue(const Colour& c, double s) {
  return {std::min(1.0, c.r * s), std::min(1.0, c.g * s), std::min(1.0, c.b * s)};
}

AppearanceSample sampleAppearance(Rng& rng, const Range& hue, const Range* saturation, const Range& value,
                                  const Range& x, const Range& y, const Range& yaw) {
  AppearanceSample a;
  a.hue_shift = hue.sample(rng);
  a.saturation_scale = saturation ? saturation->sample(rng) : 1.0;
  a.value_scale = value.sample(rng);
  a.offset_m = Eigen::Vector2d(x.sample(rng), y.sample(rng));
  a.yaw_rad = yaw.sample(rng);
  return a;
}

}  // namespace

VariationRanges VariationRanges::nominal() const {
  VariationRanges v = *this;
  for (auto& entry : fieldTable(v))
    if (entry.second.kind == Field::kRange) {
      const double m = entry.second.range->mid();
      *entry.second.range = Range{m, m};
    }
  return v;
}

VariationRanges loadVariationRanges(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw std::runtime_error(path + ": cannot read the variations file");
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(path + ": not valid YAML: " + e.what());
  }
  VariationRanges v;
  v.source = path;
  if (root.IsNull()) return v;  // an empty file: all defaults
  const auto table = fieldTable(v);
  readMap(path, "", root, table);
  return v;
}

Eigen::Vector3d LightingSample::direction() const {
  return Eigen::Vector3d(std::cos(elevation_rad) * std::cos(azimuth_rad), std::cos(elevation_rad) * std::sin(azimuth_rad),
                         std::sin(elevation_rad));
}

Colour AppearanceSample::apply(const Colour& base) const {
  double h, s, v;
  colourToHsv(base, &h, &s, &v);
  return colourFromHsv(h + hue_shift, s * saturation_scale, v * value_scale);
}

PersonSample samplePerson(const VariationRanges::Person& r, std::uint64_t seed) {
  Rng rng(seed, "person");
  PersonSample p;
  BodyParams& b = p.body;
  b.height = r.height_m.sample(rng);
  b.shoulder_width_scale = r.shoulder_width_scale.sample(rng);
  b.arm_length_scale = r.arm_length_scale.sample(rng);
  b.leg_length_scale = r.leg_length_scale.sample(rng);
  b.girth_scale = r.girth_scale.sample(rng);
  b.head_scale = r.head_scale.sample(rng);
  b.presentation = rng.bernoulli(r.feminine_probability) ? Presentation::Feminine : Presentation::Masculine;
  b.long_hair = rng.bernoulli(b.presentation == Presentation::Feminine ? r.long_hair_probability_feminine
                                                                        : r.long_hair_probability_masculine);
  b.long_sleeves = rng.bernoulli(r.long_sleeves_probability);
  b.skin = scaleValue(r.skin_tones[rng.below(r.skin_tones.size())], r.skin_value_scale.sample(rng));
  b.hair = r.hair_colours[rng.below(r.hair_colours.size())];
  b.shirt = colourFromHsv(r.shirt_hue.sample(rng), r.shirt_saturation.sample(rng), r.shirt_value.sample(rng));
  b.trousers =
      colourFromHsv(r.trousers_hue.sample(rng), r.trousers_saturation.sample(rng), r.trousers_value.sample(rng));
  const double shoe_value = r.shoes_value.sample(rng);
  b.shoes = colourFromHsv(0.07, 0.4, shoe_value);
  p.speed_scale = r.speed_scale.sample(rng);
  p.start_offset_m = Eigen::Vector2d(r.start_x_m.sample(rng), r.start_y_m.sample(rng));
  p.start_yaw_rad = r.start_yaw_rad.sample(rng);
  p.sway_m = r.sway_m.sample(rng);
  return p;
}

ClipVariation sampleClipVariation(const VariationRanges& r, std::uint64_t seed) {
  ClipVariation c;
  c.seed = seed;
  {
    Rng rng(seed, "camera");
    c.camera.offset_m = Eigen::Vector3d(r.camera.x_m.sample(rng), r.camera.y_m.sample(rng), r.camera.z_m.sample(rng));
    c.camera.rpy_rad =
        Eigen::Vector3d(r.camera.roll_rad.sample(rng), r.camera.pitch_rad.sample(rng), r.camera.yaw_rad.sample(rng));
    c.camera.focal_scale = r.camera.focal_scale.sample(rng);
  }
  {
    Rng rng(seed, "lighting");
    c.lighting.intensity = r.lighting.intensity.sample(rng);
    c.lighting.ambient = r.lighting.ambient.sample(rng);
    c.lighting.azimuth_rad = r.lighting.azimuth_rad.sample(rng);
    c.lighting.elevation_rad = r.lighting.elevation_rad.sample(rng);
    c.lighting.warmth = r.lighting.warmth.sample(rng);
  }
  c.person = samplePerson(r.person, seed);
  {
    Rng rng(seed, "room");
    c.room.wall_hue_shift = r.room.wall_hue_shift.sample(rng);
    c.room.wall_value_scale = r.room.wall_value_scale.sample(rng);
    c.room.floor_hue_shift = r.room.floor_hue_shift.sample(rng);
    c.room.floor_value_scale = r.room.floor_value_scale.sample(rng);
  }
  {
    Rng rng(seed, "image");
    c.image.noise_sigma = r.image.noise_sigma.sample(rng);
    c.image.blur_sigma_px = r.image.blur_sigma_px.sample(rng);
    c.image.exposure_scale = r.image.exposure_scale.sample(rng);
    c.image.noise_seed = rng.next();
  }
  c.timing = r.timing;
  c.objects_ = r.objects;
  c.furniture_ = r.furniture;
  return c;
}

AppearanceSample ClipVariation::object(const std::string& name) const {
  Rng rng(seed, "object:" + name);
  return sampleAppearance(rng, objects_.hue_shift, &objects_.saturation_scale, objects_.value_scale, objects_.x_m,
                          objects_.y_m, objects_.yaw_rad);
}

AppearanceSample ClipVariation::furniture(const std::string& name) const {
  Rng rng(seed, "furniture:" + name);
  return sampleAppearance(rng, furniture_.hue_shift, nullptr, furniture_.value_scale, furniture_.x_m, furniture_.y_m,
                          furniture_.yaw_rad);
}

}  // namespace person
}  // namespace bala
