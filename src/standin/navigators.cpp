#include "bala/standin/navigators.h"

#include <cmath>
#include <stdexcept>

namespace bala {
namespace standin {

const std::vector<std::string>& Navigators::names() {
  static const std::vector<std::string> n = {"left", "right", "torso_left", "torso_right"};
  return n;
}
const std::vector<std::string>& Navigators::buttonNames() {
  static const std::vector<std::string> n = {"OK", "BACK", "SHOW"};
  return n;
}
const std::vector<std::string>& Navigators::lightNames() {
  static const std::vector<std::string> n = {"inner", "outer"};
  return n;
}

int Navigators::index(const std::string& navigator) const {
  const auto& n = names();
  for (std::size_t i = 0; i < n.size(); ++i)
    if (n[i] == navigator) return static_cast<int>(i);
  return -1;
}

bool Navigators::press(const std::string& navigator, int button, double duration, double now, std::string* message) {
  const int i = index(navigator);
  if (i < 0) {
    *message = "unknown navigator '" + navigator + "' (expected left, right, torso_left or torso_right)";
    return false;
  }
  if (button < 0 || button > 2) {
    *message = "unknown button " + std::to_string(button) + " (0 = OK, 1 = back, 2 = show)";
    return false;
  }
  if (!std::isfinite(duration) || duration <= 0.0 || duration > 10.0) {
    *message = "press duration must lie in (0, 10] s";
    return false;
  }
  states_[i].buttons[button] = true;
  release_at_[i][button] = now + duration;
  message->clear();
  return true;
}

bool Navigators::turn(const std::string& navigator, int steps, std::string* message) {
  const int i = index(navigator);
  if (i < 0) {
    *message = "unknown navigator '" + navigator + "'";
    return false;
  }
  states_[i].wheel = static_cast<std::uint8_t>((static_cast<int>(states_[i].wheel) + steps % 256 + 256) % 256);
  message->clear();
  return true;
}

bool Navigators::setLight(const std::string& navigator, int light, bool on) {
  const int i = index(navigator);
  if (i < 0 || light < 0 || light > 1) return false;
  states_[i].lights[light] = on;
  return true;
}

void Navigators::update(double now) {
  for (std::size_t i = 0; i < states_.size(); ++i)
    for (int b = 0; b < 3; ++b)
      if (states_[i].buttons[b] && now >= release_at_[i][b]) states_[i].buttons[b] = false;
}

const NavigatorState& Navigators::state(const std::string& navigator) const {
  const int i = index(navigator);
  if (i < 0) throw std::out_of_range("unknown navigator '" + navigator + "'");
  return states_[i];
}

}  // namespace standin
}  // namespace bala
