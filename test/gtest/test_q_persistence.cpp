// gtest of the SQLite persistence (q_store.h, through the core): round trip, forget, reset, corrupt
// or inconsistent files refused or moved aside (their repair: test_q_memory_repair.cpp), a SIGKILL
// between two updates, the remembered verb vectors and the schema upgrade.
#include <gtest/gtest.h>
#include <signal.h>
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <system_error>
#include <tuple>
#include <vector>

#include "bala/q_learner/q_learner_core.h"
#include "bala/q_learner/q_store.h"
#include "q_learner_test_helpers.h"

using namespace bala;
using namespace bala::q_test;  // q_learner_test_helpers.h
namespace fs = std::filesystem;

namespace {

TEST(Persistence, RoundTripKeepsValuesNamesCountersAndStability) {
  TempDir dir;
  const std::string path = dir.file("sub/q.sqlite");  // the folder is created
  QLearnerSettings settings = testSettings();
  std::vector<std::tuple<std::uint32_t, std::size_t, float>> values;
  std::vector<SceneSummary> scenes;
  MemoryCounters counters;
  {
    QLearnerCore core(settings);
    OpenReport report;
    openOrFail(&core, path, &report);
    EXPECT_TRUE(report.created);
    EXPECT_FALSE(report.moved_aside);
    double now = 0.0;
    SyntheticStream stream(3);
    for (const std::string scene : {"wipe_table", "do_nothing", "wipe_table", "do_nothing"}) {
      for (int i = 0; i < 40; ++i) {
        FrameDecision d;
        std::string reason;
        ASSERT_TRUE(core.observe(stream.next(scene), now += 0.1, &d, &reason));
        if (d.question) {
          ASSERT_TRUE(core.answer(teacherAnswer(*d.question, scene), {}, now).ok);
        }
      }
    }
    ASSERT_TRUE(core.label("open door", {{77, 0.5f}}, now).ok);
    core.matrix().forEachValue([&](std::uint32_t id, std::size_t c, float v) { values.emplace_back(id, c, v); });
    scenes = core.scenes();
    counters = core.counters();
    ASSERT_TRUE(core.save().ok);
  }
  ASSERT_GE(scenes.size(), 3u);
  QLearnerCore reloaded(settings);
  OpenReport report;
  openOrFail(&reloaded, path, &report);
  EXPECT_FALSE(report.created);
  const std::vector<SceneSummary> loaded = reloaded.scenes();
  ASSERT_EQ(loaded.size(), scenes.size());
  for (std::size_t i = 0; i < scenes.size(); ++i) {
    EXPECT_EQ(loaded[i].name, scenes[i].name);
    EXPECT_EQ(loaded[i].interactions, scenes[i].interactions);
    EXPECT_EQ(loaded[i].positives, scenes[i].positives);
    EXPECT_EQ(loaded[i].negatives, scenes[i].negatives);
    EXPECT_EQ(loaded[i].stable, scenes[i].stable);
  }
  EXPECT_EQ(reloaded.counters().interactions, counters.interactions);
  EXPECT_EQ(reloaded.counters().labels, counters.labels);
  EXPECT_EQ(reloaded.counters().next_scene_id, counters.next_scene_id);
  std::size_t n = 0;
  reloaded.matrix().forEachValue([&](std::uint32_t, std::size_t, float) { ++n; });
  EXPECT_EQ(n, values.size());
  for (const auto& [id, c, v] : values) EXPECT_FLOAT_EQ(reloaded.matrix().value(id, c), v) << id << "," << c;
}

TEST(Persistence, ForgetRemovesTheColumnDurably) {
  TempDir dir;
  const std::string path = dir.file("q.sqlite");
  {
    QLearnerCore core;
    openOrFail(&core, path);
    double now = 0.0;
    for (const std::string scene : {"wipe_table", "do_nothing", "open_door"}) {
      labelScene(&core, scene, &now);
    }
    const float door_open = q(core, 14, "open_door");
    const Outcome o = core.forget("do_nothing", now);
    ASSERT_TRUE(o.ok) << o.message;
    EXPECT_EQ(core.matrix().columns(), 2u);
    EXPECT_EQ(core.column("open_door"), 1u);
    EXPECT_FLOAT_EQ(q(core, 14, "open_door"), door_open);
    EXPECT_FALSE(core.forget("do_nothing", now).ok);
    const std::vector<SceneChange> events = core.takeEvents();
    ASSERT_FALSE(events.empty());
    EXPECT_EQ(events.back().kind, SceneChange::kForgotten);
  }
  QLearnerCore core;
  openOrFail(&core, path);
  ASSERT_EQ(core.scenes().size(), 2u);
  EXPECT_EQ(core.scenes()[0].name, "wipe_table");
  EXPECT_EQ(core.scenes()[1].name, "open_door");
  EXPECT_GT(q(core, 14, "open_door"), 0.0f);
  // A new scene after a forget gets a fresh column and id.
  double now = 0.0;
  labelScene(&core, "take_phone", &now);
  EXPECT_EQ(core.column("take_phone"), 2u);
}

TEST(Persistence, ResetNeedsTheConfirmationAndKeepsABackup) {
  TempDir dir;
  const std::string path = dir.file("q.sqlite");
  QLearnerCore core;
  openOrFail(&core, path);
  double now = 0.0;
  labelScene(&core, "wipe_table", &now);
  EXPECT_FALSE(core.reset("erase all", now).ok);
  EXPECT_FALSE(core.reset("", now).ok);
  EXPECT_EQ(core.scenes().size(), 1u);
  const Outcome o = core.reset("erase all scenes", now);
  ASSERT_TRUE(o.ok) << o.message;
  EXPECT_TRUE(core.scenes().empty());
  EXPECT_EQ(core.matrix().rows(), 0u);
  std::string backup;
  for (const std::string& e : dir.entries())
    if (e.find("q.sqlite.reset-") == 0) backup = dir.file(e);
  ASSERT_FALSE(backup.empty()) << "no backup file";
  QLearnerCore from_backup;
  openOrFail(&from_backup, backup);
  EXPECT_TRUE(from_backup.hasScene("wipe_table"));
  QLearnerCore reopened;
  openOrFail(&reopened, path);
  EXPECT_TRUE(reopened.scenes().empty());
}

std::string movedAsideFile(const TempDir& dir) {
  for (const std::string& e : dir.entries())
    if (e.find(".corrupt-") != std::string::npos && e.find("-wal") == std::string::npos &&
        e.find("-shm") == std::string::npos)
      return dir.file(e);
  return "";
}

TEST(Persistence, ALockedMemoryIsLeftUntouchedNotTakenForACorruptOne) {
  TempDir dir;
  const std::string path = dir.file("q.sqlite");
  {
    QLearnerCore core;
    OpenReport report;
    openOrFail(&core, path, &report);
    double now = 0.0;
    feed(&core, frameOf(kScenes.at("wipe_table")), 1, &now);
    ASSERT_TRUE(core.label("wipe_table", {}, now).ok);
  }
  sqlite3* holder = nullptr;  // another process's connection, holding an exclusive lock
  ASSERT_EQ(sqlite3_open(path.c_str(), &holder), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(holder, "PRAGMA locking_mode=EXCLUSIVE; BEGIN EXCLUSIVE;", nullptr, nullptr, nullptr),
            SQLITE_OK);
  {
    QLearnerCore core;
    OpenReport report;
    std::string error;
    EXPECT_FALSE(core.open(path, &report, &error));
    EXPECT_TRUE(report.locked) << error;
    EXPECT_FALSE(report.moved_aside);
    EXPECT_NE(error.find("locked"), std::string::npos) << error;
    EXPECT_EQ(movedAsideFile(dir), "") << "nothing is moved aside";
  }
  sqlite3_exec(holder, "COMMIT;", nullptr, nullptr, nullptr);
  sqlite3_close(holder);
  QLearnerCore core;  // the lock released: the memory opens with its scene
  OpenReport report;
  openOrFail(&core, path, &report);
  EXPECT_FALSE(report.created);
  ASSERT_EQ(core.scenes().size(), 1u);
  EXPECT_EQ(core.scenes()[0].name, "wipe_table");
}

TEST(Persistence, AGarbageFileIsMovedAsideNeverOverwrittenWhenStartingEmpty) {
  TempDir dir;
  const std::string path = dir.file("q.sqlite");
  const std::string garbage = "this is not an SQLite database, but somebody's precious file\n";
  {
    std::ofstream out(path, std::ios::binary);
    for (int i = 0; i < 100; ++i) out << garbage;
  }
  const std::string original = readAll(path);
  QLearnerCore core;
  OpenReport report;
  openOrFail(&core, path, &report, OnCorruptMemory::kStartEmpty);
  EXPECT_TRUE(report.moved_aside);
  EXPECT_TRUE(report.created);
  EXPECT_FALSE(report.problem.empty());
  ASSERT_EQ(movedAsideFile(dir), report.moved_to);
  EXPECT_EQ(readAll(report.moved_to), original) << "the bad file's bytes are kept";
  double now = 0.0;
  feed(&core, frameOf(kScenes.at("wipe_table")), 1, &now);
  EXPECT_TRUE(core.label("wipe_table", {}, now).ok) << "the fresh database works";
}

// Every tampering is refused by default (the file left as it is) and moved aside when starting empty.
TEST(Persistence, InconsistentDatabasesAreRefusedOrMovedAside) {
  const std::vector<std::string> tamperings = {
      "UPDATE q_values SET value = 2.0",                    // Q value outside [0, 1]
      "UPDATE scenes SET name = 'Bad Name!'",               // invalid stored name
      "UPDATE meta SET value = '99' WHERE key = 'schema_version'",
      "UPDATE scenes SET column_index = 5",                  // columns not 0..n-1
      "DROP TABLE meta",
  };
  for (const std::string& sql : tamperings) {
    TempDir dir;
    const std::string path = dir.file("q.sqlite");
    {
      QLearnerCore core;
      openOrFail(&core, path);
      double now = 0.0;
      labelScene(&core, "wipe_table", &now);
    }
    execSql(path, sql);
    const std::string tampered = readAll(path);
    {
      QLearnerCore core;
      OpenReport report;
      std::string error;
      EXPECT_FALSE(core.open(path, &report, &error)) << sql;
      EXPECT_TRUE(report.refused) << sql;
      EXPECT_FALSE(report.moved_aside) << sql;
      EXPECT_NE(error.find(path), std::string::npos) << error;
      EXPECT_EQ(readAll(path), tampered) << sql;
      EXPECT_EQ(movedAsideFile(dir), "") << sql;
    }
    QLearnerCore core;
    OpenReport report;
    openOrFail(&core, path, &report, OnCorruptMemory::kStartEmpty);
    EXPECT_TRUE(report.moved_aside) << sql;
    EXPECT_TRUE(core.scenes().empty()) << sql;
    EXPECT_TRUE(fs::exists(report.moved_to)) << sql;
  }
}

TEST(Persistence, AnEmptyFileIsANewDatabase) {
  TempDir dir;
  const std::string path = dir.file("q.sqlite");
  std::ofstream(path).close();
  QLearnerCore core;
  OpenReport report;
  openOrFail(&core, path, &report);
  EXPECT_TRUE(report.created);
  EXPECT_FALSE(report.moved_aside);
}

TEST(Persistence, AnUnusableFolderIsAnError) {
  QLearnerCore core;
  OpenReport report;
  std::string error;
  EXPECT_FALSE(core.open("/proc/bala_no_such_folder/q.sqlite", &report, &error));
  EXPECT_FALSE(error.empty());
}

// The deterministic update sequence of the kill test: label i of a varying window.
void killTestStep(QLearnerCore* core, int i, double* now) {
  static const char* names[] = {"wipe_table", "do_nothing", "open_door"};
  std::vector<Word> words = kScenes.at(names[i % 3]);
  words.push_back(Word{static_cast<std::uint32_t>(1000 + i), kKindNoun, 0.5f});  // every update touches a new row
  feed(core, frameOf(words), kEvidence, now);
  const Outcome o = core->label(names[i % 3], {}, *now);
  if (!o.ok) std::abort();
}

TEST(Persistence, AKillBetweenTwoUpdatesLosesAtMostTheUnacknowledgedOne) {
  TempDir dir;
  const std::string path = dir.file("q.sqlite");
  int pipe_fd[2];
  ASSERT_EQ(pipe(pipe_fd), 0);
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    close(pipe_fd[0]);
    QLearnerCore core;
    OpenReport report;
    std::string error;
    if (!core.open(path, &report, &error)) _exit(2);
    double now = 0.0;
    for (int i = 0;; ++i) {
      killTestStep(&core, i, &now);
      const std::int32_t acknowledged = i + 1;  // committed: acknowledge it
      if (write(pipe_fd[1], &acknowledged, sizeof(acknowledged)) != sizeof(acknowledged)) _exit(3);
    }
  }
  close(pipe_fd[1]);
  std::int32_t acknowledged = 0, value = 0;
  while (acknowledged < 25 && read(pipe_fd[0], &value, sizeof(value)) == sizeof(value)) acknowledged = value;
  kill(child, SIGKILL);  // somewhere in the middle of the next update
  int status = 0;
  waitpid(child, &status, 0);
  while (read(pipe_fd[0], &value, sizeof(value)) == sizeof(value)) acknowledged = value;  // acks before the kill
  close(pipe_fd[0]);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the child ended on its own";
  ASSERT_GE(acknowledged, 25);

  QLearnerCore reloaded;
  OpenReport report;
  openOrFail(&reloaded, path, &report);
  EXPECT_FALSE(report.moved_aside) << report.problem;
  const std::uint64_t kept = reloaded.counters().labels;
  EXPECT_GE(kept, static_cast<std::uint64_t>(acknowledged)) << "an acknowledged update was lost";
  EXPECT_LE(kept, static_cast<std::uint64_t>(acknowledged) + 1);
  // The reloaded memory equals exactly `kept` updates replayed in RAM.
  QLearnerCore replay;
  openOrFail(&replay, "");
  double now = 0.0;
  for (int i = 0; i < static_cast<int>(kept); ++i) killTestStep(&replay, i, &now);
  std::size_t n = 0, m = 0;
  replay.matrix().forEachValue([&](std::uint32_t id, std::size_t c, float v) {
    ++n;
    EXPECT_FLOAT_EQ(reloaded.matrix().value(id, c), v) << id << "," << c;
  });
  reloaded.matrix().forEachValue([&](std::uint32_t, std::size_t, float) { ++m; });
  EXPECT_EQ(n, m);
  ASSERT_EQ(reloaded.scenes().size(), replay.scenes().size());
  for (std::size_t i = 0; i < replay.scenes().size(); ++i)
    EXPECT_EQ(reloaded.scenes()[i].positives, replay.scenes()[i].positives);
}

TEST(Persistence, RememberedVectorsSurviveARestartAndGoWithAForgottenScene) {
  TempDir dir;
  const std::string path = dir.file("q.sqlite");
  float far_before = 0.0f;
  {
    QLearnerCore core(memorySettings());
    openOrFail(&core, path);
    double now = 0.0;
    labelLook(&core, "wipe_table", axis(8, 0), &now);
    labelLook(&core, "do_nothing", axis(8, 4), &now);
    far_before = feed(&core, frameWithVector("wipe_table", axis(8, 2, 1.0f)), 1, &now).novelty.far_from_memory;
  }
  QLearnerCore core(memorySettings());
  openOrFail(&core, path);
  ASSERT_EQ(core.episodes().columns(), 2u);
  EXPECT_EQ(core.episodes().exemplars(core.column("wipe_table")).size(), static_cast<std::size_t>(kEvidence));
  EXPECT_EQ(core.episodes().exemplars(core.column("do_nothing")).size(), static_cast<std::size_t>(kEvidence));
  double now = 10.0;
  EXPECT_FLOAT_EQ(feed(&core, frameWithVector("wipe_table", axis(8, 2, 1.0f)), 1, &now).novelty.far_from_memory,
                  far_before);
  ASSERT_TRUE(core.forget("wipe_table", now).ok);
  QLearnerCore reopened(memorySettings());
  openOrFail(&reopened, path);
  ASSERT_EQ(reopened.episodes().columns(), 1u);
  EXPECT_EQ(reopened.episodes().size(), static_cast<std::size_t>(kEvidence));
}

TEST(Persistence, ASchemaVersion1MemoryIsUpgradedInPlaceAndKeepsItsScenes) {
  TempDir dir;
  const std::string path = dir.file("q.sqlite");
  {
    QLearnerCore core;
    openOrFail(&core, path);
    double now = 0.0;
    labelScene(&core, "wipe_table", &now);
  }
  execSql(path, "DROP TABLE exemplars; UPDATE meta SET value = '1' WHERE key = 'schema_version'");
  QLearnerCore core(memorySettings());
  OpenReport report;
  openOrFail(&core, path, &report);
  EXPECT_FALSE(report.moved_aside) << report.problem;
  ASSERT_EQ(core.scenes().size(), 1u);
  double now = 1.0;
  feed(&core, frameWithVector("wipe_table", axis(8, 0)), kEvidence, &now);
  ASSERT_TRUE(core.label("wipe_table", {}, now).ok);  // the upgraded file stores vectors
  QLearnerCore reopened;
  openOrFail(&reopened, path, &report);
  EXPECT_FALSE(report.moved_aside) << report.problem;
  EXPECT_EQ(reopened.episodes().size(), static_cast<std::size_t>(kEvidence));
}

TEST(Persistence, AMalformedRememberedVectorMovesTheMemoryAsideWhenStartingEmpty) {
  for (const char* sql : {"UPDATE exemplars SET vector = x'0000'", "UPDATE exemplars SET scene_id = 99",
                          "UPDATE exemplars SET vector = x'0000c07f0000803f'"}) {  // too short; no scene; a NaN
    TempDir dir;
    const std::string path = dir.file("q.sqlite");
    {
      QLearnerCore core(memorySettings());
      openOrFail(&core, path);
      double now = 0.0;
      labelLook(&core, "wipe_table", axis(8, 0), &now);
    }
    execSql(path, sql);
    QLearnerCore core;
    OpenReport report;
    openOrFail(&core, path, &report, OnCorruptMemory::kStartEmpty);
    EXPECT_TRUE(report.moved_aside) << sql;
    EXPECT_NE(report.problem.find("exemplar"), std::string::npos) << report.problem;
    EXPECT_TRUE(fs::exists(report.moved_to)) << sql;
  }
}

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
