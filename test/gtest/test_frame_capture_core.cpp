// gtest of the ROS-free frame_capture core: cadence, encodings, geometry, bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "bala/frame_capture/frame_capture_core.h"

using namespace bala;

namespace {

struct OwnedImage {
  std::vector<std::uint8_t> bytes;
  ImageView view;
};

// A width x height image whose every pixel is the given bytes (bytes per pixel = pixel.size()).
OwnedImage uniformImage(int width, int height, const std::string& encoding, const std::vector<std::uint8_t>& pixel,
                        int row_padding = 0) {
  OwnedImage img;
  const int step = width * static_cast<int>(pixel.size()) + row_padding;
  img.bytes.assign(static_cast<size_t>(step) * height, 0);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      for (size_t c = 0; c < pixel.size(); ++c) img.bytes[y * step + x * pixel.size() + c] = pixel[c];
  img.view.width = width;
  img.view.height = height;
  img.view.step = step;
  img.view.encoding = encoding;
  img.view.data = img.bytes.data();
  img.view.size = img.bytes.size();
  return img;
}

void expectAllPixels(const cv::Mat& rgb, int r, int g, int b, int tolerance = 0) {
  ASSERT_EQ(rgb.type(), CV_8UC3);
  for (int y = 0; y < rgb.rows; ++y)
    for (int x = 0; x < rgb.cols; ++x) {
      const cv::Vec3b px = rgb.at<cv::Vec3b>(y, x);
      ASSERT_NEAR(px[0], r, tolerance) << "at " << x << "," << y;
      ASSERT_NEAR(px[1], g, tolerance) << "at " << x << "," << y;
      ASSERT_NEAR(px[2], b, tolerance) << "at " << x << "," << y;
    }
}

cv::Mat normalizeOrFail(const ImageView& view, int w = 227, int h = 227) {
  NormalizerConfig config;
  config.target_width = w;
  config.target_height = h;
  FrameNormalizer normalizer(config);
  cv::Mat out;
  RejectReason reason;
  std::string detail;
  EXPECT_TRUE(normalizer.normalize(view, &out, &reason, &detail)) << detail;
  return out;
}

}  // namespace

// ------------------------------------------------------------------ cadence

TEST(FrameCadence, ThirtyHertzInTenHertzOut) {
  FrameCadence cadence(0.1);
  int kept = 0;
  const int frames = 30 * 60;  // one minute at 30 Hz
  for (int i = 0; i < frames; ++i) kept += cadence.keep(100.0 + i / 30.0);
  EXPECT_NEAR(kept, 600, 1);
}

TEST(FrameCadence, JitteredStampsKeepTheAverageRate) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> jitter(-0.008, 0.008);  // +-8 ms on a 33 ms period
  FrameCadence cadence(0.1);
  std::vector<double> kept;
  for (int i = 0; i < 30 * 60; ++i) {
    const double stamp = 5.0 + i / 30.0 + jitter(rng);
    if (cadence.keep(stamp)) kept.push_back(stamp);
  }
  EXPECT_NEAR(static_cast<double>(kept.size()), 600.0, 3.0);
  for (size_t i = 1; i < kept.size(); ++i) {
    const double gap = kept[i] - kept[i - 1];
    EXPECT_GT(gap, 0.05) << "kept frames too close at " << i;
    EXPECT_LT(gap, 0.15) << "kept frames too far apart at " << i;
  }
}

TEST(FrameCadence, GapReanchorsInsteadOfBursting) {
  FrameCadence cadence(0.1);
  EXPECT_TRUE(cadence.keep(0.0));
  EXPECT_TRUE(cadence.keep(5.0));   // after a 5 s stall
  EXPECT_FALSE(cadence.keep(5.05));  // no burst of catch-up frames
  EXPECT_TRUE(cadence.keep(5.1));
}

TEST(FrameCadence, UsesStampsNotCallCount) {
  FrameCadence cadence(0.1);
  // Frames delivered in a burst (arrival time irrelevant) but stamped 10 ms apart.
  int kept = 0;
  for (int i = 0; i < 100; ++i) kept += cadence.keep(i * 0.01);
  EXPECT_EQ(kept, 10);
}

TEST(FrameCadence, RejectsNonPositivePeriod) {
  EXPECT_THROW(FrameCadence(0.0), std::invalid_argument);
  EXPECT_THROW(FrameCadence(-1.0), std::invalid_argument);
}

// ------------------------------------------------------------------ encodings

TEST(FrameNormalizer, Rgb8PassesThrough) {
  auto img = uniformImage(64, 40, "rgb8", {10, 20, 30});
  expectAllPixels(normalizeOrFail(img.view, 32, 32), 10, 20, 30);
}

TEST(FrameNormalizer, Bgr8IsSwapped) {
  auto img = uniformImage(64, 40, "bgr8", {30, 20, 10});
  expectAllPixels(normalizeOrFail(img.view, 32, 32), 10, 20, 30);
}

TEST(FrameNormalizer, Rgba8DropsAlpha) {
  auto img = uniformImage(64, 40, "rgba8", {10, 20, 30, 7});
  expectAllPixels(normalizeOrFail(img.view, 32, 32), 10, 20, 30);
}

TEST(FrameNormalizer, Bgra8IsSwappedAndDropsAlpha) {
  auto img = uniformImage(64, 40, "bgra8", {30, 20, 10, 200});
  expectAllPixels(normalizeOrFail(img.view, 32, 32), 10, 20, 30);
}

TEST(FrameNormalizer, Mono8BecomesGrey) {
  auto img = uniformImage(64, 40, "mono8", {77});
  expectAllPixels(normalizeOrFail(img.view, 32, 32), 77, 77, 77);
}

TEST(FrameNormalizer, Yuv422UyvyGivesBt601Rgb) {
  // BT.601 video range (Y 16..235), as cameras and OpenCV use it:
  // grey Y = 100, U = V = 128 -> (100 - 16) * 255 / 219 = 97.8 -> (98, 98, 98).
  auto grey = uniformImage(64, 40, "yuv422", {128, 100, 128, 100});
  expectAllPixels(normalizeOrFail(grey.view, 32, 32), 98, 98, 98, 1);
  // Y = 235 is white, Y = 16 black.
  auto white = uniformImage(64, 40, "yuv422", {128, 235, 128, 235});
  expectAllPixels(normalizeOrFail(white.view, 32, 32), 255, 255, 255, 1);
  auto black = uniformImage(64, 40, "yuv422", {128, 16, 128, 16});
  expectAllPixels(normalizeOrFail(black.view, 32, 32), 0, 0, 0, 1);
  // Saturated red in BT.601 video range: Y=81, U=90, V=240 -> about (255, 0, 0).
  auto red = uniformImage(64, 40, "yuv422", {90, 81, 240, 81});
  const cv::Mat out = normalizeOrFail(red.view, 32, 32);
  const cv::Vec3b px = out.at<cv::Vec3b>(5, 5);
  EXPECT_GT(px[0], 230);
  EXPECT_LT(px[1], 25);
  EXPECT_LT(px[2], 25);
}

TEST(FrameNormalizer, Yuv422Yuy2OrderIsRespected) {
  auto red = uniformImage(64, 40, "yuv422_yuy2", {81, 90, 81, 240});
  const cv::Vec3b px = normalizeOrFail(red.view, 32, 32).at<cv::Vec3b>(3, 3);
  EXPECT_GT(px[0], 230);
  EXPECT_LT(px[1], 25);
  EXPECT_LT(px[2], 25);
}

TEST(FrameNormalizer, RowPaddingIsHonoured) {
  auto img = uniformImage(50, 30, "bgr8", {1, 2, 3}, /*row_padding=*/14);
  expectAllPixels(normalizeOrFail(img.view, 30, 30), 3, 2, 1);
}

// ------------------------------------------------------------------ geometry

TEST(CentreCrop, WideImageLosesColumnsEqually) {
  const cv::Rect r = centreCropRect(640, 400, 227, 227);
  EXPECT_EQ(r, cv::Rect(120, 0, 400, 400));
}

TEST(CentreCrop, TallImageLosesRowsEqually) {
  const cv::Rect r = centreCropRect(300, 500, 227, 227);
  EXPECT_EQ(r, cv::Rect(0, 100, 300, 300));
}

TEST(CentreCrop, MatchingAspectIsUntouched) {
  EXPECT_EQ(centreCropRect(454, 454, 227, 227), cv::Rect(0, 0, 454, 454));
  EXPECT_EQ(centreCropRect(640, 400, 320, 200), cv::Rect(0, 0, 640, 400));
}

TEST(CentreCrop, EvenColumnsForChromaPairs) {
  const cv::Rect r = centreCropRect(641, 400, 227, 227, true);
  EXPECT_EQ(r.x % 2, 0);
  EXPECT_EQ(r.width % 2, 0);
}

TEST(FrameNormalizer, CropKeepsTheCentreAndDropsTheSides) {
  // 640x400 image: left 120 columns red, right 120 blue, centre 400 green.
  OwnedImage img = uniformImage(640, 400, "rgb8", {0, 255, 0});
  for (int y = 0; y < 400; ++y)
    for (int x = 0; x < 640; ++x) {
      std::uint8_t* px = &img.bytes[(y * 640 + x) * 3];
      if (x < 120) { px[0] = 255; px[1] = 0; px[2] = 0; }
      if (x >= 520) { px[0] = 0; px[1] = 0; px[2] = 255; }
    }
  const cv::Mat out = normalizeOrFail(img.view);
  ASSERT_EQ(out.cols, 227);
  ASSERT_EQ(out.rows, 227);
  expectAllPixels(out, 0, 255, 0);
}

TEST(FrameNormalizer, StretchKeepsTheWholeViewResizingEachAxis) {
  // The same 640x400 image (left 120 columns red, right 120 blue, centre green), stretched:
  // the sides stay, scaled by 227/640 horizontally (120 px -> about 42.6 px).
  OwnedImage img = uniformImage(640, 400, "rgb8", {0, 255, 0});
  for (int y = 0; y < 400; ++y)
    for (int x = 0; x < 640; ++x) {
      std::uint8_t* px = &img.bytes[(y * 640 + x) * 3];
      if (x < 120) { px[0] = 255; px[1] = 0; px[2] = 0; }
      if (x >= 520) { px[0] = 0; px[1] = 0; px[2] = 255; }
    }
  NormalizerConfig config;
  config.framing = Framing::kStretch;
  FrameNormalizer normalizer(config);
  cv::Mat out;
  RejectReason reason;
  std::string detail;
  ASSERT_TRUE(normalizer.normalize(img.view, &out, &reason, &detail)) << detail;
  ASSERT_EQ(out.cols, 227);
  ASSERT_EQ(out.rows, 227);
  for (int y : {0, 113, 226}) {
    EXPECT_EQ(out.at<cv::Vec3b>(y, 0), cv::Vec3b(255, 0, 0));
    EXPECT_EQ(out.at<cv::Vec3b>(y, 41), cv::Vec3b(255, 0, 0));
    EXPECT_EQ(out.at<cv::Vec3b>(y, 113), cv::Vec3b(0, 255, 0));
    EXPECT_EQ(out.at<cv::Vec3b>(y, 185), cv::Vec3b(0, 0, 255));
    EXPECT_EQ(out.at<cv::Vec3b>(y, 226), cv::Vec3b(0, 0, 255));
  }
}

TEST(FrameNormalizer, ResizeMapsAQuadrantToAQuadrant) {
  // 400x400: top-left quadrant white, the rest black -> 227x227 with the same split (+-1 px).
  OwnedImage img = uniformImage(400, 400, "mono8", {0});
  for (int y = 0; y < 200; ++y)
    for (int x = 0; x < 200; ++x) img.bytes[y * 400 + x] = 255;
  const cv::Mat out = normalizeOrFail(img.view);
  EXPECT_EQ(out.at<cv::Vec3b>(10, 10)[0], 255);
  EXPECT_EQ(out.at<cv::Vec3b>(111, 111)[0], 255);
  EXPECT_EQ(out.at<cv::Vec3b>(115, 115)[0], 0);
  EXPECT_EQ(out.at<cv::Vec3b>(10, 200)[0], 0);
}

// ------------------------------------------------------------------ bad input

namespace {
// now < 0: the image arrives at its stamp's time.
FrameResult processOnce(FrameCaptureCore& core, const ImageView& view, double stamp, double now = -1.0) {
  cv::Mat out;
  return core.process(view, stamp, now < 0.0 ? stamp : now, &out);
}
}  // namespace

TEST(FrameCaptureCore, RejectsZeroSize) {
  FrameCaptureCore core;
  auto img = uniformImage(8, 8, "rgb8", {1, 2, 3});
  img.view.width = 0;
  const FrameResult r = processOnce(core, img.view, 1.0);
  EXPECT_EQ(r.outcome, FrameOutcome::kRejected);
  EXPECT_EQ(r.reason, RejectReason::kZeroSize);
  EXPECT_NE(r.detail.find("0x8"), std::string::npos) << r.detail;
}

TEST(FrameCaptureCore, RejectsStepTimesHeightNotMatchingData) {
  FrameCaptureCore core;
  auto img = uniformImage(8, 8, "rgb8", {1, 2, 3});
  img.view.size -= 1;
  EXPECT_EQ(processOnce(core, img.view, 1.0).reason, RejectReason::kStepMismatch);
  auto narrow = uniformImage(8, 8, "rgb8", {1, 2, 3});
  narrow.view.step = 20;  // < 8 * 3
  narrow.view.size = 160;
  EXPECT_EQ(processOnce(core, narrow.view, 2.0).reason, RejectReason::kStepMismatch);
}

TEST(FrameCaptureCore, RejectsUnsupportedEncoding) {
  FrameCaptureCore core;
  auto img = uniformImage(8, 8, "rgb8", {1, 2, 3});
  img.view.encoding = "32FC1";
  const FrameResult r = processOnce(core, img.view, 1.0);
  EXPECT_EQ(r.reason, RejectReason::kUnsupportedEncoding);
  EXPECT_NE(r.detail.find("32FC1"), std::string::npos);
}

TEST(FrameCaptureCore, RejectsStampGoingBackwards) {
  FrameCaptureCore core;
  auto img = uniformImage(16, 16, "rgb8", {1, 2, 3});
  EXPECT_EQ(processOnce(core, img.view, 10.0).outcome, FrameOutcome::kPublished);
  EXPECT_EQ(processOnce(core, img.view, 9.0).reason, RejectReason::kStampBackwards);
  EXPECT_EQ(processOnce(core, img.view, 10.0).reason, RejectReason::kStampBackwards);  // a repeat
  EXPECT_EQ(processOnce(core, img.view, 10.2).outcome, FrameOutcome::kPublished);
  core.resetTime();
  EXPECT_EQ(processOnce(core, img.view, 1.0).outcome, FrameOutcome::kPublished);
}

TEST(FrameCaptureCore, FutureStampIsRefusedAndDoesNotHoldBackLaterFrames) {
  FrameCaptureCore core;  // max_future_stamp 1 s
  auto img = uniformImage(16, 16, "rgb8", {1, 2, 3});
  double t = 1000.0;
  EXPECT_EQ(processOnce(core, img.view, t).outcome, FrameOutcome::kPublished);
  // One image stamped 4e9 s (year 2096) arriving now.
  const FrameResult bad = processOnce(core, img.view, 4e9, t + 0.01);
  EXPECT_EQ(bad.outcome, FrameOutcome::kRejected);
  EXPECT_EQ(bad.reason, RejectReason::kStampFuture);
  EXPECT_NE(bad.detail.find("ahead of the clock"), std::string::npos) << bad.detail;
  EXPECT_NE(bad.detail.find("max_future_stamp 1.000"), std::string::npos) << bad.detail;
  // The good frames after it flow at once: 50 frames at 30 Hz, one kept per 0.1 s.
  int published = 0;
  for (int i = 1; i <= 50; ++i) {
    const FrameResult r = processOnce(core, img.view, t + i / 30.0);
    EXPECT_NE(r.outcome, FrameOutcome::kRejected) << "frame " << i << ": " << r.detail;
    published += r.outcome == FrameOutcome::kPublished;
  }
  EXPECT_NEAR(published, 17, 1);
  const FrameCaptureCounters& c = core.counters();
  EXPECT_EQ(c.rejected[static_cast<int>(RejectReason::kStampFuture)], 1u);
  EXPECT_EQ(c.rejected[static_cast<int>(RejectReason::kStampBackwards)], 0u);
  EXPECT_EQ(c.rejectedTotal(), 1u);
}

TEST(FrameCaptureCore, FutureToleranceIsMaxFutureStamp) {
  FrameCaptureSettings config;
  config.max_future_stamp_s = 0.5;
  FrameCaptureCore core(config);
  auto img = uniformImage(16, 16, "rgb8", {1, 2, 3});
  EXPECT_EQ(processOnce(core, img.view, 10.6, 10.0).reason, RejectReason::kStampFuture);
  EXPECT_EQ(processOnce(core, img.view, 10.5, 10.0).outcome, FrameOutcome::kPublished);  // at the tolerance
  config.max_future_stamp_s = 0.0;
  core.configure(config);
  EXPECT_EQ(processOnce(core, img.view, 20.001, 20.0).reason, RejectReason::kStampFuture);
  EXPECT_EQ(processOnce(core, img.view, 20.0, 20.0).outcome, FrameOutcome::kPublished);
  // A stamp in the past is no future stamp (only the backwards check applies).
  EXPECT_EQ(processOnce(core, img.view, 20.5, 30.0).outcome, FrameOutcome::kPublished);
}

TEST(FrameCaptureCore, NoFutureCheckBeforeTheClockStarts) {
  // Simulated time before the first /clock: ROS time is 0, so no stamp can be judged.
  FrameCaptureCore core;
  auto img = uniformImage(16, 16, "rgb8", {1, 2, 3});
  EXPECT_EQ(processOnce(core, img.view, 1.7e9, 0.0).outcome, FrameOutcome::kPublished);
}

TEST(FrameCaptureCore, MaxFutureStampIsBounded) {
  FrameCaptureSettings config;
  EXPECT_EQ(settingsProblem(config), "");
  EXPECT_DOUBLE_EQ(config.max_future_stamp_s, 1.0);
  for (double ok : {kMaxFutureStampMin, 0.25, kMaxFutureStampMax}) {
    config.max_future_stamp_s = ok;
    EXPECT_EQ(settingsProblem(config), "") << ok;
  }
  FrameCaptureCore core;
  for (double bad : {-0.1, kMaxFutureStampMax + 0.1, 1e9, std::nan(""), HUGE_VAL}) {
    config.max_future_stamp_s = bad;
    const std::string problem = settingsProblem(config);
    EXPECT_NE(problem.find("max_future_stamp"), std::string::npos) << bad << ": " << problem;
    EXPECT_THROW(FrameCaptureCore{config}, std::invalid_argument) << bad;
    EXPECT_THROW(core.configure(config), std::invalid_argument) << bad;
    EXPECT_DOUBLE_EQ(core.config().max_future_stamp_s, 1.0) << "a refused configuration changed the core";
  }
  config.max_future_stamp_s = 1.0;
  config.period_s = 0.0;
  EXPECT_NE(settingsProblem(config).find("period"), std::string::npos);
}

TEST(FrameCaptureCore, CountsEachReasonAndKeepsGoodFramesFlowing) {
  FrameCaptureCore core;
  auto good = uniformImage(64, 40, "bgr8", {1, 2, 3});
  auto bad = uniformImage(64, 40, "bgr8", {1, 2, 3});
  bad.view.encoding = "bayer_rggb8";
  double t = 0.0;
  for (int i = 0; i < 90; ++i, t += 1.0 / 30.0) {
    processOnce(core, good.view, t);
    if (i % 3 == 0) processOnce(core, bad.view, t + 0.001);
  }
  const FrameCaptureCounters& c = core.counters();
  EXPECT_EQ(c.received, 120u);
  EXPECT_EQ(c.rejected[static_cast<int>(RejectReason::kUnsupportedEncoding)], 30u);
  EXPECT_EQ(c.rejectedTotal(), 30u);
  EXPECT_NEAR(static_cast<double>(c.published), 30.0, 1.0);
  EXPECT_EQ(c.published + c.skipped + c.rejectedTotal(), c.received);
}

TEST(FrameCaptureCore, ReconfigureChangesPeriodAndSize) {
  FrameCaptureCore core;
  auto img = uniformImage(64, 40, "rgb8", {5, 6, 7});
  FrameCaptureSettings config;
  config.period_s = 0.5;
  config.normalizer.target_width = 20;
  config.normalizer.target_height = 10;
  core.configure(config);
  int published = 0;
  cv::Mat out;
  for (int i = 0; i < 60; ++i) {
    if (core.process(img.view, i / 30.0, i / 30.0, &out).outcome == FrameOutcome::kPublished) {
      ++published;
      EXPECT_EQ(out.cols, 20);
      EXPECT_EQ(out.rows, 10);
    }
  }
  EXPECT_EQ(published, 4);  // 2 s at one frame per 0.5 s
}

TEST(RejectReasons, HaveStableNames) {
  EXPECT_STREQ(rejectReasonName(RejectReason::kZeroSize), "zero_size");
  EXPECT_STREQ(rejectReasonName(RejectReason::kStepMismatch), "step_mismatch");
  EXPECT_STREQ(rejectReasonName(RejectReason::kUnsupportedEncoding), "unsupported_encoding");
  EXPECT_STREQ(rejectReasonName(RejectReason::kStampBackwards), "stamp_backwards");
  EXPECT_STREQ(rejectReasonName(RejectReason::kStampFuture), "stamp_future");
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
