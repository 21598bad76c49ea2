// SQLite persistence of the Q matrix (WAL mode, one transaction per change).
// A database that cannot be read as a q_learner memory is moved aside (renamed with a
// timestamp suffix) and reported; it is never overwritten.
#pragma once

#include <cstdint>
#include <set>
#include <string>
#include <vector>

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

struct OpenReport {
  bool created = false;      // no usable database was there; a new one was created
  bool moved_aside = false;  // an unusable file was renamed to moved_to
  std::string moved_to;
  std::string problem;       // why the file was unusable (when moved_aside)
  bool locked = false;       // another connection holds the file's lock: open failed, nothing touched
};

class QStore {
 public:
  QStore() = default;
  ~QStore();
  QStore(const QStore&) = delete;
  QStore& operator=(const QStore&) = delete;

  // Opens path (creating its folder and the database when absent) and loads it into memory.
  // An unreadable or inconsistent file is moved aside and a fresh database is created.
  // Returns false only when no database can be used at all (error says why).
  bool open(const std::string& path, StoredMemory* memory, OpenReport* report, std::string* error);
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

}  // namespace bala
