// Frame cadence by header stamp: keeps one frame per period on a fixed time grid.
// ROS-free; used by the frame_capture nodelet and its gtest.
#pragma once

namespace bala {

class FrameCadence {
 public:
  // period_s: seconds between kept frames (must be > 0).
  explicit FrameCadence(double period_s);

  // Decides for a frame with strictly increasing stamp (seconds) whether to keep it.
  // Kept frames lie on a grid advanced by exactly one period per kept frame, so that
  // stamp jitter does not make the output rate drift (30 Hz in -> 10 Hz out on average).
  // A gap longer than one period re-anchors the grid at the new frame.
  bool keep(double stamp_s);

  // Changes the period; the next frame is kept and re-anchors the grid.
  void setPeriod(double period_s);
  double period() const { return period_; }

  // Forgets the grid (for example after a time jump); the next frame is kept.
  void reset() { anchored_ = false; }

 private:
  double period_;
  double next_due_ = 0.0;
  bool anchored_ = false;
};

}  // namespace bala
