// Input validation for q_learner: scene names, word windows, transfer priors.
// Every check returns false with a reason a person can act on; nothing is changed by a check.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace bala {

constexpr std::size_t kMaxSceneNameLength = 64;

// A scene name: 1..64 characters from [a-z0-9_ ], not starting or ending with a space.
bool validateSceneName(const std::string& name, std::string* reason);

// The states of one SceneWords message (parallel arrays) and its window stamps, in seconds.
struct WordsFrame {
  std::vector<std::uint32_t> ids;
  std::vector<std::uint8_t> kinds;  // 0 noun, 1 verb, 2 associated
  std::vector<float> weights;       // activation in [0, 1]
  double window_start_s = 0.0;
  double window_end_s = 0.0;
  std::vector<float> verb_vector;   // the LSTM verb vector of the newest frame (empty: none came)
};

constexpr std::size_t kMaxVerbVectorLength = 65536;

constexpr std::uint8_t kKindNoun = 0;
constexpr std::uint8_t kKindVerb = 1;
constexpr std::uint8_t kKindAssociated = 2;

// A verb vector (non-empty): finite, not all zero and at most kMaxVerbVectorLength long.
bool validateVerbVector(const std::vector<float>& verb_vector, std::string* reason);

// Parallel arrays of equal length, kinds known, weights finite and in [0, 1], stamps finite
// and ordered (window_start <= window_end), a verb vector (if any) finite, not all zero and at
// most kMaxVerbVectorLength long.
bool validateWordsFrame(const WordsFrame& frame, std::string* reason);

// Transfer priors for a new scene: (state id, weight) with weight finite and in [0, 1].
using TransferPriors = std::vector<std::pair<std::uint32_t, float>>;
bool validatePriors(const TransferPriors& priors, std::string* reason);

// The node's private parameter keys that no setting or node parameter answers to (a misspelt
// key would otherwise be ignored and its default used without a word): `names` are full
// parameter names as the parameter server lists them, `ns` the node's private namespace
// ("/bala/q_learner"), `known` the first key below it that may be set. Sorted, each once.
std::vector<std::string> unknownParameters(const std::vector<std::string>& names, const std::string& ns,
                                           const std::vector<std::string>& known);

}  // namespace bala
