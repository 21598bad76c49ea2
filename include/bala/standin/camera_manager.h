// Baxter's camera service rules without ROS: the cameras a robot has, the six
// resolutions they support, and that at most two of them can be open (powered) at once.
#pragma once

#include <map>
#include <string>
#include <utility>
#include <vector>

namespace bala {
namespace standin {

struct CameraMode {
  int width = 640;
  int height = 400;
  double fps = 30.0;
};

class CameraManager {
 public:
  // Error codes returned by open() and close() (errno values, as OpenCamera.err).
  static constexpr int kOk = 0;
  static constexpr int kBusy = 16;          // EBUSY: two cameras are open already
  static constexpr int kNoSuchCamera = 19;  // ENODEV: unknown camera name
  static constexpr int kInvalid = 22;       // EINVAL: unsupported resolution or fps

  // cameras: the robot's camera names; default_fps is used when open() asks for fps 0.
  explicit CameraManager(std::vector<std::string> cameras, int max_open = 2, double max_fps = 30.0,
                         double default_fps = 30.0);

  // Baxter's resolutions: 1280x800, 960x600, 640x400, 480x300, 384x240, 320x200.
  static const std::vector<std::pair<int, int>>& resolutions();

  // Opens a camera (or changes the mode of an open one). On failure returns an error
  // code, sets message and changes nothing.
  int open(const std::string& name, int width, int height, double fps, std::string* message);
  // Closes a camera; closing a closed camera succeeds.
  int close(const std::string& name, std::string* message);

  const std::vector<std::string>& cameras() const { return cameras_; }
  std::vector<std::string> openCameras() const;  // in the order they were opened
  bool isOpen(const std::string& name) const { return open_.count(name) > 0; }
  CameraMode mode(const std::string& name) const;  // of an open camera
  int maxOpen() const { return max_open_; }

 private:
  std::vector<std::string> cameras_;
  int max_open_;
  double max_fps_, default_fps_;
  std::map<std::string, CameraMode> open_;
  std::vector<std::string> order_;
};

}  // namespace standin
}  // namespace bala
