// bala's own software rasterizer: triangle meshes, a z-buffer, a pinhole camera in the
// REP 103 optical frame (z forward, x right, y down), per-vertex Lambert + hemisphere
// ambient lighting from movable lights, mip-mapped textures, depth output, per-pixel
// object ids (which object covers how many pixels), optional sensor noise and blur.
// Deterministic: the same inputs give the same bytes. ROS-free, one thread.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include <Eigen/Geometry>

#include "bala/standin/mesh.h"
#include "bala/standin/texture.h"

namespace bala {
namespace standin {

// Pinhole intrinsics in the OpenCV / ROS camera_info convention: pixel (u, v) has its
// centre at (u, v); a point (x, y, z) in the optical frame projects to
// (fx x / z + cx, fy y / z + cy).
struct CameraIntrinsics {
  int width = 640;
  int height = 400;
  double fx = 405.0;
  double fy = 405.0;
  double cx = 319.5;
  double cy = 199.5;
  double near_clip = 0.02;  // metres; nearer geometry is clipped

  // Square pixels, principal point at the image centre, given horizontal field of view.
  static CameraIntrinsics fromHorizontalFov(int width, int height, double hfov_rad);
  // The same optics at another resolution (focal lengths scale with the width).
  CameraIntrinsics scaledTo(int width, int height) const;
  // Projects a point in the optical frame; false if it is behind the near plane.
  bool project(const Eigen::Vector3d& p, double* u, double* v) const;
};

// The pose (world <- optical frame, REP 103) of a camera at position looking at target,
// with the image's up as close to the world's +z as the direction allows.
Eigen::Isometry3d lookAt(const Eigen::Vector3d& position, const Eigen::Vector3d& target);

struct Light {
  enum class Type { kPoint, kDirectional };
  Type type = Type::kPoint;
  Eigen::Vector3f position{0.0f, 0.0f, 2.5f};    // world, metres (point light)
  Eigen::Vector3f direction{0.0f, 0.0f, -1.0f};  // world, from the light into the scene (directional)
  Eigen::Vector3f colour{1.0f, 1.0f, 1.0f};      // intensity per channel (1 = full)
  float range = 3.0f;                            // point light: intensity halves at this distance
};

struct Lighting {
  Eigen::Vector3f ambient_up{0.35f, 0.35f, 0.36f};    // ambient on surfaces facing up
  Eigen::Vector3f ambient_down{0.20f, 0.19f, 0.18f};  // ambient on surfaces facing down
  std::vector<Light> lights;
};

struct Material {
  Eigen::Vector3f colour{0.8f, 0.8f, 0.8f};  // multiplies the texture (or is the colour without one)
  std::shared_ptr<const Texture> texture;    // null: plain colour
  float texture_repeat_m = 1.0f;             // metres of surface per texture repeat
  bool emissive = false;                     // shows its colour/texture unlit (screens, window, lamp)
  bool double_sided = false;                 // no back-face culling
  bool clamp_uv = false;                     // clamp instead of repeating the texture (screens)
  // A shadow decal: darkens what is already drawn beneath it by its texture (red channel:
  // 255 = no change, 0 = black) times its strength (colour.x(), 0..1); drawn after all
  // opaque items, writes neither depth nor ids. Blob shadows under objects and people.
  bool shadow_decal = false;
};

// One mesh placed in the world, with the id reported in the object-id buffer (0 = none).
struct DrawItem {
  const Mesh* mesh = nullptr;
  const Material* material = nullptr;
  Eigen::Isometry3f pose = Eigen::Isometry3f::Identity();  // world <- mesh
  std::uint16_t object_id = 0;
  // Items are drawn layer by layer, front to back within a layer, so that the z-buffer
  // rejects hidden pixels early; large enclosing surfaces (floor, walls) go in layer 1.
  std::uint8_t layer = 0;
};

struct RenderOptions {
  bool depth = false;             // fill RenderTarget::depth (metres along the optical axis)
  bool object_ids = false;        // fill RenderTarget::ids and id_pixels
  float noise_stddev = 0.0f;      // Gaussian pixel noise, in 0..255 units (0 = off)
  float blur_sigma = 0.0f;        // Gaussian blur, pixels (0 = off)
  std::uint64_t noise_seed = 0;   // selects the noise pattern (deterministic)
  Eigen::Vector3f background{0.0f, 0.0f, 0.0f};  // where nothing is drawn, 0..1
};

struct RenderTarget {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;       // width * height * 3, row-major, R G B
  std::vector<float> inv_depth;        // 1 / z per pixel, 0 where nothing was drawn
  std::vector<float> depth;            // z in metres, NaN where nothing was drawn (RenderOptions::depth)
  std::vector<std::uint16_t> ids;      // object id per pixel (RenderOptions::object_ids)
  std::vector<std::uint32_t> id_pixels;  // pixels per object id (index = id)
  std::uint32_t triangles_drawn = 0;   // after culling and clipping, for benchmarks
};

class Rasterizer {
 public:
  // Renders items as seen from a camera whose optical frame has pose camera_pose
  // (world <- optical) into target (resized as needed; buffers are reused).
  void render(const std::vector<DrawItem>& items, const Lighting& lighting, const CameraIntrinsics& camera,
              const Eigen::Isometry3d& camera_pose, const RenderOptions& options, RenderTarget* target);

 private:
  struct Vertex {
    Eigen::Vector3f p;  // optical frame
    float light[3];     // lighting times material colour, per channel
    float u, v;         // texture coordinates in level-0 texels
    // Projection (valid when p.z() >= near): pixels, 1/z, sub-pixel fixed point.
    float sx, sy, iz;
    std::int64_t X, Y;
  };
  void project(Vertex* v) const;
  void drawTriangle(const Vertex& a, const Vertex& b, const Vertex& c, const Material& material,
                    std::uint16_t id, bool write_ids, RenderTarget* target);
  void rasterize(const Vertex* const* v, const Material& material, std::uint16_t id, bool write_ids,
                 RenderTarget* target);
  CameraIntrinsics camera_;
  std::vector<Vertex> scratch_;
  std::vector<std::int8_t> noise_table_;
  float noise_table_stddev_ = -1.0f;
};

}  // namespace standin
}  // namespace bala
