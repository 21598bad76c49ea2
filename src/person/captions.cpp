#include "bala/person/captions.h"

#include <algorithm>
#include <regex>
#include <set>

#include "bala/person/rng.h"

namespace bala {
namespace person {

std::string colourName(const Colour& c) {
  double h, s, v;
  colourToHsv(c, &h, &s, &v);
  if (v < 0.18) return "black";
  if (s < 0.18) return v > 0.8 ? "white" : "grey";
  const double deg = h * 360.0;
  std::string name;
  if (deg < 15 || deg >= 340) {
    name = "red";
  } else if (deg < 40) {
    name = (v < 0.55) ? "brown" : "orange";
  } else if (deg < 70) {
    name = (v < 0.5) ? "brown" : "yellow";
  } else if (deg < 165) {
    name = "green";
  } else if (deg < 255) {
    name = "blue";
  } else if (deg < 290) {
    name = "purple";
  } else {
    name = "pink";
  }
  if (name != "brown" && v < 0.4) name = "dark " + name;
  return name;
}

namespace {

const std::string& pick(Rng& rng, const std::vector<std::string>& words) { return words[rng.below(words.size())]; }

// with_appearance: the template goes on with " is ...", where "a man in a red shirt is
// wiping" still reads (and tags) well.
std::string subjectPhrase(Rng& rng, const SubjectWords& words, const BodyParams& body, bool with_appearance) {
  // Mostly gendered by appearance (as people write captions), sometimes neutral.
  const bool feminine = body.presentation == Presentation::Feminine;
  std::vector<std::string> gendered = feminine ? words.feminine : words.masculine;
  if (body.height < words.young_below_m) {
    const auto& young = feminine ? words.young_feminine : words.young_masculine;
    gendered.insert(gendered.end(), young.begin(), young.end());
  }
  std::string subject = rng.bernoulli(0.7) ? pick(rng, gendered) : pick(rng, words.neutral);
  const double extra = rng.uniform();
  if (!with_appearance) return subject;
  if (extra < 0.3) {
    subject += " in a " + colourName(body.shirt) + (rng.bernoulli(0.5) ? " shirt" : " top");
  } else if (extra < 0.4 && body.long_hair) {
    subject += " with long hair";
  }
  return subject;
}

// "a apple" -> "an apple", "an green apple" -> "a green apple".
std::string fixArticles(const std::string& text) {
  static const std::regex kA("\\ba ([aeiou])");
  static const std::regex kAn("\\ban ([b-df-hj-np-tv-z])");
  return std::regex_replace(std::regex_replace(text, kA, "an $1"), kAn, "a $1");
}

}  // namespace

std::vector<std::string> CaptionGenerator::captions(const SceneSpec& scene, const std::string& variant,
                                                    const BodyParams& body, std::uint32_t seed, int count) const {
  const CaptionSpec* spec = &scene.captions;
  for (const SceneVariant& v : scene.variants)
    if (v.name == variant && !v.captions.empty()) spec = &v.captions;
  std::vector<std::string> out;
  if (spec->empty() || count <= 0) return out;
  Rng rng(seed, "captions:" + scene.name + ":" + variant);
  std::set<std::string> seen;
  static const std::regex kSlot("\\{([a-z_0-9]+)\\}");
  for (int attempt = 0; attempt < 60 * count && static_cast<int>(out.size()) < count; ++attempt) {
    const std::string& templ = pick(rng, spec->templates);
    std::string text;
    size_t last = 0;
    for (std::sregex_iterator it(templ.begin(), templ.end(), kSlot), end; it != end; ++it) {
      text += templ.substr(last, it->position() - last);
      const std::string slot = (*it)[1];
      const bool before_is = templ.compare(it->position() + it->length(), 4, " is ") == 0;
      text += slot == "subject" ? subjectPhrase(rng, library_.subjects(), body, before_is) : pick(rng, spec->slots.at(slot));
      last = it->position() + it->length();
    }
    text += templ.substr(last);
    text = fixArticles(text);
    if (seen.insert(text).second) out.push_back(text);
  }
  return out;
}

}  // namespace person
}  // namespace bala
