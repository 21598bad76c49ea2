// The ROS-free heart of frame_capture: cadence + validation + normalisation + counters.
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include <opencv2/core.hpp>

#include "bala/frame_capture/frame_cadence.h"
#include "bala/frame_capture/frame_normalizer.h"

namespace bala {

struct FrameCaptureSettings {
  double period_s = 0.1;  // seconds between kept frames (the paper: one frame per 100 ms)
  NormalizerConfig normalizer;
};

struct FrameCaptureCounters {
  std::uint64_t received = 0;   // images handed to process()
  std::uint64_t published = 0;  // images kept and normalised
  std::uint64_t skipped = 0;    // valid images dropped by the cadence (by design)
  std::array<std::uint64_t, kRejectReasonCount> rejected{};  // by RejectReason
  std::uint64_t rejectedTotal() const;
};

enum class FrameOutcome { kPublished, kSkipped, kRejected };

struct FrameResult {
  FrameOutcome outcome = FrameOutcome::kSkipped;
  RejectReason reason = RejectReason::kCount;  // valid when outcome == kRejected
  std::string detail;                          // human-readable, when rejected
};

class FrameCaptureCore {
 public:
  explicit FrameCaptureCore(const FrameCaptureSettings& config = FrameCaptureSettings());

  // Applies a new configuration; a period change re-anchors the cadence.
  void configure(const FrameCaptureSettings& config);
  const FrameCaptureSettings& config() const { return config_; }

  // Processes one image with header stamp stamp_s. The stamp is checked before the
  // cadence, so a backwards stamp is rejected even if the frame would be skipped.
  // On kPublished, rgb_out holds the normalised frame.
  FrameResult process(const ImageView& image, double stamp_s, cv::Mat* rgb_out);

  // Forgets the last stamp and the cadence grid (after a ROS time jump backwards).
  void resetTime();

  const FrameCaptureCounters& counters() const { return counters_; }

 private:
  FrameCaptureSettings config_;
  FrameCadence cadence_;
  FrameNormalizer normalizer_;
  FrameCaptureCounters counters_;
  bool have_last_stamp_ = false;
  double last_stamp_s_ = 0.0;
};

}  // namespace bala
