#include "bala/q_learner/q_store.h"

#include <sqlite3.h>

#include <cerrno>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include "bala/q_learner/sqlite_util.h"
#include "bala/q_learner/validation.h"

namespace bala {

namespace fs = std::filesystem;

namespace {

const char* const kSchema =
    "CREATE TABLE meta(key TEXT PRIMARY KEY, value TEXT NOT NULL);"
    "CREATE TABLE scenes("
    "  scene_id INTEGER PRIMARY KEY,"
    "  name TEXT NOT NULL UNIQUE,"
    "  column_index INTEGER NOT NULL UNIQUE,"
    "  interactions INTEGER NOT NULL DEFAULT 0,"
    "  positives INTEGER NOT NULL DEFAULT 0,"
    "  negatives INTEGER NOT NULL DEFAULT 0,"
    "  consecutive_yes INTEGER NOT NULL DEFAULT 0,"
    "  stable INTEGER NOT NULL DEFAULT 0);"
    "CREATE TABLE q_values("
    "  state_id INTEGER NOT NULL,"
    "  scene_id INTEGER NOT NULL REFERENCES scenes(scene_id),"
    "  value REAL NOT NULL,"
    "  PRIMARY KEY(state_id, scene_id)) WITHOUT ROWID;"
    "CREATE INDEX q_values_by_scene ON q_values(scene_id);"
    "CREATE TABLE exemplars("
    "  scene_id INTEGER NOT NULL REFERENCES scenes(scene_id),"
    "  slot INTEGER NOT NULL,"
    "  vector BLOB NOT NULL,"
    "  PRIMARY KEY(scene_id, slot)) WITHOUT ROWID;";

// Schema 1 -> 2: the episodic memory's table (empty: a version-1 memory remembers no vectors).
const char* const kUpgrade1To2 =
    "CREATE TABLE exemplars("
    "  scene_id INTEGER NOT NULL REFERENCES scenes(scene_id),"
    "  slot INTEGER NOT NULL,"
    "  vector BLOB NOT NULL,"
    "  PRIMARY KEY(scene_id, slot)) WITHOUT ROWID;"
    "UPDATE meta SET value = '2' WHERE key = 'schema_version';";

// Longest verb vector a stored exemplar may have (the LSTM's is 80-d).
constexpr std::size_t kMaxExemplarDim = 65536;


std::string timestampTag() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  localtime_r(&now, &tm);
  char buf[32];
  std::strftime(buf, sizeof(buf), "%Y%m%dT%H%M%S", &tm);
  return buf;
}

bool fileNonEmpty(const std::string& path) {
  std::error_code ec;
  return fs::exists(path, ec) && fs::file_size(path, ec) > 0;
}

// Binds interactions, positives, negatives, consecutive_yes, stable from parameter `first` on.
void bindCounters(sqlite3_stmt* stmt, int first, const SceneRecord& scene) {
  sqlite3_bind_int64(stmt, first, scene.interactions);
  sqlite3_bind_int64(stmt, first + 1, scene.positives);
  sqlite3_bind_int64(stmt, first + 2, scene.negatives);
  sqlite3_bind_int64(stmt, first + 3, scene.consecutive_yes);
  sqlite3_bind_int(stmt, first + 4, scene.stable ? 1 : 0);
}

}  // namespace

std::string asideName(const std::string& path, const std::string& tag) {
  const std::string base = path + "." + tag + "-" + timestampTag();
  std::string candidate = base;
  std::error_code ec;
  for (int n = 1; fs::exists(candidate, ec) || fs::exists(candidate + "-wal", ec); ++n)
    candidate = base + "-" + std::to_string(n);
  return candidate;
}

QStore::~QStore() { close(); }

void QStore::close() {
  finalizeStatements();
  if (db_) sqlite3_close(db_);
  db_ = nullptr;
}

std::string QStore::lastError() const { return db_ ? sqlite3_errmsg(db_) : "database not open"; }

bool QStore::exec(const char* sql, std::string* error) {
  char* message = nullptr;
  if (sqlite3_exec(db_, sql, nullptr, nullptr, &message) == SQLITE_OK) return true;
  if (error) *error = message ? message : lastError();
  sqlite3_free(message);
  return false;
}

bool QStore::configure(std::string* error) {
  // WAL + synchronous=FULL: every committed transaction survives a process kill and a power cut.
  sqlite3_busy_timeout(db_, 2000);
  SqliteStatement wal(db_, "PRAGMA journal_mode=WAL");
  if (!wal.ok() || sqlite3_step(wal.get()) != SQLITE_ROW) {
    if (error) *error = "cannot switch to WAL mode: " + lastError();
    return false;
  }
  const std::string mode = reinterpret_cast<const char*>(sqlite3_column_text(wal.get(), 0));
  if (mode != "wal") {
    if (error) *error = "the database refused WAL mode (journal_mode is " + mode + ")";
    return false;
  }
  return exec("PRAGMA synchronous=FULL; PRAGMA foreign_keys=ON;", error);
}

bool parseOnCorruptMemory(const std::string& text, OnCorruptMemory* out) {
  if (text == "refuse") *out = OnCorruptMemory::kRefuse;
  else if (text == "repair") *out = OnCorruptMemory::kRepair;
  else if (text == "start_empty") *out = OnCorruptMemory::kStartEmpty;
  else return false;
  return true;
}

void closeWithoutCheckpoint(sqlite3* db, bool had_wal) {
  if (!db) return;
  // Without a WAL of its own the file gains nothing from a checkpoint (SQLite's empty WAL and
  // -shm are removed at close); with one, folding it in would rewrite the file.
  if (had_wal) sqlite3_db_config(db, SQLITE_DBCONFIG_NO_CKPT_ON_CLOSE, 1, nullptr);
  sqlite3_close(db);
}

bool QStore::open(const std::string& path, StoredMemory* memory, OpenReport* report, std::string* error,
                  OnCorruptMemory on_corrupt) {
  close();
  *memory = StoredMemory();
  *report = OpenReport();
  path_ = path;
  std::error_code ec;
  const fs::path parent = fs::path(path).parent_path();
  if (!parent.empty() && !fs::exists(parent, ec) && !fs::create_directories(parent, ec)) {
    if (error) *error = "cannot create folder " + parent.string() + ": " + ec.message();
    return false;
  }
  if (fileNonEmpty(path)) {
    const bool had_wal = fs::exists(path + "-wal", ec);
    std::string problem;
    if (openExisting(memory, &problem)) return prepareStatements(error);
    // A lock held by another connection (past the busy timeout) is no sign of damage: the file
    // is left as it is and the caller may wait and try again.
    const bool busy = db_ && sqliteBusy(db_);
    finalizeStatements();
    closeWithoutCheckpoint(db_, had_wal);
    db_ = nullptr;
    *memory = StoredMemory();
    if (busy) {
      report->locked = true;
      if (error) *error = "the memory " + path + " is locked by another process (" + problem + "); it is left untouched";
      return false;
    }
    report->problem = problem;
    if (on_corrupt == OnCorruptMemory::kStartEmpty) return moveAsideAndStartEmpty(problem, report, error);
    if (on_corrupt == OnCorruptMemory::kRefuse) {
      report->refused = true;
      if (error) *error = "the memory " + path + " fails its checks (" + problem + "); it is left untouched";
      return false;
    }
    std::string why;
    if (!repairMemory(path, &report->repair, &why)) {
      report->locked = report->repair.locked;  // taken between the check and the repair: wait, as above
      report->refused = !report->locked;
      if (error) *error = "the memory " + path + " fails its checks (" + problem + ") and cannot be repaired (" + why +
                          "); it is left untouched";
      return false;
    }
    report->repaired = true;
    report->moved_aside = !report->repair.moved_to.empty();
    report->moved_to = report->repair.moved_to;
    if (openExisting(memory, &problem)) return prepareStatements(error);
    close();
    *memory = StoredMemory();
    if (error) *error = "the repaired memory " + path + " still fails its checks (" + problem + ")";
    return false;
  }
  report->created = true;
  if (!createFresh(error)) {
    close();
    return false;
  }
  return prepareStatements(error);
}

bool QStore::moveAsideAndStartEmpty(const std::string& problem, OpenReport* report, std::string* error) {
  std::error_code ec;
  const std::string aside = asideName(path_, "corrupt");
  fs::rename(path_, aside, ec);
  if (ec) {
    if (error) *error = "the database " + path_ + " is unusable (" + problem + ") and cannot be moved aside: " + ec.message();
    return false;
  }
  for (const char* suffix : {"-wal", "-shm"})
    if (fs::exists(path_ + suffix, ec)) fs::rename(path_ + suffix, aside + suffix, ec);
  report->moved_aside = true;
  report->moved_to = aside;
  report->created = true;
  if (!createFresh(error)) {
    close();
    return false;
  }
  return prepareStatements(error);
}

bool QStore::createFresh(std::string* error) {
  if (sqlite3_open_v2(path_.c_str(), &db_, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, nullptr) != SQLITE_OK) {
    if (error) *error = "cannot create " + path_ + ": " + lastError();
    return false;
  }
  if (!configure(error)) return false;
  std::string sql = std::string("BEGIN;") + kSchema;
  sql += "INSERT INTO meta VALUES('schema_version','" + std::to_string(kQStoreSchemaVersion) + "');";
  sql += "INSERT INTO meta VALUES('interactions','0');INSERT INTO meta VALUES('labels','0');";
  sql += "INSERT INTO meta VALUES('next_question_id','1');INSERT INTO meta VALUES('next_scene_id','1');COMMIT;";
  if (!exec(sql.c_str(), error)) {
    exec("ROLLBACK", nullptr);
    return false;
  }
  column_count_ = 0;
  return true;
}

// Reads the whole file and checks it is a consistent q_learner memory; any doubt is a problem.
bool QStore::openExisting(StoredMemory* memory, std::string* problem) {
  if (sqlite3_open_v2(path_.c_str(), &db_, SQLITE_OPEN_READWRITE, nullptr) != SQLITE_OK) {
    *problem = "cannot open: " + lastError();
    return false;
  }
  sqlite3_busy_timeout(db_, 2000);
  {
    SqliteStatement check(db_, "PRAGMA quick_check");
    if (!check.ok() || sqlite3_step(check.get()) != SQLITE_ROW) {
      *problem = "not a readable SQLite database: " + lastError();
      return false;
    }
    const std::string verdict = reinterpret_cast<const char*>(sqlite3_column_text(check.get(), 0));
    if (verdict != "ok") {
      *problem = "integrity check failed: " + verdict;
      return false;
    }
  }
  std::map<std::string, std::string> meta;
  {
    SqliteStatement read(db_, "SELECT key, value FROM meta");
    if (!read.ok()) {
      *problem = "not a q_learner database (no meta table): " + lastError();
      return false;
    }
    while (sqlite3_step(read.get()) == SQLITE_ROW) {
      const unsigned char* k = sqlite3_column_text(read.get(), 0);
      const unsigned char* v = sqlite3_column_text(read.get(), 1);
      if (k && v) meta[reinterpret_cast<const char*>(k)] = reinterpret_cast<const char*>(v);
    }
  }
  std::uint64_t version = 0, interactions = 0, labels = 0, next_question = 0, next_scene = 0;
  if (!parseUnsigned(meta["schema_version"], 1000000, &version)) {
    *problem = "the meta table has no valid schema_version";
    return false;
  }
  if (version != 1 && version != static_cast<std::uint64_t>(kQStoreSchemaVersion)) {
    *problem = "schema version " + std::to_string(version) + " is not a supported version (1 or " +
               std::to_string(kQStoreSchemaVersion) + ")";
    return false;
  }
  if (!parseUnsigned(meta["interactions"], std::numeric_limits<std::uint64_t>::max(), &interactions) ||
      !parseUnsigned(meta["labels"], std::numeric_limits<std::uint64_t>::max(), &labels) ||
      !parseUnsigned(meta["next_question_id"], std::numeric_limits<std::uint32_t>::max(), &next_question) ||
      !parseUnsigned(meta["next_scene_id"], std::numeric_limits<std::int64_t>::max(), &next_scene)) {
    *problem = "the meta table has a missing or malformed counter";
    return false;
  }
  memory->counters.interactions = interactions;
  memory->counters.labels = labels;
  memory->counters.next_question_id = static_cast<std::uint32_t>(next_question);
  memory->counters.next_scene_id = static_cast<std::int64_t>(next_scene);

  std::set<std::int64_t> scene_ids;
  {
    SqliteStatement read(db_,
                   "SELECT scene_id, name, column_index, interactions, positives, negatives, consecutive_yes, stable "
                   "FROM scenes ORDER BY column_index");
    if (!read.ok()) {
      *problem = "cannot read the scenes table: " + lastError();
      return false;
    }
    int expected_column = 0;
    int rc;
    while ((rc = sqlite3_step(read.get())) == SQLITE_ROW) {
      SceneRecord scene;
      scene.scene_id = sqlite3_column_int64(read.get(), 0);
      const unsigned char* name = sqlite3_column_text(read.get(), 1);
      scene.name = name ? reinterpret_cast<const char*>(name) : "";
      std::string why;
      if (!validateSceneName(scene.name, &why)) {
        *problem = "stored scene " + std::to_string(scene.scene_id) + ": " + why;
        return false;
      }
      if (sqlite3_column_int64(read.get(), 2) != expected_column++) {
        *problem = "scene column indices are not 0..n-1";
        return false;
      }
      for (int col = 3; col <= 6; ++col) {
        const sqlite3_int64 v = sqlite3_column_int64(read.get(), col);
        if (v < 0 || v > std::numeric_limits<std::uint32_t>::max()) {
          *problem = "scene '" + scene.name + "' has a counter out of range";
          return false;
        }
      }
      scene.interactions = static_cast<std::uint32_t>(sqlite3_column_int64(read.get(), 3));
      scene.positives = static_cast<std::uint32_t>(sqlite3_column_int64(read.get(), 4));
      scene.negatives = static_cast<std::uint32_t>(sqlite3_column_int64(read.get(), 5));
      scene.consecutive_yes = static_cast<std::uint32_t>(sqlite3_column_int64(read.get(), 6));
      scene.stable = sqlite3_column_int64(read.get(), 7) != 0;
      if (scene.scene_id <= 0 || scene.scene_id >= memory->counters.next_scene_id) {
        *problem = "scene '" + scene.name + "' has an id outside 1..next_scene_id-1";
        return false;
      }
      scene_ids.insert(scene.scene_id);
      memory->scenes.push_back(scene);
    }
    if (rc != SQLITE_DONE) {
      *problem = "reading scenes failed: " + lastError();
      return false;
    }
  }
  {
    SqliteStatement read(db_, "SELECT state_id, scene_id, value FROM q_values");
    if (!read.ok()) {
      *problem = "cannot read the q_values table: " + lastError();
      return false;
    }
    int rc;
    while ((rc = sqlite3_step(read.get())) == SQLITE_ROW) {
      const sqlite3_int64 state = sqlite3_column_int64(read.get(), 0);
      QCell cell;
      cell.scene_id = sqlite3_column_int64(read.get(), 1);
      const double value = sqlite3_column_double(read.get(), 2);
      if (state < 0 || state > std::numeric_limits<std::uint32_t>::max() || !scene_ids.count(cell.scene_id) ||
          !std::isfinite(value) || value < 0.0 || value > 1.0) {
        std::ostringstream os;
        os << "q_values has an invalid cell (state " << state << ", scene " << cell.scene_id << ", value " << value
           << ")";
        *problem = os.str();
        return false;
      }
      cell.state_id = static_cast<std::uint32_t>(state);
      cell.value = static_cast<float>(value);
      memory->cells.push_back(cell);
    }
    if (rc != SQLITE_DONE) {
      *problem = "reading q_values failed: " + lastError();
      return false;
    }
  }
  if (version == 1) {
    if (!upgradeFrom1(problem)) return false;
  } else if (!readExemplars(scene_ids, memory, problem)) {
    return false;
  }
  std::string error;
  if (!configure(&error)) {
    *problem = error;
    return false;
  }
  column_count_ = static_cast<int>(memory->scenes.size());
  return true;
}

bool QStore::upgradeFrom1(std::string* problem) {
  std::string error;
  const std::string sql = std::string("BEGIN IMMEDIATE;") + kUpgrade1To2 + "COMMIT;";
  if (!exec(sql.c_str(), &error)) {
    exec("ROLLBACK", nullptr);
    *problem = "cannot upgrade schema version 1 to 2: " + error;
    return false;
  }
  return true;
}

bool QStore::readExemplars(const std::set<std::int64_t>& scene_ids, StoredMemory* memory, std::string* problem) {
  SqliteStatement read(db_, "SELECT scene_id, slot, vector FROM exemplars ORDER BY scene_id, slot");
  if (!read.ok()) {
    *problem = "cannot read the exemplars table: " + lastError();
    return false;
  }
  std::size_t dim = 0;
  int rc;
  while ((rc = sqlite3_step(read.get())) == SQLITE_ROW) {
    ExemplarRow row;
    row.scene_id = sqlite3_column_int64(read.get(), 0);
    const sqlite3_int64 slot = sqlite3_column_int64(read.get(), 1);
    const int bytes = sqlite3_column_bytes(read.get(), 2);
    const void* blob = sqlite3_column_blob(read.get(), 2);
    std::ostringstream where;
    where << "exemplar (scene " << row.scene_id << ", slot " << slot << ")";
    if (!scene_ids.count(row.scene_id) || slot < 0 || slot > std::numeric_limits<std::uint32_t>::max()) {
      *problem = where.str() + " belongs to no stored scene or has an invalid slot";
      return false;
    }
    const std::size_t n = static_cast<std::size_t>(std::max(bytes, 0)) / sizeof(float);
    if (!blob || bytes <= 0 || bytes % static_cast<int>(sizeof(float)) != 0 || n > kMaxExemplarDim ||
        (dim != 0 && n != dim)) {
      *problem = where.str() + " has a malformed vector (" + std::to_string(bytes) + " bytes)";
      return false;
    }
    dim = n;
    row.slot = static_cast<std::uint32_t>(slot);
    row.vector.resize(n);
    std::memcpy(row.vector.data(), blob, n * sizeof(float));
    for (float x : row.vector) {
      if (!std::isfinite(x)) {
        *problem = where.str() + " holds a value that is not finite";
        return false;
      }
    }
    memory->exemplars.push_back(std::move(row));
  }
  if (rc != SQLITE_DONE) {
    *problem = "reading exemplars failed: " + lastError();
    return false;
  }
  return true;
}

bool QStore::prepareStatements(std::string* error) {
  struct {
    sqlite3_stmt** stmt;
    const char* sql;
  } statements[] = {
      {&upsert_cell_,
       "INSERT INTO q_values(state_id, scene_id, value) VALUES(?1, ?2, ?3) "
       "ON CONFLICT(state_id, scene_id) DO UPDATE SET value = excluded.value"},
      {&delete_cell_, "DELETE FROM q_values WHERE state_id = ?1 AND scene_id = ?2"},
      {&insert_scene_,
       "INSERT INTO scenes(scene_id, name, column_index, interactions, positives, negatives, consecutive_yes, stable) "
       "VALUES(?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8)"},
      {&update_scene_,
       "UPDATE scenes SET interactions = ?2, positives = ?3, negatives = ?4, consecutive_yes = ?5, stable = ?6 "
       "WHERE scene_id = ?1"},
      {&set_meta_, "INSERT OR REPLACE INTO meta(key, value) VALUES(?1, ?2)"},
      {&upsert_exemplar_,
       "INSERT INTO exemplars(scene_id, slot, vector) VALUES(?1, ?2, ?3) "
       "ON CONFLICT(scene_id, slot) DO UPDATE SET vector = excluded.vector"},
  };
  for (auto& s : statements) {
    if (sqlite3_prepare_v2(db_, s.sql, -1, s.stmt, nullptr) != SQLITE_OK) {
      if (error) *error = "cannot prepare statements: " + lastError();
      close();
      return false;
    }
  }
  return true;
}

void QStore::finalizeStatements() {
  for (sqlite3_stmt** stmt : {&upsert_cell_, &delete_cell_, &insert_scene_, &update_scene_, &set_meta_, &upsert_exemplar_}) {
    sqlite3_finalize(*stmt);
    *stmt = nullptr;
  }
}

bool QStore::writeCounters(const MemoryCounters& counters, std::string* error) {
  const std::pair<const char*, std::string> values[] = {
      {"interactions", std::to_string(counters.interactions)},
      {"labels", std::to_string(counters.labels)},
      {"next_question_id", std::to_string(counters.next_question_id)},
      {"next_scene_id", std::to_string(counters.next_scene_id)},
  };
  for (const auto& kv : values) {
    sqlite3_reset(set_meta_);
    sqlite3_bind_text(set_meta_, 1, kv.first, -1, SQLITE_STATIC);
    sqlite3_bind_text(set_meta_, 2, kv.second.c_str(), -1, SQLITE_TRANSIENT);
    if (sqlite3_step(set_meta_) != SQLITE_DONE) {
      if (error) *error = "writing meta failed: " + lastError();
      return false;
    }
  }
  return true;
}

bool QStore::commit(const MemoryChange& change, std::string* error) {
  if (!db_) {
    if (error) *error = "database not open";
    return false;
  }
  if (!exec("BEGIN IMMEDIATE", error)) return false;
  auto fail = [&](const std::string& what) {
    if (error) *error = what + ": " + lastError();
    exec("ROLLBACK", nullptr);
    return false;
  };
  int column = column_count_;
  for (const SceneRecord& scene : change.new_scenes) {
    sqlite3_reset(insert_scene_);
    sqlite3_bind_int64(insert_scene_, 1, scene.scene_id);
    sqlite3_bind_text(insert_scene_, 2, scene.name.c_str(), -1, SQLITE_TRANSIENT);
    sqlite3_bind_int(insert_scene_, 3, column++);
    bindCounters(insert_scene_, 4, scene);
    if (sqlite3_step(insert_scene_) != SQLITE_DONE) return fail("inserting scene '" + scene.name + "' failed");
  }
  for (const SceneRecord& scene : change.changed_scenes) {
    sqlite3_reset(update_scene_);
    sqlite3_bind_int64(update_scene_, 1, scene.scene_id);
    bindCounters(update_scene_, 2, scene);
    if (sqlite3_step(update_scene_) != SQLITE_DONE) return fail("updating scene '" + scene.name + "' failed");
    if (sqlite3_changes(db_) != 1) return fail("scene '" + scene.name + "' is not in the database");
  }
  for (const QCell& cell : change.cells) {
    sqlite3_stmt* stmt = cell.value == 0.0f ? delete_cell_ : upsert_cell_;
    sqlite3_reset(stmt);
    sqlite3_bind_int64(stmt, 1, cell.state_id);
    sqlite3_bind_int64(stmt, 2, cell.scene_id);
    if (cell.value != 0.0f) sqlite3_bind_double(stmt, 3, cell.value);
    if (sqlite3_step(stmt) != SQLITE_DONE) return fail("writing a Q value failed");
  }
  for (const ExemplarRow& row : change.exemplars) {
    sqlite3_reset(upsert_exemplar_);
    sqlite3_bind_int64(upsert_exemplar_, 1, row.scene_id);
    sqlite3_bind_int64(upsert_exemplar_, 2, row.slot);
    sqlite3_bind_blob(upsert_exemplar_, 3, row.vector.data(), static_cast<int>(row.vector.size() * sizeof(float)),
                      SQLITE_TRANSIENT);
    if (sqlite3_step(upsert_exemplar_) != SQLITE_DONE) return fail("writing an exemplar failed");
  }
  if (!writeCounters(change.counters, error)) {
    exec("ROLLBACK", nullptr);
    return false;
  }
  if (!exec("COMMIT", error)) {
    exec("ROLLBACK", nullptr);
    return false;
  }
  column_count_ = column;
  return true;
}

bool QStore::forgetScene(std::int64_t scene_id, const MemoryCounters& counters, std::string* error) {
  if (!db_) {
    if (error) *error = "database not open";
    return false;
  }
  if (!exec("BEGIN IMMEDIATE", error)) return false;
  SqliteStatement column(db_, "SELECT column_index FROM scenes WHERE scene_id = ?1");
  sqlite3_bind_int64(column.get(), 1, scene_id);
  if (!column.ok() || sqlite3_step(column.get()) != SQLITE_ROW) {
    if (error) *error = "scene " + std::to_string(scene_id) + " is not in the database";
    exec("ROLLBACK", nullptr);
    return false;
  }
  const std::string index = std::to_string(sqlite3_column_int64(column.get(), 0));
  const std::string id = std::to_string(scene_id);
  // Shift later columns down in two steps, so that UNIQUE(column_index) holds at every row update.
  const std::string sql = "DELETE FROM q_values WHERE scene_id = " + id + ";DELETE FROM exemplars WHERE scene_id = " +
                          id + ";DELETE FROM scenes WHERE scene_id = " +
                          id + ";UPDATE scenes SET column_index = -column_index WHERE column_index > " + index +
                          ";UPDATE scenes SET column_index = -column_index - 1 WHERE column_index < 0;";
  if (!exec(sql.c_str(), error) || !writeCounters(counters, error) || !exec("COMMIT", error)) {
    exec("ROLLBACK", nullptr);
    return false;
  }
  --column_count_;
  return true;
}

bool QStore::eraseAll(const std::string& backup_path, const MemoryCounters& counters, std::string* error) {
  if (!db_) {
    if (error) *error = "database not open";
    return false;
  }
  {
    SqliteStatement backup(db_, "VACUUM INTO ?1");
    sqlite3_bind_text(backup.get(), 1, backup_path.c_str(), -1, SQLITE_TRANSIENT);
    if (!backup.ok() || sqlite3_step(backup.get()) != SQLITE_DONE) {
      if (error) *error = "cannot write the backup " + backup_path + ": " + lastError();
      return false;
    }
  }
  if (!exec("BEGIN IMMEDIATE; DELETE FROM q_values; DELETE FROM exemplars; DELETE FROM scenes;", error) ||
      !writeCounters(counters, error) || !exec("COMMIT", error)) {
    exec("ROLLBACK", nullptr);
    return false;
  }
  column_count_ = 0;
  return true;
}

bool QStore::checkpoint(std::string* error) {
  if (!db_) {
    if (error) *error = "database not open";
    return false;
  }
  int log = 0, done = 0;
  if (sqlite3_wal_checkpoint_v2(db_, nullptr, SQLITE_CHECKPOINT_TRUNCATE, &log, &done) != SQLITE_OK) {
    if (error) *error = "checkpoint failed: " + lastError();
    return false;
  }
  return true;
}

}  // namespace bala
