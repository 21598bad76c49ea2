// Captions for a clip, MSVD-like ("a man is wiping the table", "someone cleans a desk with a
// cloth"): the scene's templates with its synonym slots filled at random, and a subject
// phrase that fits the person's appearance. Deterministic in (scene, variant, seed, body).
// The offline exporter stores them in each clip's meta.json (doc/corpus_format.md), where the
// Python side (knowledge graph, pretraining vocabularies) reads them; `person_scenes
// captions SCENE SEED` prints the same captions as JSON.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "bala/person/body_model.h"
#include "bala/person/scene_spec.h"

namespace bala {
namespace person {

// A basic colour word for a colour ("red", "dark blue", "grey", ...).
std::string colourName(const Colour& colour);

class CaptionGenerator {
 public:
  explicit CaptionGenerator(const SceneLibrary& library) : library_(library) {}
  // Up to `count` distinct captions (fewer only if the templates cannot make that many).
  std::vector<std::string> captions(const SceneSpec& scene, const std::string& variant, const BodyParams& body,
                                    std::uint32_t seed, int count) const;
  std::vector<std::string> captions(const SceneSpec& scene, const std::string& variant, const BodyParams& body,
                                    std::uint32_t seed) const {
    return captions(scene, variant, body, seed, library_.captionsPerClip());
  }

 private:
  const SceneLibrary& library_;
};

}  // namespace person
}  // namespace bala
