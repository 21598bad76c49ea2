// Python binding of QLearnerCore (module bala._q_core), so that the offline evaluation runs
// the very code the q_learner node runs, in-process, without a ROS master.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <stdexcept>

#include "bala/q_learner/q_learner_core.h"
#include "bala/q_learner/settings_table.h"

namespace py = pybind11;
using namespace bala;

namespace {

QLearnerSettings settingsFrom(const py::dict& values) {
  QLearnerSettings settings;
  for (const auto& item : values) {
    const std::string name = py::str(item.first);
    std::string error;
    if (!setQLearnerSetting(&settings, name, item.second.cast<double>(), &error)) throw std::invalid_argument(error);
  }
  return settings;
}

py::dict questionDict(const Question& q) {
  py::dict d;
  d["id"] = q.id;
  d["kind"] = questionKindName(q.kind);
  d["text"] = q.text;
  d["proposed_scene"] = q.proposed_scene;
  d["candidates"] = q.candidates;
  d["timeout"] = q.timeout_s;
  d["stamp"] = q.stamp_s;
  return d;
}

py::tuple outcome(const Outcome& o) { return py::make_tuple(o.ok, o.message); }

TransferPriors priorsFrom(const std::vector<std::pair<std::uint32_t, float>>& priors) { return priors; }

class PyQLearner {
 public:
  PyQLearner(const py::dict& settings, const std::string& path) : core_(settingsFrom(settings)) {
    OpenReport report;
    std::string error;
    if (!core_.open(path, &report, &error)) throw std::runtime_error("q_learner memory: " + error);
  }

  py::dict observe(const std::vector<std::uint32_t>& ids, const std::vector<std::uint8_t>& kinds,
                   const std::vector<float>& weights, double window_start, double window_end, double now,
                   const std::vector<float>& verb_vector) {
    WordsFrame frame;
    frame.verb_vector = verb_vector;
    frame.ids = ids;
    frame.kinds = kinds;
    frame.weights = weights;
    frame.window_start_s = window_start;
    frame.window_end_s = window_end;
    FrameDecision decision;
    std::string reason;
    if (!core_.observe(frame, now, &decision, &reason)) throw std::invalid_argument(reason);
    py::dict d;
    d["scenes"] = decision.scenes;
    d["confidences"] = decision.confidences;
    d["stable"] = decision.stable;
    d["decision"] = decision.decision;
    d["decision_confidence"] = decision.decision_confidence;
    d["novelty"] = decision.novelty.score;
    d["unknown_mass"] = decision.novelty.unknown_mass;
    d["instability"] = decision.novelty.instability;
    d["far_from_memory"] = decision.novelty.far_from_memory;
    d["memory_distance"] = decision.novelty.memory_distance;
    d["evidence"] = decision.evidence;
    d["top_remembered"] = decision.top_remembered;
    d["look_drift"] = decision.look_drift;
    d["verb_vector_mismatch"] = decision.verb_vector_mismatch;
    d["waiting"] = static_cast<int>(decision.waiting);
    d["trigger"] = questionKindName(decision.trigger);
    d["interactions"] = decision.interactions;
    d["question"] = decision.question ? py::object(questionDict(*decision.question)) : py::object(py::none());
    return d;
  }

  py::tuple answer(std::uint32_t question_id, int value, const std::string& scene_name, bool will_demonstrate,
                   const std::vector<std::pair<std::uint32_t, float>>& priors, double now) {
    if (value < 0 || value > 2) throw std::invalid_argument("answer must be 0 (UNKNOWN), 1 (YES) or 2 (NO)");
    HumanAnswer a;
    a.question_id = question_id;
    a.answer = static_cast<AnswerValue>(value);
    a.scene_name = scene_name;
    a.will_demonstrate = will_demonstrate;
    return outcome(core_.answer(a, priorsFrom(priors), now));
  }

  py::list scenes() const {
    py::list out;
    for (const SceneSummary& s : core_.scenes()) {
      py::dict d;
      d["name"] = s.name;
      d["interactions"] = s.interactions;
      d["positives"] = s.positives;
      d["negatives"] = s.negatives;
      d["stable"] = s.stable;
      out.append(d);
    }
    return out;
  }

  py::list takeEvents() {
    static const char* kinds[] = {"learned", "reinforced", "forgotten", "reset"};
    py::list out;
    for (const SceneChange& change : core_.takeEvents()) {
      py::list window;
      for (const ActiveState& state : change.window) window.append(py::make_tuple(state.id, state.activation));
      py::dict d;
      d["kind"] = kinds[change.kind];
      d["scene"] = change.scene;
      d["window"] = window;
      out.append(d);
    }
    return out;
  }

  QLearnerCore core_;
};

}  // namespace

PYBIND11_MODULE(_q_core, m) {
  m.doc() = "bala's Q-matrix learner core (the code the q_learner node runs)";
  m.def("setting_names", &qLearnerSettingNames, "parameter names of config/q_learner.yaml that set the core");
  m.def("default_settings", [] {
    py::dict d;
    const QLearnerSettings defaults;
    for (const std::string& name : qLearnerSettingNames()) {
      double value = 0.0;
      getQLearnerSetting(defaults, name, &value);
      d[name.c_str()] = value;
    }
    return d;
  });
  m.attr("UNKNOWN") = 0;
  m.attr("YES") = 1;
  m.attr("NO") = 2;
  py::class_<PyQLearner>(m, "QLearner")
      .def(py::init<const py::dict&, const std::string&>(), py::arg("settings") = py::dict(), py::arg("path") = "",
           "settings: {parameter name: value} as in config/q_learner.yaml; path: SQLite memory, '' = RAM only")
      .def("observe", &PyQLearner::observe, py::arg("ids"), py::arg("kinds"), py::arg("weights"),
           py::arg("window_start"), py::arg("window_end"), py::arg("now"), py::arg("verb_vector") = std::vector<float>())
      .def("answer", &PyQLearner::answer, py::arg("question_id"), py::arg("answer"), py::arg("scene_name") = "",
           py::arg("will_demonstrate") = false, py::arg("priors") = std::vector<std::pair<std::uint32_t, float>>(),
           py::arg("now") = 0.0)
      .def("label", [](PyQLearner& self, const std::string& name, const std::vector<std::pair<std::uint32_t, float>>& priors,
                       double now) { return outcome(self.core_.label(name, priors, now)); },
           py::arg("name"), py::arg("priors") = std::vector<std::pair<std::uint32_t, float>>(), py::arg("now") = 0.0)
      .def("forget", [](PyQLearner& self, const std::string& name, double now) { return outcome(self.core_.forget(name, now)); },
           py::arg("name"), py::arg("now") = 0.0)
      .def("tick", [](PyQLearner& self, double now) { return self.core_.tick(now); }, py::arg("now"))
      .def("abandon", [](PyQLearner& self, std::uint32_t id, double now, const std::string& why) {
             return outcome(self.core_.abandonQuestion(id, now, why)); })
      .def("has_scene", [](const PyQLearner& self, const std::string& name) { return self.core_.hasScene(name); })
      .def("outstanding_question", [](const PyQLearner& self) -> py::object {
             const auto q = self.core_.outstandingQuestion();
             return q ? py::object(questionDict(*q)) : py::object(py::none()); })
      .def("scenes", &PyQLearner::scenes)
      .def("exemplars", [](const PyQLearner& self) {
             std::vector<std::size_t> out;
             for (std::size_t c = 0; c < self.core_.episodes().columns(); ++c) out.push_back(self.core_.episodes().exemplars(c).size());
             return out; }, "verb vectors remembered per scene (column order)")
      .def("take_events", &PyQLearner::takeEvents)
      .def_property_readonly("interactions", [](const PyQLearner& self) { return self.core_.counters().interactions; });
}
