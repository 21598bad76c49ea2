#include "bala/person/scene_spec.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <stdexcept>

#include <yaml-cpp/yaml.h>

namespace bala {
namespace person {

bool isBodyAnchor(const std::string& name) { return name.rfind("body:", 0) == 0; }

namespace {

// Reads YAML with file:line messages and rejects unknown keys (a typo must not silently
// change a script).
class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const YAML::Node& node, const std::string& what) const {
    std::ostringstream s;
    s << source_;
    if (node.IsDefined() && node.Mark().line >= 0) s << ":" << node.Mark().line + 1;
    s << ": " << what;
    throw std::runtime_error(s.str());
  }

  void requireMap(const YAML::Node& node, const std::string& what) const {
    if (!node.IsMap()) fail(node, what + ": expected a mapping");
  }

  void allowOnly(const YAML::Node& node, const std::string& what, std::initializer_list<const char*> keys) const {
    requireMap(node, what);
    for (const auto& item : node) {
      const std::string key = item.first.as<std::string>();
      if (std::none_of(keys.begin(), keys.end(), [&](const char* k) { return key == k; })) {
        std::string known;
        for (const char* k : keys) known += std::string(known.empty() ? "" : ", ") + k;
        fail(item.first, what + ": unknown key '" + key + "' (known: " + known + ")");
      }
    }
  }

  double number(const YAML::Node& node, const std::string& what) const {
    if (!node.IsScalar()) fail(node, what + ": expected a number");
    double x;
    try {
      x = node.as<double>();
    } catch (const YAML::Exception&) {
      fail(node, what + ": '" + node.Scalar() + "' is not a number");
    }
    if (!std::isfinite(x)) fail(node, what + ": not a finite number");
    return x;
  }

  std::string text(const YAML::Node& node, const std::string& what) const {
    if (!node.IsScalar()) fail(node, what + ": expected a string");
    return node.Scalar();
  }

  bool boolean(const YAML::Node& node, const std::string& what) const {
    if (!node.IsScalar()) fail(node, what + ": expected true or false");
    try {
      return node.as<bool>();
    } catch (const YAML::Exception&) {
      fail(node, what + ": expected true or false");
    }
  }

  std::vector<std::string> texts(const YAML::Node& node, const std::string& what) const {
    if (!node.IsSequence()) fail(node, what + ": expected a list of strings");
    std::vector<std::string> out;
    for (const auto& n : node) out.push_back(text(n, what));
    return out;
  }

  Eigen::Vector3d vector3(const YAML::Node& node, const std::string& what) const {
    if (!node.IsSequence() || node.size() != 3) fail(node, what + ": expected [x, y, z]");
    return {number(node[0], what), number(node[1], what), number(node[2], what)};
  }

  // [anchor, x, y] or [anchor, x, y, z]
  AnchorPoint point(const YAML::Node& node, const std::string& what) const {
    if (!node.IsSequence() || node.size() < 3 || node.size() > 4)
      fail(node, what + ": expected [anchor, x, y] or [anchor, x, y, z]");
    AnchorPoint p;
    p.anchor = text(node[0], what + " anchor");
    if (p.anchor.empty()) fail(node, what + ": empty anchor name");
    p.offset = Eigen::Vector3d(number(node[1], what), number(node[2], what),
                               node.size() == 4 ? number(node[3], what) : 0.0);
    return p;
  }

  Hand hand(const YAML::Node& node, const std::string& what) const {
    Hand h;
    if (!parseHand(text(node, what), &h)) fail(node, what + ": hand must be 'left' or 'right'");
    return h;
  }

  double fraction(const YAML::Node& node, const std::string& what, bool allow_zero) const {
    const double x = number(node, what);
    if (x > 1.0 || x < 0.0 || (!allow_zero && x == 0.0))
      fail(node, what + (allow_zero ? ": must lie in [0, 1)" : ": must lie in (0, 1]"));
    return x;
  }

 private:
  std::string source_;
};

HandKey parseHandKey(const Reader& r, const YAML::Node& node, const std::string& what) {
  r.allowOnly(node, what, {"at", "to", "free", "tilt_deg"});
  HandKey k;
  if (node["at"]) k.at = r.fraction(node["at"], what + ".at", false);
  if (node["to"]) k.point = r.point(node["to"], what + ".to");
  if (node["free"]) k.free = r.boolean(node["free"], what + ".free");
  if (node["tilt_deg"]) k.tilt_deg = r.vector3(node["tilt_deg"], what + ".tilt_deg");
  if (k.free && k.point) r.fail(node, what + ": a key is either 'to' a point or 'free', not both");
  if (!k.free && !k.point && !k.tilt_deg) r.fail(node, what + ": a key needs 'to', 'free' or 'tilt_deg'");
  return k;
}

HandTrack parseHandTrack(const Reader& r, const YAML::Node& node, const std::string& what) {
  HandTrack t;
  if (node.IsScalar()) {
    if (node.Scalar() != "free") r.fail(node, what + ": expected 'free' or a mapping");
    HandKey k;
    k.free = true;
    t.keys.push_back(k);
    return t;
  }
  r.allowOnly(node, what, {"to", "tilt_deg", "keys", "oscillate", "arc", "swivel_deg", "free"});
  if (node["keys"]) {
    if (node["to"] || node["tilt_deg"] || node["free"]) r.fail(node, what + ": use either 'keys' or 'to'/'tilt_deg'/'free'");
    if (!node["keys"].IsSequence() || node["keys"].size() == 0) r.fail(node["keys"], what + ".keys: expected a list");
    double last = 0.0;
    for (const auto& k : node["keys"]) {
      t.keys.push_back(parseHandKey(r, k, what + ".keys[]"));
      if (t.keys.back().at <= last) r.fail(k, what + ".keys: 'at' must increase");
      last = t.keys.back().at;
    }
  } else if (node["to"] || node["tilt_deg"] || node["free"]) {
    HandKey k;
    if (node["to"]) k.point = r.point(node["to"], what + ".to");
    if (node["tilt_deg"]) k.tilt_deg = r.vector3(node["tilt_deg"], what + ".tilt_deg");
    if (node["free"]) k.free = r.boolean(node["free"], what + ".free");
    if (k.free && k.point) r.fail(node, what + ": 'to' and 'free' exclude each other");
    t.keys.push_back(k);
  }
  if (node["oscillate"]) {
    const YAML::Node& o = node["oscillate"];
    r.allowOnly(o, what + ".oscillate", {"frame", "axis", "amplitude", "axis2", "amplitude2", "cycles"});
    Oscillation osc;
    if (!o["frame"] || !o["amplitude"] || !o["cycles"]) r.fail(o, what + ".oscillate needs frame, amplitude and cycles");
    osc.frame = r.text(o["frame"], what + ".oscillate.frame");
    if (o["axis"]) osc.axis = r.vector3(o["axis"], what + ".oscillate.axis");
    osc.amplitude = r.number(o["amplitude"], what + ".oscillate.amplitude");
    if (o["axis2"]) osc.axis2 = r.vector3(o["axis2"], what + ".oscillate.axis2");
    if (o["amplitude2"]) osc.amplitude2 = r.number(o["amplitude2"], what + ".oscillate.amplitude2");
    osc.cycles = r.number(o["cycles"], what + ".oscillate.cycles");
    if (osc.axis.norm() < 1e-9 || osc.axis2.norm() < 1e-9) r.fail(o, what + ".oscillate: zero axis");
    if (osc.cycles <= 0.0 || osc.amplitude < 0.0 || osc.amplitude2 < 0.0)
      r.fail(o, what + ".oscillate: cycles must be > 0 and amplitudes >= 0");
    osc.axis.normalize();
    osc.axis2.normalize();
    t.oscillate = osc;
  }
  if (node["arc"]) {
    const YAML::Node& a = node["arc"];
    r.allowOnly(a, what + ".arc", {"pivot", "angle_deg"});
    if (!a["pivot"] || !a["angle_deg"]) r.fail(a, what + ".arc needs pivot and angle_deg");
    t.arc = Arc{r.text(a["pivot"], what + ".arc.pivot"), r.number(a["angle_deg"], what + ".arc.angle_deg")};
    for (const HandKey& k : t.keys)
      if (k.point || k.free) r.fail(a, what + ": an arc moves the hand by itself; only 'tilt_deg' keys may go with it");
  }
  if (node["swivel_deg"]) t.swivel_deg = r.number(node["swivel_deg"], what + ".swivel_deg");
  return t;
}

BodyKey parseBodyKey(const Reader& r, const YAML::Node& node, const std::string& what) {
  r.allowOnly(node, what, {"at", "lean_deg", "twist_deg", "drop_m", "sit", "stand"});
  BodyKey k;
  if (node["at"]) k.at = r.fraction(node["at"], what + ".at", false);
  if (node["lean_deg"]) k.lean_deg = r.number(node["lean_deg"], what + ".lean_deg");
  if (node["twist_deg"]) k.twist_deg = r.number(node["twist_deg"], what + ".twist_deg");
  if (node["drop_m"]) k.drop_m = r.number(node["drop_m"], what + ".drop_m");
  if (node["sit"]) k.sit = r.text(node["sit"], what + ".sit");
  if (node["stand"]) k.stand = r.boolean(node["stand"], what + ".stand");
  if (k.sit && k.stand) r.fail(node, what + ": 'sit' and 'stand' exclude each other");
  return k;
}

std::vector<BodyKey> parseBody(const Reader& r, const YAML::Node& node, const std::string& what) {
  std::vector<BodyKey> keys;
  r.requireMap(node, what);
  if (node["keys"]) {
    r.allowOnly(node, what, {"keys"});
    double last = 0.0;
    for (const auto& k : node["keys"]) {
      keys.push_back(parseBodyKey(r, k, what + ".keys[]"));
      if (keys.back().at <= last) r.fail(k, what + ".keys: 'at' must increase");
      last = keys.back().at;
    }
  } else {
    keys.push_back(parseBodyKey(r, node, what));
  }
  return keys;
}

void parseEvents(const Reader& r, const YAML::Node& node, EventType type, const std::string& what,
                 std::vector<PhaseEvent>* out) {
  auto one = [&](const YAML::Node& n) {
    PhaseEvent e;
    e.type = type;
    if (n.IsScalar()) {
      if (type != EventType::Release) r.fail(n, what + ": expected {hand, object}");
      e.hand = r.hand(n, what);
    } else {
      if (type == EventType::Release)
        r.allowOnly(n, what, {"hand", "at"});
      else
        r.allowOnly(n, what, {"hand", "object", "at"});
      if (!n["hand"]) r.fail(n, what + ": needs 'hand'");
      e.hand = r.hand(n["hand"], what + ".hand");
      if (type != EventType::Release) {
        if (!n["object"]) r.fail(n, what + ": needs 'object'");
        e.object = r.text(n["object"], what + ".object");
      }
      if (n["at"]) e.at = r.fraction(n["at"], what + ".at", true);
      if (e.at >= 1.0) r.fail(n, what + ".at must be < 1");
    }
    out->push_back(e);
  };
  if (node.IsSequence()) {
    for (const auto& n : node) one(n);
  } else {
    one(node);
  }
}

PhaseSpec parsePhase(const Reader& r, const YAML::Node& node, const std::string& what) {
  r.allowOnly(node, what,
              {"name", "duration", "walk", "left", "right", "body", "look", "grasp", "release", "press", "visible"});
  PhaseSpec p;
  p.line = node.Mark().line + 1;
  if (!node["name"]) r.fail(node, what + ": needs a name");
  p.name = r.text(node["name"], what + ".name");
  const std::string w = what + " '" + p.name + "'";
  if (p.name == "transition") r.fail(node, w + ": 'transition' is reserved for the stream's walks between scenes");
  if (node["duration"]) {
    p.duration = r.number(node["duration"], w + ".duration");
    if (p.duration <= 0.0) r.fail(node["duration"], w + ".duration must be > 0");
  }
  if (node["walk"]) {
    const YAML::Node& n = node["walk"];
    r.allowOnly(n, w + ".walk", {"to", "yaw_deg", "face", "speed"});
    if (!n["to"]) r.fail(n, w + ".walk needs 'to'");
    WalkTrack walk;
    walk.goal = r.point(n["to"], w + ".walk.to");
    if (n["yaw_deg"]) walk.yaw_deg = r.number(n["yaw_deg"], w + ".walk.yaw_deg");
    if (n["face"]) walk.face = r.text(n["face"], w + ".walk.face");
    if (walk.yaw_deg && walk.face) r.fail(n, w + ".walk: 'yaw_deg' and 'face' exclude each other");
    if (n["speed"]) walk.speed_scale = r.number(n["speed"], w + ".walk.speed");
    if (walk.speed_scale <= 0.0) r.fail(n, w + ".walk.speed must be > 0");
    p.walk = walk;
  }
  if (!p.walk && p.duration <= 0.0) r.fail(node, w + ": needs a duration (only walks are timed by their path)");
  if (node["left"]) p.hands[index(Hand::Left)] = parseHandTrack(r, node["left"], w + ".left");
  if (node["right"]) p.hands[index(Hand::Right)] = parseHandTrack(r, node["right"], w + ".right");
  if (node["body"]) p.body = parseBody(r, node["body"], w + ".body");
  if (node["look"]) p.look = r.text(node["look"], w + ".look");
  if (node["grasp"]) parseEvents(r, node["grasp"], EventType::Grasp, w + ".grasp", &p.events);
  if (node["release"]) parseEvents(r, node["release"], EventType::Release, w + ".release", &p.events);
  if (node["press"]) parseEvents(r, node["press"], EventType::Press, w + ".press", &p.events);
  std::stable_sort(p.events.begin(), p.events.end(),
                   [](const PhaseEvent& a, const PhaseEvent& b) { return a.at < b.at; });
  if (node["visible"]) p.visible = r.boolean(node["visible"], w + ".visible");
  return p;
}

StartSpec parseStart(const Reader& r, const YAML::Node& node, const std::string& what) {
  r.allowOnly(node, what, {"at", "yaw_deg", "face", "sit", "visible", "left", "right"});
  StartSpec s;
  if (!node["at"]) r.fail(node, what + ": needs 'at'");
  s.at = r.point(node["at"], what + ".at");
  if (node["yaw_deg"]) s.yaw_deg = r.number(node["yaw_deg"], what + ".yaw_deg");
  if (node["face"]) s.face = r.text(node["face"], what + ".face");
  if (node["sit"]) s.sit = r.text(node["sit"], what + ".sit");
  if (node["visible"]) s.visible = r.boolean(node["visible"], what + ".visible");
  for (Hand h : kHands) {
    const char* key = handName(h);
    if (node[key]) {
      s.hands[index(h)] = r.point(node[key], what + "." + key);
      if (!isBodyAnchor(s.hands[index(h)]->anchor))
        r.fail(node[key], what + "." + key + ": start hand positions are relative to 'body:...' anchors");
    }
  }
  return s;
}

SceneSetup parseSetup(const Reader& r, const YAML::Node& node, const std::string& what) {
  SceneSetup s;
  r.requireMap(node, what);
  for (const auto& item : node) {
    const std::string key = item.first.as<std::string>();
    if (key == "hold") {
      r.allowOnly(item.second, what + ".hold", {"left", "right"});
      for (Hand h : kHands)
        if (item.second[handName(h)]) s.held[index(h)] = r.text(item.second[handName(h)], what + ".hold");
    } else {
      s.articulations[key] = r.number(item.second, what + "." + key);
    }
  }
  return s;
}

CaptionSpec parseCaptions(const Reader& r, const YAML::Node& node, const std::string& what) {
  r.allowOnly(node, what, {"templates", "slots"});
  CaptionSpec c;
  if (!node["templates"]) r.fail(node, what + ": needs templates");
  c.templates = r.texts(node["templates"], what + ".templates");
  if (c.templates.empty()) r.fail(node, what + ": needs at least one template");
  if (node["slots"]) {
    r.requireMap(node["slots"], what + ".slots");
    for (const auto& item : node["slots"]) {
      const std::string slot = item.first.as<std::string>();
      c.slots[slot] = r.texts(item.second, what + ".slots." + slot);
      if (c.slots[slot].empty()) r.fail(item.second, what + ".slots." + slot + ": needs at least one word");
    }
  }
  static const std::regex kSlot("\\{([a-z_0-9]+)\\}");
  for (const std::string& t : c.templates) {
    for (std::sregex_iterator it(t.begin(), t.end(), kSlot), end; it != end; ++it) {
      const std::string slot = (*it)[1];
      if (slot != "subject" && !c.slots.count(slot))
        r.fail(node["templates"], what + ": template '" + t + "' uses undefined slot {" + slot + "}");
    }
    if (std::count(t.begin(), t.end(), '{') != std::count(t.begin(), t.end(), '}'))
      r.fail(node["templates"], what + ": unbalanced braces in '" + t + "'");
  }
  return c;
}

SceneVariant parseVariantBody(const Reader& r, const YAML::Node& node, const std::string& what) {
  SceneVariant v;
  if (!node["start"]) r.fail(node, what + ": needs 'start'");
  v.start = parseStart(r, node["start"], what + ".start");
  if (node["setup"]) v.setup = parseSetup(r, node["setup"], what + ".setup");
  if (!node["phases"] || !node["phases"].IsSequence() || node["phases"].size() == 0)
    r.fail(node, what + ": needs a non-empty list of phases");
  for (const auto& ph : node["phases"]) v.phases.push_back(parsePhase(r, ph, what + " phase"));
  if (node["captions"]) v.captions = parseCaptions(r, node["captions"], what + ".captions");
  return v;
}

const std::regex kSceneName("^[a-z0-9_]{1,64}$");

SceneSpec parseScene(const Reader& r, const YAML::Node& node) {
  r.requireMap(node, "scene");
  if (!node["name"]) r.fail(node, "scene: needs a name");
  SceneSpec s;
  s.line = node.Mark().line + 1;
  s.name = r.text(node["name"], "scene name");
  const std::string what = "scene '" + s.name + "'";
  if (!std::regex_match(s.name, kSceneName)) r.fail(node["name"], what + ": names use [a-z0-9_], 1 to 64 characters");
  r.allowOnly(node, what,
              {"name", "description", "verbs", "nouns", "objects", "start", "setup", "phases", "captions", "variants"});
  if (node["description"]) s.description = r.text(node["description"], what + ".description");
  if (!node["verbs"] || !node["nouns"]) r.fail(node, what + ": needs verbs and nouns");
  s.verbs = r.texts(node["verbs"], what + ".verbs");
  s.nouns = r.texts(node["nouns"], what + ".nouns");
  if (s.verbs.empty() || s.nouns.empty()) r.fail(node, what + ": verbs and nouns must not be empty");
  if (node["objects"]) s.objects = r.texts(node["objects"], what + ".objects");
  if (node["captions"]) s.captions = parseCaptions(r, node["captions"], what + ".captions");
  if (node["variants"]) {
    if (node["phases"] || node["start"] || node["setup"])
      r.fail(node, what + ": with 'variants', start/setup/phases go inside each variant");
    if (!node["variants"].IsSequence() || node["variants"].size() == 0) r.fail(node, what + ".variants: expected a list");
    for (const auto& vn : node["variants"]) {
      r.allowOnly(vn, what + " variant", {"name", "weight", "start", "setup", "phases", "captions"});
      if (!vn["name"]) r.fail(vn, what + " variant: needs a name");
      const std::string vname = r.text(vn["name"], what + " variant name");
      SceneVariant v = parseVariantBody(r, vn, what + " variant '" + vname + "'");
      v.name = vname;
      if (vn["weight"]) v.weight = r.number(vn["weight"], what + " variant weight");
      if (v.weight <= 0.0) r.fail(vn, what + " variant '" + vname + "': weight must be > 0");
      s.variants.push_back(v);
    }
  } else {
    SceneVariant v = parseVariantBody(r, node, what);
    v.name = "default";
    s.variants.push_back(v);
  }
  for (const SceneVariant& v : s.variants)
    if (v.captions.empty() && s.captions.empty())
      r.fail(node, what + ": variant '" + v.name + "' has no captions (and the scene has none)");
  return s;
}

void collectAnchors(const SceneSpec& s, std::set<std::string>* out) {
  auto add = [out](const std::string& a) {
    if (!a.empty() && !isBodyAnchor(a) && a != "world" && a != "ahead") out->insert(a);
  };
  for (const SceneVariant& v : s.variants) {
    add(v.start.at.anchor);
    if (v.start.face) add(*v.start.face);
    if (v.start.sit) add(*v.start.sit);
    for (const auto& held : v.setup.held) add(held);
    for (const PhaseSpec& p : v.phases) {
      if (p.walk) {
        add(p.walk->goal.anchor);
        if (p.walk->face) add(*p.walk->face);
      }
      for (const HandTrack& t : p.hands) {
        for (const HandKey& k : t.keys)
          if (k.point) add(k.point->anchor);
        if (t.oscillate) add(t.oscillate->frame);
        if (t.arc) add(t.arc->pivot);
      }
      for (const BodyKey& k : p.body)
        if (k.sit) add(*k.sit);
      if (p.look) add(*p.look);
      for (const PhaseEvent& e : p.events) add(e.object);
    }
  }
}

}  // namespace

SceneLibrary SceneLibrary::load(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot read the scenes file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return parse(buffer.str(), path);
}

SceneLibrary SceneLibrary::parse(const std::string& yaml_text, const std::string& source_name) {
  Reader r(source_name);
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(source_name + ": not valid YAML: " + e.what());
  }
  r.allowOnly(root, "scenes file", {"format", "captions_per_clip", "subjects", "scenes"});
  if (!root["format"] || r.text(root["format"], "format") != "bala-scenes/1")
    r.fail(root, "scenes file: 'format: bala-scenes/1' expected");
  SceneLibrary lib;
  lib.source_ = source_name;
  if (root["captions_per_clip"]) {
    lib.captions_per_clip_ = static_cast<int>(r.number(root["captions_per_clip"], "captions_per_clip"));
    if (lib.captions_per_clip_ < 1) r.fail(root["captions_per_clip"], "captions_per_clip must be >= 1");
  }
  if (!root["subjects"]) r.fail(root, "scenes file: needs 'subjects'");
  const YAML::Node& subj = root["subjects"];
  r.allowOnly(subj, "subjects",
              {"masculine", "feminine", "neutral", "nouns", "young_masculine", "young_feminine", "young_below_m"});
  if (subj["young_masculine"]) lib.subjects_.young_masculine = r.texts(subj["young_masculine"], "subjects.young_masculine");
  if (subj["young_feminine"]) lib.subjects_.young_feminine = r.texts(subj["young_feminine"], "subjects.young_feminine");
  if (subj["young_below_m"]) lib.subjects_.young_below_m = r.number(subj["young_below_m"], "subjects.young_below_m");
  for (const char* key : {"masculine", "feminine", "neutral", "nouns"})
    if (!subj[key]) r.fail(subj, std::string("subjects: needs '") + key + "'");
  lib.subjects_.masculine = r.texts(subj["masculine"], "subjects.masculine");
  lib.subjects_.feminine = r.texts(subj["feminine"], "subjects.feminine");
  lib.subjects_.neutral = r.texts(subj["neutral"], "subjects.neutral");
  lib.subjects_.nouns = r.texts(subj["nouns"], "subjects.nouns");
  if (lib.subjects_.masculine.empty() || lib.subjects_.feminine.empty() || lib.subjects_.neutral.empty())
    r.fail(subj, "subjects: every list needs at least one phrase");
  if (!root["scenes"] || !root["scenes"].IsSequence()) r.fail(root, "scenes file: needs a list 'scenes'");
  std::set<std::string> names;
  for (const auto& node : root["scenes"]) {
    SceneSpec s = parseScene(r, node);
    if (!names.insert(s.name).second) r.fail(node, "scene '" + s.name + "' is defined twice");
    lib.scenes_.push_back(s);
  }
  if (lib.scenes_.empty()) r.fail(root["scenes"], "scenes file: no scenes");
  return lib;
}

const SceneSpec* SceneLibrary::find(const std::string& name) const {
  for (const SceneSpec& s : scenes_)
    if (s.name == name) return &s;
  return nullptr;
}

const SceneSpec& SceneLibrary::get(const std::string& name) const {
  if (const SceneSpec* s = find(name)) return *s;
  std::string known;
  for (const SceneSpec& s : scenes_) known += (known.empty() ? "" : ", ") + s.name;
  throw std::out_of_range("unknown scene '" + name + "' (known: " + known + ")");
}

std::vector<std::string> SceneLibrary::names() const {
  std::vector<std::string> out;
  for (const SceneSpec& s : scenes_) out.push_back(s.name);
  return out;
}

std::vector<std::string> SceneLibrary::anchorsUsed() const {
  std::set<std::string> anchors;
  for (const SceneSpec& s : scenes_) collectAnchors(s, &anchors);
  return {anchors.begin(), anchors.end()};
}

}  // namespace person
}  // namespace bala
