#include "bala/q_learner/q_learner_core.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include "bala/q_learner/look_drift.h"
#include "bala/q_learner/memory_match.h"

namespace bala {

namespace {

Outcome refuse(const std::string& why) { return Outcome{false, why}; }
Outcome done(const std::string& what) { return Outcome{true, what}; }

// Prototype values below this are stored as 0, so decayed states leave the column.
constexpr float kDropValue = 1e-3f;

std::uint64_t cellKey(std::uint32_t id, std::size_t column) {
  return (static_cast<std::uint64_t>(column) << 32) | id;
}

}  // namespace

// Collects one update without touching the learner: Q edits over the current values, scene
// records (copied on first change), new columns and events. Nothing is applied until the
// store has committed it, so a failed write leaves memory and file as they were.
class QLearnerCore::ChangeBuilder {
 public:
  explicit ChangeBuilder(const QLearnerCore& core)
      : counters(core.counters_), core_(core), records_(core.scenes_) {}

  bool has(const std::string& name) const { return columnOf(name) >= 0; }
  int columnOf(const std::string& name) const {
    for (std::size_t c = 0; c < records_.size(); ++c)
      if (records_[c].name == name) return static_cast<int>(c);
    return -1;
  }
  SceneRecord& record(std::size_t column) {
    if (column < core_.scenes_.size()) changed_.insert(column);
    return records_[column];
  }

  std::size_t addScene(const std::string& name) {
    SceneRecord scene;
    scene.scene_id = counters.next_scene_id++;
    scene.name = name;
    records_.push_back(scene);
    return records_.size() - 1;
  }

  float value(std::uint32_t id, std::size_t column) const {
    const auto it = edits_.find(cellKey(id, column));
    if (it != edits_.end()) return it->second;
    return column < core_.q_.columns() ? core_.q_.value(id, column) : 0.0f;
  }
  // Sum of squares of the column with this change's edits.
  double columnNorm2(std::size_t column) const {
    double norm2 = column < core_.q_.columns() ? core_.q_.columnNorm2(column) : 0.0;
    for (const auto& edit : edits_) {
      if ((edit.first >> 32) != column) continue;
      const std::uint32_t id = static_cast<std::uint32_t>(edit.first & 0xffffffffu);
      const double before = column < core_.q_.columns() ? core_.q_.value(id, column) : 0.0;
      norm2 += static_cast<double>(edit.second) * edit.second - before * before;
    }
    return std::max(0.0, norm2);
  }

  void set(std::uint32_t id, std::size_t column, float v) {
    if (!core_.q_.hasRow(id) && !new_rows_.count(id)) {
      if (core_.q_.rows() + new_rows_.size() >= core_.q_.maxRows()) return;  // memory bound: skip
      new_rows_.insert(id);
    }
    edits_[cellKey(id, column)] = std::clamp(v, 0.0f, 1.0f);
  }

  float score(const std::vector<ActiveState>& window, std::size_t column) const {
    double dot = 0.0;
    for (const ActiveState& s : window) dot += static_cast<double>(s.activation) * value(s.id, column);
    return QMatrix::score(dot, QMatrix::windowMass(window), columnNorm2(column));
  }

  // The reward update of one column toward target on window (the rule: q_learner_core.h).
  void reward(const std::vector<ActiveState>& window, std::size_t column, float target, float rate) {
    if (window.empty()) return;
    float strongest = 0.0f;
    for (const ActiveState& s : window) strongest = std::max(strongest, s.activation);
    if (strongest <= 0.0f) return;
    if (target > 0.0f) {
      // Prototype step: the column moves toward the window's pattern (strongest state = 1),
      // so states the window lacks decay; values this small are dropped to keep rows sparse.
      std::unordered_map<std::uint32_t, float> pattern;
      for (const ActiveState& s : window) pattern[s.id] = std::max(pattern[s.id], s.activation / strongest);
      std::set<std::uint32_t> ids;
      if (column < core_.q_.columns())
        for (std::uint32_t id : core_.q_.idsInColumn(column)) ids.insert(id);
      for (const auto& edit : edits_)
        if ((edit.first >> 32) == column) ids.insert(static_cast<std::uint32_t>(edit.first & 0xffffffffu));
      for (const auto& entry : pattern) ids.insert(entry.first);
      for (std::uint32_t id : ids) {
        const auto it = pattern.find(id);
        const float old = value(id, column);
        float v = old + rate * ((it == pattern.end() ? 0.0f : it->second) - old);
        if (v < kDropValue) v = 0.0f;
        if (v != old) set(id, column, v);
      }
      return;
    }
    // A negative reward: the reward-prediction-error step, the cosine score as the prediction.
    const float error = target - score(window, column);
    for (const ActiveState& s : window)
      set(s.id, column, value(s.id, column) + rate * (s.activation / strongest) * error);
  }

  // Stores unit verb vectors as examples of column (on a copy of its list, written when applied).
  void remember(int column, const Vectors& vectors) {
    const std::size_t capacity = core_.settings_.exemplars_per_scene;
    if (column < 0 || vectors.empty() || capacity == 0) return;
    const std::size_t c = static_cast<std::size_t>(column);
    auto it = remembered_.find(c);
    if (it == remembered_.end())
      it = remembered_.emplace(c, Remembered{c < core_.episodes_.columns() ? core_.episodes_.exemplars(c) : Vectors(), {}})
               .first;
    for (const EpisodicMemory::Vector& v : vectors) {
      if (v.empty()) continue;
      const std::size_t slot = EpisodicMemory::add(&it->second.list, v, capacity);
      if (slot != EpisodicMemory::kNotStored) it->second.written.insert(slot);
    }
  }

  void event(SceneChange::Kind kind, const std::string& scene, const std::vector<ActiveState>& window) {
    events.push_back(SceneChange{kind, scene, window});
  }

  MemoryChange build() const {
    MemoryChange change;
    change.counters = counters;
    for (std::size_t c = core_.scenes_.size(); c < records_.size(); ++c) change.new_scenes.push_back(records_[c]);
    for (std::size_t c : changed_) change.changed_scenes.push_back(records_[c]);
    for (const auto& edit : edits_) {
      const std::size_t column = static_cast<std::size_t>(edit.first >> 32);
      change.cells.push_back(
          QCell{static_cast<std::uint32_t>(edit.first & 0xffffffffu), records_[column].scene_id, edit.second});
    }
    for (const auto& entry : remembered_)
      for (std::size_t slot : entry.second.written)
        change.exemplars.push_back(
            ExemplarRow{records_[entry.first].scene_id, static_cast<std::uint32_t>(slot), entry.second.list[slot]});
    return change;
  }

  // Applies the committed change to the learner's memory.
  void applyTo(QLearnerCore* core) const {
    for (std::size_t c = core->scenes_.size(); c < records_.size(); ++c) {
      core->q_.addColumn();
      core->episodes_.addColumn();
      core->column_of_[records_[c].name] = c;
    }
    for (const auto& entry : remembered_) core->episodes_.exemplars(entry.first) = entry.second.list;
    core->scenes_ = records_;
    for (const auto& edit : edits_)
      core->q_.set(static_cast<std::uint32_t>(edit.first & 0xffffffffu), static_cast<std::size_t>(edit.first >> 32),
                   edit.second);
    core->counters_ = counters;
    core->events_.insert(core->events_.end(), events.begin(), events.end());
  }

  MemoryCounters counters;
  std::vector<SceneChange> events;

 private:
  const QLearnerCore& core_;
  std::vector<SceneRecord> records_;
  std::set<std::size_t> changed_;
  std::unordered_map<std::uint64_t, float> edits_;
  std::set<std::uint32_t> new_rows_;
  struct Remembered {
    Vectors list;                  // the column's exemplars after this change
    std::set<std::size_t> written;  // the slots it wrote
  };
  std::map<std::size_t, Remembered> remembered_;
};

QLearnerCore::QLearnerCore(const QLearnerSettings& settings)
    : settings_(settings),
      q_(settings.max_states),
      novelty_(settings.novelty),
      policy_(settings.asking),
      score_average_(settings.score_frames) {}

void QLearnerCore::configure(const QLearnerSettings& settings) {
  settings_ = settings;
  novelty_.configure(settings.novelty);
  policy_.configure(settings.asking);
  score_average_.setFrames(settings.score_frames);
}

bool QLearnerCore::open(const std::string& path, OpenReport* report, std::string* error, OnCorruptMemory on_corrupt) {
  *report = OpenReport();
  q_ = QMatrix(settings_.max_states);
  scenes_.clear();
  column_of_.clear();
  counters_ = MemoryCounters();
  pending_.reset();
  demonstration_.reset();
  follow_.reset();
  recent_.clear();
  recent_vectors_.clear();
  episodes_.clear();
  clearScoreHistory();
  policy_.scenesChanged();
  path_ = path;
  store_.reset();
  if (path.empty()) {
    report->created = true;
    return true;
  }
  auto store = std::make_unique<QStore>();
  StoredMemory memory;
  if (!store->open(path, &memory, report, error, on_corrupt)) return false;
  std::unordered_map<std::int64_t, std::size_t> column_of_id;
  for (const SceneRecord& scene : memory.scenes) {
    column_of_id[scene.scene_id] = q_.addColumn();
    episodes_.addColumn();
    column_of_[scene.name] = scenes_.size();
    scenes_.push_back(scene);
  }
  for (const QCell& cell : memory.cells) q_.set(cell.state_id, column_of_id.at(cell.scene_id), cell.value);
  for (const ExemplarRow& row : memory.exemplars) {
    EpisodicMemory::Vector unit = row.vector;
    if (EpisodicMemory::normalise(&unit)) episodes_.exemplars(column_of_id.at(row.scene_id)).push_back(std::move(unit));
  }
  counters_ = memory.counters;
  store_ = std::move(store);
  return true;
}

std::vector<ActiveState> QLearnerCore::buildWindow(const WordsFrame& frame) const {
  std::unordered_map<std::uint32_t, std::size_t> index;
  std::vector<ActiveState> window;
  window.reserve(frame.ids.size());
  for (std::size_t i = 0; i < frame.ids.size(); ++i) {
    const float factor = frame.kinds[i] == kKindNoun   ? settings_.noun_factor
                         : frame.kinds[i] == kKindVerb ? settings_.verb_factor
                                                       : settings_.associated_factor;
    const float activation = frame.weights[i] * factor;
    if (!(activation > 0.0f)) continue;
    const auto it = index.find(frame.ids[i]);
    if (it == index.end()) {
      index.emplace(frame.ids[i], window.size());
      window.push_back(ActiveState{frame.ids[i], activation});
    } else {
      window[it->second].activation = std::max(window[it->second].activation, activation);  // duplicate id: keep the strongest
    }
  }
  return window;
}

EpisodicMemory::Vector QLearnerCore::unitVerbVector(const WordsFrame& frame) const {
  if (frame.verb_vector.empty() || settings_.exemplars_per_scene == 0) return {};
  const std::size_t dim = episodes_.dim();
  if (dim != 0 && dim != frame.verb_vector.size()) return {};
  EpisodicMemory::Vector unit = frame.verb_vector;
  if (!EpisodicMemory::normalise(&unit)) return {};
  return unit;
}

QLearnerCore::Vectors QLearnerCore::recentVectors(int frames) const {
  Vectors out;
  const std::size_t n = std::min(recent_vectors_.size(), static_cast<std::size_t>(std::max(0, frames)));
  for (std::size_t i = recent_vectors_.size() - n; i < recent_vectors_.size(); ++i)
    if (!recent_vectors_[i].empty()) out.push_back(recent_vectors_[i]);
  return out;
}

const std::vector<ActiveState>& QLearnerCore::lastWindow() const {
  static const std::vector<ActiveState> kNone;
  return recent_.empty() ? kNone : recent_.back();
}

std::vector<ActiveState> QLearnerCore::evidence() const {
  std::unordered_map<std::uint32_t, double> sum;
  std::vector<std::uint32_t> order;  // first-seen order, so the result is deterministic
  for (const std::vector<ActiveState>& window : recent_) {
    for (const ActiveState& s : window) {
      auto it = sum.find(s.id);
      if (it == sum.end()) {
        sum.emplace(s.id, s.activation);
        order.push_back(s.id);
      } else {
        it->second += s.activation;
      }
    }
  }
  std::vector<ActiveState> out;
  out.reserve(order.size());
  const double frames = static_cast<double>(std::max<std::size_t>(1, recent_.size()));
  for (std::uint32_t id : order) out.push_back(ActiveState{id, static_cast<float>(sum[id] / frames)});
  return out;
}

bool QLearnerCore::commit(const MemoryChange& change, std::string* error) {
  return !store_ || store_->commit(change, error);
}

bool QLearnerCore::observe(const WordsFrame& frame, double now_s, FrameDecision* out, std::string* reason) {
  if (!validateWordsFrame(frame, reason)) return false;
  if (!std::isfinite(now_s)) {
    if (reason) *reason = "the time is not finite";
    return false;
  }
  tick(now_s);
  // The steps of doc/decision_rule.md, "Every frame".
  const std::vector<ActiveState> window = buildWindow(frame);
  for (const ActiveState& s : window) q_.ensureRow(s.id);  // rows are allocated the first time an id is seen
  const std::vector<float> scores = averagedScores(window);
  const SceneRanking ranking = rankScenes(scores);
  const EpisodicMemory::Vector unit = unitVerbVector(frame);
  const MemoryMatch memory = matchMemory(episodes_, unit);
  const bool top_remembered = memory.remembersAs(ranking.top, settings_.novelty.memory_near);
  const NoveltyParts novelty = novelty_.update(q_, window, scores, memory.distance);
  *out = reportFrame(frame, window, scores, novelty);
  out->top_remembered = top_remembered;
  const int decided = decide(ranking, novelty.score, policy_.decisionThreshold(top_remembered), settings_.asking);
  if (decided >= 0) {
    out->decision = scenes_[static_cast<std::size_t>(decided)].name;
    out->decision_confidence = ranking.top_score;
  }
  last_decision_ = out->decision;
  keepRecent(window, unit);
  gatherFrame(window, unit, ranking.top, novelty.score, now_s);
  out->look_drift = lookDrift(recent_vectors_, lookDriftFrames());
  triggerAndAsk(ranking, frame.window_end_s, now_s, out);
  out->interactions = counters_.interactions;
  return true;
}

std::vector<float> QLearnerCore::averagedScores(const std::vector<ActiveState>& window) {
  // A window without activation enters the average with a score of 0 for every scene
  // (doc/learner.md, "Gaps in the evidence").
  return score_average_.add(q_.scores(window));
}

FrameDecision QLearnerCore::reportFrame(const WordsFrame& frame, const std::vector<ActiveState>& window,
                                        const std::vector<float>& scores, const NoveltyParts& novelty) const {
  FrameDecision out;
  out.novelty = novelty;
  out.evidence = !window.empty();  // every state of a window has activation > 0
  out.verb_vector_mismatch = !frame.verb_vector.empty() && settings_.exemplars_per_scene > 0 && episodes_.dim() != 0 &&
                             episodes_.dim() != frame.verb_vector.size();
  out.confidences = scores;
  for (const SceneRecord& scene : scenes_) {
    out.scenes.push_back(scene.name);
    out.stable.push_back(scene.stable);
  }
  return out;
}

void QLearnerCore::keepRecent(const std::vector<ActiveState>& window, const EpisodicMemory::Vector& unit) {
  recent_.push_back(window);
  recent_vectors_.push_back(unit);
  while (static_cast<int>(recent_.size()) > std::max(1, settings_.evidence_frames)) recent_.pop_front();
  while (static_cast<int>(recent_vectors_.size()) >
         std::max({1, settings_.evidence_frames, settings_.memory_frames, lookDriftFrames() + 1}))
    recent_vectors_.pop_front();
}

void QLearnerCore::gatherFrame(const std::vector<ActiveState>& window, const EpisodicMemory::Vector& unit, int top,
                               float novelty, double now_s) {
  if (demonstration_) {
    demonstration_->add(window, unit);
    if (now_s >= demonstration_->until_s) finishDemonstration(now_s);
  }
  if (follow_) {
    // The confirmed scene goes on while it stays the best of the scores since the answer and the
    // frame does not look new; an empty window (a gap in the stream), another best scene or a
    // novel frame ends it.
    const auto it = column_of_.find(follow_->scene);
    if (it != column_of_.end() && !window.empty() && top == static_cast<int>(it->second) &&
        novelty < settings_.follow_through_novelty && now_s < follow_->until_s) {
      follow_->add(window, unit);
    } else {
      finishFollowThrough();
    }
  }
}

void QLearnerCore::triggerAndAsk(const SceneRanking& ranking, double stamp_s, double now_s, FrameDecision* out) {
  PolicyFrame frame;
  frame.now_s = now_s;
  frame.window_ready = out->evidence;
  frame.question_outstanding = pending_.has_value();
  frame.demonstrating = demonstration_.has_value();
  frame.novelty = out->novelty.score;
  frame.top = ranking.top;
  frame.top_score = ranking.top_score;
  frame.margin = ranking.margin;
  frame.top_stable = ranking.top >= 0 && scenes_[ranking.order[0]].stable;
  frame.top_remembered = out->top_remembered;
  frame.look_drift = out->look_drift;
  const PolicyDecision decision = policy_.step(frame);
  out->waiting = decision.waiting;
  out->trigger = decision.trigger;
  if (!decision.ask) return;
  Pending pending;
  pending.question = makeQuestion(decision.trigger, ranking);
  pending.question.stamp_s = stamp_s;  // the teacher answers about this frame
  pending.window = evidence();
  pending.vectors = recentVectors(std::max(settings_.evidence_frames, settings_.memory_frames));
  pending.scores = out->confidences;
  pending.deadline_s = now_s + settings_.question_timeout_s + settings_.answer_grace_s;
  out->question = pending.question;
  out->waiting = Waiting::kAnswer;
  pending_ = std::move(pending);
}

void QLearnerCore::clearScoreHistory() {
  score_average_.clear();
  novelty_.clearHistory();
}

Question QLearnerCore::makeQuestion(QuestionKind kind, const SceneRanking& ranking) {
  Question question;
  question.id = counters_.next_question_id++;
  question.kind = kind;
  question.timeout_s = settings_.question_timeout_s;
  const std::size_t first_candidate = kind == QuestionKind::kNovel ? 0 : 1;
  for (std::size_t i = first_candidate; i < ranking.order.size() && question.candidates.size() < 4; ++i)
    question.candidates.push_back(scenes_[ranking.order[i]].name);
  std::ostringstream text;
  if (kind == QuestionKind::kNovel) {
    text << "This looks new to me";
    if (ranking.top >= 0) text << " (closest: " << scenes_[static_cast<std::size_t>(ranking.top)].name << ")";
    text << ". What is it?";
  } else {
    question.proposed_scene = scenes_[static_cast<std::size_t>(ranking.top)].name;
    text << "Is this " << question.proposed_scene << "?";
    if (kind == QuestionKind::kUncertain) {
      text << " (I am not sure";
      if (!question.candidates.empty()) text << "; it could be " << question.candidates.front();
      text << ")";
    }
  }
  question.text = text.str();
  return question;
}

bool QLearnerCore::tick(double now_s) {
  if (demonstration_ && now_s >= demonstration_->until_s) finishDemonstration(now_s);
  if (follow_ && now_s >= follow_->until_s) finishFollowThrough();
  if (pending_ && now_s >= pending_->deadline_s) {
    resolveQuestion(now_s, false);
    return true;
  }
  return false;
}

void QLearnerCore::resolveQuestion(double now_s, bool answered) {
  pending_.reset();
  policy_.questionResolved(now_s, answered);
}

std::optional<Question> QLearnerCore::outstandingQuestion() const {
  if (!pending_) return std::nullopt;
  return pending_->question;
}

std::size_t QLearnerCore::learnNamed(ChangeBuilder* change, const std::string& name,
                                     const std::vector<ActiveState>& window, const TransferPriors& priors) {
  int column = change->columnOf(name);
  if (column < 0) {
    column = static_cast<int>(change->addScene(name));
    // The prototype step would decay priors that the window lacks: they go in after it,
    // where they do not lower a state the window already has.
    change->reward(window, column, 1.0f, settings_.new_scene_learning_rate);
    for (const auto& prior : priors)
      change->set(prior.first, column,
                  std::max(change->value(prior.first, column), settings_.transfer_prior_scale * prior.second));
    change->event(SceneChange::kLearned, name, window);
  } else {
    change->reward(window, column, 1.0f, settings_.learning_rate);
    change->event(SceneChange::kReinforced, name, window);
  }
  ++change->record(column).positives;
  return static_cast<std::size_t>(column);
}

Outcome QLearnerCore::answer(const HumanAnswer& answer, const TransferPriors& priors, double now_s) {
  if (!pending_) {
    return refuse("answer to question " + std::to_string(answer.question_id) +
                  " refused: no question is outstanding (it was answered, expired or never asked)");
  }
  const Pending pending = *pending_;
  const std::uint32_t id = pending.question.id;
  if (answer.question_id != id) {
    return refuse("answer to question " + std::to_string(answer.question_id) +
                  " refused: the outstanding question is " + std::to_string(id));
  }
  const std::string& proposed = pending.question.proposed_scene;
  const AnswerPlan plan = planAnswer(answer, priors, proposed, scoreWhenAsked(pending, proposed),
                                     [this](const std::string& name) { return hasScene(name); }, settings_.asking);
  if (!plan.refusal.empty()) return refuse(plan.refusal);
  if (!plan.learns) {
    resolveQuestion(now_s, false);
    return done("no answer to question " + std::to_string(id) + ": nothing learned");
  }
  // The steps of doc/decision_rule.md, "Every answer".
  if (follow_) finishFollowThrough();  // what it gathered came before this answer
  ChangeBuilder change(*this);
  updateQ(&change, plan, pending, priors);
  updateStability(&change, plan, pending, now_s);
  const std::string& scene = plan.positiveScene();  // the scene the evidence is now known to be
  if (!scene.empty()) change.remember(change.columnOf(scene), pending.vectors);
  ++change.counters.interactions;
  std::string error;
  if (!commit(change.build(), &error)) return refuse("answer not applied: the memory could not be saved: " + error);
  change.applyTo(this);
  resolveQuestion(now_s);
  clearScoreHistory();
  const std::string message = plan.describe(!proposed.empty() && scenes_[column_of_.at(proposed)].stable);
  return done(message + startFollowThrough(scene, answer.will_demonstrate, now_s));
}

float QLearnerCore::scoreWhenAsked(const Pending& pending, const std::string& scene) const {
  const auto it = column_of_.find(scene);
  return it == column_of_.end() ? 0.0f : pending.scoreOf(it->second);
}

void QLearnerCore::updateQ(ChangeBuilder* change, const AnswerPlan& plan, const Pending& pending,
                           const TransferPriors& priors) {
  if (plan.proposed_step != AnswerPlan::ProposedStep::kNone) {
    const std::size_t column = column_of_.at(plan.proposed);
    SceneRecord& record = change->record(column);
    ++record.interactions;
    if (plan.proposed_step == AnswerPlan::ProposedStep::kYes) {
      change->reward(pending.window, column, 1.0f, settings_.learning_rate);  // the prototype step
      ++record.positives;
      change->event(SceneChange::kReinforced, plan.proposed, pending.window);
    } else {
      change->reward(pending.window, column, 0.0f, settings_.negative_learning_rate);  // the error step
      ++record.negatives;
    }
  }
  if (!plan.name.empty()) ++change->record(learnNamed(change, plan.name, pending.window, priors)).interactions;
}

void QLearnerCore::updateStability(ChangeBuilder* change, const AnswerPlan& plan, const Pending& pending,
                                   double now_s) {
  if (plan.proposed_step != AnswerPlan::ProposedStep::kNone) {
    const std::size_t column = column_of_.at(plan.proposed);
    if (plan.proposed_step == AnswerPlan::ProposedStep::kYes) {
      policy_.recordYes(&change->record(column), pending.scoreOf(column));
      policy_.noteConfirmed(static_cast<int>(column), now_s);
    } else {
      policy_.recordNo(&change->record(column), pending.scoreOf(column));
    }
  }
  if (plan.missed) policy_.recordMiss(&change->record(column_of_.at(plan.name)));
  if (plan.counts_as_yes) {
    const std::size_t column = column_of_.at(plan.name);
    policy_.recordYes(&change->record(column), pending.scoreOf(column));
  }
}

std::string QLearnerCore::startFollowThrough(const std::string& scene, bool demonstration, double now_s) {
  if (scene.empty()) return "";
  if (demonstration) {
    demonstration_ = GatheredFrames{scene, now_s + settings_.demonstration_s, {}, 0, {}};
    std::ostringstream message;
    message << "; watching the demonstration of '" << scene << "' for " << settings_.demonstration_s << " s";
    return message.str();
  }
  if (settings_.follow_through_s > 0.0) follow_ = GatheredFrames{scene, now_s + settings_.follow_through_s, {}, 0, {}};
  return "";
}

Outcome QLearnerCore::abandonQuestion(std::uint32_t question_id, double now_s, const std::string& why) {
  if (!pending_ || pending_->question.id != question_id)
    return refuse("question " + std::to_string(question_id) + " is not outstanding");
  resolveQuestion(now_s);
  return done("question " + std::to_string(question_id) + " abandoned (" + why + "): nothing learned");
}

Outcome QLearnerCore::label(const std::string& name, const TransferPriors& priors, double now_s) {
  std::string why;
  if (!validateSceneName(name, &why)) return refuse("label refused: " + why);
  if (!validatePriors(priors, &why)) return refuse("label refused: " + why);
  if (recent_.empty()) return refuse("label refused: no words received yet, so there is no window to label");
  const std::vector<ActiveState> window = evidence();
  if (window.empty()) return refuse("label refused: the current window has no active states");
  if (follow_) finishFollowThrough();  // what it gathered came before this label
  ChangeBuilder change(*this);
  const bool known = change.has(name);
  const std::size_t column = learnNamed(&change, name, window, priors);
  if (known && last_decision_ != name) policy_.recordMiss(&change.record(column));  // not recognised: a miss
  change.remember(change.columnOf(name), recentVectors(settings_.evidence_frames));
  ++change.counters.labels;
  std::string error;
  if (!commit(change.build(), &error)) return refuse("label not applied: the memory could not be saved: " + error);
  change.applyTo(this);
  clearScoreHistory();
  policy_.scenesChanged();
  startFollowThrough(name, false, now_s);
  return done(known ? "reinforced '" + name + "' on the current window"
                    : "learned new scene '" + name + "' (column " + std::to_string(scenes_.size() - 1) + ")");
}

void QLearnerCore::GatheredFrames::add(const std::vector<ActiveState>& window, const EpisodicMemory::Vector& vector) {
  for (const ActiveState& s : window) activation_sum[s.id] += s.activation;
  ++frames;
  if (!vector.empty()) vectors.push_back(vector);
}

std::vector<ActiveState> QLearnerCore::GatheredFrames::mean() const {
  std::vector<ActiveState> window;
  for (const auto& entry : activation_sum)
    window.push_back(ActiveState{entry.first, static_cast<float>(entry.second / std::max(1, frames))});
  std::sort(window.begin(), window.end(), [](const ActiveState& a, const ActiveState& b) { return a.id < b.id; });
  return window;
}

void QLearnerCore::finishDemonstration(double now_s) {
  GatheredFrames demo = std::move(*demonstration_);
  demonstration_.reset();
  policy_.questionResolved(now_s);
  if (demo.frames == 0 || !column_of_.count(demo.scene)) return;
  ChangeBuilder change(*this);
  learnNamed(&change, demo.scene, demo.mean(), {});
  change.remember(change.columnOf(demo.scene), demo.vectors);
  std::string error;
  if (commit(change.build(), &error)) {
    change.applyTo(this);
    clearScoreHistory();
  }
}

void QLearnerCore::finishFollowThrough() {
  GatheredFrames follow = std::move(*follow_);
  follow_.reset();
  const auto it = column_of_.find(follow.scene);
  if (follow.frames == 0 || it == column_of_.end()) return;
  const std::vector<ActiveState> window = follow.mean();
  ChangeBuilder change(*this);
  change.reward(window, it->second, 1.0f, settings_.learning_rate);
  change.remember(static_cast<int>(it->second), follow.vectors);
  change.event(SceneChange::kReinforced, follow.scene, window);
  std::string error;
  if (commit(change.build(), &error)) {
    change.applyTo(this);
    clearScoreHistory();
  }
}

Outcome QLearnerCore::forget(const std::string& name, double now_s) {
  std::string why;
  if (!validateSceneName(name, &why)) return refuse("forget refused: " + why);
  const auto it = column_of_.find(name);
  if (it == column_of_.end()) return refuse("forget refused: no scene named '" + name + "' (learned: " + sceneList() + ")");
  const std::size_t column = it->second;
  std::string error;
  if (store_ && !store_->forgetScene(scenes_[column].scene_id, counters_, &error))
    return refuse("forget not applied: the memory could not be saved: " + error);
  q_.removeColumn(column);
  episodes_.removeColumn(column);
  scenes_.erase(scenes_.begin() + static_cast<std::ptrdiff_t>(column));
  column_of_.clear();
  for (std::size_t c = 0; c < scenes_.size(); ++c) column_of_[scenes_[c].name] = c;
  std::string note;
  if (pending_) {
    note = "; question " + std::to_string(pending_->question.id) + " withdrawn";
    resolveQuestion(now_s);
  }
  if (demonstration_ && demonstration_->scene == name) demonstration_.reset();
  if (follow_ && follow_->scene == name) follow_.reset();
  clearScoreHistory();
  policy_.scenesChanged();
  events_.push_back(SceneChange{SceneChange::kForgotten, name, {}});
  return done("forgot '" + name + "'" + note);
}

Outcome QLearnerCore::reset(const std::string& confirm, double now_s) {
  if (confirm != kResetConfirmation)
    return refuse(std::string("reset refused: confirm must be exactly '") + kResetConfirmation + "'");
  MemoryCounters counters = counters_;
  counters.interactions = 0;
  counters.labels = 0;
  std::string backup, error;
  if (store_) {
    backup = asideName(store_->path(), "reset");
    if (!store_->eraseAll(backup, counters, &error)) return refuse("reset not applied: " + error);
  }
  const std::size_t erased = scenes_.size();
  q_.clear();
  episodes_.clear();
  scenes_.clear();
  column_of_.clear();
  counters_ = counters;
  if (pending_) resolveQuestion(now_s);
  demonstration_.reset();
  follow_.reset();
  clearScoreHistory();
  policy_.scenesChanged();
  events_.push_back(SceneChange{SceneChange::kReset, "", {}});
  return done("erased " + std::to_string(erased) + " scenes" +
              (backup.empty() ? std::string() : "; the previous memory is kept in " + backup));
}

Outcome QLearnerCore::save() {
  std::ostringstream os;
  os << scenes_.size() << " scenes, " << q_.rows() << " states";
  if (!store_) return done(os.str() + " (memory only: no database path)");
  std::string error;
  if (!store_->checkpoint(&error)) return refuse("save failed: " + error);
  return done(os.str() + " saved in " + store_->path());
}

std::vector<SceneSummary> QLearnerCore::scenes() const {
  std::vector<SceneSummary> out;
  for (const SceneRecord& s : scenes_) out.push_back(SceneSummary{s.name, s.interactions, s.positives, s.negatives, s.stable});
  return out;
}

std::vector<SceneChange> QLearnerCore::takeEvents() {
  std::vector<SceneChange> out;
  out.swap(events_);
  return out;
}

std::string QLearnerCore::sceneList() const {
  if (scenes_.empty()) return "none";
  std::string out;
  for (const SceneRecord& s : scenes_) out += (out.empty() ? "" : ", ") + s.name;
  return out;
}

}  // namespace bala
