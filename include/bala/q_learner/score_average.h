// The scores a frame is judged by (doc/decision_rule.md, step 2): the mean of the last `frames`
// frames' raw scores per scene. The history starts over when the number of scenes changes, and
// the learner clears it whenever the Q matrix changes (old scores no longer compare).
#pragma once

#include <cstddef>
#include <deque>
#include <vector>

namespace bala {

class ScoreAverage {
 public:
  explicit ScoreAverage(int frames = 1) : frames_(frames) {}
  // Frames averaged from the next add() on (at least 1).
  void setFrames(int frames) { frames_ = frames; }

  // Appends one frame's raw scores (one per scene) and returns the mean over the history.
  std::vector<float> add(const std::vector<float>& raw);
  void clear() { history_.clear(); }
  std::size_t frames() const { return history_.size(); }  // frames in the history now

 private:
  int frames_;
  std::deque<std::vector<float>> history_;
};

}  // namespace bala
