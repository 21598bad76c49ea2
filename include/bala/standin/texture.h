// Textures for the software renderer: power-of-two RGB images with a mip chain, and the
// procedural generators (wood planks, plaster, wood grain, fabric, ...) that make the
// room's surfaces. Generators are deterministic functions of their spec (seed included).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace bala {
namespace standin {

// One mip level: width x height texels, row-major, each packed R | G << 8 | B << 16
// (one aligned load per texel in the renderer's inner loop).
struct TextureLevel {
  int width = 0;
  int height = 0;
  std::vector<std::uint32_t> texels;
};

class Texture {
 public:
  // rgb is width x height x 3 bytes; width and height must be powers of two (>= 1).
  Texture(int width, int height, std::vector<std::uint8_t> rgb);
  // Replaces the image (same or other power-of-two size) and rebuilds the mip chain.
  void setImage(int width, int height, std::vector<std::uint8_t> rgb);
  int width() const { return levels_[0].width; }
  int height() const { return levels_[0].height; }
  int levelCount() const { return static_cast<int>(levels_.size()); }
  const TextureLevel& level(int index) const { return levels_[index]; }
  // Changes whenever setImage() is called (lets caches notice).
  std::uint64_t version() const { return version_; }
  // Mean colour in 0..1, for quick checks and for flat-shaded far surfaces.
  Eigen::Vector3f meanColour() const;

 private:
  void buildMips();
  std::vector<TextureLevel> levels_;
  std::uint64_t version_ = 0;
};

// The kinds of procedural texture the world uses.
enum class Pattern {
  kSolid,        // flat colour (with optional fine noise)
  kPlaster,      // painted wall: colour with soft large-scale mottling
  kWoodPlanks,   // floor boards along u, staggered joints
  kWoodGrain,    // table top, door, cabinet: grain lines along u
  kFabric,       // woven cloth: fine weave + soft noise
  kStripes,      // rug, clothes: stripes along v with two colours
  kChecker,      // ball panels, tiles
  kKeyboard,     // a grid of key caps on a dark frame
  kBookCover,    // cover colour with a title band
  kSky,          // window view: sky gradient over a tree line (emissive)
  kPainting,     // a framed picture: soft colour blobs
  kFoliage,      // leaves: mottled greens
  kMetal,        // brushed metal: streaks along u
};

// Parses "wood_planks" etc.; returns false for an unknown name.
bool parsePattern(const std::string& name, Pattern* pattern);
const char* patternName(Pattern pattern);

struct TextureSpec {
  Pattern pattern = Pattern::kSolid;
  Eigen::Vector3f colour{0.8f, 0.8f, 0.8f};     // main colour, 0..1
  Eigen::Vector3f colour2{0.3f, 0.3f, 0.3f};    // second colour (stripes, checker, keys, band)
  float contrast = 1.0f;                        // strength of the pattern's variation
  int size = 256;                               // texels per side (power of two)
  std::uint32_t seed = 1;                       // noise seed
};

// Generates the texture described by spec (deterministic).
std::shared_ptr<Texture> makeTexture(const TextureSpec& spec);

// Smooth value noise in [0, 1] on a periodic lattice (period cells per side), used by
// the generators; exposed for tests and for part 2's clothes.
float periodicNoise(float x, float y, int period, std::uint32_t seed);

}  // namespace standin
}  // namespace bala
