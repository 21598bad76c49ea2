#include "bala/q_learner/validation.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace bala {

namespace {
bool fail(std::string* reason, const std::string& text) {
  if (reason) *reason = text;
  return false;
}
bool unitInterval(float w) { return std::isfinite(w) && w >= 0.0f && w <= 1.0f; }
}  // namespace

bool validateSceneName(const std::string& name, std::string* reason) {
  if (name.empty()) return fail(reason, "the scene name is empty (1 to 64 characters from [a-z0-9_ ])");
  if (name.size() > kMaxSceneNameLength) {
    std::ostringstream os;
    os << "the scene name has " << name.size() << " characters; at most " << kMaxSceneNameLength << " are allowed";
    return fail(reason, os.str());
  }
  for (std::size_t i = 0; i < name.size(); ++i) {
    const char c = name[i];
    const bool ok = (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == ' ';
    if (!ok) {
      std::ostringstream os;
      const unsigned code = static_cast<unsigned char>(c);
      os << "the scene name '" << name << "' has a character outside [a-z0-9_ ] at position " << i;
      if (code >= 0x20 && code < 0x7f) os << " ('" << c << "')";
      else os << " (byte 0x" << std::hex << code << ")";
      return fail(reason, os.str());
    }
  }
  if (name.front() == ' ' || name.back() == ' ')
    return fail(reason, "the scene name '" + name + "' starts or ends with a space");
  return true;
}

bool validateWordsFrame(const WordsFrame& frame, std::string* reason) {
  const std::size_t n = frame.ids.size();
  if (frame.kinds.size() != n || frame.weights.size() != n) {
    std::ostringstream os;
    os << "parallel arrays differ in length: " << n << " ids, " << frame.kinds.size() << " kinds, "
       << frame.weights.size() << " weights";
    return fail(reason, os.str());
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (frame.kinds[i] > kKindAssociated) {
      std::ostringstream os;
      os << "state " << frame.ids[i] << " has unknown kind " << static_cast<unsigned>(frame.kinds[i])
         << " (0 noun, 1 verb, 2 associated)";
      return fail(reason, os.str());
    }
    if (!unitInterval(frame.weights[i])) {
      std::ostringstream os;
      os << "state " << frame.ids[i] << " has weight " << frame.weights[i] << " (must be finite and in [0, 1])";
      return fail(reason, os.str());
    }
  }
  if (!std::isfinite(frame.window_start_s) || !std::isfinite(frame.window_end_s))
    return fail(reason, "the window stamps are not finite");
  if (frame.window_start_s > frame.window_end_s) return fail(reason, "window_start is after window_end");
  return frame.verb_vector.empty() || validateVerbVector(frame.verb_vector, reason);
}

bool validateVerbVector(const std::vector<float>& verb_vector, std::string* reason) {
  if (verb_vector.size() > kMaxVerbVectorLength) {
    std::ostringstream os;
    os << "the verb vector has " << verb_vector.size() << " values (at most " << kMaxVerbVectorLength << ")";
    return fail(reason, os.str());
  }
  if (verb_vector.empty()) return fail(reason, "the verb vector is empty");
  bool any = false;
  for (std::size_t i = 0; i < verb_vector.size(); ++i) {
    if (!std::isfinite(verb_vector[i])) {
      std::ostringstream os;
      os << "the verb vector's value " << i << " is not finite";
      return fail(reason, os.str());
    }
    any = any || verb_vector[i] != 0.0f;
  }
  if (!any) return fail(reason, "the verb vector is all zeros");
  return true;
}

bool validatePriors(const TransferPriors& priors, std::string* reason) {
  for (const auto& prior : priors) {
    if (!unitInterval(prior.second)) {
      std::ostringstream os;
      os << "transfer prior for state " << prior.first << " has weight " << prior.second
         << " (must be finite and in [0, 1])";
      return fail(reason, os.str());
    }
  }
  return true;
}

std::vector<std::string> unknownParameters(const std::vector<std::string>& names, const std::string& ns,
                                           const std::vector<std::string>& known) {
  const std::string prefix = ns.empty() || ns.back() != '/' ? ns + "/" : ns;
  std::vector<std::string> unknown;
  for (const std::string& name : names) {
    if (name.compare(0, prefix.size(), prefix) != 0 || name.size() == prefix.size()) continue;
    const std::string key = name.substr(prefix.size(), name.find('/', prefix.size()) - prefix.size());
    if (std::find(known.begin(), known.end(), key) == known.end() &&
        std::find(unknown.begin(), unknown.end(), key) == unknown.end())
      unknown.push_back(key);
  }
  std::sort(unknown.begin(), unknown.end());
  return unknown;
}

}  // namespace bala
