// Baxter's digital inputs and outputs as SDK 1.2.0 names them (baxter_interface.DigitalIO,
// /robot/digital_io/<name>/state and /robot/digital_io/command), without ROS: the cuff and
// shoulder buttons and the navigator buttons as inputs, the navigator and head lights as
// outputs. Commands to an unknown component or to an input are refused and change nothing.
// The navigators (navigators.h) are tied in by syncNavigators(): their buttons are the
// <navigator>_button_{ok,back,show} inputs, and the <navigator>_{inner,outer}_light outputs
// are their lights.
#pragma once

#include <string>
#include <vector>

#include "bala/standin/navigators.h"

namespace bala {
namespace standin {

struct DigitalComponent {
  std::string name;
  bool output = false;  // false: input only (DigitalIOState.isInputOnly)
  bool state = false;   // on / pressed
};

class DigitalIO {
 public:
  // Baxter's components, all off.
  DigitalIO();

  const std::vector<DigitalComponent>& components() const { return components_; }
  int index(const std::string& name) const;  // -1 if unknown
  const DigitalComponent* find(const std::string& name) const;

  // DigitalOutputCommand: sets output `name` to value and returns true (also when it already was).
  // Returns false with a message, changing nothing, for an unknown component or an input.
  bool command(const std::string& name, bool value, std::string* message);

  // Sets an input (what a hand on the robot would do: a cuff squeeze, a cuff button). Returns
  // false with a message, changing nothing, for an unknown component or an output.
  bool setInput(const std::string& name, bool value, std::string* message);

  // Reads the navigators' buttons into the <navigator>_button_{ok,back,show} inputs and writes
  // the <navigator>_{inner,outer}_light outputs to the navigators' lights. Returns the indices of
  // the components whose state this changed (to publish them at once).
  std::vector<int> syncNavigators(Navigators* navigators);

 private:
  // Sets component `name` to value when it is an output (output true) or an input (false).
  bool set(const std::string& name, bool value, bool output, std::string* message);
  struct NavigatorLink {
    std::string navigator;
    int kind;  // 0: button, 1: light
    int slot;  // button 0..2 or light 0..1
    int component;
  };
  void add(const std::string& name, bool output);

  std::vector<DigitalComponent> components_;
  std::vector<NavigatorLink> navigator_links_;
};

}  // namespace standin
}  // namespace bala
