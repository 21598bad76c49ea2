// Image validation and normalisation for frame_capture: any supported camera encoding
// in, an RGB image of the target size out (centre crop to the target aspect or the whole
// view stretched, then resize). ROS-free: it sees a plain view of the image buffer.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>

#include <opencv2/core.hpp>

namespace bala {

// Why an input image was rejected. kCount is the number of reasons.
enum class RejectReason : int {
  kZeroSize = 0,         // width or height is zero
  kStepMismatch,         // step * height differs from the data length, or step < width * bytes per pixel
  kUnsupportedEncoding,  // encoding is not one of supportedEncodings()
  kStampBackwards,       // header stamp not later than the previous frame's
  kStampFuture,          // header stamp further ahead of the clock than FrameCaptureSettings::max_future_stamp_s
  kCount
};
constexpr int kRejectReasonCount = static_cast<int>(RejectReason::kCount);

// Stable, machine-readable names ("zero_size", "step_mismatch", ...).
const char* rejectReasonName(RejectReason reason);

// Pixel layouts frame_capture accepts (sensor_msgs/image_encodings names).
enum class PixelFormat { kRgb8, kBgr8, kRgba8, kBgra8, kMono8, kYuv422Uyvy, kYuv422Yuy2 };

// Parses a sensor_msgs encoding string; returns false for an unsupported one.
// "yuv422" is UYVY (as in sensor_msgs), "yuv422_yuy2" is YUYV.
bool parsePixelFormat(const std::string& encoding, PixelFormat* format);
int bytesPerPixel(PixelFormat format);
// Comma-separated list of accepted encodings, for messages.
std::string supportedEncodings();

// A non-owning view of an image buffer, as a sensor_msgs/Image carries it.
struct ImageView {
  std::uint32_t width = 0;
  std::uint32_t height = 0;
  std::uint32_t step = 0;  // bytes per row
  std::string encoding;
  const std::uint8_t* data = nullptr;
  std::size_t size = 0;  // bytes in data
};

// Checks geometry and encoding. On failure returns false and sets reason and a
// human-readable detail naming the offending values.
bool validateImage(const ImageView& image, RejectReason* reason, std::string* detail);

// The centred region of a width x height image that has the target aspect ratio.
// With even_columns (4:2:2 input) the x offset and width are even, so that chroma
// pairs are not split.
cv::Rect centreCropRect(int width, int height, int target_width, int target_height,
                        bool even_columns = false);

enum class Interpolation { kArea, kLinear };

// How the camera image becomes the target's aspect: kCentreCrop keeps the pixels square and
// loses the sides; kStretch keeps the whole field of view and resizes each axis on its own
// (the stand-in exporter's framing, which the shipped models were trained on).
enum class Framing { kCentreCrop, kStretch };

struct NormalizerConfig {
  int target_width = 227;
  int target_height = 227;
  Interpolation interpolation = Interpolation::kArea;
  Framing framing = Framing::kCentreCrop;
};

class FrameNormalizer {
 public:
  explicit FrameNormalizer(const NormalizerConfig& config = NormalizerConfig());
  void setConfig(const NormalizerConfig& config) { config_ = config; }
  const NormalizerConfig& config() const { return config_; }

  // Converts a validated image to RGB (CV_8UC3), framed (centre-cropped or stretched, see
  // Framing) and resized to the target size. Returns false (with detail) if the image does not validate.
  bool normalize(const ImageView& image, cv::Mat* rgb_out, RejectReason* reason,
                 std::string* detail);

 private:
  NormalizerConfig config_;
  cv::Mat scratch_;  // reused between frames to avoid allocations on the hot path
};

}  // namespace bala
