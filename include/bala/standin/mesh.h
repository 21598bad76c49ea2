// Triangle meshes built from primitives (box, cylinder, cone, sphere, capsule, torus), the
// geometry that both the renderer draws and, as simple shapes, Bullet collides. ROS-free.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <Eigen/Geometry>

namespace bala {
namespace standin {

// An indexed triangle mesh in its own frame. Triangles are counter-clockwise seen from
// outside (the side the normal points to). uv is in metres on the surface; a material
// turns metres into texels, so that textures keep their physical scale on any size.
struct Mesh {
  std::vector<Eigen::Vector3f> positions;
  std::vector<Eigen::Vector3f> normals;
  std::vector<Eigen::Vector2f> uvs;
  std::vector<std::array<std::uint32_t, 3>> triangles;
  Eigen::Vector3f bound_center = Eigen::Vector3f::Zero();  // bounding sphere, mesh frame
  float bound_radius = 0.0f;

  // Appends another mesh placed at pose (in this mesh's frame).
  void append(const Mesh& other, const Eigen::Isometry3f& pose = Eigen::Isometry3f::Identity());
  // Recomputes the bounding sphere (call after building or appending).
  void computeBounds();
  std::size_t triangleCount() const { return triangles.size(); }
};

// A box centred at the origin with the given full extents. Faces larger than max_cell
// (metres) are split into a grid so that per-vertex lighting varies across them.
// With uv_unit, each face's uv runs 0..1 instead of metres (for decals, screens).
Mesh makeBox(const Eigen::Vector3f& size, float max_cell = 1e9f, bool uv_unit = false);
// A single rectangle in the z = 0 plane facing +z, size x by y, split as makeBox.
Mesh makeQuad(float size_x, float size_y, float max_cell = 1e9f, bool uv_unit = false);
// A cylinder along z, centred, with end caps.
Mesh makeCylinder(float radius, float length, int segments = 16, bool caps = true);
// A frustum along z from radius_bottom at -length/2 to radius_top at +length/2 (cone if 0).
Mesh makeFrustum(float radius_bottom, float radius_top, float length, int segments = 16, bool caps = true);
// A UV sphere; scale stretches it into an ellipsoid (apple, bread, foliage).
Mesh makeSphere(float radius, int rings = 10, int segments = 16,
                const Eigen::Vector3f& scale = Eigen::Vector3f::Ones());
// A capsule along z: cylinder of the given length between two hemispheres.
Mesh makeCapsule(float radius, float length, int rings = 8, int segments = 16);
// A torus in the xy plane (major radius R around z, tube radius r), optionally only
// the arc [0, sweep] radians (a cup handle).
Mesh makeTorus(float major_radius, float minor_radius, int major_segments = 16, int minor_segments = 8,
               float sweep = 6.2831853f);

}  // namespace standin
}  // namespace bala
