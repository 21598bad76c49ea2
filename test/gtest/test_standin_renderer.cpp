// Tests of bala's software rasterizer: projection onto the expected pixels and depth,
// z-buffer occlusion, crack-free meshes, culling, lighting, determinism, textures.
#include <gtest/gtest.h>

#include <cmath>

#include "bala/standin/renderer.h"

using namespace bala::standin;

namespace {
// The optical frame as the world frame: the camera looks along +z, x right, y down.
const Eigen::Isometry3d kCamera = Eigen::Isometry3d::Identity();

CameraIntrinsics camera(int w = 160, int h = 120) { return CameraIntrinsics::fromHorizontalFov(w, h, 1.0); }

DrawItem item(const Mesh& mesh, const Material& material, const Eigen::Vector3f& position, std::uint16_t id) {
  DrawItem d;
  d.mesh = &mesh;
  d.material = &material;
  d.pose.translation() = position;
  d.object_id = id;
  return d;
}

RenderOptions withIdsAndDepth() {
  RenderOptions o;
  o.depth = true;
  o.object_ids = true;
  return o;
}

std::uint16_t idAt(const RenderTarget& t, int u, int v) { return t.ids[static_cast<std::size_t>(v) * t.width + u]; }
float depthAt(const RenderTarget& t, int u, int v) { return t.depth[static_cast<std::size_t>(v) * t.width + u]; }
}  // namespace

TEST(Renderer, BoxAtKnownPoseLandsOnExpectedPixelsAndDepth) {
  const CameraIntrinsics k = camera();
  const Mesh box = makeBox(Eigen::Vector3f(0.4f, 0.3f, 0.2f));
  Material m;
  Rasterizer r;
  RenderTarget t;
  // Box centre at (0.1, -0.05, 2.0): its front face (z = 1.9) spans x 0.1 +- 0.2, y -0.05 +- 0.15.
  r.render({item(box, m, Eigen::Vector3f(0.1f, -0.05f, 2.0f), 7)}, Lighting(), k, kCamera, withIdsAndDepth(), &t);
  double u0, v0, u1, v1;
  ASSERT_TRUE(k.project(Eigen::Vector3d(-0.1, -0.2, 1.9), &u0, &v0));
  ASSERT_TRUE(k.project(Eigen::Vector3d(0.3, 0.1, 1.9), &u1, &v1));
  EXPECT_NEAR(u0, k.fx * -0.1 / 1.9 + k.cx, 1e-9);
  int inside = 0, outside = 0;
  for (int v = 0; v < t.height; ++v) {
    for (int u = 0; u < t.width; ++u) {
      // Pixel centres well inside / well outside the projected face (1 px margin).
      const bool in = u > u0 + 1 && u < u1 - 1 && v > v0 + 1 && v < v1 - 1;
      const bool out = u < u0 - 1 || u > u1 + 1 || v < v0 - 1 || v > v1 + 1;
      if (in) {
        ++inside;
        EXPECT_EQ(idAt(t, u, v), 7) << u << "," << v;
        EXPECT_NEAR(depthAt(t, u, v), 1.9f, 1e-4f) << u << "," << v;
      } else if (out) {
        ++outside;
        EXPECT_EQ(idAt(t, u, v), 0) << u << "," << v;
        EXPECT_TRUE(std::isnan(depthAt(t, u, v))) << u << "," << v;
      }
    }
  }
  EXPECT_GT(inside, 300);
  EXPECT_GT(outside, 10000);
  // The pixel counts per id add up, and the box covers about its projected area.
  ASSERT_EQ(t.id_pixels.size(), 8u);
  EXPECT_EQ(t.id_pixels[0] + t.id_pixels[7], static_cast<std::uint32_t>(t.width * t.height));
  EXPECT_NEAR(static_cast<double>(t.id_pixels[7]), (u1 - u0) * (v1 - v0), 0.06 * (u1 - u0) * (v1 - v0));
}

TEST(Renderer, ZBufferKeepsTheNearerSurfaceInEitherDrawOrder) {
  const CameraIntrinsics k = camera();
  const Mesh near_box = makeBox(Eigen::Vector3f(0.2f, 0.2f, 0.2f));
  const Mesh far_box = makeBox(Eigen::Vector3f(1.0f, 1.0f, 0.2f));
  Material red, blue;
  red.colour = Eigen::Vector3f(1, 0, 0);
  blue.colour = Eigen::Vector3f(0, 0, 1);
  Rasterizer r;
  for (int order = 0; order < 2; ++order) {
    std::vector<DrawItem> items = {item(near_box, red, Eigen::Vector3f(0, 0, 1.5f), 1),
                                   item(far_box, blue, Eigen::Vector3f(0, 0, 3.0f), 2)};
    if (order) std::swap(items[0], items[1]);
    for (auto& i : items) i.layer = 0;  // same layer: the z-buffer alone decides
    RenderTarget t;
    r.render(items, Lighting(), k, kCamera, withIdsAndDepth(), &t);
    const int cu = t.width / 2, cv = t.height / 2;
    EXPECT_EQ(idAt(t, cu, cv), 1) << "order " << order;
    EXPECT_NEAR(depthAt(t, cu, cv), 1.4f, 1e-4f);
    const int side = static_cast<int>(k.fx * 0.3 / 2.9 + k.cx);  // on the far box, beside the near one
    EXPECT_EQ(idAt(t, side, cv), 2);
    EXPECT_NEAR(depthAt(t, side, cv), 2.9f, 1e-3f);
  }
}

TEST(Renderer, TessellatedSurfaceHasNoCracks) {
  // A finely split quad that fills the view: every pixel covered (shared edges leave no gaps).
  const CameraIntrinsics k = camera(97, 61);
  const Mesh wall = makeQuad(6.0f, 6.0f, 0.13f);
  Material m;
  m.double_sided = true;
  DrawItem d = item(wall, m, Eigen::Vector3f(0.01f, -0.02f, 2.0f), 3);
  d.pose.linear() = Eigen::AngleAxisf(0.3f, Eigen::Vector3f::UnitX()).toRotationMatrix() *
                    Eigen::AngleAxisf(0.2f, Eigen::Vector3f::UnitY()).toRotationMatrix();
  Rasterizer r;
  RenderTarget t;
  r.render({d}, Lighting(), k, kCamera, withIdsAndDepth(), &t);
  EXPECT_EQ(t.id_pixels[3], static_cast<std::uint32_t>(t.width * t.height));
}

TEST(Renderer, BackFacesAreCulledUnlessDoubleSided) {
  const CameraIntrinsics k = camera();
  Mesh quad = makeQuad(1.0f, 1.0f);  // faces +z, i.e. away from the camera
  Material single, both;
  both.double_sided = true;
  Rasterizer r;
  RenderTarget t;
  r.render({item(quad, single, Eigen::Vector3f(0, 0, 2), 1)}, Lighting(), k, kCamera, withIdsAndDepth(), &t);
  EXPECT_EQ(t.id_pixels[1], 0u);
  r.render({item(quad, both, Eigen::Vector3f(0, 0, 2), 1)}, Lighting(), k, kCamera, withIdsAndDepth(), &t);
  EXPECT_GT(t.id_pixels[1], 1000u);
}

TEST(Renderer, GeometryBehindTheCameraIsClippedNotWrapped) {
  // A floor that passes under and behind the camera: drawn only in the lower half.
  const CameraIntrinsics k = camera();
  const Mesh floor = makeQuad(20.0f, 20.0f, 1.0f);
  Material m;
  DrawItem d = item(floor, m, Eigen::Vector3f(0, 1.0f, 0), 1);
  d.pose.linear() = Eigen::AngleAxisf(static_cast<float>(M_PI / 2), Eigen::Vector3f::UnitX()).toRotationMatrix();  // faces -y (up)
  Rasterizer r;
  RenderTarget t;
  r.render({d}, Lighting(), k, kCamera, withIdsAndDepth(), &t);
  for (int u = 0; u < t.width; u += 7) {
    EXPECT_EQ(idAt(t, u, t.height - 1), 1);
    EXPECT_EQ(idAt(t, u, 0), 0);
    EXPECT_NEAR(depthAt(t, u, t.height - 1), 1.0 * k.fy / (t.height - 1 - k.cy), 0.05);
  }
}

TEST(Renderer, LambertLightingBrightensSurfacesFacingTheLight) {
  const CameraIntrinsics k = camera();
  const Mesh box = makeBox(Eigen::Vector3f(0.5f, 0.5f, 0.5f));
  Material grey;
  grey.colour = Eigen::Vector3f(0.5f, 0.5f, 0.5f);
  Lighting lit;
  lit.ambient_up = lit.ambient_down = Eigen::Vector3f(0.1f, 0.1f, 0.1f);
  Light l;
  l.position = Eigen::Vector3f(0, 0, 0);  // at the camera: the front face faces it
  l.range = 100.0f;
  lit.lights.push_back(l);
  Rasterizer r;
  RenderTarget dark, bright;
  const std::vector<DrawItem> items = {item(box, grey, Eigen::Vector3f(0, 0, 2), 1)};
  r.render(items, Lighting(), k, kCamera, RenderOptions(), &dark);
  r.render(items, lit, k, kCamera, RenderOptions(), &bright);
  const std::size_t centre = (static_cast<std::size_t>(k.height / 2) * k.width + k.width / 2) * 3;
  EXPECT_GT(bright.rgb[centre], dark.rgb[centre] + 60);
  // Moving the light behind the box leaves only ambient on the visible face.
  lit.lights[0].position = Eigen::Vector3f(0, 0, 5);
  RenderTarget behind;
  r.render(items, lit, k, kCamera, RenderOptions(), &behind);
  EXPECT_NEAR(behind.rgb[centre], std::lround(255 * 0.5 * 0.1), 3);
}

TEST(Renderer, SameInputsGiveIdenticalBytesAndNoiseFollowsItsSeed) {
  const CameraIntrinsics k = camera();
  const Mesh sphere = makeSphere(0.4f, 10, 16);
  TextureSpec spec;
  spec.pattern = Pattern::kWoodPlanks;
  Material m;
  m.texture = makeTexture(spec);
  RenderOptions noisy;
  noisy.noise_stddev = 4.0f;
  noisy.blur_sigma = 0.7f;
  noisy.noise_seed = 11;
  Rasterizer r1, r2;
  RenderTarget a, b, c;
  const std::vector<DrawItem> items = {item(sphere, m, Eigen::Vector3f(0.1f, 0, 2), 1)};
  r1.render(items, Lighting(), k, kCamera, noisy, &a);
  r2.render(items, Lighting(), k, kCamera, noisy, &b);
  EXPECT_EQ(a.rgb, b.rgb);
  noisy.noise_seed = 12;
  r1.render(items, Lighting(), k, kCamera, noisy, &c);
  EXPECT_NE(a.rgb, c.rgb);
}

TEST(Renderer, IntrinsicsScaleWithResolution) {
  const CameraIntrinsics k = CameraIntrinsics::fromHorizontalFov(640, 400, 1.3372);
  const CameraIntrinsics half = k.scaledTo(320, 200);
  EXPECT_NEAR(half.fx, k.fx / 2, 1e-9);
  EXPECT_NEAR(half.cx, 159.5, 1e-9);
  EXPECT_NEAR(half.cy, 99.5, 1e-9);
  EXPECT_NEAR(2 * std::atan(320.0 / k.fx), 1.3372, 1e-9);
}

TEST(Mesh, PrimitivesAreClosedOutwardFacingTriangles) {
  const std::vector<Mesh> meshes = {makeBox(Eigen::Vector3f(1, 2, 3), 0.4f), makeCylinder(0.3f, 1.0f, 12),
                                    makeFrustum(0.3f, 0.1f, 0.5f, 12), makeSphere(0.5f, 8, 12),
                                    makeCapsule(0.2f, 0.6f, 6, 12), makeTorus(0.5f, 0.1f, 12, 6)};
  for (std::size_t m = 0; m < meshes.size(); ++m) {
    const Mesh& mesh = meshes[m];
    ASSERT_FALSE(mesh.triangles.empty());
    for (const auto& t : mesh.triangles) {
      const Eigen::Vector3f a = mesh.positions[t[0]], b = mesh.positions[t[1]], c = mesh.positions[t[2]];
      const Eigen::Vector3f face = (b - a).cross(c - a);
      if (face.norm() < 1e-9f) continue;  // degenerate pole triangles carry no area
      const Eigen::Vector3f n = mesh.normals[t[0]] + mesh.normals[t[1]] + mesh.normals[t[2]];
      EXPECT_GT(face.dot(n), 0.0f) << "mesh " << m;
    }
    for (const auto& p : mesh.positions) EXPECT_LE((p - mesh.bound_center).norm(), mesh.bound_radius + 1e-5f);
  }
}

TEST(Texture, MipChainAndDeterministicGenerators) {
  TextureSpec spec;
  spec.pattern = Pattern::kFabric;
  spec.size = 64;
  const auto a = makeTexture(spec), b = makeTexture(spec);
  EXPECT_EQ(a->levelCount(), 7);
  EXPECT_EQ(a->level(6).width, 1);
  EXPECT_EQ(a->level(0).texels, b->level(0).texels);
  spec.seed = 2;
  EXPECT_NE(makeTexture(spec)->level(0).texels, a->level(0).texels);
  EXPECT_THROW(Texture(3, 4, std::vector<std::uint8_t>(36)), std::invalid_argument);
  Pattern p;
  EXPECT_TRUE(parsePattern("wood_planks", &p));
  EXPECT_EQ(p, Pattern::kWoodPlanks);
  EXPECT_FALSE(parsePattern("marble", &p));
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
