// The ROS-free heart of frame_capture: cadence + validation + normalisation + counters.
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include <opencv2/core.hpp>

#include "bala/frame_capture/frame_cadence.h"
#include "bala/frame_capture/frame_normalizer.h"

namespace bala {

// Bounds of FrameCaptureSettings::max_future_stamp_s, seconds. A frame accepted within the
// tolerance is the reference of the next "stamp went backwards" check, so one frame stamped that
// far ahead can hold the output for up to the tolerance: the upper bound keeps that short.
constexpr double kMaxFutureStampMin = 0.0;
constexpr double kMaxFutureStampMax = 10.0;

struct FrameCaptureSettings {
  double period_s = 0.1;  // seconds between kept frames (the paper: one frame per 100 ms)
  // Seconds a header stamp may lie ahead of the clock (now) before the image is refused as
  // stamp_future: a stamp no clock has reached yet cannot be a camera's. In
  // [kMaxFutureStampMin, kMaxFutureStampMax].
  double max_future_stamp_s = 1.0;
  NormalizerConfig normalizer;
};

// Why a configuration cannot be used ("" when it can): a period that is not positive, a
// max_future_stamp_s outside its bounds (or not finite).
std::string settingsProblem(const FrameCaptureSettings& config);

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
  // Throws std::invalid_argument (naming the values) for a configuration settingsProblem() refuses.
  explicit FrameCaptureCore(const FrameCaptureSettings& config = FrameCaptureSettings());

  // Applies a new configuration; a period change re-anchors the cadence. Throws
  // std::invalid_argument, changing nothing, for a configuration settingsProblem() refuses.
  void configure(const FrameCaptureSettings& config);
  const FrameCaptureSettings& config() const { return config_; }

  // Processes one image with header stamp stamp_s, received at clock time now_s (seconds, the
  // clock the stamps are on: ROS time, simulated or not). The stamp is checked before the
  // cadence, so a bad stamp is rejected even if the frame would be skipped: a stamp more than
  // max_future_stamp_s after now_s is stamp_future, a stamp not after the last accepted one is
  // stamp_backwards. A rejected image changes neither the last stamp nor the cadence, so a
  // frame stamped in the future does not hold back the good frames after it. now_s <= 0 means
  // the clock has not started (simulated time before the first /clock): no future check.
  // On kPublished, rgb_out holds the normalised frame.
  FrameResult process(const ImageView& image, double stamp_s, double now_s, cv::Mat* rgb_out);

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
