// gtest of what happens to a memory that fails its checks (memory_repair.h, q_store.h): refused
// by default and left byte for byte as it was; repaired, every intact scene and cell kept and
// the original kept aside; a file that is not SQLite left alone by both; start_empty as before.
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "bala/q_learner/memory_repair.h"
#include "bala/q_learner/q_learner_core.h"
#include "bala/q_learner/q_store.h"
#include "q_learner_test_helpers.h"

using namespace bala;
using namespace bala::q_test;  // q_learner_test_helpers.h
namespace fs = std::filesystem;

namespace {

// Everything a memory holds, as the core loads it: scenes (name and counters) and every cell.
struct Snapshot {
  std::vector<SceneSummary> scenes;
  std::map<std::pair<std::uint32_t, std::string>, float> cells;  // (state, scene name) -> value
  MemoryCounters counters;
};

Snapshot snapshotOf(const QLearnerCore& core) {
  Snapshot s;
  s.scenes = core.scenes();
  core.matrix().forEachValue(
      [&](std::uint32_t id, std::size_t c, float v) { s.cells[{id, core.scenes()[c].name}] = v; });
  s.counters = core.counters();
  return s;
}

const std::vector<std::string> kFourScenes = {"wipe_table", "do_nothing", "open_door", "take_phone"};

// A memory of the four synthetic scenes, each labelled twice; returns what it holds.
Snapshot learnFourScenes(const std::string& path) {
  QLearnerCore core;
  openOrFail(&core, path);
  double now = 0.0;
  for (int round = 0; round < 2; ++round)
    for (const std::string& scene : kFourScenes) labelScene(&core, scene, &now);
  return snapshotOf(core);
}

// The scene name of the first stored cell of the scene in column 1, and that cell's state:
// the cell a test damages.
std::pair<std::uint32_t, std::string> firstCellOfSecondScene(const Snapshot& s) {
  for (const auto& entry : s.cells)
    if (entry.first.second == s.scenes[1].name) return entry.first;
  return {0, ""};
}

std::string corruptFileIn(const TempDir& dir) {
  for (const std::string& e : dir.entries())
    if (e.find(".corrupt-") != std::string::npos && e.find("-wal") == std::string::npos &&
        e.find("-shm") == std::string::npos)
      return dir.file(e);
  return "";
}

// The memory of four scenes with one Q value set to 5.0 (outside [0, 1]); *bad is that cell.
Snapshot fourScenesWithOneBadCell(const std::string& path, std::pair<std::uint32_t, std::string>* bad) {
  Snapshot before = learnFourScenes(path);
  *bad = firstCellOfSecondScene(before);
  execSql(path, "UPDATE q_values SET value = 5.0 WHERE state_id = " + std::to_string(bad->first) +
                    " AND scene_id = (SELECT scene_id FROM scenes WHERE name = '" + bad->second + "')");
  return before;
}

void expectSameScenes(const Snapshot& got, const Snapshot& want) {
  ASSERT_EQ(got.scenes.size(), want.scenes.size());
  for (std::size_t i = 0; i < want.scenes.size(); ++i) {
    EXPECT_EQ(got.scenes[i].name, want.scenes[i].name);
    EXPECT_EQ(got.scenes[i].interactions, want.scenes[i].interactions);
    EXPECT_EQ(got.scenes[i].positives, want.scenes[i].positives);
    EXPECT_EQ(got.scenes[i].negatives, want.scenes[i].negatives);
    EXPECT_EQ(got.scenes[i].stable, want.scenes[i].stable);
  }
}

TEST(MemoryRepair, OneBadCellIsRefusedByDefaultAndTheFileLeftByteForByte) {
  TempDir dir;
  const std::string path = dir.file("q.sqlite");
  std::pair<std::uint32_t, std::string> bad;
  fourScenesWithOneBadCell(path, &bad);
  ASSERT_FALSE(bad.second.empty());
  const std::string damaged = readAll(path);
  QLearnerCore core;
  OpenReport report;
  std::string error;
  EXPECT_FALSE(core.open(path, &report, &error));
  EXPECT_TRUE(report.refused);
  EXPECT_FALSE(report.moved_aside);
  EXPECT_FALSE(report.created);
  EXPECT_NE(error.find(path), std::string::npos) << error;
  EXPECT_NE(error.find("value 5"), std::string::npos) << error;
  EXPECT_EQ(readAll(path), damaged) << "the refused file is changed";
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"q.sqlite"}) << "a file was added beside it";
}

TEST(MemoryRepair, TheRepairKeepsEverySceneAndEveryOtherCellAndTheOriginal) {
  TempDir dir;
  const std::string path = dir.file("q.sqlite");
  std::pair<std::uint32_t, std::string> bad;
  const Snapshot before = fourScenesWithOneBadCell(path, &bad);
  const std::string damaged = readAll(path);
  RepairReport report;
  std::string error;
  ASSERT_TRUE(repairMemory(path, &report, &error)) << error;
  EXPECT_FALSE(report.intact);
  EXPECT_EQ(report.scenes.kept, kFourScenes.size());
  EXPECT_EQ(report.scenes.dropped, 0u);
  EXPECT_EQ(report.cells.kept, before.cells.size() - 1);
  EXPECT_EQ(report.cells.dropped, 1u);
  EXPECT_TRUE(report.repaired_counters.empty()) << report.summary();
  EXPECT_NE(report.summary().find("value 5 is outside [0, 1]"), std::string::npos) << report.summary();
  ASSERT_EQ(corruptFileIn(dir), report.moved_to);
  EXPECT_EQ(readAll(report.moved_to), damaged) << "the original's bytes are kept";

  QLearnerCore core;
  OpenReport opened;
  openOrFail(&core, path, &opened);
  EXPECT_FALSE(opened.created);
  const Snapshot after = snapshotOf(core);
  expectSameScenes(after, before);
  Snapshot want = before;
  want.cells.erase(bad);
  EXPECT_EQ(after.cells, want.cells);
  EXPECT_EQ(after.counters.interactions, before.counters.interactions);
  EXPECT_EQ(after.counters.labels, before.counters.labels);
  EXPECT_EQ(after.counters.next_question_id, before.counters.next_question_id);
  EXPECT_EQ(after.counters.next_scene_id, before.counters.next_scene_id);
  double now = 100.0;
  labelScene(&core, "take_phone", &now);  // the repaired memory learns on
  EXPECT_GT(q(core, 16, "take_phone"), 0.0f);

  RepairReport again;
  ASSERT_TRUE(repairMemory(path, &again, &error)) << error;
  EXPECT_TRUE(again.intact) << again.summary();
  EXPECT_EQ(again.moved_to, "");
}

// The damage only in the WAL (a process that died before its checkpoint): refused, the file and
// its WAL are left byte for byte; the repair reads through the WAL and keeps both aside.
TEST(MemoryRepair, DamageInTheWalIsRefusedWithTheWalUntouchedAndRepairedThroughIt) {
  TempDir dir;
  const std::string path = dir.file("q.sqlite");
  const Snapshot before = learnFourScenes(path);
  sqlite3* writer = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &writer), SQLITE_OK);
  sqlite3_db_config(writer, SQLITE_DBCONFIG_NO_CKPT_ON_CLOSE, 1, nullptr);
  ASSERT_EQ(sqlite3_exec(writer, "PRAGMA wal_autocheckpoint=0; UPDATE q_values SET value = 5.0 WHERE state_id = 10",
                         nullptr, nullptr, nullptr),
            SQLITE_OK);
  sqlite3_close(writer);
  ASSERT_TRUE(fs::exists(path + "-wal"));
  const std::string main_file = readAll(path), wal = readAll(path + "-wal");
  QLearnerCore core;
  OpenReport report;
  std::string error;
  EXPECT_FALSE(core.open(path, &report, &error));
  EXPECT_TRUE(report.refused) << error;
  EXPECT_EQ(readAll(path), main_file);
  EXPECT_EQ(readAll(path + "-wal"), wal);
  EXPECT_EQ(corruptFileIn(dir), "");

  RepairReport repair;
  ASSERT_TRUE(repairMemory(path, &repair, &error)) << error;
  EXPECT_EQ(repair.scenes.kept, 4u);
  std::size_t damaged = 0;
  for (const auto& entry : before.cells) damaged += entry.first.first == 10;
  EXPECT_GT(damaged, 0u);
  EXPECT_EQ(repair.cells.dropped, damaged);
  EXPECT_EQ(readAll(repair.moved_to), main_file);
  EXPECT_EQ(readAll(repair.moved_to + "-wal"), wal);
  EXPECT_FALSE(fs::exists(path + "-wal")) << "the old WAL stayed beside the repaired file";
  QLearnerCore repaired;
  openOrFail(&repaired, path);
  EXPECT_EQ(snapshotOf(repaired).cells.size(), before.cells.size() - damaged);
}

TEST(MemoryRepair, OnCorruptRepairRepairsAtOpen) {
  TempDir dir;
  const std::string path = dir.file("q.sqlite");
  std::pair<std::uint32_t, std::string> bad;
  const Snapshot before = fourScenesWithOneBadCell(path, &bad);
  QLearnerCore core;
  OpenReport report;
  openOrFail(&core, path, &report, OnCorruptMemory::kRepair);
  EXPECT_TRUE(report.repaired);
  EXPECT_TRUE(report.moved_aside);
  EXPECT_FALSE(report.created);
  EXPECT_NE(report.problem.find("value 5"), std::string::npos) << report.problem;
  EXPECT_EQ(report.repair.cells.dropped, 1u);
  EXPECT_EQ(corruptFileIn(dir), report.moved_to);
  expectSameScenes(snapshotOf(core), before);
  EXPECT_EQ(snapshotOf(core).cells.size(), before.cells.size() - 1);
}

TEST(MemoryRepair, OnCorruptStartEmptyMovesTheFileAsideAsBefore) {
  TempDir dir;
  const std::string path = dir.file("q.sqlite");
  std::pair<std::uint32_t, std::string> bad;
  fourScenesWithOneBadCell(path, &bad);
  const std::string damaged = readAll(path);
  QLearnerCore core;
  OpenReport report;
  openOrFail(&core, path, &report, OnCorruptMemory::kStartEmpty);
  EXPECT_TRUE(report.moved_aside);
  EXPECT_TRUE(report.created);
  EXPECT_FALSE(report.repaired);
  EXPECT_TRUE(core.scenes().empty());
  ASSERT_EQ(corruptFileIn(dir), report.moved_to);
  EXPECT_EQ(readAll(report.moved_to), damaged);
}

TEST(MemoryRepair, AFileThatIsNotSqliteIsLeftAloneByTheRefusalAndTheRepair) {
  TempDir dir;
  const std::string path = dir.file("q.sqlite");
  {
    std::ofstream out(path, std::ios::binary);
    for (int i = 0; i < 100; ++i) out << "this is not an SQLite database, but somebody's precious file\n";
  }
  const std::string original = readAll(path);
  for (OnCorruptMemory policy : {OnCorruptMemory::kRefuse, OnCorruptMemory::kRepair}) {
    QLearnerCore core;
    OpenReport report;
    std::string error;
    EXPECT_FALSE(core.open(path, &report, &error, policy));
    EXPECT_TRUE(report.refused) << error;
    EXPECT_NE(error.find(path), std::string::npos) << error;
  }
  RepairReport report;
  std::string error;
  EXPECT_FALSE(repairMemory(path, &report, &error));
  EXPECT_NE(error.find("not a readable SQLite database"), std::string::npos) << error;
  EXPECT_EQ(report.moved_to, "");
  EXPECT_EQ(readAll(path), original);
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"q.sqlite"});
}

TEST(MemoryRepair, ABadSceneCostsThatSceneAndItsCellsOnly) {
  TempDir dir;
  const std::string path = dir.file("q.sqlite");
  const Snapshot before = learnFourScenes(path);
  execSql(path, "UPDATE scenes SET name = 'Bad Name!' WHERE name = 'do_nothing'");
  RepairReport report;
  std::string error;
  ASSERT_TRUE(repairMemory(path, &report, &error)) << error;
  EXPECT_EQ(report.scenes.kept, 3u);
  EXPECT_EQ(report.scenes.dropped, 1u);
  std::size_t lost = 0;
  for (const auto& entry : before.cells) lost += entry.first.second == "do_nothing";
  EXPECT_EQ(report.cells.dropped, lost);
  QLearnerCore core;
  openOrFail(&core, path);
  const Snapshot after = snapshotOf(core);
  ASSERT_EQ(after.scenes.size(), 3u);
  EXPECT_EQ(after.scenes[0].name, "wipe_table");
  EXPECT_EQ(after.scenes[1].name, "open_door");  // columns renumbered in their order
  EXPECT_EQ(after.scenes[2].name, "take_phone");
  for (const auto& entry : before.cells) {
    if (entry.first.second == "do_nothing") continue;
    EXPECT_FLOAT_EQ(after.cells.at(entry.first), entry.second);
  }
  EXPECT_EQ(after.counters.next_scene_id, before.counters.next_scene_id) << "the dropped scene's id is not reused";
}

TEST(MemoryRepair, MalformedCountersAreRaisedAboveEveryIdInUse) {
  TempDir dir;
  const std::string path = dir.file("q.sqlite");
  const Snapshot before = learnFourScenes(path);
  execSql(path, "UPDATE meta SET value = 'many' WHERE key = 'next_scene_id'; "
                "UPDATE meta SET value = '0' WHERE key = 'next_question_id'; DELETE FROM meta WHERE key = 'labels'");
  RepairReport report;
  std::string error;
  ASSERT_TRUE(repairMemory(path, &report, &error)) << error;
  EXPECT_EQ(report.scenes.kept, 4u);
  EXPECT_EQ(report.cells.dropped, 0u);
  EXPECT_EQ(report.repaired_counters, (std::vector<std::string>{"labels", "next_question_id", "next_scene_id"}));
  QLearnerCore core;
  openOrFail(&core, path);
  const Snapshot after = snapshotOf(core);
  expectSameScenes(after, before);
  EXPECT_EQ(after.cells, before.cells);
  EXPECT_EQ(after.counters.next_scene_id, 5);  // scene ids 1..4 are in use
  EXPECT_GE(after.counters.next_question_id, 1u);
  double now = 100.0;
  labelScene(&core, "wipe_table", &now);
  ASSERT_TRUE(core.label("new_scene", {}, now).ok);  // a fresh id, no clash
}

TEST(MemoryRepair, ABadRememberedVectorCostsThatVectorOnly) {
  TempDir dir;
  const std::string path = dir.file("q.sqlite");
  {
    QLearnerCore core(memorySettings());
    openOrFail(&core, path);
    double now = 0.0;
    labelLook(&core, "wipe_table", axis(8, 0), &now);
    labelLook(&core, "do_nothing", axis(8, 4), &now);
  }
  // A NaN in wipe_table's first vector, and a vector of another length in do_nothing's.
  const std::string nan_then_one = "x'0000c07f0000803f" + std::string(6 * 8, '0') + "'";  // 8 floats: NaN, 1, 0...
  execSql(path, "UPDATE exemplars SET vector = " + nan_then_one + " WHERE scene_id = 1 AND slot = 0; " +
                    "UPDATE exemplars SET vector = x'0000803f' WHERE scene_id = 2 AND slot = 1");
  RepairReport report;
  std::string error;
  ASSERT_TRUE(repairMemory(path, &report, &error)) << error;
  EXPECT_EQ(report.exemplars.dropped, 2u) << report.summary();
  EXPECT_EQ(report.exemplars.kept, static_cast<std::size_t>(2 * kEvidence - 2));
  QLearnerCore core(memorySettings());
  openOrFail(&core, path);
  EXPECT_EQ(core.episodes().exemplars(core.column("wipe_table")).size(), static_cast<std::size_t>(kEvidence - 1));
  EXPECT_EQ(core.episodes().exemplars(core.column("do_nothing")).size(), static_cast<std::size_t>(kEvidence - 1));
  double now = 10.0;
  labelLook(&core, "wipe_table", axis(8, 0), &now);  // new vectors go to renumbered slots 0..n-1
  QLearnerCore reopened(memorySettings());
  openOrFail(&reopened, path);
  EXPECT_EQ(reopened.episodes().size(), core.episodes().size());
}

TEST(MemoryRepair, NothingIsChangedWhenNoStoredSceneIsIntact) {
  TempDir dir;
  const std::string path = dir.file("q.sqlite");
  learnFourScenes(path);
  execSql(path, "UPDATE scenes SET name = 'Bad Name!' || scene_id");
  const std::string damaged = readAll(path);
  RepairReport report;
  std::string error;
  EXPECT_FALSE(repairMemory(path, &report, &error));
  EXPECT_NE(error.find("none of its 4 stored scenes is intact"), std::string::npos) << error;
  EXPECT_EQ(readAll(path), damaged);
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"q.sqlite"});
}

TEST(MemoryRepair, ALockedMemoryIsNotRepaired) {
  TempDir dir;
  const std::string path = dir.file("q.sqlite");
  learnFourScenes(path);
  execSql(path, "UPDATE q_values SET value = 5.0");
  sqlite3* holder = nullptr;  // another process's connection, holding an exclusive lock
  ASSERT_EQ(sqlite3_open(path.c_str(), &holder), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(holder, "PRAGMA locking_mode=EXCLUSIVE; BEGIN EXCLUSIVE;", nullptr, nullptr, nullptr),
            SQLITE_OK);
  RepairReport report;
  std::string error;
  EXPECT_FALSE(repairMemory(path, &report, &error));
  EXPECT_TRUE(report.locked) << error;
  EXPECT_EQ(corruptFileIn(dir), "");
  sqlite3_exec(holder, "COMMIT;", nullptr, nullptr, nullptr);
  sqlite3_close(holder);
}

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
