// Baxter's four navigators (left, right, torso_left, torso_right arm/torso wheels with
// OK, back and show buttons) as state a person or a test can operate: press() holds a
// button down for a while, then releases it, as a finger would; turn() moves the wheel.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace bala {
namespace standin {

struct NavigatorState {
  std::array<bool, 3> buttons{{false, false, false}};  // 0 = OK (wheel press), 1 = back, 2 = show
  std::uint8_t wheel = 0;                               // wraps around 0..255
  std::array<bool, 2> lights{{false, false}};           // inner, outer
};

class Navigators {
 public:
  static const std::vector<std::string>& names();        // left, right, torso_left, torso_right
  static const std::vector<std::string>& buttonNames();  // OK, BACK, SHOW
  static const std::vector<std::string>& lightNames();   // inner, outer

  // Presses button (0..2) of the named navigator from now for duration seconds. Returns
  // false with a message for an unknown navigator or button or a bad duration.
  bool press(const std::string& navigator, int button, double duration, double now, std::string* message);
  bool turn(const std::string& navigator, int steps, std::string* message);
  // Switches light (0 = inner, 1 = outer) of the named navigator (the <navigator>_{inner,outer}_light
  // digital outputs, digital_io.h). Returns false, changing nothing, for an unknown navigator or light.
  bool setLight(const std::string& navigator, int light, bool on);
  // Releases buttons whose time is up.
  void update(double now);
  const NavigatorState& state(const std::string& navigator) const;

 private:
  int index(const std::string& navigator) const;
  std::array<NavigatorState, 4> states_;
  std::array<std::array<double, 3>, 4> release_at_{};
};

}  // namespace standin
}  // namespace bala
