#include "bala/standin/renderer.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <numeric>

#include <opencv2/imgproc.hpp>

namespace bala {
namespace standin {

namespace {
constexpr std::int64_t kSub = 16;  // sub-pixel steps per pixel (4 bits of vertex precision)

std::int64_t floorDiv(std::int64_t n, std::int64_t d) {  // d > 0
  return n >= 0 ? n / d : -((-n + d - 1) / d);
}
std::int64_t ceilDiv(std::int64_t n, std::int64_t d) {  // d > 0
  return n >= 0 ? (n + d - 1) / d : -((-n) / d);
}

// Pixels to sub-pixel fixed point, rounding half away from zero (inline, no libm call).
inline std::int64_t roundToFixed(float pixels) {
  const float scaled = pixels * static_cast<float>(kSub);
  return static_cast<std::int64_t>(scaled + std::copysign(0.5f, scaled));
}

// Screen-space vertex: position in pixels (pixel centres at +0.5), 1/z, and the
// attributes premultiplied by 1/z for perspective-correct interpolation.
struct Projected {
  float x, y, iz;
  float attr[5];  // light r, g, b, u, v (each times iz)
};

// A linear function of the pixel position, a(x, y) = a0 + dx (x - x0) + dy (y - y0).
struct Plane {
  float at_origin, dx, dy;
};

std::uint64_t splitmix64(std::uint64_t* state) {
  std::uint64_t z = (*state += 0x9e3779b97f4a7c15ull);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}
}  // namespace

Eigen::Isometry3d lookAt(const Eigen::Vector3d& position, const Eigen::Vector3d& target) {
  const Eigen::Vector3d z = (target - position).normalized();
  Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitZ());
  if (x.norm() < 1e-6) x = Eigen::Vector3d::UnitY();  // looking straight up or down
  x.normalize();
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear().col(0) = x;
  pose.linear().col(1) = z.cross(x);
  pose.linear().col(2) = z;
  pose.translation() = position;
  return pose;
}

CameraIntrinsics CameraIntrinsics::fromHorizontalFov(int width, int height, double hfov_rad) {
  CameraIntrinsics c;
  c.width = width;
  c.height = height;
  c.fx = c.fy = 0.5 * width / std::tan(0.5 * hfov_rad);
  c.cx = 0.5 * (width - 1);
  c.cy = 0.5 * (height - 1);
  return c;
}

CameraIntrinsics CameraIntrinsics::scaledTo(int width, int height) const {
  CameraIntrinsics c = *this;
  const double s = static_cast<double>(width) / this->width;
  c.width = width;
  c.height = height;
  c.fx = fx * s;
  c.fy = fy * s;
  c.cx = (cx + 0.5) * s - 0.5;
  c.cy = (cy + 0.5) * static_cast<double>(height) / this->height - 0.5;
  return c;
}

bool CameraIntrinsics::project(const Eigen::Vector3d& p, double* u, double* v) const {
  if (!(p.z() > near_clip)) return false;
  *u = fx * p.x() / p.z() + cx;
  *v = fy * p.y() / p.z() + cy;
  return true;
}

void Rasterizer::render(const std::vector<DrawItem>& items, const Lighting& lighting, const CameraIntrinsics& camera,
                        const Eigen::Isometry3d& camera_pose, const RenderOptions& options, RenderTarget* target) {
  camera_ = camera;
  const int w = camera.width, h = camera.height;
  const std::size_t pixels = static_cast<std::size_t>(w) * h;
  target->width = w;
  target->height = h;
  target->rgb.resize(pixels * 3);
  target->inv_depth.assign(pixels, 0.0f);
  target->triangles_drawn = 0;
  {
    const std::uint8_t bg[3] = {static_cast<std::uint8_t>(std::lround(255.0f * options.background.x())),
                                static_cast<std::uint8_t>(std::lround(255.0f * options.background.y())),
                                static_cast<std::uint8_t>(std::lround(255.0f * options.background.z()))};
    if (bg[0] == bg[1] && bg[1] == bg[2]) {
      std::fill(target->rgb.begin(), target->rgb.end(), bg[0]);
    } else {
      for (std::size_t i = 0; i < pixels; ++i) std::copy(bg, bg + 3, &target->rgb[i * 3]);
    }
  }
  if (options.object_ids) target->ids.assign(pixels, 0);

  const Eigen::Isometry3f world_to_camera = camera_pose.inverse().cast<float>();
  // Side planes of the view frustum (through the optical centre, normals pointing inside).
  const float left = static_cast<float>((-0.5 - camera.cx) / camera.fx);
  const float right = static_cast<float>((w - 0.5 - camera.cx) / camera.fx);
  const float top = static_cast<float>((-0.5 - camera.cy) / camera.fy);
  const float bottom = static_cast<float>((h - 0.5 - camera.cy) / camera.fy);
  const Eigen::Vector3f planes[4] = {Eigen::Vector3f(1, 0, -left).normalized(), Eigen::Vector3f(-1, 0, right).normalized(),
                                     Eigen::Vector3f(0, 1, -top).normalized(), Eigen::Vector3f(0, -1, bottom).normalized()};
  const float near_clip = static_cast<float>(camera.near_clip);

  // Cull whole items by bounding sphere, then draw front to back so that the z-buffer
  // rejects hidden pixels before they are shaded.
  std::vector<std::pair<std::pair<int, float>, std::size_t>> order;
  order.reserve(items.size());
  for (std::size_t i = 0; i < items.size(); ++i) {
    const DrawItem& item = items[i];
    if (!item.mesh || !item.material || item.mesh->triangles.empty()) continue;
    const Eigen::Vector3f centre = world_to_camera * (item.pose * item.mesh->bound_center);
    const float radius = item.mesh->bound_radius;
    if (centre.z() + radius < near_clip) continue;
    bool outside = false;
    for (const auto& plane : planes) outside = outside || plane.dot(centre) < -radius;
    if (outside) continue;
    order.push_back({{item.layer, centre.z()}, i});
  }
  // Shadow decals last: they darken the surfaces drawn before them.
  std::stable_partition(order.begin(), order.end(), [&](const std::pair<std::pair<int, float>, std::size_t>& e) {
    return !items[e.second].material->shadow_decal;
  });
  const auto decals = std::find_if(order.begin(), order.end(), [&](const std::pair<std::pair<int, float>, std::size_t>& e) {
    return items[e.second].material->shadow_decal;
  });
  std::sort(order.begin(), decals);

  for (const auto& entry : order) {
    const DrawItem& item = items[entry.second];
    const Mesh& mesh = *item.mesh;
    const Material& material = *item.material;
    const Eigen::Isometry3f mesh_to_camera = world_to_camera * item.pose;
    const Eigen::Matrix3f rotation = item.pose.linear();
    float texels_u = 1.0f, texels_v = 1.0f;
    if (material.texture) {
      const float repeat = material.clamp_uv ? 1.0f : std::max(1e-4f, material.texture_repeat_m);
      texels_u = material.texture->width() / repeat;
      texels_v = material.texture->height() / repeat;
    }
    scratch_.resize(mesh.positions.size());
    for (std::size_t k = 0; k < mesh.positions.size(); ++k) {
      Vertex& out = scratch_[k];
      out.p = mesh_to_camera * mesh.positions[k];
      Eigen::Vector3f light;
      if (material.emissive || material.shadow_decal) {
        light = material.colour;
      } else {
        const Eigen::Vector3f n = rotation * mesh.normals[k];
        const Eigen::Vector3f p = item.pose * mesh.positions[k];
        const float up = 0.5f + 0.5f * n.z();
        light = lighting.ambient_down + (lighting.ambient_up - lighting.ambient_down) * up;
        for (const Light& l : lighting.lights) {
          if (l.type == Light::Type::kPoint) {
            const Eigen::Vector3f d = l.position - p;
            const float dist2 = d.squaredNorm();
            const float ndotl = n.dot(d) / std::sqrt(std::max(dist2, 1e-8f));
            if (ndotl > 0.0f) light += l.colour * (ndotl / (1.0f + dist2 / (l.range * l.range)));
          } else {
            const float ndotl = -n.dot(l.direction);
            if (ndotl > 0.0f) light += l.colour * ndotl;
          }
        }
        light = light.cwiseProduct(material.colour);
      }
      out.light[0] = light.x();
      out.light[1] = light.y();
      out.light[2] = light.z();
      out.u = mesh.uvs[k].x() * texels_u;
      out.v = mesh.uvs[k].y() * texels_v;
      if (out.p.z() >= near_clip) project(&out);
    }
    for (const auto& tri : mesh.triangles) {
      drawTriangle(scratch_[tri[0]], scratch_[tri[1]], scratch_[tri[2]], material, item.object_id, options.object_ids,
                   target);
    }
  }

  if (options.depth) {
    target->depth.resize(pixels);
    const float nan = std::numeric_limits<float>::quiet_NaN();
    for (std::size_t i = 0; i < pixels; ++i) {
      const float iz = target->inv_depth[i];
      target->depth[i] = iz > 0.0f ? 1.0f / iz : nan;
    }
  }
  if (options.object_ids) {
    std::uint16_t max_id = 0;
    for (const auto& item : items) max_id = std::max(max_id, item.object_id);
    target->id_pixels.assign(static_cast<std::size_t>(max_id) + 1, 0);
    for (std::size_t i = 0; i < pixels; ++i) ++target->id_pixels[target->ids[i]];
  }
  if (options.noise_stddev > 0.0f) {
    if (noise_table_stddev_ != options.noise_stddev) {
      // A fixed table of Gaussian samples (Box-Muller on splitmix64), indexed per pixel
      // by a seeded generator: cheap and identical on every run and platform.
      noise_table_.resize(1 << 16);
      std::uint64_t state = 0x5eed;
      for (std::size_t i = 0; i < noise_table_.size(); i += 2) {
        const double u1 = (static_cast<double>(splitmix64(&state) >> 11) + 0.5) * (1.0 / 9007199254740992.0);
        const double u2 = (static_cast<double>(splitmix64(&state) >> 11) + 0.5) * (1.0 / 9007199254740992.0);
        const double r = std::sqrt(-2.0 * std::log(u1)) * options.noise_stddev;
        noise_table_[i] = static_cast<std::int8_t>(std::max(-127.0, std::min(127.0, std::round(r * std::cos(6.283185307179586 * u2)))));
        noise_table_[i + 1] = static_cast<std::int8_t>(std::max(-127.0, std::min(127.0, std::round(r * std::sin(6.283185307179586 * u2)))));
      }
      noise_table_stddev_ = options.noise_stddev;
    }
    std::uint64_t state = options.noise_seed * 0x2545f4914f6cdd1dull + 1;
    std::uint8_t* rgb = target->rgb.data();
    for (std::size_t i = 0; i < pixels; ++i) {
      const std::uint64_t r = splitmix64(&state);
      for (int c = 0; c < 3; ++c) {
        const int value = rgb[i * 3 + c] + noise_table_[(r >> (16 * c)) & 0xffff];
        rgb[i * 3 + c] = static_cast<std::uint8_t>(std::min(255, std::max(0, value)));
      }
    }
  }
  if (options.blur_sigma > 0.0f) {
    cv::Mat image(h, w, CV_8UC3, target->rgb.data());
    cv::GaussianBlur(image, image, cv::Size(0, 0), options.blur_sigma, options.blur_sigma, cv::BORDER_REPLICATE);
  }
}

void Rasterizer::project(Vertex* v) const {
  constexpr float kGuard = 1.0e6f;  // pixels; keeps fixed-point products far from overflow
  const float iz = 1.0f / v->p.z();
  v->iz = iz;
  v->sx = std::min(kGuard, std::max(-kGuard, static_cast<float>(camera_.fx) * v->p.x() * iz + static_cast<float>(camera_.cx) + 0.5f));
  v->sy = std::min(kGuard, std::max(-kGuard, static_cast<float>(camera_.fy) * v->p.y() * iz + static_cast<float>(camera_.cy) + 0.5f));
  v->X = roundToFixed(v->sx);
  v->Y = roundToFixed(v->sy);
}

void Rasterizer::drawTriangle(const Vertex& a, const Vertex& b, const Vertex& c, const Material& material,
                              std::uint16_t id, bool write_ids, RenderTarget* target) {
  const float near_clip = static_cast<float>(camera_.near_clip);
  const int inside = (a.p.z() >= near_clip) + (b.p.z() >= near_clip) + (c.p.z() >= near_clip);
  if (inside == 0) return;
  if (inside == 3) {
    const Vertex* tri[3] = {&a, &b, &c};
    rasterize(tri, material, id, write_ids, target);
    return;
  }
  // Clip the polygon against the near plane (Sutherland-Hodgman), then fan it.
  const Vertex* in[3] = {&a, &b, &c};
  Vertex poly[4];
  int count = 0;
  for (int i = 0; i < 3; ++i) {
    const Vertex& p = *in[i];
    const Vertex& q = *in[(i + 1) % 3];
    const bool p_in = p.p.z() >= near_clip, q_in = q.p.z() >= near_clip;
    if (p_in) poly[count++] = p;
    if (p_in != q_in) {
      const float t = (near_clip - p.p.z()) / (q.p.z() - p.p.z());
      Vertex m;
      m.p = p.p + t * (q.p - p.p);
      m.p.z() = near_clip;
      for (int k = 0; k < 3; ++k) m.light[k] = p.light[k] + t * (q.light[k] - p.light[k]);
      m.u = p.u + t * (q.u - p.u);
      m.v = p.v + t * (q.v - p.v);
      project(&m);
      poly[count++] = m;
    }
  }
  for (int i = 1; i + 1 < count; ++i) {
    const Vertex* tri[3] = {&poly[0], &poly[i], &poly[i + 1]};
    rasterize(tri, material, id, write_ids, target);
  }
}

namespace {
template <bool kTextured, bool kClamp, bool kIds, bool kDecal = false>
void fillSpans(int py0, int py1, int px_min, int px_max, const std::int64_t X[3], const std::int64_t Y[3],
               const Plane planes[6], const TextureLevel* level, std::uint16_t id, RenderTarget* target) {
  const int w = target->width;
  // Edge e runs from vertex e to e+1; inside is E >= bias. An edge owns the pixels
  // exactly on it only for one of its two directions, so neighbours never overlap.
  std::int64_t edge_a[3], edge_c[3], edge_step[3], bias[3];
  double edge_inv_a[3];
  for (int e = 0; e < 3; ++e) {
    const int n = (e + 1) % 3;
    const std::int64_t dx = X[n] - X[e], dy = Y[n] - Y[e];
    edge_a[e] = -dy * kSub;
    edge_inv_a[e] = edge_a[e] != 0 ? 1.0 / static_cast<double>(edge_a[e]) : 0.0;
    const std::int64_t py_fixed = static_cast<std::int64_t>(py0) * kSub + kSub / 2;
    edge_c[e] = dx * (py_fixed - Y[e]) - dy * (kSub / 2 - X[e]);
    edge_step[e] = dx * kSub;
    bias[e] = (dy > 0 || (dy == 0 && dx < 0)) ? 0 : 1;
  }
  const int tex_w = kTextured ? level->width : 1, tex_h = kTextured ? level->height : 1;
  const std::uint32_t* texels = kTextured ? level->texels.data() : nullptr;
  for (int py = py0; py <= py1; ++py) {
    std::int64_t lo = px_min, hi = px_max;
    bool empty = false;
    for (int e = 0; e < 3; ++e) {
      const std::int64_t t = bias[e] - edge_c[e];  // need a * px >= t
      const std::int64_t a = edge_a[e];
      if (a != 0) {
        // The exact integer bound, from a floating-point estimate corrected by a step or
        // two (64-bit integer division would dominate the cost of small triangles).
        std::int64_t bound = static_cast<std::int64_t>(static_cast<double>(t) * edge_inv_a[e]);
        if (a > 0) {
          while (a * bound < t) ++bound;        // smallest px with a px >= t
          while (a * (bound - 1) >= t) --bound;
          lo = std::max(lo, bound);
        } else {
          while (a * bound < t) --bound;        // largest px with a px >= t
          while (a * (bound + 1) >= t) ++bound;
          hi = std::min(hi, bound);
        }
      } else if (t > 0) {
        empty = true;
      }
      edge_c[e] += edge_step[e];
    }
    if (empty || lo > hi) continue;
    const float fx = static_cast<float>(lo) + 0.5f, fy = static_cast<float>(py) + 0.5f;
    float value[6];
    for (int k = 0; k < (kTextured ? 6 : 4); ++k) value[k] = planes[k].at_origin + planes[k].dx * fx + planes[k].dy * fy;
    float* zrow = target->inv_depth.data() + static_cast<std::size_t>(py) * w;
    std::uint8_t* crow = target->rgb.data() + static_cast<std::size_t>(py) * w * 3;
    std::uint16_t* idrow = kIds ? target->ids.data() + static_cast<std::size_t>(py) * w : nullptr;
    // Perspective-correct values (light r g b, texel u v) exactly at every kChunk-th pixel
    // and at the span's ends, linear in between: one division per chunk instead of per
    // pixel. The depth test uses the exact 1/z of every pixel.
    constexpr int kAttrs = kTextured ? 5 : 3;
    constexpr int kChunk = 8;
    static const float kInverse[kChunk + 1] = {0.0f, 1.0f, 1.0f / 2, 1.0f / 3, 1.0f / 4, 1.0f / 5, 1.0f / 6, 1.0f / 7, 1.0f / 8};
    float d_iz_attr[kAttrs];
    for (int k = 0; k < kAttrs; ++k) d_iz_attr[k] = planes[k + 1].dx;
    const float d_iz = planes[0].dx;
    float iz = value[0];
    float attr_iz[kAttrs];  // attributes times 1/z at the current chunk start
    for (int k = 0; k < kAttrs; ++k) attr_iz[k] = value[k + 1];
    float current[kAttrs];
    {
      const float z = 1.0f / iz;
      for (int k = 0; k < kAttrs; ++k) current[k] = attr_iz[k] * z;
    }
    auto shade = [&](std::int64_t px, float pixel_iz, const float* attr) {
      if (kDecal) {
        // Darken what is drawn, where the decal is in front of it (it lies just above).
        if (!(pixel_iz >= zrow[px] * 0.999f)) return;
        int tu = static_cast<int>(attr[kTextured ? 3 : 0]), tv = static_cast<int>(attr[kTextured ? 4 : 0]);
        tu = std::min(tex_w - 1, std::max(0, tu));
        tv = std::min(tex_h - 1, std::max(0, tv));
        const int shade_value = static_cast<int>(texels[static_cast<std::size_t>(tv) * tex_w + tu] & 0xff);
        const int strength = std::max(0, std::min(256, static_cast<int>(attr[0] * 256.0f)));
        const int factor = 256 - ((strength * (256 - shade_value)) >> 8);
        std::uint8_t* out = crow + px * 3;
        for (int c = 0; c < 3; ++c) out[c] = static_cast<std::uint8_t>((out[c] * factor) >> 8);
        return;
      }
      if (!(pixel_iz > zrow[px])) return;
      // Light in 8.8 fixed point times the texel byte: integer multiply and saturate.
      const int ir = std::max(0, static_cast<int>(attr[0] * 256.0f));
      const int ig = std::max(0, static_cast<int>(attr[1] * 256.0f));
      const int ib = std::max(0, static_cast<int>(attr[2] * 256.0f));
      std::uint32_t texel = 0xffffffu;
      if (kTextured) {
        int tu = static_cast<int>(attr[kTextured ? 3 : 0]), tv = static_cast<int>(attr[kTextured ? 4 : 0]);
        if (kClamp) {
          tu = std::min(tex_w - 1, std::max(0, tu));
          tv = std::min(tex_h - 1, std::max(0, tv));
        } else {
          tu &= tex_w - 1;
          tv &= tex_h - 1;
        }
        texel = texels[static_cast<std::size_t>(tv) * tex_w + tu];
      }
      std::uint8_t* out = crow + px * 3;
      out[0] = static_cast<std::uint8_t>(std::min(255, static_cast<int>((texel & 0xff) * ir) >> 8));
      out[1] = static_cast<std::uint8_t>(std::min(255, static_cast<int>(((texel >> 8) & 0xff) * ig) >> 8));
      out[2] = static_cast<std::uint8_t>(std::min(255, static_cast<int>(((texel >> 16) & 0xff) * ib) >> 8));
      zrow[px] = pixel_iz;
      if (kIds) idrow[px] = id;
    };
    std::int64_t px = lo;
    while (true) {
      const int n = static_cast<int>(std::min<std::int64_t>(kChunk, hi - px));
      if (n == 0) {
        shade(px, iz, current);
        break;
      }
      // Exact values at the chunk's end pixel px + n.
      const float end_iz = iz + d_iz * n;
      float next[kAttrs], step[kAttrs], attr[kAttrs];
      const float z = 1.0f / end_iz;
      for (int k = 0; k < kAttrs; ++k) {
        attr_iz[k] += d_iz_attr[k] * n;
        next[k] = attr_iz[k] * z;
        step[k] = (next[k] - current[k]) * kInverse[n];
        attr[k] = current[k];
      }
      float pixel_iz = iz;
      for (int i = 0; i < n; ++i) {
        shade(px + i, pixel_iz, attr);
        pixel_iz += d_iz;
        for (int k = 0; k < kAttrs; ++k) attr[k] += step[k];
      }
      px += n;
      iz = end_iz;
      for (int k = 0; k < kAttrs; ++k) current[k] = next[k];
    }
  }
}
}  // namespace

void Rasterizer::rasterize(const Vertex* const* v, const Material& material, std::uint16_t id, bool write_ids,
                           RenderTarget* target) {
  const int w = target->width, h = target->height;
  const std::int64_t X[3] = {v[0]->X, v[1]->X, v[2]->X};
  const std::int64_t Y[3] = {v[0]->Y, v[1]->Y, v[2]->Y};
  // Seen by the camera (x right, y down), a front face (counter-clockwise from outside)
  // has negative signed area.
  std::int64_t area2 = (X[1] - X[0]) * (Y[2] - Y[0]) - (X[2] - X[0]) * (Y[1] - Y[0]);
  if (area2 == 0) return;
  if (area2 > 0 && !material.double_sided) return;
  int order[3] = {0, 1, 2};
  if (area2 < 0) {
    std::swap(order[1], order[2]);
    area2 = -area2;
  }
  const std::int64_t Xo[3] = {X[order[0]], X[order[1]], X[order[2]]};
  const std::int64_t Yo[3] = {Y[order[0]], Y[order[1]], Y[order[2]]};
  const std::int64_t min_x = std::min({Xo[0], Xo[1], Xo[2]}), max_x = std::max({Xo[0], Xo[1], Xo[2]});
  const std::int64_t min_y = std::min({Yo[0], Yo[1], Yo[2]}), max_y = std::max({Yo[0], Yo[1], Yo[2]});
  const int px0 = static_cast<int>(std::max<std::int64_t>(0, ceilDiv(min_x - kSub / 2, kSub)));
  const int px1 = static_cast<int>(std::min<std::int64_t>(w - 1, floorDiv(max_x - kSub / 2, kSub)));
  const int py0 = static_cast<int>(std::max<std::int64_t>(0, ceilDiv(min_y - kSub / 2, kSub)));
  const int py1 = static_cast<int>(std::min<std::int64_t>(h - 1, floorDiv(max_y - kSub / 2, kSub)));
  if (px0 > px1 || py0 > py1) return;
  ++target->triangles_drawn;

  const TextureLevel* level = nullptr;
  float uv_scale = 1.0f, u_shift = 0.0f, v_shift = 0.0f;
  if (material.texture) {
    // One mip level per triangle, from its texel footprint per pixel.
    const float uv_area =
        std::fabs((v[1]->u - v[0]->u) * (v[2]->v - v[0]->v) - (v[2]->u - v[0]->u) * (v[1]->v - v[0]->v));
    const float screen_area = static_cast<float>(area2) / (kSub * kSub);
    int lod = 0;
    if (uv_area > screen_area && screen_area > 0.0f) {
      // floor(log2(ratio * sqrt 2) / 2) from the float's exponent bits (no libm call).
      const float ratio = uv_area / screen_area * 1.41421356f;
      std::uint32_t bits;
      std::memcpy(&bits, &ratio, sizeof bits);
      lod = (static_cast<int>((bits >> 23) & 0xff) - 127) >> 1;
    }
    lod = std::max(0, std::min(material.texture->levelCount() - 1, lod));
    level = &material.texture->level(lod);
    uv_scale = 1.0f / static_cast<float>(1 << lod);
    if (!material.clamp_uv) {
      // Shift by whole repeats so that coordinates (and small extrapolations) stay positive.
      const float tw = static_cast<float>(level->width), th = static_cast<float>(level->height);
      const float min_u = std::min({v[0]->u, v[1]->u, v[2]->u}) * uv_scale;
      const float min_v = std::min({v[0]->v, v[1]->v, v[2]->v}) * uv_scale;
      u_shift = (4.0f - std::floor(min_u / tw)) * tw;
      v_shift = (4.0f - std::floor(min_v / th)) * th;
    }
  }
  Projected p[3];
  for (int i = 0; i < 3; ++i) {
    const float iz = v[i]->iz;
    p[i].iz = iz;
    for (int k = 0; k < 3; ++k) p[i].attr[k] = v[i]->light[k] * iz;
    p[i].attr[3] = (v[i]->u * uv_scale + u_shift) * iz;
    p[i].attr[4] = (v[i]->v * uv_scale + v_shift) * iz;
  }

  // Attribute planes from the snapped positions of the (re-ordered) vertices.
  const Projected& a = p[order[0]];
  const Projected& b = p[order[1]];
  const Projected& c = p[order[2]];
  const float x0 = static_cast<float>(Xo[0]) / kSub, y0 = static_cast<float>(Yo[0]) / kSub;
  const float x1 = static_cast<float>(Xo[1]) / kSub - x0, y1 = static_cast<float>(Yo[1]) / kSub - y0;
  const float x2 = static_cast<float>(Xo[2]) / kSub - x0, y2 = static_cast<float>(Yo[2]) / kSub - y0;
  const float inv_det = 1.0f / (x1 * y2 - x2 * y1);
  auto plane = [&](float a0, float a1, float a2) {
    const float d1 = a1 - a0, d2 = a2 - a0;
    Plane pl;
    pl.dx = (d1 * y2 - d2 * y1) * inv_det;
    pl.dy = (d2 * x1 - d1 * x2) * inv_det;
    pl.at_origin = a0 - pl.dx * x0 - pl.dy * y0;
    return pl;
  };
  Plane planes[6];
  planes[0] = plane(a.iz, b.iz, c.iz);
  for (int k = 0; k < 5; ++k) planes[k + 1] = plane(a.attr[k], b.attr[k], c.attr[k]);

  if (material.shadow_decal) {
    if (level) fillSpans<true, true, false, true>(py0, py1, px0, px1, Xo, Yo, planes, level, id, target);
    return;
  }
  if (level) {
    if (material.clamp_uv) {
      if (write_ids)
        fillSpans<true, true, true>(py0, py1, px0, px1, Xo, Yo, planes, level, id, target);
      else
        fillSpans<true, true, false>(py0, py1, px0, px1, Xo, Yo, planes, level, id, target);
    } else {
      if (write_ids)
        fillSpans<true, false, true>(py0, py1, px0, px1, Xo, Yo, planes, level, id, target);
      else
        fillSpans<true, false, false>(py0, py1, px0, px1, Xo, Yo, planes, level, id, target);
    }
  } else {
    if (write_ids)
      fillSpans<false, false, true>(py0, py1, px0, px1, Xo, Yo, planes, level, id, target);
    else
      fillSpans<false, false, false>(py0, py1, px0, px1, Xo, Yo, planes, level, id, target);
  }
}

}  // namespace standin
}  // namespace bala
