#include "bala/frame_capture/frame_capture_core.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace bala {

std::uint64_t FrameCaptureCounters::rejectedTotal() const {
  std::uint64_t total = 0;
  for (auto count : rejected) total += count;
  return total;
}

std::string settingsProblem(const FrameCaptureSettings& config) {
  std::ostringstream why;
  if (!(config.period_s > 0.0) || !std::isfinite(config.period_s)) {
    why << "period " << config.period_s << " s is not a positive number";
  } else if (!(config.max_future_stamp_s >= kMaxFutureStampMin && config.max_future_stamp_s <= kMaxFutureStampMax)) {
    why << "max_future_stamp " << config.max_future_stamp_s << " s is outside [" << kMaxFutureStampMin << ", "
        << kMaxFutureStampMax << "] s";
  }
  return why.str();
}

namespace {
const FrameCaptureSettings& checked(const FrameCaptureSettings& config) {
  const std::string problem = settingsProblem(config);
  if (!problem.empty()) throw std::invalid_argument("FrameCaptureCore: " + problem);
  return config;
}
}  // namespace

FrameCaptureCore::FrameCaptureCore(const FrameCaptureSettings& config)
    : config_(checked(config)), cadence_(config.period_s), normalizer_(config.normalizer) {}

void FrameCaptureCore::configure(const FrameCaptureSettings& config) {
  checked(config);
  if (config.period_s != config_.period_s) cadence_.setPeriod(config.period_s);
  normalizer_.setConfig(config.normalizer);
  config_ = config;
}

void FrameCaptureCore::resetTime() {
  have_last_stamp_ = false;
  cadence_.reset();
}

FrameResult FrameCaptureCore::process(const ImageView& image, double stamp_s, double now_s, cv::Mat* rgb_out) {
  FrameResult result;
  ++counters_.received;
  auto reject = [&](RejectReason reason, const std::string& detail) {
    ++counters_.rejected[static_cast<int>(reason)];
    result.outcome = FrameOutcome::kRejected;
    result.reason = reason;
    result.detail = detail;
    return result;
  };

  std::string detail;
  RejectReason reason;
  if (!validateImage(image, &reason, &detail)) return reject(reason, detail);
  // Refused before it can become the reference of the backwards check: one frame stamped far
  // ahead would otherwise make every later good frame "not after the previous" one.
  if (now_s > 0.0 && stamp_s - now_s > config_.max_future_stamp_s) {
    std::ostringstream why;
    why.precision(3);
    why << std::fixed << "stamp " << stamp_s << " s is " << stamp_s - now_s << " s ahead of the clock ("
        << now_s << " s; max_future_stamp " << config_.max_future_stamp_s << " s)";
    return reject(RejectReason::kStampFuture, why.str());
  }
  if (have_last_stamp_ && !(stamp_s > last_stamp_s_)) {
    std::ostringstream why;
    why.precision(9);
    why << std::fixed << "stamp " << stamp_s << " s is not after the previous " << last_stamp_s_ << " s";
    return reject(RejectReason::kStampBackwards, why.str());
  }
  have_last_stamp_ = true;
  last_stamp_s_ = stamp_s;

  if (!cadence_.keep(stamp_s)) {
    ++counters_.skipped;
    result.outcome = FrameOutcome::kSkipped;
    return result;
  }
  if (!normalizer_.normalize(image, rgb_out, &reason, &detail)) return reject(reason, detail);
  ++counters_.published;
  result.outcome = FrameOutcome::kPublished;
  return result;
}

}  // namespace bala
