#include "bala/standin/mesh.h"

#include <algorithm>
#include <cmath>

namespace bala {
namespace standin {

namespace {
constexpr float kPi = 3.14159265358979f;

// Adds a grid of (nu+1) x (nv+1) vertices spanning origin + [0,1]u_axis x [0,1]v_axis,
// facing normal, and its triangles (counter-clockwise seen from the normal side).
void addGrid(Mesh* mesh, const Eigen::Vector3f& origin, const Eigen::Vector3f& u_axis, const Eigen::Vector3f& v_axis,
             const Eigen::Vector3f& normal, int nu, int nv, bool uv_unit) {
  const auto base = static_cast<std::uint32_t>(mesh->positions.size());
  const float u_len = u_axis.norm(), v_len = v_axis.norm();
  for (int j = 0; j <= nv; ++j) {
    for (int i = 0; i <= nu; ++i) {
      const float s = static_cast<float>(i) / nu, t = static_cast<float>(j) / nv;
      mesh->positions.push_back(origin + s * u_axis + t * v_axis);
      mesh->normals.push_back(normal);
      mesh->uvs.emplace_back(uv_unit ? s : s * u_len, uv_unit ? t : t * v_len);
    }
  }
  // Orientation: u x v should point along the normal for counter-clockwise triangles.
  const bool flip = u_axis.cross(v_axis).dot(normal) < 0.0f;
  for (int j = 0; j < nv; ++j) {
    for (int i = 0; i < nu; ++i) {
      const std::uint32_t a = base + j * (nu + 1) + i, b = a + 1, c = a + (nu + 1), d = c + 1;
      if (!flip) {
        mesh->triangles.push_back({a, b, d});
        mesh->triangles.push_back({a, d, c});
      } else {
        mesh->triangles.push_back({a, d, b});
        mesh->triangles.push_back({a, c, d});
      }
    }
  }
}

int cells(float length, float max_cell) {
  return std::max(1, static_cast<int>(std::ceil(length / max_cell - 1e-4f)));
}
}  // namespace

void Mesh::append(const Mesh& other, const Eigen::Isometry3f& pose) {
  const auto base = static_cast<std::uint32_t>(positions.size());
  for (std::size_t i = 0; i < other.positions.size(); ++i) {
    positions.push_back(pose * other.positions[i]);
    normals.push_back((pose.linear() * other.normals[i]).normalized());
    uvs.push_back(other.uvs[i]);
  }
  for (const auto& t : other.triangles) triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
  computeBounds();
}

void Mesh::computeBounds() {
  if (positions.empty()) {
    bound_center.setZero();
    bound_radius = 0.0f;
    return;
  }
  Eigen::Vector3f lo = positions[0], hi = positions[0];
  for (const auto& p : positions) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  bound_center = 0.5f * (lo + hi);
  float r2 = 0.0f;
  for (const auto& p : positions) r2 = std::max(r2, (p - bound_center).squaredNorm());
  bound_radius = std::sqrt(r2);
}

Mesh makeBox(const Eigen::Vector3f& size, float max_cell, bool uv_unit) {
  Mesh mesh;
  const Eigen::Vector3f h = 0.5f * size;
  const float sx = size.x(), sy = size.y(), sz = size.z();
  const int nx = cells(sx, max_cell), ny = cells(sy, max_cell), nz = cells(sz, max_cell);
  using V = Eigen::Vector3f;
  // +x, -x faces: u along y (or -y), v along z.
  addGrid(&mesh, V(h.x(), -h.y(), -h.z()), V(0, sy, 0), V(0, 0, sz), V(1, 0, 0), ny, nz, uv_unit);
  addGrid(&mesh, V(-h.x(), h.y(), -h.z()), V(0, -sy, 0), V(0, 0, sz), V(-1, 0, 0), ny, nz, uv_unit);
  // +y, -y faces: u along -x (or x), v along z.
  addGrid(&mesh, V(h.x(), h.y(), -h.z()), V(-sx, 0, 0), V(0, 0, sz), V(0, 1, 0), nx, nz, uv_unit);
  addGrid(&mesh, V(-h.x(), -h.y(), -h.z()), V(sx, 0, 0), V(0, 0, sz), V(0, -1, 0), nx, nz, uv_unit);
  // +z, -z faces: u along x, v along y (or -y).
  addGrid(&mesh, V(-h.x(), -h.y(), h.z()), V(sx, 0, 0), V(0, sy, 0), V(0, 0, 1), nx, ny, uv_unit);
  addGrid(&mesh, V(-h.x(), h.y(), -h.z()), V(sx, 0, 0), V(0, -sy, 0), V(0, 0, -1), nx, ny, uv_unit);
  mesh.computeBounds();
  return mesh;
}

Mesh makeQuad(float size_x, float size_y, float max_cell, bool uv_unit) {
  Mesh mesh;
  addGrid(&mesh, Eigen::Vector3f(-0.5f * size_x, -0.5f * size_y, 0), Eigen::Vector3f(size_x, 0, 0),
          Eigen::Vector3f(0, size_y, 0), Eigen::Vector3f(0, 0, 1), cells(size_x, max_cell), cells(size_y, max_cell),
          uv_unit);
  mesh.computeBounds();
  return mesh;
}

Mesh makeFrustum(float radius_bottom, float radius_top, float length, int segments, bool caps) {
  Mesh mesh;
  segments = std::max(3, segments);
  const float z0 = -0.5f * length, z1 = 0.5f * length;
  // Side normal tilts with the slope of the side.
  const float slope = (radius_bottom - radius_top) / std::max(length, 1e-6f);
  const float mean_r = 0.5f * (radius_bottom + radius_top);
  const float circumference = 2.0f * kPi * mean_r;
  for (int i = 0; i <= segments; ++i) {
    const float a = 2.0f * kPi * i / segments, c = std::cos(a), s = std::sin(a);
    const Eigen::Vector3f n = Eigen::Vector3f(c, s, slope).normalized();
    const float u = circumference * i / segments;
    mesh.positions.emplace_back(radius_bottom * c, radius_bottom * s, z0);
    mesh.normals.push_back(n);
    mesh.uvs.emplace_back(u, 0.0f);
    mesh.positions.emplace_back(radius_top * c, radius_top * s, z1);
    mesh.normals.push_back(n);
    mesh.uvs.emplace_back(u, length);
  }
  for (int i = 0; i < segments; ++i) {
    const std::uint32_t b0 = 2 * i, t0 = b0 + 1, b1 = b0 + 2, t1 = b0 + 3;
    mesh.triangles.push_back({b0, b1, t1});
    mesh.triangles.push_back({b0, t1, t0});
  }
  if (caps) {
    for (int end = 0; end < 2; ++end) {
      const float r = end ? radius_top : radius_bottom;
      if (r <= 0.0f) continue;
      const float z = end ? z1 : z0;
      const Eigen::Vector3f n(0, 0, end ? 1.0f : -1.0f);
      const auto centre = static_cast<std::uint32_t>(mesh.positions.size());
      mesh.positions.emplace_back(0, 0, z);
      mesh.normals.push_back(n);
      mesh.uvs.emplace_back(0.0f, 0.0f);
      for (int i = 0; i <= segments; ++i) {
        const float a = 2.0f * kPi * i / segments;
        mesh.positions.emplace_back(r * std::cos(a), r * std::sin(a), z);
        mesh.normals.push_back(n);
        mesh.uvs.emplace_back(r * std::cos(a), r * std::sin(a));
      }
      for (int i = 0; i < segments; ++i) {
        const std::uint32_t a = centre + 1 + i, b = a + 1;
        if (end)
          mesh.triangles.push_back({centre, a, b});
        else
          mesh.triangles.push_back({centre, b, a});
      }
    }
  }
  mesh.computeBounds();
  return mesh;
}

Mesh makeCylinder(float radius, float length, int segments, bool caps) {
  return makeFrustum(radius, radius, length, segments, caps);
}

Mesh makeSphere(float radius, int rings, int segments, const Eigen::Vector3f& scale) {
  Mesh mesh;
  rings = std::max(2, rings);
  segments = std::max(3, segments);
  const Eigen::Vector3f inv_scale = scale.cwiseInverse();
  for (int j = 0; j <= rings; ++j) {
    const float polar = kPi * j / rings, z = std::cos(polar), rr = std::sin(polar);
    for (int i = 0; i <= segments; ++i) {
      const float a = 2.0f * kPi * i / segments;
      const Eigen::Vector3f unit(rr * std::cos(a), rr * std::sin(a), z);
      mesh.positions.push_back(radius * unit.cwiseProduct(scale));
      mesh.normals.push_back(unit.cwiseProduct(inv_scale).normalized());
      mesh.uvs.emplace_back(2.0f * kPi * radius * i / segments, kPi * radius * j / rings);
    }
  }
  for (int j = 0; j < rings; ++j) {
    for (int i = 0; i < segments; ++i) {
      const std::uint32_t a = j * (segments + 1) + i, b = a + 1, c = a + segments + 1, d = c + 1;
      if (j != 0) mesh.triangles.push_back({a, c, b});
      if (j != rings - 1) mesh.triangles.push_back({b, c, d});
    }
  }
  mesh.computeBounds();
  return mesh;
}

Mesh makeCapsule(float radius, float length, int rings, int segments) {
  Mesh mesh;
  rings = std::max(2, rings + (rings & 1));  // even, so that the equator splits the halves
  segments = std::max(3, segments);
  const int half = rings / 2;
  // Rings 0..half belong to the top hemisphere (shifted +length/2), the rest to the bottom.
  for (int j = 0; j <= rings + 1; ++j) {
    const int k = j <= half ? j : j - 1;
    const float polar = kPi * k / rings, z = std::cos(polar), rr = std::sin(polar);
    const float shift = j <= half ? 0.5f * length : -0.5f * length;
    for (int i = 0; i <= segments; ++i) {
      const float a = 2.0f * kPi * i / segments;
      const Eigen::Vector3f unit(rr * std::cos(a), rr * std::sin(a), z);
      mesh.positions.push_back(radius * unit + Eigen::Vector3f(0, 0, shift));
      mesh.normals.push_back(unit);
      mesh.uvs.emplace_back(2.0f * kPi * radius * i / segments, radius * polar + (j <= half ? 0.0f : length));
    }
  }
  for (int j = 0; j <= rings; ++j) {
    for (int i = 0; i < segments; ++i) {
      const std::uint32_t a = j * (segments + 1) + i, b = a + 1, c = a + segments + 1, d = c + 1;
      if (j != 0) mesh.triangles.push_back({a, c, b});
      if (j != rings) mesh.triangles.push_back({b, c, d});
    }
  }
  mesh.computeBounds();
  return mesh;
}

Mesh makeTorus(float major_radius, float minor_radius, int major_segments, int minor_segments, float sweep) {
  Mesh mesh;
  major_segments = std::max(3, major_segments);
  minor_segments = std::max(3, minor_segments);
  for (int i = 0; i <= major_segments; ++i) {
    const float a = sweep * i / major_segments;
    const Eigen::Vector3f radial(std::cos(a), std::sin(a), 0.0f);
    for (int j = 0; j <= minor_segments; ++j) {
      const float b = 2.0f * kPi * j / minor_segments;
      const Eigen::Vector3f n = std::cos(b) * radial + std::sin(b) * Eigen::Vector3f::UnitZ();
      mesh.positions.push_back(major_radius * radial + minor_radius * n);
      mesh.normals.push_back(n);
      mesh.uvs.emplace_back(major_radius * a, minor_radius * b);
    }
  }
  for (int i = 0; i < major_segments; ++i) {
    for (int j = 0; j < minor_segments; ++j) {
      const std::uint32_t a = i * (minor_segments + 1) + j, b = a + 1, c = a + minor_segments + 1, d = c + 1;
      mesh.triangles.push_back({a, c, d});
      mesh.triangles.push_back({a, d, b});
    }
  }
  mesh.computeBounds();
  return mesh;
}

}  // namespace standin
}  // namespace bala
