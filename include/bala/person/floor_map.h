// Where the person may walk: the room's floor bounds and the footprints of furniture, and a
// planner that finds a smooth collision-free path between two floor points (grid A* over a
// clearance map, then shortcuts).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

namespace bala {
namespace person {

// A furniture footprint: a rectangle on the floor.
struct FloorObstacle {
  std::string name;
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();        // m, world
  Eigen::Vector2d half_extents = Eigen::Vector2d::Zero();  // m, along the rectangle's own x and y
  double yaw = 0.0;                                        // rad, about world z
};

struct FloorMap {
  // Walkable rectangle (the room's inside walls), m, world.
  double x_min = -5.0, x_max = 5.0, y_min = -5.0, y_max = 5.0;
  std::vector<FloorObstacle> obstacles;
  // Distance (m) from a floor point to the nearest obstacle or wall (negative inside one).
  double clearance(const Eigen::Vector2d& point) const;
};

struct FloorPlannerParams {
  double cell = 0.05;            // m, grid resolution
  double body_radius = 0.16;     // m, the person may not come closer than this to a footprint
  double comfort_radius = 0.45;  // m, closer than this costs extra (paths keep away from furniture)
};

struct FloorPath {
  std::vector<Eigen::Vector2d> points;  // from start to goal, at least two
  bool found = true;                    // false: no path, `points` is the straight line
  double length() const;
};

FloorPath planFloorPath(const FloorMap& map, const Eigen::Vector2d& start, const Eigen::Vector2d& goal,
                        const FloorPlannerParams& params = FloorPlannerParams());

}  // namespace person
}  // namespace bala
