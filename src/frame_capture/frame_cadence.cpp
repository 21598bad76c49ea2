#include "bala/frame_capture/frame_cadence.h"

#include <stdexcept>

namespace bala {

FrameCadence::FrameCadence(double period_s) { setPeriod(period_s); }

void FrameCadence::setPeriod(double period_s) {
  if (!(period_s > 0.0)) throw std::invalid_argument("FrameCadence: period must be > 0");
  period_ = period_s;
  anchored_ = false;
}

bool FrameCadence::keep(double stamp_s) {
  if (!anchored_) {
    anchored_ = true;
    next_due_ = stamp_s + period_;
    return true;
  }
  if (stamp_s < next_due_) return false;
  // Advance on the grid; re-anchor after a gap so that a stall is not followed by a burst.
  next_due_ += period_;
  if (stamp_s >= next_due_) next_due_ = stamp_s + period_;
  return true;
}

}  // namespace bala
