// The shipped scenes and variations files, loaded once per test binary.
#pragma once

#include <string>

#include "bala/person/scene_spec.h"
#include "bala/person/variations.h"

namespace bala {
namespace person {
namespace test {

const std::string kScenesFile = std::string(BALA_SOURCE_DIR) + "/config/scenes.yaml";
const std::string kVariationsFile = std::string(BALA_SOURCE_DIR) + "/config/variations.yaml";
constexpr double kDt = 1.0 / 30.0;  // s, the camera rate the node and the exporter use

inline const SceneLibrary& library() {
  static const SceneLibrary lib = SceneLibrary::load(kScenesFile);
  return lib;
}

inline const VariationRanges& ranges() {
  static const VariationRanges r = loadVariationRanges(kVariationsFile);
  return r;
}

}  // namespace test
}  // namespace person
}  // namespace bala
