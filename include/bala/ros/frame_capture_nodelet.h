// ROS wrapper of FrameCaptureCore: image_transport in, /bala/frame out, counters at 1 Hz.
#pragma once

#include <memory>
#include <mutex>
#include <string>

#include <dynamic_reconfigure/server.h>
#include <image_transport/image_transport.h>
#include <nodelet/nodelet.h>
#include <ros/ros.h>
#include <sensor_msgs/Image.h>

#include "bala/FrameCaptureConfig.h"
#include "bala/frame_capture/frame_capture_core.h"

namespace bala {

class FrameCaptureNodelet : public nodelet::Nodelet {
 public:
  FrameCaptureNodelet() = default;

 private:
  void onInit() override;
  void connectCallback();
  void imageCallback(const sensor_msgs::ImageConstPtr& msg);
  void reconfigureCallback(bala::FrameCaptureConfig& config, uint32_t level);
  void publishStats(const ros::TimerEvent&);

  std::unique_ptr<image_transport::ImageTransport> it_;
  image_transport::Subscriber image_sub_;
  image_transport::Publisher frame_pub_;
  ros::Publisher stats_pub_;
  ros::Timer stats_timer_;
  std::unique_ptr<dynamic_reconfigure::Server<bala::FrameCaptureConfig>> reconfigure_server_;

  std::mutex connect_mutex_;  // guards image_sub_ (connect callbacks vs. stats)
  std::mutex mutex_;          // guards core_ and the timing accumulators
  FrameCaptureCore core_;
  std::string image_topic_;
  std::string transport_;
  int queue_size_ = 1;
  bool lazy_ = true;
  double warn_throttle_s_ = 5.0;
  ros::Time last_now_;
  double process_us_sum_ = 0.0;
  std::uint64_t process_count_ = 0;
};

}  // namespace bala
