#include "bala/ros/frame_capture_nodelet.h"

#include <chrono>
#include <cstring>

#include <pluginlib/class_list_macros.hpp>

#include "bala/FrameCaptureStats.h"

namespace bala {

namespace {
ImageView viewOf(const sensor_msgs::Image& msg) {
  ImageView view;
  view.width = msg.width;
  view.height = msg.height;
  view.step = msg.step;
  view.encoding = msg.encoding;
  view.data = msg.data.data();
  view.size = msg.data.size();
  return view;
}
}  // namespace

void FrameCaptureNodelet::onInit() {
  ros::NodeHandle& nh = getNodeHandle();
  ros::NodeHandle& pnh = getPrivateNodeHandle();

  FrameCaptureSettings core_config;
  int width = 227, height = 227;
  std::string interpolation = "area";
  std::string framing = "stretch";
  pnh.param<std::string>("image_topic", image_topic_, "/cameras/head_camera/image");
  pnh.param<std::string>("image_transport", transport_, "raw");
  pnh.param("queue_size", queue_size_, 1);
  pnh.param("lazy", lazy_, true);
  pnh.param("period", core_config.period_s, 0.1);
  pnh.param("width", width, 227);
  pnh.param("height", height, 227);
  pnh.param<std::string>("interpolation", interpolation, "area");
  pnh.param<std::string>("framing", framing, "stretch");
  pnh.param("max_future_stamp", core_config.max_future_stamp_s, 1.0);
  pnh.param("warn_throttle", warn_throttle_s_, 5.0);
  std::string output_topic;
  pnh.param<std::string>("output_topic", output_topic, "frame");

  const std::string settings_problem = settingsProblem(core_config);
  if (!settings_problem.empty() || width < 8 || height < 8 || queue_size_ < 1 ||
      (interpolation != "area" && interpolation != "linear") || (framing != "stretch" && framing != "crop")) {
    NODELET_FATAL("frame_capture: invalid parameters (period %.3f s, max_future_stamp %.3f s (allowed %.0f to %.0f s), "
                  "width %d, height %d, queue_size %d, interpolation '%s', framing '%s')%s%s; "
                  "see config/frame_capture.yaml",
                  core_config.period_s, core_config.max_future_stamp_s, kMaxFutureStampMin, kMaxFutureStampMax,
                  width, height, queue_size_, interpolation.c_str(), framing.c_str(),
                  settings_problem.empty() ? "" : ": ", settings_problem.c_str());
    ros::shutdown();
    return;
  }
  core_config.normalizer.target_width = width;
  core_config.normalizer.target_height = height;
  core_config.normalizer.interpolation = interpolation == "area" ? Interpolation::kArea : Interpolation::kLinear;
  core_config.normalizer.framing = framing == "crop" ? Framing::kCentreCrop : Framing::kStretch;
  core_.configure(core_config);

  it_.reset(new image_transport::ImageTransport(nh));
  const auto connect_cb = [this](const image_transport::SingleSubscriberPublisher&) { connectCallback(); };
  {
    // Hold the lock so that a subscriber connecting during advertise waits for us.
    std::lock_guard<std::mutex> lock(connect_mutex_);
    frame_pub_ = it_->advertise(output_topic, 1, connect_cb, connect_cb);
  }
  stats_pub_ = pnh.advertise<bala::FrameCaptureStats>("stats", 1);
  stats_timer_ = nh.createTimer(ros::Duration(1.0), &FrameCaptureNodelet::publishStats, this);

  reconfigure_server_.reset(new dynamic_reconfigure::Server<bala::FrameCaptureConfig>(pnh));
  bala::FrameCaptureConfig initial;
  initial.period = core_config.period_s;
  initial.width = width;
  initial.height = height;
  reconfigure_server_->updateConfig(initial);
  reconfigure_server_->setCallback(
      [this](bala::FrameCaptureConfig& config, uint32_t level) { reconfigureCallback(config, level); });

  if (!lazy_) connectCallback();
  NODELET_INFO("frame_capture: %s -> %s, one frame per %.3f s, %dx%d rgb8%s", image_topic_.c_str(),
               frame_pub_.getTopic().c_str(), core_config.period_s, width, height,
               lazy_ ? " (subscribes while the output has subscribers)" : "");
}

void FrameCaptureNodelet::connectCallback() {
  std::lock_guard<std::mutex> lock(connect_mutex_);
  const bool wanted = !lazy_ || frame_pub_.getNumSubscribers() > 0;
  if (!wanted && image_sub_) {
    image_sub_.shutdown();
    NODELET_DEBUG("frame_capture: no subscribers, unsubscribed from %s", image_topic_.c_str());
  } else if (wanted && !image_sub_) {
    image_sub_ = it_->subscribe(image_topic_, static_cast<uint32_t>(queue_size_),
                                &FrameCaptureNodelet::imageCallback, this,
                                image_transport::TransportHints(transport_, ros::TransportHints().tcpNoDelay(),
                                                                getPrivateNodeHandle()));
    NODELET_DEBUG("frame_capture: subscribed to %s", image_sub_.getTopic().c_str());
  }
}

void FrameCaptureNodelet::imageCallback(const sensor_msgs::ImageConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  const ros::Time now = ros::Time::now();
  if (!last_now_.isZero() && now < last_now_) {
    NODELET_WARN("frame_capture: ROS time jumped backwards (%.3f -> %.3f s); restarting the cadence",
                 last_now_.toSec(), now.toSec());
    core_.resetTime();
  }
  last_now_ = now;

  // An unset stamp cannot drive the cadence; fall back to the arrival time and say so once.
  ros::Time stamp = msg->header.stamp;
  if (stamp.isZero()) {
    NODELET_WARN_ONCE("frame_capture: images on %s have no header stamp; using arrival time",
                      image_topic_.c_str());
    stamp = now;
  }

  auto frame = boost::make_shared<sensor_msgs::Image>();
  cv::Mat rgb;
  const auto t0 = std::chrono::steady_clock::now();
  // The stamps are on ROS time (simulated under use_sim_time); zero: no /clock yet, not checked.
  const FrameResult result = core_.process(viewOf(*msg), stamp.toSec(), now.isZero() ? 0.0 : now.toSec(), &rgb);
  if (result.outcome == FrameOutcome::kRejected && result.reason == RejectReason::kStampFuture) {
    // A throttle of its own, so that other rejections cannot hide it: the camera's clock may be off.
    NODELET_WARN_THROTTLE(warn_throttle_s_,
                          "frame_capture: refused an image from %s stamped in the future: %s; the frames after it "
                          "are not held back. Is the camera's clock (or use_sim_time) in step with this node's? "
                          "%lu refused so far (stamp_future)",
                          image_topic_.c_str(), result.detail.c_str(),
                          static_cast<unsigned long>(
                              core_.counters().rejected[static_cast<int>(RejectReason::kStampFuture)]));
    return;
  }
  if (result.outcome == FrameOutcome::kRejected) {
    NODELET_WARN_THROTTLE(warn_throttle_s_, "frame_capture: rejected an image from %s: %s (%s); %lu rejected so far",
                          image_topic_.c_str(), rejectReasonName(result.reason), result.detail.c_str(),
                          static_cast<unsigned long>(core_.counters().rejectedTotal()));
    return;
  }
  if (result.outcome != FrameOutcome::kPublished) return;

  frame->header.stamp = stamp;
  frame->header.frame_id = msg->header.frame_id;
  frame->width = static_cast<uint32_t>(rgb.cols);
  frame->height = static_cast<uint32_t>(rgb.rows);
  frame->encoding = "rgb8";
  frame->is_bigendian = 0;
  frame->step = static_cast<uint32_t>(rgb.cols * 3);
  frame->data.resize(static_cast<size_t>(frame->step) * frame->height);
  for (int row = 0; row < rgb.rows; ++row) {
    std::memcpy(&frame->data[static_cast<size_t>(row) * frame->step], rgb.ptr(row), frame->step);
  }
  process_us_sum_ += std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
  ++process_count_;
  frame_pub_.publish(frame);
}

void FrameCaptureNodelet::reconfigureCallback(bala::FrameCaptureConfig& config, uint32_t) {
  std::lock_guard<std::mutex> lock(mutex_);
  FrameCaptureSettings core_config = core_.config();
  core_config.period_s = config.period;
  core_config.normalizer.target_width = config.width;
  core_config.normalizer.target_height = config.height;
  core_.configure(core_config);
  NODELET_INFO("frame_capture: period %.3f s, %dx%d", config.period, config.width, config.height);
}

void FrameCaptureNodelet::publishStats(const ros::TimerEvent&) {
  bala::FrameCaptureStats stats;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const FrameCaptureCounters& counters = core_.counters();
    stats.header.stamp = ros::Time::now();
    stats.received = counters.received;
    stats.published = counters.published;
    stats.skipped = counters.skipped;
    stats.rejected = counters.rejectedTotal();
    for (int i = 0; i < kRejectReasonCount; ++i) {
      stats.reject_reasons.push_back(rejectReasonName(static_cast<RejectReason>(i)));
      stats.reject_counts.push_back(counters.rejected[i]);
    }
    stats.period = core_.config().period_s;
    stats.width = static_cast<uint32_t>(core_.config().normalizer.target_width);
    stats.height = static_cast<uint32_t>(core_.config().normalizer.target_height);
    stats.mean_process_us = process_count_ > 0 ? process_us_sum_ / static_cast<double>(process_count_) : 0.0;
    process_us_sum_ = 0.0;
    process_count_ = 0;
  }
  {
    std::lock_guard<std::mutex> lock(connect_mutex_);
    stats.subscribed = static_cast<bool>(image_sub_);
  }
  stats_pub_.publish(stats);
}

}  // namespace bala

PLUGINLIB_EXPORT_CLASS(bala::FrameCaptureNodelet, nodelet::Nodelet)
