#include "bala/standin/texture.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace bala {
namespace standin {

namespace {
bool isPowerOfTwo(int v) { return v > 0 && (v & (v - 1)) == 0; }

std::uint32_t hash3(std::uint32_t x, std::uint32_t y, std::uint32_t seed) {
  std::uint32_t h = x * 0x8da6b343u ^ y * 0xd8163841u ^ seed * 0xcb1ab31fu;
  h ^= h >> 13;
  h *= 0x5bd1e995u;
  h ^= h >> 15;
  return h;
}
float hashUnit(std::uint32_t x, std::uint32_t y, std::uint32_t seed) {
  return static_cast<float>(hash3(x, y, seed) & 0xffffffu) / static_cast<float>(0xffffff);
}
float smooth(float t) { return t * t * (3.0f - 2.0f * t); }
float clamp01(float v) { return std::min(1.0f, std::max(0.0f, v)); }

// Fractal periodic noise: octaves from period base_period up, in [0, 1].
float fractal(float u, float v, int size, int base_period, int octaves, std::uint32_t seed) {
  float sum = 0.0f, amplitude = 1.0f, total = 0.0f;
  int period = base_period;
  for (int o = 0; o < octaves; ++o) {
    const float scale = static_cast<float>(period) / size;
    sum += amplitude * periodicNoise(u * scale, v * scale, period, seed + 101u * o);
    total += amplitude;
    amplitude *= 0.5f;
    period *= 2;
  }
  return sum / total;
}

struct Rgb {
  float r, g, b;
};
Rgb mix(const Eigen::Vector3f& a, const Eigen::Vector3f& b, float t) {
  const Eigen::Vector3f c = a + (b - a) * t;
  return {c.x(), c.y(), c.z()};
}
Rgb scaled(const Eigen::Vector3f& a, float s) { return {a.x() * s, a.y() * s, a.z() * s}; }

Rgb texel(const TextureSpec& spec, int x, int y) {
  const int n = spec.size;
  const float u = x + 0.5f, v = y + 0.5f;
  const float k = spec.contrast;
  const std::uint32_t seed = spec.seed;
  switch (spec.pattern) {
    case Pattern::kSolid: {
      const float f = fractal(u, v, n, 16, 3, seed);
      return scaled(spec.colour, 1.0f + 0.04f * k * (f - 0.5f));
    }
    case Pattern::kPlaster: {
      const float coarse = fractal(u, v, n, 4, 4, seed);
      const float fine = periodicNoise(u * 64.0f / n, v * 64.0f / n, 64, seed + 7);
      return scaled(spec.colour, 1.0f + k * (0.10f * (coarse - 0.5f) + 0.05f * (fine - 0.5f)));
    }
    case Pattern::kWoodPlanks: {
      // 6 boards across v, each row split into boards of length n/2 with staggered joints.
      const int rows = 6;
      const float row_h = static_cast<float>(n) / rows;
      const int row = std::min(rows - 1, static_cast<int>(v / row_h));
      const float board_len = n * 0.5f;
      const float shift = hashUnit(static_cast<std::uint32_t>(row), 3u, seed) * board_len;
      const float along = std::fmod(u + shift, static_cast<float>(n));
      const int board = static_cast<int>(along / board_len);
      const float in_row = v - row * row_h, in_board = std::fmod(along, board_len);
      const float jitter = hashUnit(static_cast<std::uint32_t>(row * 7 + board), 11u, seed) - 0.5f;
      const float grain = fractal(u, v * 6.0f, n, 4, 3, seed + static_cast<std::uint32_t>(row * 13 + board));
      const float lines = 0.5f + 0.5f * std::sin(v * 1.3f + grain * 14.0f);
      float shade = 1.0f + k * (0.22f * jitter + 0.12f * (lines - 0.5f) + 0.08f * (grain - 0.5f));
      if (in_row < 1.0f || in_board < 1.0f) shade *= 0.55f;  // dark joints
      return scaled(spec.colour, shade);
    }
    case Pattern::kWoodGrain: {
      // Fine grain lines along u, gently wavy, with darker streaks and soft figure.
      const float warp = fractal(u, v, n, 4, 3, seed);
      const float lines = 0.5f + 0.5f * std::sin((v / n) * 2.0f * 3.14159265f * 36.0f + warp * 5.0f);
      const float streak = periodicNoise(u * 2.0f / n, v * 96.0f / n, 96, seed + 5);
      const float figure = fractal(u, v, n, 2, 2, seed + 9);
      const float t = 0.45f * lines * lines + 0.35f * streak + 0.2f * figure;
      return scaled(spec.colour, 1.0f + k * 0.22f * (t - 0.45f));
    }
    case Pattern::kFabric: {
      const int weave = std::max(2, n / 64);
      const bool warp = ((x / weave) + (y / weave)) & 1;
      const float fine = periodicNoise(u * 32.0f / n, v * 32.0f / n, 32, seed);
      return scaled(spec.colour, 1.0f + k * ((warp ? 0.07f : -0.07f) + 0.10f * (fine - 0.5f)));
    }
    case Pattern::kStripes: {
      const int stripes = 8;
      const float phase = v * stripes / n;
      const bool second = static_cast<int>(phase) & 1;
      const float fine = periodicNoise(u * 32.0f / n, v * 32.0f / n, 32, seed);
      const Eigen::Vector3f& c = second ? spec.colour2 : spec.colour;
      return scaled(c, 1.0f + k * 0.08f * (fine - 0.5f));
    }
    case Pattern::kChecker: {
      const int cells = 4;
      const bool second = ((x * cells / n) + (y * cells / n)) & 1;
      return scaled(second ? spec.colour2 : spec.colour, 1.0f);
    }
    case Pattern::kKeyboard: {
      // 16 x 6 keys on the texture; the mesh's uv spans one repeat.
      const float kx = u * 16.0f / n, ky = v * 6.0f / n;
      const float fx = kx - std::floor(kx), fy = ky - std::floor(ky);
      const bool key = fx > 0.12f && fx < 0.88f && fy > 0.15f && fy < 0.85f;
      return key ? scaled(spec.colour2, 1.0f - 0.15f * (fy - 0.5f)) : scaled(spec.colour, 1.0f);
    }
    case Pattern::kBookCover: {
      const float t = v / n;
      const bool band = t > 0.62f && t < 0.78f;
      const float fine = periodicNoise(u * 16.0f / n, v * 16.0f / n, 16, seed);
      return band ? scaled(spec.colour2, 1.0f) : scaled(spec.colour, 1.0f + k * 0.06f * (fine - 0.5f));
    }
    case Pattern::kSky: {
      // v = 0 at the bottom of the window: trees, then sky brightening upward.
      const float t = v / n;
      const float tree_line = 0.28f + 0.10f * fractal(u, 0.0f, n, 8, 3, seed);
      if (t < tree_line) {
        const float leaf = fractal(u, v, n, 16, 3, seed + 3);
        return scaled(spec.colour2, 0.7f + 0.5f * leaf);
      }
      const float cloud = clamp01((fractal(u, v * 2.0f, n, 4, 4, seed + 9) - 0.55f) * 3.0f);
      const Rgb sky = mix(spec.colour, Eigen::Vector3f(0.95f, 0.97f, 1.0f), 0.35f * (1.0f - t));
      return {sky.r + (1.0f - sky.r) * cloud, sky.g + (1.0f - sky.g) * cloud, sky.b + (1.0f - sky.b) * cloud};
    }
    case Pattern::kPainting: {
      const float a = fractal(u, v, n, 2, 3, seed), b = fractal(u, v, n, 3, 3, seed + 17);
      const Rgb c = mix(spec.colour, spec.colour2, clamp01((a - 0.35f) * 2.5f));
      return {c.r * (0.8f + 0.4f * b), c.g * (0.8f + 0.4f * b), c.b * (0.9f + 0.2f * b)};
    }
    case Pattern::kFoliage: {
      const float leaf = fractal(u, v, n, 16, 3, seed);
      const Rgb c = mix(spec.colour, spec.colour2, leaf);
      return {c.r, c.g, c.b};
    }
    case Pattern::kMetal: {
      const float streak = periodicNoise(u * 2.0f / n, v * 128.0f / n, 128, seed);
      return scaled(spec.colour, 1.0f + k * 0.12f * (streak - 0.5f));
    }
  }
  return {spec.colour.x(), spec.colour.y(), spec.colour.z()};
}

std::uint8_t toByte(float v) { return static_cast<std::uint8_t>(std::lround(clamp01(v) * 255.0f)); }
}  // namespace

float periodicNoise(float x, float y, int period, std::uint32_t seed) {
  const float fx = std::floor(x), fy = std::floor(y);
  const float tx = smooth(x - fx), ty = smooth(y - fy);
  const int p = std::max(1, period);
  auto wrap = [p](int v) { return static_cast<std::uint32_t>(((v % p) + p) % p); };
  const int ix = static_cast<int>(fx), iy = static_cast<int>(fy);
  const float a = hashUnit(wrap(ix), wrap(iy), seed), b = hashUnit(wrap(ix + 1), wrap(iy), seed);
  const float c = hashUnit(wrap(ix), wrap(iy + 1), seed), d = hashUnit(wrap(ix + 1), wrap(iy + 1), seed);
  return (a + (b - a) * tx) + ((c + (d - c) * tx) - (a + (b - a) * tx)) * ty;
}

Texture::Texture(int width, int height, std::vector<std::uint8_t> rgb) { setImage(width, height, std::move(rgb)); }

void Texture::setImage(int width, int height, std::vector<std::uint8_t> rgb) {
  if (!isPowerOfTwo(width) || !isPowerOfTwo(height))
    throw std::invalid_argument("Texture: width and height must be powers of two");
  if (rgb.size() != static_cast<std::size_t>(width) * height * 3)
    throw std::invalid_argument("Texture: rgb must hold width * height * 3 bytes");
  TextureLevel base;
  base.width = width;
  base.height = height;
  base.texels.resize(static_cast<std::size_t>(width) * height);
  for (std::size_t i = 0; i < base.texels.size(); ++i)
    base.texels[i] = rgb[i * 3] | (static_cast<std::uint32_t>(rgb[i * 3 + 1]) << 8) |
                     (static_cast<std::uint32_t>(rgb[i * 3 + 2]) << 16);
  levels_.clear();
  levels_.push_back(std::move(base));
  buildMips();
  ++version_;
}

void Texture::buildMips() {
  while (levels_.back().width > 1 || levels_.back().height > 1) {
    const TextureLevel& src = levels_.back();
    TextureLevel dst;
    dst.width = std::max(1, src.width / 2);
    dst.height = std::max(1, src.height / 2);
    dst.texels.resize(static_cast<std::size_t>(dst.width) * dst.height);
    for (int y = 0; y < dst.height; ++y) {
      for (int x = 0; x < dst.width; ++x) {
        std::uint32_t packed = 0;
        for (int c = 0; c < 3; ++c) {
          int sum = 0, count = 0;
          for (int dy = 0; dy < 2; ++dy) {
            for (int dx = 0; dx < 2; ++dx) {
              const int sx = std::min(src.width - 1, 2 * x + dx), sy = std::min(src.height - 1, 2 * y + dy);
              sum += (src.texels[static_cast<std::size_t>(sy) * src.width + sx] >> (8 * c)) & 0xff;
              ++count;
            }
          }
          packed |= static_cast<std::uint32_t>((sum + count / 2) / count) << (8 * c);
        }
        dst.texels[static_cast<std::size_t>(y) * dst.width + x] = packed;
      }
    }
    levels_.push_back(std::move(dst));
  }
}

Eigen::Vector3f Texture::meanColour() const {
  const std::uint32_t t = levels_.back().texels[0];
  return Eigen::Vector3f(t & 0xff, (t >> 8) & 0xff, (t >> 16) & 0xff) / 255.0f;
}

std::shared_ptr<Texture> makeTexture(const TextureSpec& spec) {
  if (!isPowerOfTwo(spec.size) || spec.size > 2048)
    throw std::invalid_argument("makeTexture: size must be a power of two up to 2048");
  const int n = spec.size;
  std::vector<std::uint8_t> rgb(static_cast<std::size_t>(n) * n * 3);
  for (int y = 0; y < n; ++y) {
    for (int x = 0; x < n; ++x) {
      const Rgb c = texel(spec, x, y);
      std::uint8_t* p = &rgb[(static_cast<std::size_t>(y) * n + x) * 3];
      p[0] = toByte(c.r);
      p[1] = toByte(c.g);
      p[2] = toByte(c.b);
    }
  }
  return std::make_shared<Texture>(n, n, std::move(rgb));
}

namespace {
struct PatternName {
  Pattern pattern;
  const char* name;
};
constexpr PatternName kPatternNames[] = {
    {Pattern::kSolid, "solid"},         {Pattern::kPlaster, "plaster"},   {Pattern::kWoodPlanks, "wood_planks"},
    {Pattern::kWoodGrain, "wood_grain"}, {Pattern::kFabric, "fabric"},     {Pattern::kStripes, "stripes"},
    {Pattern::kChecker, "checker"},     {Pattern::kKeyboard, "keyboard"}, {Pattern::kBookCover, "book_cover"},
    {Pattern::kSky, "sky"},             {Pattern::kPainting, "painting"}, {Pattern::kFoliage, "foliage"},
    {Pattern::kMetal, "metal"},
};
}  // namespace

bool parsePattern(const std::string& name, Pattern* pattern) {
  for (const auto& entry : kPatternNames) {
    if (name == entry.name) {
      *pattern = entry.pattern;
      return true;
    }
  }
  return false;
}

const char* patternName(Pattern pattern) {
  for (const auto& entry : kPatternNames)
    if (entry.pattern == pattern) return entry.name;
  return "unknown";
}

}  // namespace standin
}  // namespace bala
