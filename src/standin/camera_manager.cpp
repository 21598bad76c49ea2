#include "bala/standin/camera_manager.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace bala {
namespace standin {

CameraManager::CameraManager(std::vector<std::string> cameras, int max_open, double max_fps, double default_fps)
    : cameras_(std::move(cameras)), max_open_(max_open), max_fps_(max_fps), default_fps_(default_fps) {}

const std::vector<std::pair<int, int>>& CameraManager::resolutions() {
  static const std::vector<std::pair<int, int>> sizes = {{1280, 800}, {960, 600}, {640, 400},
                                                         {480, 300},  {384, 240}, {320, 200}};
  return sizes;
}

int CameraManager::open(const std::string& name, int width, int height, double fps, std::string* message) {
  if (std::find(cameras_.begin(), cameras_.end(), name) == cameras_.end()) {
    std::ostringstream why;
    why << "no camera '" << name << "' (cameras:";
    for (const auto& c : cameras_) why << ' ' << c;
    why << ")";
    *message = why.str();
    return kNoSuchCamera;
  }
  const auto& sizes = resolutions();
  if (std::find(sizes.begin(), sizes.end(), std::make_pair(width, height)) == sizes.end()) {
    std::ostringstream why;
    why << "unsupported resolution " << width << "x" << height << " (supported:";
    for (const auto& s : sizes) why << ' ' << s.first << 'x' << s.second;
    why << ")";
    *message = why.str();
    return kInvalid;
  }
  if (!std::isfinite(fps) || fps < 0.0 || fps > max_fps_) {
    std::ostringstream why;
    why << "unsupported frame rate " << fps << " (0 < fps <= " << max_fps_ << ", 0 = default " << default_fps_ << ")";
    *message = why.str();
    return kInvalid;
  }
  if (!isOpen(name) && static_cast<int>(open_.size()) >= max_open_) {
    std::ostringstream why;
    why << "cannot open " << name << ": " << max_open_ << " cameras are open already (";
    for (std::size_t i = 0; i < order_.size(); ++i) why << (i ? ", " : "") << order_[i];
    why << "); close one first";
    *message = why.str();
    return kBusy;
  }
  CameraMode mode;
  mode.width = width;
  mode.height = height;
  mode.fps = fps > 0.0 ? fps : default_fps_;
  if (!isOpen(name)) order_.push_back(name);
  open_[name] = mode;
  message->clear();
  return kOk;
}

int CameraManager::close(const std::string& name, std::string* message) {
  if (std::find(cameras_.begin(), cameras_.end(), name) == cameras_.end()) {
    *message = "no camera '" + name + "'";
    return kNoSuchCamera;
  }
  open_.erase(name);
  order_.erase(std::remove(order_.begin(), order_.end(), name), order_.end());
  message->clear();
  return kOk;
}

std::vector<std::string> CameraManager::openCameras() const { return order_; }

CameraMode CameraManager::mode(const std::string& name) const {
  const auto it = open_.find(name);
  return it == open_.end() ? CameraMode() : it->second;
}

}  // namespace standin
}  // namespace bala
