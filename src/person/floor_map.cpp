#include "bala/person/floor_map.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <utility>

namespace bala {
namespace person {

double FloorMap::clearance(const Eigen::Vector2d& point) const {
  double best = std::min({point.x() - x_min, x_max - point.x(), point.y() - y_min, y_max - point.y()});
  for (const FloorObstacle& o : obstacles) {
    const double c = std::cos(o.yaw), s = std::sin(o.yaw);
    const Eigen::Vector2d rel = point - o.centre;
    const Eigen::Vector2d local(c * rel.x() + s * rel.y(), -s * rel.x() + c * rel.y());
    const Eigen::Vector2d q = local.cwiseAbs() - o.half_extents;
    const double outside = q.cwiseMax(0.0).norm();
    const double inside = std::min(std::max(q.x(), q.y()), 0.0);
    best = std::min(best, outside + inside);
  }
  return best;
}

double FloorPath::length() const {
  double total = 0.0;
  for (size_t i = 1; i < points.size(); ++i) total += (points[i] - points[i - 1]).norm();
  return total;
}

namespace {

// A segment is acceptable if it stays as clear as its clearer requirement: comfortable
// everywhere, or at least as clear as its less clear end (so paths that start next to a
// table may leave it, but never cut closer to furniture than needed).
bool segmentClear(const FloorMap& map, const Eigen::Vector2d& a, const Eigen::Vector2d& b, double comfort) {
  const double need = std::min(comfort, std::min(map.clearance(a), map.clearance(b))) - 1e-9;
  const double length = (b - a).norm();
  const int samples = std::max(2, static_cast<int>(std::ceil(length / 0.025)));
  for (int i = 1; i < samples; ++i) {
    const Eigen::Vector2d p = a + (b - a) * (static_cast<double>(i) / samples);
    if (map.clearance(p) < need) return false;
  }
  return true;
}

}  // namespace

FloorPath planFloorPath(const FloorMap& map, const Eigen::Vector2d& start, const Eigen::Vector2d& goal,
                        const FloorPlannerParams& params) {
  FloorPath path;
  if (segmentClear(map, start, goal, params.comfort_radius)) {
    path.points = {start, goal};
    return path;
  }
  const double cell = params.cell;
  const int nx = std::max(1, static_cast<int>(std::ceil((map.x_max - map.x_min) / cell)));
  const int ny = std::max(1, static_cast<int>(std::ceil((map.y_max - map.y_min) / cell)));
  auto centre = [&](int ix, int iy) {
    return Eigen::Vector2d(map.x_min + (ix + 0.5) * cell, map.y_min + (iy + 0.5) * cell);
  };
  auto cellOf = [&](const Eigen::Vector2d& p) {
    const int ix = std::clamp(static_cast<int>(std::floor((p.x() - map.x_min) / cell)), 0, nx - 1);
    const int iy = std::clamp(static_cast<int>(std::floor((p.y() - map.y_min) / cell)), 0, ny - 1);
    return iy * nx + ix;
  };
  // Per-cell cost factor: 1 in the open, growing near furniture, very high inside the body radius.
  std::vector<double> factor(static_cast<size_t>(nx) * ny);
  std::vector<double> clear(factor.size());
  for (int iy = 0; iy < ny; ++iy) {
    for (int ix = 0; ix < nx; ++ix) {
      const double c = map.clearance(centre(ix, iy));
      clear[iy * nx + ix] = c;
      double f = 1.0;
      if (c < params.body_radius) {
        f = 200.0;
      } else if (c < params.comfort_radius) {
        const double u = (params.comfort_radius - c) / (params.comfort_radius - params.body_radius);
        f = 1.0 + 6.0 * u * u;
      }
      factor[iy * nx + ix] = f;
    }
  }
  const int start_cell = cellOf(start);
  const int goal_cell = cellOf(goal);
  std::vector<double> cost(factor.size(), std::numeric_limits<double>::infinity());
  std::vector<int> parent(factor.size(), -1);
  using Entry = std::pair<double, int>;  // (f, cell); ties broken by the cell index: deterministic
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
  cost[start_cell] = 0.0;
  const Eigen::Vector2d goal_centre = centre(goal_cell % nx, goal_cell / nx);
  open.push({(centre(start_cell % nx, start_cell / nx) - goal_centre).norm(), start_cell});
  static const int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
  static const int kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  while (!open.empty()) {
    const auto [f, current] = open.top();
    open.pop();
    if (current == goal_cell) break;
    const int cx = current % nx, cy = current / nx;
    const double g = cost[current];
    if (f - (centre(cx, cy) - goal_centre).norm() > g + 1e-9) continue;  // stale entry
    for (int k = 0; k < 8; ++k) {
      const int x = cx + kDx[k], y = cy + kDy[k];
      if (x < 0 || y < 0 || x >= nx || y >= ny) continue;
      const int next = y * nx + x;
      const double step = (k < 4 ? 1.0 : M_SQRT2) * cell * 0.5 * (factor[current] + factor[next]);
      if (g + step < cost[next]) {
        cost[next] = g + step;
        parent[next] = current;
        open.push({cost[next] + (centre(x, y) - goal_centre).norm(), next});
      }
    }
  }
  std::vector<Eigen::Vector2d> raw;
  if (parent[goal_cell] < 0 && goal_cell != start_cell) {
    path.points = {start, goal};
    path.found = false;
    return path;
  }
  for (int c = goal_cell; c != start_cell; c = parent[c]) {
    raw.push_back(centre(c % nx, c / nx));
    // A path through furniture (other than where it starts or ends) is not a real path.
    if (clear[c] < params.body_radius && (raw.back() - start).norm() > 0.3 && (raw.back() - goal).norm() > 0.3)
      path.found = false;
  }
  raw.push_back(start);
  std::reverse(raw.begin(), raw.end());
  raw.back() = goal;
  if (raw.size() < 2) raw.push_back(goal);

  // Shortcuts: from each kept point jump to the farthest point reachable by a clear segment.
  path.points.push_back(raw.front());
  size_t i = 0;
  while (i + 1 < raw.size()) {
    size_t j = raw.size() - 1;
    while (j > i + 1 && !segmentClear(map, raw[i], raw[j], params.comfort_radius)) --j;
    path.points.push_back(raw[j]);
    i = j;
  }
  return path;
}

}  // namespace person
}  // namespace bala
