// SQLite persistence of the Q matrix (WAL mode, one transaction per change).
// A database that fails its checks is never overwritten: by default it is left untouched and
// open() fails; it may instead be repaired (memory_repair.h) or moved aside for an empty memory.
#pragma once

#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include "bala/q_learner/memory_repair.h"

struct sqlite3;
struct sqlite3_stmt;

namespace bala {

// 2 added the episodic memory (table exemplars); a version-1 file is upgraded in place when opened.
constexpr int kQStoreSchemaVersion = 2;

struct SceneRecord {
  std::int64_t scene_id = 0;          // stable database key, never reused
  std::string name;
  std::uint32_t interactions = 0;     // answered questions about this scene (proposed or named)
  std::uint32_t positives = 0;        // positive rewards (YES, named in an answer, label, demonstration)
  std::uint32_t negatives = 0;        // NO answers while this scene was proposed
  std::uint32_t consecutive_yes = 0;  // confident YES answers in a row (the stopping rule)
  bool stable = false;                // the stopping rule holds: no more confirmation questions
};

struct QCell {
  std::uint32_t state_id = 0;
  std::int64_t scene_id = 0;
  float value = 0.0f;  // in [0, 1]; 0 deletes the cell (rows are sparse)
};

// One remembered verb vector of a scene (EpisodicMemory), at a slot of that scene's list.
struct ExemplarRow {
  std::int64_t scene_id = 0;
  std::uint32_t slot = 0;
  std::vector<float> vector;  // unit length
};

// Counters kept in the meta table.
struct MemoryCounters {
  std::uint64_t interactions = 0;     // questions answered YES or NO since the memory was created
  std::uint64_t labels = 0;           // /label calls accepted
  std::uint32_t next_question_id = 1; // question ids keep increasing across restarts
  std::int64_t next_scene_id = 1;
};

// Everything the store holds, as loaded at start.
struct StoredMemory {
  std::vector<SceneRecord> scenes;  // in column order
  std::vector<QCell> cells;
  std::vector<ExemplarRow> exemplars;  // by scene, in slot order
  MemoryCounters counters;
};

// One update, written in one transaction: new scenes appended as columns (in order),
// counters of existing scenes replaced, cells upserted (or deleted when 0), exemplars
// upserted at their slots, meta counters set.
struct MemoryChange {
  std::vector<SceneRecord> new_scenes;
  std::vector<SceneRecord> changed_scenes;
  std::vector<QCell> cells;
  std::vector<ExemplarRow> exemplars;
  MemoryCounters counters;
};

// What open() does with a file that fails its checks (the node's ~on_corrupt_memory).
enum class OnCorruptMemory {
  kRefuse,     // leave it untouched and fail: no learned scene is ever thrown away unasked
  kRepair,     // repairMemory(): keep every intact row, the original moved aside
  kStartEmpty, // move it aside and start an empty memory
};

// "refuse", "repair", "start_empty" -> the value; false for any other text.
bool parseOnCorruptMemory(const std::string& text, OnCorruptMemory* out);

struct OpenReport {
  bool created = false;      // no usable database was there; a new one was created
  bool moved_aside = false;  // a file that failed its checks was renamed to moved_to
  std::string moved_to;
  std::string problem;       // why the file failed its checks (refused, repaired or moved aside)
  bool locked = false;       // another connection holds the file's lock: open failed, nothing touched
  bool refused = false;      // the file failed its checks and was left untouched: open failed
  bool repaired = false;     // the file failed its checks and was repaired (repair says what was kept)
  RepairReport repair;
};

class QStore {
 public:
  QStore() = default;
  ~QStore();
  QStore(const QStore&) = delete;
  QStore& operator=(const QStore&) = delete;

  // Opens path (creating its folder and the database when absent) and loads it into memory.
  // An unreadable or inconsistent file is handled as on_corrupt says (report says what was done).
  // Returns false when no database can be used (error says why), a refused file included.
  bool open(const std::string& path, StoredMemory* memory, OpenReport* report, std::string* error,
            OnCorruptMemory on_corrupt = OnCorruptMemory::kRefuse);
  bool isOpen() const { return db_ != nullptr; }
  const std::string& path() const { return path_; }

  bool commit(const MemoryChange& change, std::string* error);
  // Removes a scene's column: its cells, its record; later columns shift down.
  bool forgetScene(std::int64_t scene_id, const MemoryCounters& counters, std::string* error);
  // Copies the database to backup_path (VACUUM INTO), then erases scenes and cells.
  bool eraseAll(const std::string& backup_path, const MemoryCounters& counters, std::string* error);
  // Folds the WAL into the main file (the memory is already durable; this makes one file).
  bool checkpoint(std::string* error);
  void close();

 private:
  bool exec(const char* sql, std::string* error);
  bool openExisting(StoredMemory* memory, std::string* problem);
  bool moveAsideAndStartEmpty(const std::string& problem, OpenReport* report, std::string* error);
  bool createFresh(std::string* error);
  bool upgradeFrom1(std::string* problem);
  bool readExemplars(const std::set<std::int64_t>& scene_ids, StoredMemory* memory, std::string* problem);
  bool configure(std::string* error);
  bool writeCounters(const MemoryCounters& counters, std::string* error);
  bool prepareStatements(std::string* error);
  void finalizeStatements();
  std::string lastError() const;

  sqlite3* db_ = nullptr;
  std::string path_;
  sqlite3_stmt* upsert_cell_ = nullptr;
  sqlite3_stmt* delete_cell_ = nullptr;
  sqlite3_stmt* insert_scene_ = nullptr;
  sqlite3_stmt* update_scene_ = nullptr;
  sqlite3_stmt* set_meta_ = nullptr;
  sqlite3_stmt* upsert_exemplar_ = nullptr;
  int column_count_ = 0;  // scenes in the database, for the column index of new ones
};

// "<path>.corrupt-YYYYmmddTHHMMSS" (with -N appended if taken): where a bad file goes.
std::string asideName(const std::string& path, const std::string& tag);

// Closes a connection that read a file without changing it: when the file had a WAL before it
// was opened (had_wal), the WAL is not folded into it, so the file stays byte for byte as it was.
void closeWithoutCheckpoint(sqlite3* db, bool had_wal);

}  // namespace bala
