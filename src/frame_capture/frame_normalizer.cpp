#include "bala/frame_capture/frame_normalizer.h"

#include <algorithm>
#include <sstream>

#include <opencv2/imgproc.hpp>

namespace bala {

const char* rejectReasonName(RejectReason reason) {
  switch (reason) {
    case RejectReason::kZeroSize: return "zero_size";
    case RejectReason::kStepMismatch: return "step_mismatch";
    case RejectReason::kUnsupportedEncoding: return "unsupported_encoding";
    case RejectReason::kStampBackwards: return "stamp_backwards";
    case RejectReason::kStampFuture: return "stamp_future";
    case RejectReason::kCount: break;
  }
  return "unknown";
}

bool parsePixelFormat(const std::string& encoding, PixelFormat* format) {
  static const std::pair<const char*, PixelFormat> kTable[] = {
      {"rgb8", PixelFormat::kRgb8},   {"bgr8", PixelFormat::kBgr8},
      {"rgba8", PixelFormat::kRgba8}, {"bgra8", PixelFormat::kBgra8},
      {"mono8", PixelFormat::kMono8}, {"yuv422", PixelFormat::kYuv422Uyvy},
      {"yuv422_yuy2", PixelFormat::kYuv422Yuy2},
  };
  for (const auto& entry : kTable) {
    if (encoding == entry.first) {
      *format = entry.second;
      return true;
    }
  }
  return false;
}

int bytesPerPixel(PixelFormat format) {
  switch (format) {
    case PixelFormat::kRgb8:
    case PixelFormat::kBgr8: return 3;
    case PixelFormat::kRgba8:
    case PixelFormat::kBgra8: return 4;
    case PixelFormat::kMono8: return 1;
    case PixelFormat::kYuv422Uyvy:
    case PixelFormat::kYuv422Yuy2: return 2;
  }
  return 0;
}

std::string supportedEncodings() { return "rgb8, bgr8, rgba8, bgra8, mono8, yuv422, yuv422_yuy2"; }

bool validateImage(const ImageView& image, RejectReason* reason, std::string* detail) {
  std::ostringstream why;
  if (image.width == 0 || image.height == 0) {
    why << "image is " << image.width << "x" << image.height;
    *reason = RejectReason::kZeroSize;
    *detail = why.str();
    return false;
  }
  PixelFormat format;
  if (!parsePixelFormat(image.encoding, &format)) {
    why << "encoding '" << image.encoding << "' is not one of " << supportedEncodings();
    *reason = RejectReason::kUnsupportedEncoding;
    *detail = why.str();
    return false;
  }
  const std::uint64_t min_step = static_cast<std::uint64_t>(image.width) * bytesPerPixel(format);
  const std::uint64_t expected = static_cast<std::uint64_t>(image.step) * image.height;
  if (image.step < min_step || expected != image.size || image.data == nullptr) {
    why << "step " << image.step << " x height " << image.height << " = " << expected
        << " bytes, data has " << image.size << " (a row needs at least " << min_step << ")";
    *reason = RejectReason::kStepMismatch;
    *detail = why.str();
    return false;
  }
  if ((format == PixelFormat::kYuv422Uyvy || format == PixelFormat::kYuv422Yuy2) && image.width % 2 != 0) {
    why << "4:2:2 image width " << image.width << " is odd";
    *reason = RejectReason::kStepMismatch;
    *detail = why.str();
    return false;
  }
  return true;
}

cv::Rect centreCropRect(int width, int height, int target_width, int target_height, bool even_columns) {
  // Compare aspects in integers: width/height vs target_width/target_height.
  const long long lhs = static_cast<long long>(width) * target_height;
  const long long rhs = static_cast<long long>(height) * target_width;
  int crop_w = width, crop_h = height;
  if (lhs > rhs) {  // too wide: crop columns
    crop_w = static_cast<int>((static_cast<long long>(height) * target_width + target_height / 2) / target_height);
  } else if (lhs < rhs) {  // too tall: crop rows
    crop_h = static_cast<int>((static_cast<long long>(width) * target_height + target_width / 2) / target_width);
  }
  crop_w = std::max(1, std::min(width, crop_w));
  crop_h = std::max(1, std::min(height, crop_h));
  int x = (width - crop_w) / 2;
  if (even_columns) {  // whole 4:2:2 chroma pairs: even offset and even width
    x &= ~1;
    crop_w = std::max(2, crop_w & ~1);
  }
  const int y = (height - crop_h) / 2;
  return cv::Rect(x, y, crop_w, crop_h);
}

FrameNormalizer::FrameNormalizer(const NormalizerConfig& config) : config_(config) {}

bool FrameNormalizer::normalize(const ImageView& image, cv::Mat* rgb_out, RejectReason* reason,
                                std::string* detail) {
  if (!validateImage(image, reason, detail)) return false;
  PixelFormat format;
  parsePixelFormat(image.encoding, &format);
  const int type = format == PixelFormat::kMono8 ? CV_8UC1
                   : bytesPerPixel(format) == 2  ? CV_8UC2
                   : bytesPerPixel(format) == 3  ? CV_8UC3
                                                 : CV_8UC4;
  // Wraps the buffer without copying; OpenCV only reads it.
  const cv::Mat src(static_cast<int>(image.height), static_cast<int>(image.width), type,
                    const_cast<std::uint8_t*>(image.data), image.step);
  const bool chroma_pairs = format == PixelFormat::kYuv422Uyvy || format == PixelFormat::kYuv422Yuy2;
  // Stretch: the whole image (with even columns for 4:2:2 input), each axis resized on its own.
  const cv::Mat roi = config_.framing == Framing::kStretch
                          ? src(centreCropRect(src.cols, src.rows, src.cols, src.rows, chroma_pairs))
                          : src(centreCropRect(src.cols, src.rows, config_.target_width, config_.target_height,
                                               chroma_pairs));
  const cv::Size target(config_.target_width, config_.target_height);
  const int interp = config_.interpolation == Interpolation::kArea ? cv::INTER_AREA : cv::INTER_LINEAR;

  if (chroma_pairs) {
    // Chroma is shared by pixel pairs: convert at full resolution, then resize.
    cv::cvtColor(roi, scratch_, format == PixelFormat::kYuv422Uyvy ? cv::COLOR_YUV2RGB_UYVY : cv::COLOR_YUV2RGB_YUY2);
    cv::resize(scratch_, *rgb_out, target, 0, 0, interp);
    return true;
  }
  // Per-pixel formats: resize first (fewer pixels to convert), then reorder channels.
  if (format == PixelFormat::kRgb8) {
    cv::resize(roi, *rgb_out, target, 0, 0, interp);
    return true;
  }
  cv::resize(roi, scratch_, target, 0, 0, interp);
  switch (format) {
    case PixelFormat::kBgr8: cv::cvtColor(scratch_, *rgb_out, cv::COLOR_BGR2RGB); break;
    case PixelFormat::kRgba8: cv::cvtColor(scratch_, *rgb_out, cv::COLOR_RGBA2RGB); break;
    case PixelFormat::kBgra8: cv::cvtColor(scratch_, *rgb_out, cv::COLOR_BGRA2RGB); break;
    case PixelFormat::kMono8: cv::cvtColor(scratch_, *rgb_out, cv::COLOR_GRAY2RGB); break;
    default: break;
  }
  return true;
}

}  // namespace bala
