// Cost of one q_learner step at the paper's scale: 11,508 states (7737 nouns + 3771 verbs)
// x 100 learned scenes, with the shipped settings (cosine scores).
//   q_decision_ms  observe(): validation, scores of all 100 scenes, novelty, policy
//   q_update_ms    a positive reward (label), committed to SQLite (WAL, synchronous=FULL: one
//                  fsync per update); with cosine scores a prototype step over every non-zero
//                  row of the scene's column
//   q_step_ms      decision + update (what a frame with an answer costs), median
//   q_load_s       opening and loading the 1.15 M-cell database at start
// on a dense memory, every cell non-zero (the worst case: a label rewrites a whole column, 11,508
// cells), and as *_sparse_ms on a memory whose columns hold 200 non-zero rows each (what the
// prototype steps leave: a state a column's windows no longer show decays below 1e-3 and is
// dropped after about 20 confirmations).
// Prints one JSON object. Not a test: run by `make bench`. Usage: bench_q_learner [steps] [folder]
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "bala/q_learner/q_learner_core.h"
#include "bala/q_learner/q_store.h"

namespace {

constexpr std::uint32_t kStates = 11508;
constexpr int kScenes = 100;
constexpr int kOwnStates = 60;     // states that mostly belong to one scene
constexpr int kWindowOwn = 30;     // a window: 30 states of its scene ...
constexpr int kWindowOthers = 10;  // ... and 10 others

double ms(std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

double median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

struct Timings {
  double step_ms = 0.0, decision_ms = 0.0, update_ms = 0.0, load_s = 0.0, db_mb = 0.0;
};

constexpr int kSparseRows = 200;  // non-zero rows per column in the sparse memory

// Builds a memory at path (dense: every cell; else kSparseRows per column), then times `steps`
// decisions and labels. Returns false (with a message printed) on a failure.
bool run(const std::string& path, bool dense, int steps, Timings* out) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> low(0.001f, 0.05f), high(0.5f, 1.0f);
  std::uniform_int_distribution<std::uint32_t> any_state(0, kStates - 1);

  {  // Build the database directly through the store: 100 scenes over 11,508 states.
    bala::QStore store;
    bala::StoredMemory memory;
    bala::OpenReport report;
    std::string error;
    if (!store.open(path, &memory, &report, &error)) {
      std::fprintf(stderr, "bench_q_learner: %s\n", error.c_str());
      return false;
    }
    bala::MemoryChange change;
    for (int c = 0; c < kScenes; ++c) {
      bala::SceneRecord scene;
      scene.scene_id = c + 1;
      scene.name = "scene_" + std::to_string(c);
      change.new_scenes.push_back(scene);
    }
    change.cells.reserve(static_cast<std::size_t>(kStates) * kScenes);
    for (std::uint32_t id = 0; id < kStates; ++id)
      for (int c = 0; c < kScenes; ++c) {
        const bool own = static_cast<int>(id / kOwnStates) % kScenes == c && id < kOwnStates * kScenes;
        if (dense || own) change.cells.push_back(bala::QCell{id, c + 1, own ? high(rng) : low(rng)});
      }
    if (!dense) {  // top each column up to kSparseRows with weak values on random states
      for (int c = 0; c < kScenes; ++c)
        for (int k = kOwnStates; k < kSparseRows; ++k) {
          const std::uint32_t id = kOwnStates * kScenes + any_state(rng) % (kStates - kOwnStates * kScenes);
          change.cells.push_back(bala::QCell{id, c + 1, low(rng)});
        }
    }
    change.counters.next_scene_id = kScenes + 1;
    if (!store.commit(change, &error)) {
      std::fprintf(stderr, "bench_q_learner: %s\n", error.c_str());
      return false;
    }
  }

  bala::QLearnerSettings settings;
  settings.asking.ask_after_frames = 1000000;  // measure the decision path without questions
  bala::QLearnerCore core(settings);
  bala::OpenReport report;
  std::string error;
  const auto load0 = std::chrono::steady_clock::now();
  if (!core.open(path, &report, &error)) {
    std::fprintf(stderr, "bench_q_learner: %s\n", error.c_str());
    return false;
  }
  out->load_s = ms(load0, std::chrono::steady_clock::now()) / 1000.0;
  if (dense && (core.matrix().rows() != kStates || core.matrix().columns() != static_cast<std::size_t>(kScenes))) {
    std::fprintf(stderr, "bench_q_learner: loaded %zu x %zu, expected %u x %d\n", core.matrix().rows(),
                 core.matrix().columns(), kStates, kScenes);
    return false;
  }

  std::vector<double> decision_ms, update_ms, step_ms;
  double now = 0.0;
  for (int i = 0; i < steps; ++i) {
    const int scene = i % kScenes;
    bala::WordsFrame frame;
    for (int k = 0; k < kWindowOwn; ++k) frame.ids.push_back(static_cast<std::uint32_t>(scene * kOwnStates + k * 2));
    for (int k = 0; k < kWindowOthers; ++k) frame.ids.push_back(any_state(rng));
    std::sort(frame.ids.begin(), frame.ids.end());
    frame.ids.erase(std::unique(frame.ids.begin(), frame.ids.end()), frame.ids.end());
    for (std::size_t k = 0; k < frame.ids.size(); ++k) {
      frame.kinds.push_back(static_cast<std::uint8_t>(k % 3));
      frame.weights.push_back(0.3f + 0.7f * static_cast<float>(k % 7) / 6.0f);
    }
    frame.window_start_s = now;
    frame.window_end_s = now + 1.0;
    now += 0.1;
    bala::FrameDecision decision;
    std::string reason;
    const auto t0 = std::chrono::steady_clock::now();
    if (!core.observe(frame, now, &decision, &reason)) {
      std::fprintf(stderr, "bench_q_learner: %s\n", reason.c_str());
      return false;
    }
    const auto t1 = std::chrono::steady_clock::now();
    const bala::Outcome outcome = core.label("scene_" + std::to_string(scene), {}, now);
    const auto t2 = std::chrono::steady_clock::now();
    if (!outcome.ok) {
      std::fprintf(stderr, "bench_q_learner: %s\n", outcome.message.c_str());
      return false;
    }
    decision_ms.push_back(ms(t0, t1));
    update_ms.push_back(ms(t1, t2));
    step_ms.push_back(ms(t0, t2));
  }
  std::error_code ec;
  out->db_mb = static_cast<double>(std::filesystem::file_size(path, ec)) / 1e6;
  for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(path + suffix, ec);
  out->step_ms = median(step_ms);
  out->decision_ms = median(decision_ms);
  out->update_ms = median(update_ms);
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  const int steps = argc > 1 ? std::max(10, std::atoi(argv[1])) : 200;
  const std::string folder = argc > 2 ? argv[2] : std::filesystem::temp_directory_path().string();
  const std::string path = folder + "/bench_q_learner_" + std::to_string(getpid()) + ".sqlite";
  Timings dense, sparse;
  if (!run(path, true, steps, &dense) || !run(path, false, steps, &sparse)) return 1;
  std::printf(
      "{\"q_step_ms\": %.3f, \"q_decision_ms\": %.3f, \"q_update_ms\": %.3f, \"q_load_s\": %.3f, "
      "\"q_rows\": %u, \"q_columns\": %d, \"q_db_mb\": %.1f, \"q_steps\": %d, "
      "\"q_step_sparse_ms\": %.3f, \"q_decision_sparse_ms\": %.3f, \"q_update_sparse_ms\": %.3f, "
      "\"q_sparse_rows_per_column\": %d}\n",
      dense.step_ms, dense.decision_ms, dense.update_ms, dense.load_s, kStates, kScenes, dense.db_mb, steps,
      sparse.step_ms, sparse.decision_ms, sparse.update_ms, kSparseRows);
  return 0;
}
