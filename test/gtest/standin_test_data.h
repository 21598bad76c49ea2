// The shipped URDF and world file, loaded once per test binary (the scenes and variations
// files: person_test_data.h).
#pragma once

#include <memory>
#include <string>

#include "bala/standin/robot_model.h"
#include "bala/standin/world_settings.h"

namespace bala {
namespace standin {
namespace test {

inline std::shared_ptr<RobotModel> robot() {
  static const auto model = RobotModel::fromUrdfFile(std::string(BALA_SOURCE_DIR) + "/urdf/baxter_standin.urdf");
  return model;
}

inline const WorldSettings& settings() {
  static const WorldSettings s = loadWorldSettings(std::string(BALA_SOURCE_DIR) + "/config/standin_world.yaml");
  return s;
}

}  // namespace test
}  // namespace standin
}  // namespace bala
