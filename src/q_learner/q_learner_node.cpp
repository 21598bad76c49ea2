#include "bala/ros/q_learner_node.h"

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "bala/AskHuman.h"
#include "bala/Associate.h"
#include "bala/QMatrixView.h"
#include "bala/SceneBelief.h"
#include "bala/SceneEvent.h"
#include "bala/q_learner/settings_table.h"
#include "bala/q_learner/validation.h"

namespace bala {

namespace {

std::string expandHome(const std::string& path) {
  const char* home = std::getenv("HOME");
  if (path.size() >= 1 && path[0] == '~' && (path.size() == 1 || path[1] == '/') && home)
    return std::string(home) + path.substr(1);
  return path;
}

std::vector<std::string> tokens(const std::string& name) {
  std::vector<std::string> out;
  std::string current;
  for (char c : name + " ") {
    if (c == '_' || c == ' ') {
      if (!current.empty()) out.push_back(current);
      current.clear();
    } else {
      current += c;
    }
  }
  return out;
}

}  // namespace

std::string defaultQDatabasePath() {
  const char* ros_home = std::getenv("ROS_HOME");
  const std::string base = ros_home && *ros_home ? std::string(ros_home) : expandHome("~/.ros");
  return base + "/bala/q_matrix.sqlite";
}

QLearnerNode::QLearnerNode(const ros::NodeHandle& nh, const ros::NodeHandle& pnh) : nh_(nh), pnh_(pnh) {}

QLearnerNode::~QLearnerNode() {
  // Teacher calls return when ROS shuts their connections down; wait for them, since they use this object.
  std::lock_guard<std::mutex> lock(calls_mutex_);
  for (auto& call : calls_) call.wait();
}

// The node's own private parameters (beside the core's settings, qLearnerSettingNames()).
static const std::vector<std::string>& nodeParameterNames() {
  static const std::vector<std::string> names = {
      "associate_service", "associate_wait", "ask_enabled", "max_pending_calls", "warn_throttle", "words_queue_size",
      "use_verb_vectors", "verb_vector_max_age", "tick_period", "q_matrix_rate", "q_matrix_rows", "q_matrix_order",
      "database_path", "on_corrupt_memory"};
  return names;
}

bool QLearnerNode::start(std::string* error) {
  std::vector<std::string> known = qLearnerSettingNames();
  known.insert(known.end(), nodeParameterNames().begin(), nodeParameterNames().end());
  std::vector<std::string> all;
  if (ros::param::getParamNames(all)) {
    const std::vector<std::string> unknown = unknownParameters(all, pnh_.getNamespace(), known);
    if (!unknown.empty()) {
      std::string list;
      for (const std::string& key : unknown) list += (list.empty() ? "~" : ", ~") + key;
      *error = "unknown parameter" + std::string(unknown.size() > 1 ? "s " : " ") + list +
               " (misspelt? every parameter is listed in config/q_learner.yaml)";
      return false;
    }
  }
  QLearnerSettings s;
  for (const std::string& name : qLearnerSettingNames()) {
    if (!pnh_.hasParam(name)) continue;  // absent: the documented default
    SettingKind kind = SettingKind::kNumber;
    qLearnerSettingKind(name, &kind);
    // The on/off settings are YAML booleans (true / false) and the others numbers: a value of the
    // other type (1 for true, true for 1) is refused rather than converted.
    double value = 0.0;
    bool flag = false;
    const bool read = kind == SettingKind::kBoolean ? pnh_.getParam(name, flag) : pnh_.getParam(name, value);
    if (!read) {
      *error = "~" + name +
               (kind == SettingKind::kBoolean ? " must be a boolean, true or false (not a number or a string)"
                                              : " must be " + qLearnerSettingRange(name) + " (not a boolean or a string)") +
               " (see config/q_learner.yaml)";
      return false;
    }
    if (kind == SettingKind::kBoolean) value = flag ? 1.0 : 0.0;
    std::string problem;
    if (!setQLearnerSetting(&s, name, value, &problem)) {
      *error = problem + " (~" + name + ", see config/q_learner.yaml)";
      return false;
    }
  }
  pnh_.param<std::string>("associate_service", associate_service_, "associate");
  pnh_.param("associate_wait", associate_wait_s_, 0.2);
  pnh_.param("ask_enabled", ask_enabled_, true);
  pnh_.param("max_pending_calls", max_pending_calls_, 2);
  pnh_.param("warn_throttle", warn_throttle_s_, 5.0);
  int words_queue = 10;
  pnh_.param("words_queue_size", words_queue, 10);
  bool use_verb_vectors = true;
  pnh_.param("use_verb_vectors", use_verb_vectors, true);
  pnh_.param("verb_vector_max_age", verb_vector_max_age_s_, 0.5);
  double tick_period = 0.5;
  pnh_.param("tick_period", tick_period, 0.5);
  double q_matrix_rate = 1.0;
  pnh_.param("q_matrix_rate", q_matrix_rate, 1.0);
  pnh_.param("q_matrix_rows", q_matrix_rows_, 24);
  std::string q_matrix_order;
  pnh_.param<std::string>("q_matrix_order", q_matrix_order, "active");
  if (!parseRowOrder(q_matrix_order, &q_matrix_order_)) {
    *error = "~q_matrix_order must be 'active' or 'strongest', not '" + q_matrix_order + "' (see config/q_learner.yaml)";
    return false;
  }
  if (!std::isfinite(q_matrix_rate) || q_matrix_rate < 0.0 || q_matrix_rows_ < 1) {
    *error = "~q_matrix_rate must be >= 0 and ~q_matrix_rows >= 1 (see config/q_learner.yaml)";
    return false;
  }
  std::string path;
  pnh_.param<std::string>("database_path", path, defaultQDatabasePath());
  path = expandHome(path);
  std::string on_corrupt_text;
  pnh_.param<std::string>("on_corrupt_memory", on_corrupt_text, "refuse");
  OnCorruptMemory on_corrupt = OnCorruptMemory::kRefuse;
  if (!parseOnCorruptMemory(on_corrupt_text, &on_corrupt)) {
    *error = "~on_corrupt_memory must be 'refuse', 'repair' or 'start_empty', not '" + on_corrupt_text +
             "' (see config/q_learner.yaml)";
    return false;
  }

  core_.configure(s);
  OpenReport report;
  // A memory locked by another process is waited for, never taken for a damaged one.
  while (!core_.open(path, &report, error, on_corrupt)) {
    if (report.refused) {
      *error += ". To keep every intact scene, run `rosrun bala repair_memory " + path +
                "` while q_learner is stopped, or start it with ~on_corrupt_memory: repair; to start an empty "
                "memory instead (the file is kept, moved aside), set ~on_corrupt_memory: start_empty "
                "(see doc/learner.md, \"The memory\")";
      return false;
    }
    if (!report.locked || !ros::ok()) return false;
    ROS_WARN_THROTTLE(10.0, "q_learner: %s; waiting for the lock to be released", error->c_str());
    ros::Duration(1.0).sleep();
  }
  if (report.repaired) {
    ROS_WARN("q_learner: the memory %s failed its checks (%s) and was repaired: %s; the original was kept as %s",
             path.c_str(), report.problem.c_str(), report.repair.summary().c_str(), report.moved_to.c_str());
  } else if (report.moved_aside) {
    ROS_ERROR("q_learner: the memory %s failed its checks (%s); it was moved to %s and an empty memory was started "
              "(~on_corrupt_memory: start_empty)",
              path.c_str(), report.problem.c_str(), report.moved_to.c_str());
  }
  std::ostringstream scenes;
  for (const SceneSummary& scene : core_.scenes()) scenes << " " << scene.name << (scene.stable ? "(stable)" : "");
  ROS_INFO("q_learner: memory %s: %s%zu scenes%s, %zu states, %lu interactions", path.empty() ? "(RAM only)" : path.c_str(),
           report.created ? "new, " : "", core_.scenes().size(), scenes.str().c_str(), core_.matrix().rows(),
           static_cast<unsigned long>(core_.counters().interactions));

  belief_pub_ = nh_.advertise<SceneBelief>("belief", 10);
  events_pub_ = nh_.advertise<bala::SceneEvent>("scene_events", 10);
  label_srv_ = nh_.advertiseService("label", &QLearnerNode::labelService, this);
  forget_srv_ = nh_.advertiseService("forget", &QLearnerNode::forgetService, this);
  list_srv_ = nh_.advertiseService("list_scenes", &QLearnerNode::listScenesService, this);
  save_srv_ = nh_.advertiseService("save", &QLearnerNode::saveService, this);
  reset_srv_ = nh_.advertiseService("reset", &QLearnerNode::resetService, this);
  words_sub_ = nh_.subscribe("words", static_cast<std::uint32_t>(std::max(1, words_queue)), &QLearnerNode::wordsCallback, this);
  if (use_verb_vectors)
    verb_vector_sub_ = nh_.subscribe("verb_vector", 10, &QLearnerNode::verbVectorCallback, this);
  tick_timer_ = nh_.createTimer(ros::Duration(std::max(0.05, tick_period)), &QLearnerNode::tickCallback, this);
  if (q_matrix_rate > 0.0) {
    q_matrix_pub_ = nh_.advertise<QMatrixView>("q_matrix_view", 1);
    q_matrix_timer_ = nh_.createTimer(ros::Duration(1.0 / q_matrix_rate), &QLearnerNode::qMatrixCallback, this);
  }
  return true;
}

void QLearnerNode::qMatrixCallback(const ros::TimerEvent&) {
  if (q_matrix_pub_.getNumSubscribers() == 0) return;  // the view costs a pass over the matrix
  QMatrixView view;
  view.header.stamp = ros::Time::now();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const QMatrixRows rows = selectRows(core_.matrix(), core_.lastWindow(), static_cast<std::size_t>(q_matrix_rows_),
                                        q_matrix_order_);
    for (const SceneSummary& scene : core_.scenes()) view.scenes.push_back(scene.name);
    view.ids = rows.ids;
    view.activations = rows.activations;
    view.values = rows.values;
    for (std::uint32_t id : rows.ids) {
      const auto it = word_of_id_.find(id);
      view.words.push_back(it == word_of_id_.end() ? std::string() : it->second);
    }
    view.total_states = static_cast<std::uint32_t>(core_.matrix().rows());
  }
  q_matrix_pub_.publish(view);
}

void QLearnerNode::rememberWords(const SceneWords& msg) {
  if (msg.words.size() != msg.ids.size()) return;
  for (std::size_t i = 0; i < msg.ids.size(); ++i) {
    if (msg.words[i].empty() || word_of_id_.count(msg.ids[i]) || word_of_id_.size() >= max_words_) continue;
    word_of_id_[msg.ids[i]] = msg.words[i];
    ids_of_word_[msg.words[i]].push_back(msg.ids[i]);
  }
}

TransferPriors QLearnerNode::priorsFor(const std::string& scene_name) const {
  // The knowledge graph's words for the scene's name, as far as the stream has shown them:
  // "wipe_table" -> the ids of "wipe" and "table" (and "tables"/"table" for a plural token).
  TransferPriors priors;
  for (const std::string& token : tokens(scene_name)) {
    std::vector<std::string> forms = {token};
    if (token.size() > 3 && token.back() == 's') forms.push_back(token.substr(0, token.size() - 1));
    for (const std::string& form : forms) {
      const auto it = ids_of_word_.find(form);
      if (it == ids_of_word_.end()) continue;
      for (std::uint32_t id : it->second) priors.emplace_back(id, 1.0f);
    }
  }
  return priors;
}

TransferPriors QLearnerNode::graphPriors(const std::string& scene_name) {
  // The label's words and what the knowledge graph associates with them ("wipe_table" ->
  // wipe, table, clean, desk, ...): the paper's transfer from learned to related scenes.
  if (associate_service_.empty()) return {};
  ros::ServiceClient client = nh_.serviceClient<Associate>(associate_service_);
  if (!client.waitForExistence(ros::Duration(associate_wait_s_))) return {};
  Associate srv;
  srv.request.text = scene_name;
  if (!client.call(srv) || !srv.response.success) {
    ROS_WARN_THROTTLE(warn_throttle_s_, "q_learner: no knowledge-graph priors for '%s' from %s%s%s",
                      scene_name.c_str(), client.getService().c_str(), srv.response.message.empty() ? "" : ": ",
                      srv.response.message.c_str());
    return {};
  }
  TransferPriors priors;
  for (std::size_t i = 0; i < srv.response.seed_ids.size() && i < srv.response.seed_weights.size(); ++i)
    priors.emplace_back(srv.response.seed_ids[i], srv.response.seed_weights[i]);
  for (std::size_t i = 0; i < srv.response.ids.size() && i < srv.response.weights.size(); ++i)
    priors.emplace_back(srv.response.ids[i], srv.response.weights[i]);
  return priors;
}

TransferPriors QLearnerNode::mergePriors(const TransferPriors& a, const TransferPriors& b) {
  std::unordered_map<std::uint32_t, float> best;
  std::vector<std::uint32_t> order;
  for (const TransferPriors* list : {&a, &b}) {
    for (const auto& prior : *list) {
      if (!std::isfinite(prior.second)) continue;
      const float weight = std::min(1.0f, std::max(0.0f, prior.second));
      auto it = best.find(prior.first);
      if (it == best.end()) {
        best.emplace(prior.first, weight);
        order.push_back(prior.first);
      } else {
        it->second = std::max(it->second, weight);
      }
    }
  }
  TransferPriors merged;
  for (std::uint32_t id : order) merged.emplace_back(id, best[id]);
  return merged;
}

void QLearnerNode::verbVectorCallback(const FeatureVector::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!verb_vectors_.empty() && msg->header.stamp < verb_vectors_.back().first) verb_vectors_.clear();  // time went back
  std::string reason;
  if (!validateVerbVector(msg->data, &reason)) {
    // Costs this frame's memory signal only: its words are still learned from, without a vector.
    ++bad_verb_vectors_;
    ROS_WARN_THROTTLE(warn_throttle_s_,
                      "q_learner: verb vector stamped %.3f s refused (%s); its frame is used without one "
                      "(%lu refused so far)",
                      msg->header.stamp.toSec(), reason.c_str(), static_cast<unsigned long>(bad_verb_vectors_));
    verb_vectors_.emplace_back(msg->header.stamp, std::vector<float>());
  } else {
    verb_vectors_.emplace_back(msg->header.stamp, msg->data);
  }
  while (verb_vectors_.size() > 20) verb_vectors_.pop_front();  // 2 s at 10 Hz: words follow their vector closely
}

std::vector<float> QLearnerNode::verbVectorFor(const ros::Time& stamp) const {
  for (auto it = verb_vectors_.rbegin(); it != verb_vectors_.rend(); ++it) {
    if (it->first > stamp) continue;
    if ((stamp - it->first).toSec() <= verb_vector_max_age_s_) return it->second;
    break;
  }
  return {};
}

void QLearnerNode::wordsCallback(const SceneWords::ConstPtr& msg) {
  WordsFrame frame;
  frame.ids = msg->ids;
  frame.kinds = msg->kinds;
  frame.weights = msg->weights;
  frame.window_start_s = msg->window_start.toSec();
  frame.window_end_s = msg->window_end.toSec();
  FrameDecision decision;
  std::string reason;
  std::vector<SceneChange> events;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    frame.verb_vector = verbVectorFor(msg->header.stamp);
    if (!core_.observe(frame, ros::Time::now().toSec(), &decision, &reason)) {
      ++rejected_;
      ROS_WARN_THROTTLE(warn_throttle_s_, "q_learner: words message refused (%lu so far): %s",
                        static_cast<unsigned long>(rejected_), reason.c_str());
      return;
    }
    if (decision.verb_vector_mismatch)
      ROS_WARN_THROTTLE(warn_throttle_s_,
                        "q_learner: the verb vector has %zu values, the remembered ones %zu: the episodic memory is "
                        "not used (the LSTM model changed? /bala/reset starts a new memory)",
                        frame.verb_vector.size(), core_.episodes().dim());
    rememberWords(*msg);
    events = core_.takeEvents();
  }
  SceneBelief belief;
  belief.header = msg->header;
  belief.scenes = decision.scenes;
  belief.confidences = decision.confidences;
  belief.stable.assign(decision.stable.begin(), decision.stable.end());
  belief.decision = decision.decision;
  belief.decision_confidence = decision.decision_confidence;
  belief.novelty = decision.novelty.score;
  belief.unknown_mass = decision.novelty.unknown_mass;
  belief.instability = decision.novelty.instability;
  belief.far_from_memory = decision.novelty.far_from_memory;
  belief.waiting_for = static_cast<std::uint8_t>(decision.waiting);
  belief.interactions = static_cast<std::uint32_t>(decision.interactions);
  belief_pub_.publish(belief);
  publishEvents(events);
  if (decision.question) ask(*decision.question);
}

void QLearnerNode::reapFinishedCalls() {
  std::lock_guard<std::mutex> lock(calls_mutex_);
  for (auto it = calls_.begin(); it != calls_.end();) {
    if (it->wait_for(std::chrono::seconds(0)) == std::future_status::ready) it = calls_.erase(it);
    else ++it;
  }
}

void QLearnerNode::ask(const Question& question) {
  reapFinishedCalls();
  std::string refusal;
  {
    std::lock_guard<std::mutex> lock(calls_mutex_);
    if (!ask_enabled_) {
      refusal = "asking is disabled (~ask_enabled false)";
    } else if (static_cast<int>(calls_.size()) >= max_pending_calls_) {
      refusal = std::to_string(calls_.size()) + " earlier calls to ask_human have not returned";
    } else {
      ROS_INFO("q_learner: question %u (%s): %s", question.id, questionKindName(question.kind), question.text.c_str());
      calls_.push_back(std::async(std::launch::async, [this, question] { callTeacher(question); }));
      return;
    }
  }
  std::lock_guard<std::mutex> lock(mutex_);
  const Outcome outcome = core_.abandonQuestion(question.id, ros::Time::now().toSec(), refusal);
  ROS_WARN_THROTTLE(warn_throttle_s_, "q_learner: %s", outcome.message.c_str());
}

void QLearnerNode::callTeacher(const Question& question) {
  AskHuman srv;
  srv.request.question_id = question.id;
  srv.request.text = question.text;
  srv.request.proposed_scene = question.proposed_scene;
  srv.request.candidates = question.candidates;
  srv.request.timeout = static_cast<float>(question.timeout_s);
  srv.request.stamp = ros::Time(std::max(0.0, question.stamp_s));
  ros::ServiceClient client = nh_.serviceClient<AskHuman>("ask_human");
  const bool delivered = client.call(srv);
  // The knowledge graph's associations of a named scene's words: a service call, outside the lock.
  const TransferPriors graph =
      delivered && !srv.response.scene_name.empty() ? graphPriors(srv.response.scene_name) : TransferPriors();
  std::vector<SceneChange> events;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const double now = ros::Time::now().toSec();
    if (!delivered) {
      const Outcome outcome = core_.abandonQuestion(question.id, now, "the call to " + client.getService() + " failed");
      ROS_WARN_THROTTLE(warn_throttle_s_, "q_learner: %s (is a teacher running?)", outcome.message.c_str());
      return;
    }
    HumanAnswer answer;
    answer.question_id = srv.response.question_id;
    answer.answer = static_cast<AnswerValue>(srv.response.answer);
    answer.scene_name = srv.response.scene_name;
    answer.will_demonstrate = srv.response.will_demonstrate;
    const TransferPriors priors = answer.scene_name.empty() || core_.hasScene(answer.scene_name)
                                      ? TransferPriors()
                                      : mergePriors(priorsFor(answer.scene_name), graph);
    const Outcome outcome = core_.answer(answer, priors, now);
    if (outcome.ok) {
      ROS_INFO("q_learner: answer to question %u: %s", question.id, outcome.message.c_str());
    } else {
      ROS_WARN("q_learner: %s", outcome.message.c_str());
    }
    events = core_.takeEvents();
  }
  publishEvents(events);
}

void QLearnerNode::tickCallback(const ros::TimerEvent&) {
  std::lock_guard<std::mutex> lock(mutex_);
  const std::optional<Question> question = core_.outstandingQuestion();
  if (core_.tick(ros::Time::now().toSec()) && question)
    ROS_WARN("q_learner: question %u expired without an answer: nothing learned", question->id);
}

void QLearnerNode::publishEvents(const std::vector<SceneChange>& events) {
  for (const SceneChange& event : events) {
    bala::SceneEvent msg;
    msg.header.stamp = ros::Time::now();
    msg.event = static_cast<std::uint8_t>(event.kind);
    msg.scene_name = event.scene;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      for (const ActiveState& state : event.window) {
        msg.ids.push_back(state.id);
        const auto it = word_of_id_.find(state.id);
        msg.words.push_back(it == word_of_id_.end() ? std::string() : it->second);
        msg.weights.push_back(std::min(1.0f, state.activation));
      }
    }
    events_pub_.publish(msg);
  }
}

template <typename Response, typename Action>
void QLearnerNode::serve(Response* res, const char* what, Action&& action) {
  std::vector<SceneChange> events;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const Outcome outcome = action();
    res->success = outcome.ok;
    res->message = outcome.message;
    events = core_.takeEvents();
  }
  if (res->success) ROS_INFO("q_learner: %s: %s", what, res->message.c_str());
  else ROS_WARN("q_learner: %s", res->message.c_str());
  publishEvents(events);
}

bool QLearnerNode::labelService(Label::Request& req, Label::Response& res) {
  const TransferPriors graph = graphPriors(req.scene_name);  // a service call: outside the lock
  serve(&res, "label", [&] {
    const TransferPriors priors =
        core_.hasScene(req.scene_name) ? TransferPriors() : mergePriors(priorsFor(req.scene_name), graph);
    return core_.label(req.scene_name, priors, ros::Time::now().toSec());
  });
  return true;
}

bool QLearnerNode::forgetService(Forget::Request& req, Forget::Response& res) {
  serve(&res, "forget", [&] { return core_.forget(req.scene_name, ros::Time::now().toSec()); });
  return true;
}

bool QLearnerNode::listScenesService(ListScenes::Request&, ListScenes::Response& res) {
  std::lock_guard<std::mutex> lock(mutex_);
  for (const SceneSummary& scene : core_.scenes()) {
    res.scenes.push_back(scene.name);
    res.interactions.push_back(scene.interactions);
    res.positives.push_back(scene.positives);
    res.negatives.push_back(scene.negatives);
    res.stable.push_back(scene.stable);
  }
  return true;
}

bool QLearnerNode::saveService(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
  std::lock_guard<std::mutex> lock(mutex_);
  const Outcome outcome = core_.save();
  res.success = outcome.ok;
  res.message = outcome.message;
  return true;
}

bool QLearnerNode::resetService(Reset::Request& req, Reset::Response& res) {
  serve(&res, "reset", [&] { return core_.reset(req.confirm, ros::Time::now().toSec()); });
  return true;
}

}  // namespace bala
