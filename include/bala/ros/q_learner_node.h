// ROS wrapper of QLearnerCore: words in, belief out every frame, asks the human
// asynchronously, serves label / forget / list_scenes / save / reset.
#pragma once

#include <cstdint>
#include <deque>
#include <future>
#include <mutex>
#include <string>
#include <unordered_map>
#include <vector>

#include <ros/ros.h>
#include <std_srvs/Trigger.h>

#include "bala/FeatureVector.h"
#include "bala/Forget.h"
#include "bala/Label.h"
#include "bala/ListScenes.h"
#include "bala/Reset.h"
#include "bala/SceneWords.h"
#include "bala/q_learner/q_learner_core.h"
#include "bala/q_learner/q_matrix_view.h"

namespace bala {

class QLearnerNode {
 public:
  QLearnerNode(const ros::NodeHandle& nh, const ros::NodeHandle& pnh);
  ~QLearnerNode();
  // Reads the parameters, opens the memory, advertises; false (with a reason) if the memory is unusable.
  bool start(std::string* error);

 private:
  void wordsCallback(const SceneWords::ConstPtr& msg);
  void verbVectorCallback(const FeatureVector::ConstPtr& msg);
  // The verb vector of the frame the words are stamped with (lstm_node publishes both from one
  // frame): the newest one not after the stamp and at most verb_vector_max_age older; else empty.
  // A verb vector validateVerbVector() refuses is kept as an empty one at its stamp, so that its
  // frame's words are learned from without a verb vector (no memory signal) instead of refused.
  std::vector<float> verbVectorFor(const ros::Time& stamp) const;
  void tickCallback(const ros::TimerEvent&);
  void qMatrixCallback(const ros::TimerEvent&);  // QMatrixView on q_matrix_view, only while subscribed
  bool labelService(Label::Request& req, Label::Response& res);
  bool forgetService(Forget::Request& req, Forget::Response& res);
  bool listScenesService(ListScenes::Request& req, ListScenes::Response& res);
  bool saveService(std_srvs::Trigger::Request& req, std_srvs::Trigger::Response& res);
  bool resetService(Reset::Request& req, Reset::Response& res);

  // Runs a memory-changing action under the lock, answers with its outcome, logs, publishes events.
  template <typename Response, typename Action>
  void serve(Response* res, const char* what, Action&& action);
  void ask(const Question& question);        // starts the asynchronous call
  void callTeacher(const Question& question);  // runs on its own thread
  void rememberWords(const SceneWords& msg);
  TransferPriors priorsFor(const std::string& scene_name) const;  // words of the name seen in the stream
  TransferPriors graphPriors(const std::string& scene_name);      // knowledge-graph associations (service)
  static TransferPriors mergePriors(const TransferPriors& a, const TransferPriors& b);
  void publishEvents(const std::vector<SceneChange>& events);
  void reapFinishedCalls();

  ros::NodeHandle nh_, pnh_;
  ros::Subscriber words_sub_, verb_vector_sub_;
  std::deque<std::pair<ros::Time, std::vector<float>>> verb_vectors_;  // the latest few, oldest first
  double verb_vector_max_age_s_ = 0.5;
  ros::Publisher belief_pub_, events_pub_;
  ros::ServiceServer label_srv_, forget_srv_, list_srv_, save_srv_, reset_srv_;
  ros::Timer tick_timer_;
  ros::Publisher q_matrix_pub_;
  ros::Timer q_matrix_timer_;
  int q_matrix_rows_ = 24;
  RowOrder q_matrix_order_ = RowOrder::kActiveFirst;

  std::mutex mutex_;  // guards core_, the word map and rejected_
  QLearnerCore core_;
  std::unordered_map<std::uint32_t, std::string> word_of_id_;
  std::unordered_map<std::string, std::vector<std::uint32_t>> ids_of_word_;
  std::uint64_t rejected_ = 0;
  std::uint64_t bad_verb_vectors_ = 0;  // verb vectors refused by validateVerbVector (guarded by mutex_)
  std::string associate_service_;  // knowledge_node's associate service ("" = no graph priors)
  double associate_wait_s_ = 0.2;

  std::mutex calls_mutex_;  // guards calls_
  std::vector<std::future<void>> calls_;  // teacher calls in flight (a hung teacher keeps one)
  bool ask_enabled_ = true;
  int max_pending_calls_ = 2;
  std::size_t max_words_ = 200000;
  double warn_throttle_s_ = 5.0;
};

// $ROS_HOME/bala/q_matrix.sqlite, with ROS_HOME defaulting to ~/.ros.
std::string defaultQDatabasePath();

}  // namespace bala
