#include "bala/standin/digital_io.h"

namespace bala {
namespace standin {

namespace {
// The navigator buttons' component suffixes, in the order of NavigatorState.buttons.
const char* const kButtonSuffixes[3] = {"_button_ok", "_button_back", "_button_show"};
// The lights', in the order of NavigatorState.lights.
const char* const kLightSuffixes[2] = {"_inner_light", "_outer_light"};
}  // namespace

void DigitalIO::add(const std::string& name, bool output) {
  DigitalComponent c;
  c.name = name;
  c.output = output;
  components_.push_back(c);
}

DigitalIO::DigitalIO() {
  for (const char* side : {"left", "right"}) {
    const std::string s(side);
    add(s + "_lower_cuff", false);       // the cuff's touch sensor (squeezed)
    add(s + "_lower_button", false);     // the round cuff button
    add(s + "_upper_button", false);     // the long cuff button
    add(s + "_shoulder_button", false);  // on the back of the torso
  }
  for (const std::string& navigator : Navigators::names()) {
    for (int b = 0; b < 3; ++b) {
      navigator_links_.push_back({navigator, 0, b, static_cast<int>(components_.size())});
      add(navigator + kButtonSuffixes[b], false);
    }
    for (int l = 0; l < 2; ++l) {
      navigator_links_.push_back({navigator, 1, l, static_cast<int>(components_.size())});
      add(navigator + kLightSuffixes[l], true);
    }
  }
  for (const char* colour : {"red", "yellow", "green"}) add(std::string("head_") + colour + "_light", true);
}

int DigitalIO::index(const std::string& name) const {
  for (std::size_t i = 0; i < components_.size(); ++i)
    if (components_[i].name == name) return static_cast<int>(i);
  return -1;
}

const DigitalComponent* DigitalIO::find(const std::string& name) const {
  const int i = index(name);
  return i < 0 ? nullptr : &components_[i];
}

bool DigitalIO::command(const std::string& name, bool value, std::string* message) {
  return set(name, value, true, message);
}

bool DigitalIO::setInput(const std::string& name, bool value, std::string* message) {
  return set(name, value, false, message);
}

bool DigitalIO::set(const std::string& name, bool value, bool output, std::string* message) {
  const int i = index(name);
  if (i < 0) {
    *message = "unknown digital component '" + name + "'";
    return false;
  }
  if (components_[i].output != output) {
    *message = "digital component '" + name + "' is an " + (output ? "input, not an output" : "output, not an input");
    return false;
  }
  components_[i].state = value;
  message->clear();
  return true;
}

std::vector<int> DigitalIO::syncNavigators(Navigators* navigators) {
  std::vector<int> changed;
  for (const NavigatorLink& link : navigator_links_) {
    DigitalComponent& c = components_[link.component];
    if (link.kind == 0) {
      const bool pressed = navigators->state(link.navigator).buttons[link.slot];
      if (c.state != pressed) {
        c.state = pressed;
        changed.push_back(link.component);
      }
    } else {
      navigators->setLight(link.navigator, link.slot, c.state);
    }
  }
  return changed;
}

}  // namespace standin
}  // namespace bala
