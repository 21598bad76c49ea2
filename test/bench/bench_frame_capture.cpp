// Per-frame cost of frame_capture's conversion + crop + resize, 640x400 -> 227x227,
// for each encoding. Prints microseconds (median of many frames) as JSON lines.
// Not a test: run by `make bench`.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <random>
#include <vector>

#include "bala/frame_capture/frame_normalizer.h"

int main(int argc, char** argv) {
  const int iterations = argc > 1 ? std::atoi(argv[1]) : 500;
  const struct { const char* encoding; int bpp; } formats[] = {
      {"bgr8", 3}, {"rgb8", 3}, {"bgra8", 4}, {"rgba8", 4}, {"mono8", 1}, {"yuv422", 2}};
  std::mt19937 rng(1);
  bala::FrameNormalizer normalizer;
  std::printf("{");
  bool first = true;
  for (const auto& f : formats) {
    std::vector<std::uint8_t> bytes(640 * 400 * f.bpp);
    for (auto& b : bytes) b = static_cast<std::uint8_t>(rng());
    bala::ImageView view;
    view.width = 640;
    view.height = 400;
    view.step = 640 * f.bpp;
    view.encoding = f.encoding;
    view.data = bytes.data();
    view.size = bytes.size();
    cv::Mat out;
    bala::RejectReason reason;
    std::string detail;
    std::vector<double> us;
    for (int i = 0; i < iterations + 20; ++i) {
      const auto t0 = std::chrono::steady_clock::now();
      normalizer.normalize(view, &out, &reason, &detail);
      const auto t1 = std::chrono::steady_clock::now();
      if (i >= 20) us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
    }
    std::nth_element(us.begin(), us.begin() + us.size() / 2, us.end());
    std::printf("%s\"frame_capture_%s_us\": %.1f", first ? "" : ", ", f.encoding, us[us.size() / 2]);
    first = false;
  }
  std::printf("}\n");
  return 0;
}
