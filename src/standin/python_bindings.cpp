// Python binding of the clip renderer (module bala._standin): the offline exporter
// (bala.corpus_export, `rosrun bala export_corpus`) renders each clip in-process with the
// very world, person and renderer the baxter_standin node runs, without a ROS master. The
// GIL is released while a clip renders, and every ClipSource builds its own World per clip,
// so worker processes (or threads) render independently.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cstdint>
#include <cstring>
#include <memory>
#include <stdexcept>

#include "bala/person/captions.h"
#include "bala/person/scene_spec.h"
#include "bala/person/variations.h"
#include "bala/standin/clip_renderer.h"
#include "bala/standin/world_settings.h"

namespace py = pybind11;
using namespace bala;

namespace {

class ClipSource {
 public:
  ClipSource(const std::string& world_file, const std::string& urdf_file, const std::string& scenes_file,
             const std::string& variations_file)
      : settings_(standin::loadWorldSettings(world_file)),
        robot_(standin::RobotModel::fromUrdfFile(urdf_file)),
        library_(person::SceneLibrary::load(scenes_file)),
        ranges_(person::loadVariationRanges(variations_file)),
        captions_(library_) {}

  std::vector<std::string> scenes() const { return library_.names(); }

  // Renders one clip: {"frames": uint8 [T, H, W, 3] RGB, "meta": per-clip metadata with
  // per-frame ground truth (doc/corpus_format.md), "errors": script errors}.
  // appearance_seed < 0: the clip's look (person, lighting, camera, objects, image noise)
  // is drawn from `seed` like its performance; >= 0: from appearance_seed, so that clips of
  // different scenes can share one person in one room (bala.corpus_export, shared appearance).
  // start_from_seed: with an appearance seed, the person still starts the performance where
  // `seed` puts them (start offset and heading), as every performance of the live stream does
  // (person::StreamScheduler::prepare): one world, a new start each time.
  py::dict render(const std::string& scene, std::uint32_t seed, double rate_hz, int width, int height,
                  std::int64_t appearance_seed, bool start_from_seed) {
    if (appearance_seed > static_cast<std::int64_t>(UINT32_MAX))
      throw std::invalid_argument("appearance_seed must be < 2^32 (or negative: the clip's seed)");
    const std::uint32_t look_seed = appearance_seed < 0 ? seed : static_cast<std::uint32_t>(appearance_seed);
    const person::SceneSpec* found = library_.find(scene);
    if (!found) {
      std::string known;
      for (const std::string& name : library_.names()) known += (known.empty() ? "" : ", ") + name;
      throw std::invalid_argument("unknown scene '" + scene + "'; known: " + known);
    }
    const person::SceneSpec& spec = *found;
    if (width <= 0 || height <= 0 || !(rate_hz > 0.0)) throw std::invalid_argument("size and rate must be positive");
    standin::ClipRenderOptions options;
    options.rate_hz = rate_hz;
    options.width = width;
    options.height = height;
    std::vector<std::uint8_t> all, frame;
    std::vector<standin::ClipFrame> truth;
    std::vector<std::string> errors;
    std::string variant;
    person::BodyParams body;
    {
      py::gil_scoped_release release;
      person::ClipVariation variation = person::sampleClipVariation(ranges_, look_seed);
      if (start_from_seed) {
        const person::PersonSample own = person::samplePerson(ranges_.person, seed);
        variation.person.start_offset_m = own.start_offset_m;
        variation.person.start_yaw_rad = own.start_yaw_rad;
      }
      standin::ClipRenderer clip(settings_, robot_, library_, scene, seed, variation, options);
      standin::ClipFrame g;
      while (clip.next(&frame, &g)) {
        all.insert(all.end(), frame.begin(), frame.end());
        truth.push_back(g);
      }
      for (const person::ScriptError& e : clip.errors()) errors.push_back(e.phase + ": " + e.message);
      variant = clip.player().performance().variant;
      body = variation.person.body;
    }
    const py::ssize_t t = static_cast<py::ssize_t>(truth.size());
    py::array_t<std::uint8_t> frames({t, static_cast<py::ssize_t>(height), static_cast<py::ssize_t>(width),
                                      static_cast<py::ssize_t>(3)});
    if (!all.empty()) std::memcpy(frames.mutable_data(), all.data(), all.size());

    py::dict meta;
    meta["id"] = person::clipId(scene, seed);
    meta["scene"] = scene;
    meta["seed"] = seed;
    meta["appearance_seed"] = look_seed;
    meta["start_seed"] = start_from_seed ? seed : look_seed;
    meta["rate_hz"] = rate_hz;
    meta["variant"] = variant;
    meta["captions"] = captions_.captions(spec, variant, body, seed);
    meta["verbs"] = spec.verbs;
    meta["nouns"] = spec.nouns;
    py::list per_frame;
    for (const standin::ClipFrame& g : truth) {
      py::dict f;
      f["t"] = g.t;
      f["phase"] = g.phase;
      py::dict visible;
      for (const auto& v : g.visible) visible[py::str(v.first)] = v.second;
      f["visible"] = visible;
      per_frame.append(f);
    }
    meta["frames"] = per_frame;
    py::dict out;
    out["frames"] = frames;
    out["meta"] = meta;
    out["errors"] = errors;
    return out;
  }

 private:
  standin::WorldSettings settings_;
  std::shared_ptr<const standin::RobotModel> robot_;
  person::SceneLibrary library_;
  person::VariationRanges ranges_;
  person::CaptionGenerator captions_;
};

}  // namespace

PYBIND11_MODULE(_standin, m) {
  m.doc() = "bala stand-in clip renderer: the person performing a scene in the Bullet world, head camera frames";
  py::class_<ClipSource>(m, "ClipSource")
      .def(py::init<const std::string&, const std::string&, const std::string&, const std::string&>(),
           py::arg("world_file"), py::arg("urdf_file"), py::arg("scenes_file"), py::arg("variations_file"))
      .def("scenes", &ClipSource::scenes)
      .def("render", &ClipSource::render, py::arg("scene"), py::arg("seed"), py::arg("rate_hz") = 10.0,
           py::arg("width") = 227, py::arg("height") = 227, py::arg("appearance_seed") = -1,
           py::arg("start_from_seed") = false);
}
