// person_scenes: command-line access to the person and its scenes, no ROS needed.
//   person_scenes list                          scenes with verbs, nouns and planned duration (JSON lines)
//   person_scenes captions SCENE SEED [COUNT]   the clip's captions (JSON), as the exporter stores them
//   person_scenes run SCENE SEED                phase timeline, script errors, object motion (text)
//   person_scenes check [SEEDS]                 every scene for seeds 1..SEEDS: duration and errors
//   person_scenes render SCENE SEED OUT.png [T1,T2,...]   front and side silhouettes at those times
//   person_scenes render-scenes OUT.png S1,S2,... [SEED] [FRACTION]   one column per scene
//   person_scenes stream SECONDS [random|list|repeat] [SCENES]   ground-truth changes of a stream
// Options (before the subcommand): --scenes FILE, --variations FILE, --nominal (no variation).
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "bala/person/captions.h"
#include "bala/person/kinematic_world.h"
#include "bala/person/silhouette.h"
#include "bala/person/stream_scheduler.h"

using namespace bala::person;

namespace {

std::string json(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

std::string jsonList(const std::vector<std::string>& items) {
  std::string out = "[";
  for (size_t i = 0; i < items.size(); ++i) out += (i ? ", " : "") + json(items[i]);
  return out + "]";
}

std::vector<std::string> split(const std::string& text, char sep) {
  std::vector<std::string> out;
  std::stringstream s(text);
  std::string item;
  while (std::getline(s, item, sep))
    if (!item.empty()) out.push_back(item);
  return out;
}

struct Context {
  SceneLibrary library;
  VariationRanges ranges;
};

constexpr double kDt = 1.0 / 30.0;

int list(const Context& c) {
  for (const SceneSpec& s : c.library.scenes()) {
    const ClipVariation v = sampleClipVariation(c.ranges, 1);
    KinematicWorld world = KinematicWorld::referenceRoom(&v);
    ClipPlayer player(c.library, s.name, 1, v, world, world);
    std::printf("{\"scene\": %s, \"verbs\": %s, \"nouns\": %s, \"variants\": %zu, \"duration_s\": %.2f}\n",
                json(s.name).c_str(), jsonList(s.verbs).c_str(), jsonList(s.nouns).c_str(), s.variants.size(),
                player.duration());
  }
  return 0;
}

int captions(const Context& c, const std::string& scene, std::uint32_t seed, int count) {
  const ClipVariation v = sampleClipVariation(c.ranges, seed);
  const SceneSpec& spec = c.library.get(scene);
  const Performance perf = makePerformance(spec, seed, v);
  const CaptionGenerator generator(c.library);
  const auto caps = count > 0 ? generator.captions(spec, perf.variant, v.person.body, seed, count)
                              : generator.captions(spec, perf.variant, v.person.body, seed);
  std::printf("{\"scene\": %s, \"seed\": %u, \"clip_id\": %s, \"variant\": %s, \"verbs\": %s, \"nouns\": %s, "
              "\"subject_nouns\": %s, \"captions\": %s}\n",
              json(scene).c_str(), seed, json(perf.clip_id).c_str(), json(perf.variant).c_str(),
              jsonList(spec.verbs).c_str(), jsonList(spec.nouns).c_str(),
              jsonList(c.library.subjects().nouns).c_str(), jsonList(caps).c_str());
  return 0;
}

int run(const Context& c, const std::string& scene, std::uint32_t seed) {
  const ClipVariation v = sampleClipVariation(c.ranges, seed);
  KinematicWorld world = KinematicWorld::referenceRoom(&v);
  ClipPlayer player(c.library, scene, seed, v, world, world);
  std::printf("%s variant %s, planned %.2f s, person %.2f m\n", player.performance().clip_id.c_str(),
              player.performance().variant.c_str(), player.duration(), v.person.body.height);
  std::string phase = "";
  while (!player.finished() && player.time() < 60.0) {
    player.step(kDt);
    if (player.groundTruth().phase != phase) {
      phase = player.groundTruth().phase;
      const auto& grip = player.pose().grips[1];
      std::printf("%6.2f  %-12s  right palm (%.2f %.2f %.2f)  door %.2f  drawer %.2f  held %s/%s\n", player.time(),
                  phase.c_str(), grip.translation().x(), grip.translation().y(), grip.translation().z(),
                  world.articulation("door"), world.articulation("drawer"), world.heldBy(Hand::Left).c_str(),
                  world.heldBy(Hand::Right).c_str());
    }
  }
  std::printf("%6.2f  end\n", player.time());
  for (const auto& name : world.bodies()) {
    const auto pose = world.bodyPose(name);
    std::printf("  %-14s (%.2f %.2f %.2f)\n", name.c_str(), pose->translation().x(), pose->translation().y(),
                pose->translation().z());
  }
  std::printf("  lamp_switch %s\n", world.switchOn("lamp_switch") ? "on" : "off");
  for (const auto& e : player.actor().errors()) std::printf("ERROR %.2f %s: %s\n", e.time, e.phase.c_str(), e.message.c_str());
  return player.actor().errors().empty() ? 0 : 1;
}

int check(const Context& c, int seeds) {
  int failures = 0;
  for (const SceneSpec& s : c.library.scenes()) {
    double min_d = 1e9, max_d = 0;
    int errors = 0;
    std::string first;
    for (int seed = 1; seed <= seeds; ++seed) {
      const ClipVariation v = sampleClipVariation(c.ranges, seed);
      KinematicWorld world = KinematicWorld::referenceRoom(&v);
      ClipPlayer player(c.library, s.name, seed, v, world, world);
      while (!player.finished() && player.time() < 60.0) player.step(kDt);
      min_d = std::min(min_d, player.time());
      max_d = std::max(max_d, player.time());
      errors += static_cast<int>(player.actor().errors().size());
      if (first.empty() && !player.actor().errors().empty())
        first = "seed " + std::to_string(seed) + " " + player.actor().errors()[0].phase + ": " +
                player.actor().errors()[0].message;
    }
    std::printf("%-16s %5.1f .. %5.1f s  errors %d  %s\n", s.name.c_str(), min_d, max_d, errors, first.c_str());
    failures += errors;
  }
  return failures ? 1 : 0;
}

std::vector<SilhouetteMarker> markers(const KinematicWorld& world) {
  std::vector<SilhouetteMarker> out;
  for (const auto& name : world.bodies()) {
    const auto pose = world.bodyPose(name);
    out.push_back({pose->translation(), cv::Scalar(30, 110, 230)});
  }
  for (const char* a : {"door_handle", "drawer_handle", "chair_back", "chair_seat", "table_edge", "lamp_switch"})
    if (const auto p = world.anchor(a)) out.push_back({p->translation(), cv::Scalar(40, 160, 40)});
  return out;
}

int render(const Context& c, const std::string& scene, std::uint32_t seed, const std::string& out,
           std::vector<double> times) {
  const ClipVariation v = sampleClipVariation(c.ranges, seed);
  KinematicWorld world = KinematicWorld::referenceRoom(&v);
  ClipPlayer player(c.library, scene, seed, v, world, world);
  if (times.empty())
    for (int i = 0; i < 5; ++i) times.push_back(player.duration() * (0.1 + 0.2 * i));
  const cv::Size cell(260, 330);
  const double scale = 140.0;
  cv::Mat sheet(cell.height * 2, cell.width * static_cast<int>(times.size()), CV_8UC3, cv::Scalar(255, 255, 255));
  size_t next = 0;
  while (next < times.size() && player.time() < 60.0) {
    if (player.time() + 1e-9 >= times[next]) {
      char label[64];
      std::snprintf(label, sizeof(label), "%s %.1fs", player.groundTruth().phase.c_str(), player.time());
      const auto m = markers(world);
      drawSilhouette(player.pose(), SilhouetteView::Front, m, cell, scale, label)
          .copyTo(sheet(cv::Rect(cell.width * static_cast<int>(next), 0, cell.width, cell.height)));
      drawSilhouette(player.pose(), SilhouetteView::Side, m, cell, scale, "side")
          .copyTo(sheet(cv::Rect(cell.width * static_cast<int>(next), cell.height, cell.width, cell.height)));
      ++next;
      continue;
    }
    if (player.finished()) break;
    player.step(kDt);
  }
  cv::putText(sheet, player.performance().clip_id, cv::Point(6, sheet.rows - 8), cv::FONT_HERSHEY_SIMPLEX, 0.45,
              cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  if (!cv::imwrite(out, sheet)) {
    std::fprintf(stderr, "render: cannot write %s\n", out.c_str());
    return 1;
  }
  std::printf("wrote %s (%d x %d)\n", out.c_str(), sheet.cols, sheet.rows);
  return 0;
}

// One column per scene: front and side at a fraction of each clip.
int renderScenes(const Context& c, const std::vector<std::string>& scenes, std::uint32_t seed, double fraction,
                 const std::string& out) {
  const cv::Size cell(220, 300);
  const double scale = 125.0;
  cv::Mat sheet(cell.height * 2, cell.width * static_cast<int>(scenes.size()), CV_8UC3, cv::Scalar(255, 255, 255));
  for (size_t k = 0; k < scenes.size(); ++k) {
    const ClipVariation v = sampleClipVariation(c.ranges, seed + k);
    KinematicWorld world = KinematicWorld::referenceRoom(&v);
    ClipPlayer player(c.library, scenes[k], static_cast<std::uint32_t>(seed + k), v, world, world);
    while (!player.finished() && player.time() < fraction * player.duration()) player.step(kDt);
    const std::string label = scenes[k] + ": " + player.groundTruth().phase;
    const auto m = markers(world);
    drawSilhouette(player.pose(), SilhouetteView::Front, m, cell, scale, label)
        .copyTo(sheet(cv::Rect(cell.width * static_cast<int>(k), 0, cell.width, cell.height)));
    drawSilhouette(player.pose(), SilhouetteView::Side, m, cell, scale, "side")
        .copyTo(sheet(cv::Rect(cell.width * static_cast<int>(k), cell.height, cell.width, cell.height)));
  }
  if (!cv::imwrite(out, sheet)) {
    std::fprintf(stderr, "render-scenes: cannot write %s\n", out.c_str());
    return 1;
  }
  std::printf("wrote %s (%d x %d)\n", out.c_str(), sheet.cols, sheet.rows);
  return 0;
}

int stream(const Context& c, double seconds, const std::string& mode, const std::vector<std::string>& scenes) {
  ScheduleSpec spec;
  if (!parseScheduleMode(mode, &spec.mode)) {
    std::fprintf(stderr, "stream: mode must be random, list or repeat\n");
    return 2;
  }
  spec.scenes = scenes;
  spec.order_seed = 7;
  spec.person_seed = 7;
  KinematicWorld world = KinematicWorld::referenceRoom();
  StreamScheduler scheduler(c.library, c.ranges, spec, world, world);
  std::string last;
  while (scheduler.time() < seconds) {
    scheduler.step(kDt);
    const GroundTruth& g = scheduler.groundTruth();
    const std::string now = g.clip_id + " " + g.phase;
    if (now != last) {
      std::printf("%7.2f  %-22s %-12s start %7.2f end %7.2f\n", scheduler.time(), g.clip_id.c_str(), g.phase.c_str(),
                  g.start, g.end);
      last = now;
    }
  }
  for (const auto& e : scheduler.actor().errors())
    std::printf("ERROR %.2f %s: %s\n", e.time, e.phase.c_str(), e.message.c_str());
  return scheduler.actor().errors().empty() ? 0 : 1;
}

int usage() {
  std::fprintf(stderr,
               "usage: person_scenes [--scenes FILE] [--variations FILE] [--nominal] COMMAND ...\n"
               "  list | captions SCENE SEED [COUNT] | run SCENE SEED | check [SEEDS]\n"
               "  render SCENE SEED OUT.png [T1,T2,...] | render-scenes OUT.png S1,S2,... [SEED] [FRACTION]\n"
               "  stream SECONDS [random|list|repeat] [S1,S2,...]\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  std::string scenes_file = std::string(BALA_CONFIG_DIR) + "/scenes.yaml";
  std::string variations_file = std::string(BALA_CONFIG_DIR) + "/variations.yaml";
  bool nominal = false;
  std::vector<std::string> args;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--scenes" && i + 1 < argc) {
      scenes_file = argv[++i];
    } else if (a == "--variations" && i + 1 < argc) {
      variations_file = argv[++i];
    } else if (a == "--nominal") {
      nominal = true;
    } else {
      args.push_back(a);
    }
  }
  if (args.empty()) return usage();
  try {
    Context c{SceneLibrary::load(scenes_file), loadVariationRanges(variations_file)};
    if (nominal) c.ranges = c.ranges.nominal();
    const std::string& cmd = args[0];
    if (cmd == "list") return list(c);
    if (cmd == "captions" && args.size() >= 3)
      return captions(c, args[1], static_cast<std::uint32_t>(std::stoul(args[2])), args.size() > 3 ? std::stoi(args[3]) : 0);
    if (cmd == "run" && args.size() == 3) return run(c, args[1], static_cast<std::uint32_t>(std::stoul(args[2])));
    if (cmd == "check") return check(c, args.size() > 1 ? std::stoi(args[1]) : 3);
    if (cmd == "render" && args.size() >= 4) {
      std::vector<double> times;
      if (args.size() > 4)
        for (const auto& t : split(args[4], ',')) times.push_back(std::stod(t));
      return render(c, args[1], static_cast<std::uint32_t>(std::stoul(args[2])), args[3], times);
    }
    if (cmd == "render-scenes" && args.size() >= 3)
      return renderScenes(c, split(args[2], ','), args.size() > 3 ? static_cast<std::uint32_t>(std::stoul(args[3])) : 1,
                          args.size() > 4 ? std::stod(args[4]) : 0.55, args[1]);
    if (cmd == "stream" && args.size() >= 2)
      return stream(c, std::stod(args[1]), args.size() > 2 ? args[2] : "random",
                    args.size() > 3 ? split(args[3], ',') : std::vector<std::string>());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "person_scenes: %s\n", e.what());
    return 1;
  }
  return usage();
}
