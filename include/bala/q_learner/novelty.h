// Novelty score: "this window is none of the scenes I know", in [0, 1].
// Four signals, each in [0, 1], combined as a weighted mean:
//   unknown mass  the share of the window's activation on states that no learned scene
//                 has weight on (open-set: evidence the learned columns cannot explain);
//   low score     1 - the best scene's score (open-set's max-score rejection);
//   instability   the paper's Fig. 9: on an unknown scene the learned scenes' confidence
//                 lines keep crossing. Measured as the rate at which the top scene changes
//                 over the last history_frames frames, relative to flip_rate_ref. A window
//                 sliding from one known scene to another crosses once (a low rate); noise
//                 on a known scene does not cross (its lead is a margin). Per-frame score
//                 jitter is deliberately not counted: word weights are noisy on known scenes
//                 too, and an early version that counted it flagged them as new;
//   far from memory  how far the frame's LSTM verb vector is from every vector the human
//                 confirmed as a learned scene (EpisodicMemory): 0 up to a cosine distance of
//                 memory_near, 1 from memory_far, linear between. Left out of the mean (its
//                 weight too) while there is no vector or nothing remembered.
#pragma once

#include <deque>
#include <vector>

#include "bala/q_learner/q_matrix.h"

namespace bala {

struct NoveltySettings {
  float familiar_level = 0.25f;   // a state whose best Q value reaches this counts as known
  int history_frames = 10;        // frames of score history for the instability signal
  float flip_rate_ref = 0.3f;     // top-scene changes per frame that count as fully unstable
  float weight_unknown = 0.5f;    // weights of the signals (normalised by the sum of those present)
  float weight_low_score = 0.25f;
  float weight_unstable = 0.25f;
  float weight_memory = 1.0f;       // weight of the verb vector's distance from the episodic memory
  float memory_near = 0.1f;        // cosine distance (1 - cos) that still counts as remembered
  float memory_far = 0.3f;         // cosine distance that counts as fully unfamiliar
};

struct NoveltyParts {
  float unknown_mass = 0.0f;
  float low_score = 0.0f;
  float instability = 0.0f;
  float far_from_memory = -1.0f;  // in [0, 1]; -1: no verb vector or nothing remembered
  float memory_distance = -1.0f;  // the cosine distance it maps (-1: none), for tools and logs
  float score = 0.0f;  // the weighted mean of the signals present
};

class NoveltyMonitor {
 public:
  explicit NoveltyMonitor(const NoveltySettings& settings = NoveltySettings()) : settings_(settings) {}
  void configure(const NoveltySettings& settings);

  // Scores one frame and appends its scene scores to the history. memory_distance: the cosine
  // distance of the frame's verb vector to the nearest remembered one (< 0: none).
  NoveltyParts update(const QMatrix& q, const std::vector<ActiveState>& window, const std::vector<float>& scores,
                      float memory_distance = -1.0f);
  // memory_distance -> the "far from memory" signal (-1 for a negative distance).
  float farFromMemory(float memory_distance) const;
  // Forgets the history (after the Q matrix changed: old scores no longer compare).
  void clearHistory() { history_.clear(); }

  // The pieces, exposed for tests.
  float unknownMass(const QMatrix& q, const std::vector<ActiveState>& window) const;
  float instability() const;

 private:
  NoveltySettings settings_;
  std::deque<std::vector<float>> history_;
};

}  // namespace bala
