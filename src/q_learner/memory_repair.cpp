#include "bala/q_learner/memory_repair.h"

#include <sqlite3.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <system_error>

#include "bala/q_learner/q_store.h"
#include "bala/q_learner/sqlite_util.h"
#include "bala/q_learner/validation.h"

namespace bala {

namespace fs = std::filesystem;

namespace {

// Notes kept per table: enough to see what went wrong without a line per bad row.
constexpr std::size_t kNotesPerTable = 5;

// An integer column in [low, high] (a text or real value is damage, not converted).
bool integerIn(sqlite3_stmt* row, int column, std::int64_t low, std::int64_t high, std::int64_t* out) {
  if (sqlite3_column_type(row, column) != SQLITE_INTEGER) return false;
  const std::int64_t v = sqlite3_column_int64(row, column);
  if (v < low || v > high) return false;
  *out = v;
  return true;
}

constexpr std::int64_t kMaxU32 = std::numeric_limits<std::uint32_t>::max();

// What the tolerant read recovered, before anything is written.
struct Recovered {
  StoredMemory memory;
  bool every_table_read = true;  // no table stopped early or was unreadable
  bool renumbered = false;       // column indices or exemplar slots were not 0..n-1
  std::size_t stored_scenes = 0; // scene rows found, intact or not
};

class Reader {
 public:
  Reader(sqlite3* db, RepairReport* report) : db_(db), report_(report) {}

  void note(const std::string& table, const std::string& text) {
    if (notes_of_[table]++ < kNotesPerTable) report_->notes.push_back(table + ": " + text);
    else ++report_->notes_left_out;
  }

  // After a row loop: SQLITE_DONE, or a table that stops part way (its later rows are lost).
  bool finished(int rc, const std::string& table, std::size_t rows, Recovered* out) {
    if (rc == SQLITE_DONE) return true;
    if (sqliteBusy(db_)) {
      report_->locked = true;
      return false;
    }
    out->every_table_read = false;
    note(table, "reading stopped after " + std::to_string(rows) + " rows (" + sqlite3_errmsg(db_) +
                    "); the rows after that are lost");
    return true;
  }

  std::int64_t maxSceneId() const { return max_scene_id_; }

  bool readScenes(Recovered* out, std::string* error) {
    SqliteStatement read(db_,
               "SELECT scene_id, name, column_index, interactions, positives, negatives, consecutive_yes, stable "
               "FROM scenes");
    if (!read.ok()) {
      if (sqliteBusy(db_)) report_->locked = true;
      *error = "no readable scenes table (" + std::string(sqlite3_errmsg(db_)) + "): not a q_learner memory";
      return false;
    }
    struct Row {
      SceneRecord scene;
      std::int64_t column;
    };
    std::vector<Row> rows;
    std::size_t seen = 0;
    int rc;
    while ((rc = sqlite3_step(read.get())) == SQLITE_ROW) {
      ++seen;
      sqlite3_stmt* r = read.get();
      Row row;
      const bool has_id = integerIn(r, 0, 1, std::numeric_limits<std::int64_t>::max() - 1, &row.scene.scene_id);
      if (has_id) max_scene_id_ = std::max<std::int64_t>(max_scene_id_, row.scene.scene_id);
      const unsigned char* name = sqlite3_column_type(r, 1) == SQLITE_TEXT ? sqlite3_column_text(r, 1) : nullptr;
      row.scene.name = name ? reinterpret_cast<const char*>(name) : "";
      std::string why;
      // interactions, positives, negatives, consecutive_yes in [0, 2^32); stable any integer (0 = no).
      std::int64_t counters[5] = {0, 0, 0, 0, 0};
      bool counters_ok = true;
      for (int c = 0; c < 4; ++c) counters_ok = counters_ok && integerIn(r, 3 + c, 0, kMaxU32, &counters[c]);
      counters_ok = counters_ok && integerIn(r, 7, std::numeric_limits<std::int64_t>::min(),
                                             std::numeric_limits<std::int64_t>::max(), &counters[4]);
      if (!integerIn(r, 2, std::numeric_limits<std::int64_t>::min(), std::numeric_limits<std::int64_t>::max(),
                     &row.column))
        row.column = std::numeric_limits<std::int64_t>::max();  // unknown column: after the others
      if (!has_id) why = "no valid scene id";
      else if (!validateSceneName(row.scene.name, &why)) why = "invalid name (" + why + ")";
      else if (!counters_ok) why = "a counter is not an integer in range";
      if (!why.empty()) {
        note("scenes", "scene row " + std::to_string(seen) + " dropped: " + why);
        ++report_->scenes.dropped;
        continue;
      }
      row.scene.interactions = static_cast<std::uint32_t>(counters[0]);
      row.scene.positives = static_cast<std::uint32_t>(counters[1]);
      row.scene.negatives = static_cast<std::uint32_t>(counters[2]);
      row.scene.consecutive_yes = static_cast<std::uint32_t>(counters[3]);
      row.scene.stable = counters[4] != 0;
      rows.push_back(row);
    }
    out->stored_scenes = seen;
    if (!finished(rc, "scenes", seen, out)) {
      *error = "the memory is locked by another process";
      return false;
    }
    // Column order as stored (ties and unknown columns by id); the first of a repeated id or name is kept.
    std::stable_sort(rows.begin(), rows.end(), [](const Row& a, const Row& b) {
      return a.column != b.column ? a.column < b.column : a.scene.scene_id < b.scene.scene_id;
    });
    std::set<std::string> names;
    for (const Row& row : rows) {
      if (scene_ids_.count(row.scene.scene_id) || names.count(row.scene.name)) {
        note("scenes", "scene '" + row.scene.name + "' (id " + std::to_string(row.scene.scene_id) +
                           ") dropped: its id or name repeats an earlier scene");
        ++report_->scenes.dropped;
        continue;
      }
      if (row.column != static_cast<std::int64_t>(out->memory.scenes.size())) out->renumbered = true;
      scene_ids_.insert(row.scene.scene_id);
      names.insert(row.scene.name);
      out->memory.scenes.push_back(row.scene);
    }
    if (out->renumbered) note("scenes", "column indices were not 0..n-1: renumbered in their stored order");
    report_->scenes.kept = out->memory.scenes.size();
    return true;
  }

  bool readCells(Recovered* out) {
    SqliteStatement read(db_, "SELECT state_id, scene_id, value FROM q_values");
    if (!read.ok()) {
      if (sqliteBusy(db_)) {
        report_->locked = true;
        return false;
      }
      out->every_table_read = false;
      note("q_values", std::string("unreadable (") + sqlite3_errmsg(db_) + "): no Q values recovered");
      return true;
    }
    std::set<std::pair<std::uint32_t, std::int64_t>> seen_cells;
    std::size_t seen = 0;
    int rc;
    while ((rc = sqlite3_step(read.get())) == SQLITE_ROW) {
      ++seen;
      sqlite3_stmt* r = read.get();
      std::int64_t state = 0, scene = 0;
      const int type = sqlite3_column_type(r, 2);
      const double value = sqlite3_column_double(r, 2);
      std::ostringstream why;
      if (!integerIn(r, 0, 0, kMaxU32, &state)) why << "no valid state id";
      else if (!integerIn(r, 1, 1, std::numeric_limits<std::int64_t>::max(), &scene) || !scene_ids_.count(scene))
        why << "belongs to no intact scene";
      else if (type != SQLITE_FLOAT && type != SQLITE_INTEGER) why << "the value is not a number";
      else if (!std::isfinite(value) || value < 0.0 || value > 1.0) why << "value " << value << " is outside [0, 1]";
      else if (value == 0.0) why << "value 0 (rows are sparse: an empty cell)";
      else if (!seen_cells.emplace(static_cast<std::uint32_t>(state), scene).second) why << "a repeated cell";
      if (!why.str().empty()) {
        std::ostringstream where;
        where << "cell (state " << sqlite3_column_int64(r, 0) << ", scene " << sqlite3_column_int64(r, 1)
              << ") dropped: ";
        note("q_values", where.str() + why.str());
        ++report_->cells.dropped;
        continue;
      }
      out->memory.cells.push_back(QCell{static_cast<std::uint32_t>(state), scene, static_cast<float>(value)});
    }
    if (!finished(rc, "q_values", seen, out)) return false;
    report_->cells.kept = out->memory.cells.size();
    return true;
  }

  // Version-2 memories only (a version-1 file has no exemplars table).
  bool readExemplars(Recovered* out) {
    SqliteStatement read(db_, "SELECT scene_id, slot, vector FROM exemplars");
    if (!read.ok()) {
      if (sqliteBusy(db_)) {
        report_->locked = true;
        return false;
      }
      out->every_table_read = false;
      note("exemplars", std::string("unreadable (") + sqlite3_errmsg(db_) + "): no remembered vectors recovered");
      return true;
    }
    struct Row {
      std::int64_t scene_id, slot;
      std::vector<float> vector;
    };
    std::vector<Row> rows;
    std::map<std::size_t, std::size_t> rows_of_length;
    std::size_t seen = 0;
    int rc;
    while ((rc = sqlite3_step(read.get())) == SQLITE_ROW) {
      ++seen;
      sqlite3_stmt* r = read.get();
      Row row{0, 0, {}};
      const int bytes = sqlite3_column_bytes(r, 2);
      const void* blob = sqlite3_column_blob(r, 2);
      std::string why;
      const bool whole_floats = bytes > 0 && bytes % static_cast<int>(sizeof(float)) == 0;
      if (!integerIn(r, 0, 1, std::numeric_limits<std::int64_t>::max(), &row.scene_id) ||
          !scene_ids_.count(row.scene_id))
        why = "belongs to no intact scene";
      else if (!integerIn(r, 1, 0, kMaxU32, &row.slot)) why = "no valid slot";
      else if (sqlite3_column_type(r, 2) != SQLITE_BLOB || !blob || !whole_floats)
        why = "a malformed vector (" + std::to_string(bytes) + " bytes)";
      if (why.empty()) {
        row.vector.resize(static_cast<std::size_t>(bytes) / sizeof(float));
        std::memcpy(row.vector.data(), blob, row.vector.size() * sizeof(float));
        if (!validateVerbVector(row.vector, &why)) why = "an unusable vector (" + why + ")";
      }
      if (!why.empty()) {
        note("exemplars", "exemplar row " + std::to_string(seen) + " dropped: " + why);
        ++report_->exemplars.dropped;
        continue;
      }
      ++rows_of_length[row.vector.size()];
      rows.push_back(std::move(row));
    }
    if (!finished(rc, "exemplars", seen, out)) return false;
    // The episodic memory compares vectors of one length: keep the most common one.
    std::size_t dim = 0, most = 0;
    for (const auto& entry : rows_of_length)
      if (entry.second > most) dim = entry.first, most = entry.second;
    std::stable_sort(rows.begin(), rows.end(), [](const Row& a, const Row& b) {
      return a.scene_id != b.scene_id ? a.scene_id < b.scene_id : a.slot < b.slot;
    });
    std::map<std::int64_t, std::uint32_t> next_slot;
    for (Row& row : rows) {
      if (row.vector.size() != dim) {
        note("exemplars", "exemplar (scene " + std::to_string(row.scene_id) + ", slot " + std::to_string(row.slot) +
                              ") dropped: " + std::to_string(row.vector.size()) + " values, the others " +
                              std::to_string(dim));
        ++report_->exemplars.dropped;
        continue;
      }
      const std::uint32_t slot = next_slot[row.scene_id]++;
      if (slot != row.slot) out->renumbered = true;
      out->memory.exemplars.push_back(ExemplarRow{row.scene_id, slot, std::move(row.vector)});
    }
    report_->exemplars.kept = out->memory.exemplars.size();
    return true;
  }

 private:
  sqlite3* db_;
  RepairReport* report_;
  std::map<std::string, std::size_t> notes_of_;
  std::set<std::int64_t> scene_ids_;
  std::int64_t max_scene_id_ = 0;
};

// Every meta counter: the stored value when it is well formed and consistent, else the lowest
// value consistent with the recovered rows (ids above every id in use are never reused).
void repairCounters(const std::map<std::string, std::string>& meta, std::int64_t max_scene_id, Recovered* out,
                    RepairReport* report) {
  auto stored = [&](const char* key, std::uint64_t max, std::uint64_t* value) {
    const auto it = meta.find(key);
    return it != meta.end() && parseUnsigned(it->second, max, value);
  };
  MemoryCounters& counters = out->memory.counters;
  std::uint64_t v = 0;
  std::uint64_t scene_interactions = 0;
  for (const SceneRecord& scene : out->memory.scenes)
    scene_interactions = std::max<std::uint64_t>(scene_interactions, scene.interactions);
  if (stored("interactions", std::numeric_limits<std::uint64_t>::max(), &v)) {
    counters.interactions = v;
  } else {
    counters.interactions = scene_interactions;  // each answer counts for its scenes too: a lower bound
    report->repaired_counters.push_back("interactions");
  }
  if (stored("labels", std::numeric_limits<std::uint64_t>::max(), &v)) {
    counters.labels = v;
  } else {
    counters.labels = 0;
    report->repaired_counters.push_back("labels");
  }
  if (stored("next_question_id", kMaxU32, &v) && v >= 1) {
    counters.next_question_id = static_cast<std::uint32_t>(v);
  } else {
    counters.next_question_id =
        static_cast<std::uint32_t>(std::min<std::uint64_t>(kMaxU32, counters.interactions + 1));
    report->repaired_counters.push_back("next_question_id");
  }
  if (stored("next_scene_id", std::numeric_limits<std::int64_t>::max(), &v) &&
      static_cast<std::int64_t>(v) > max_scene_id) {
    counters.next_scene_id = static_cast<std::int64_t>(v);
  } else {
    counters.next_scene_id = max_scene_id + 1;
    report->repaired_counters.push_back("next_scene_id");
  }
}

// Moves path (and its -wal/-shm) to aside and puts repaired at path. A hard link keeps path
// naming a whole memory throughout (the old one, then the repaired one by an atomic rename).
bool replaceKeepingOriginal(const std::string& path, const std::string& repaired, const std::string& aside,
                            std::string* error) {
  std::error_code ec;
  fs::create_hard_link(path, aside, ec);
  const bool linked = !ec;
  if (!linked) {
    fs::rename(path, aside, ec);
    if (ec) {
      *error = "cannot move " + path + " aside to " + aside + ": " + ec.message();
      return false;
    }
  }
  for (const char* suffix : {"-wal", "-shm"})
    if (fs::exists(path + suffix, ec)) fs::rename(path + suffix, aside + suffix, ec);
  fs::rename(repaired, path, ec);
  if (ec) {
    *error = "cannot put the repaired memory " + repaired + " at " + path + ": " + ec.message() +
             (linked ? "" : " (the original is at " + aside + ")");
    return false;
  }
  return true;
}

std::string tally(const char* what, const RowTally& t) {
  return std::string(what) + " " + std::to_string(t.kept) + " kept, " + std::to_string(t.dropped) + " dropped";
}

}  // namespace

std::string RepairReport::summary() const {
  std::ostringstream os;
  os << tally("scenes", scenes) << "; " << tally("Q cells", cells) << "; " << tally("exemplars", exemplars);
  if (!repaired_counters.empty()) {
    os << "; counters repaired:";
    for (const std::string& name : repaired_counters) os << " " << name;
  }
  for (const std::string& line : notes) os << "\n  " << line;
  if (notes_left_out > 0) os << "\n  (" << notes_left_out << " more rows dropped, not listed)";
  return os.str();
}

bool repairMemory(const std::string& path, RepairReport* report, std::string* error) {
  *report = RepairReport();
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) {
    *error = path + " is not a file";
    return false;
  }
  const bool had_wal = fs::exists(path + "-wal", ec);
  sqlite3* db = nullptr;
  if (sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READWRITE, nullptr) != SQLITE_OK) {
    *error = "cannot open " + path + ": " + (db ? sqlite3_errmsg(db) : "out of memory");
    sqlite3_close(db);
    return false;
  }
  sqlite3_busy_timeout(db, 2000);
  auto give_up = [&](const std::string& why) {
    *error = why;
    closeWithoutCheckpoint(db, had_wal);
    return false;
  };
  std::string integrity;
  {
    SqliteStatement check(db, "PRAGMA quick_check");
    if (!check.ok() || sqlite3_step(check.get()) != SQLITE_ROW) {
      if (sqliteBusy(db)) {
        report->locked = true;
        return give_up("the memory is locked by another process; nothing was changed");
      }
      return give_up("not a readable SQLite database (" + std::string(sqlite3_errmsg(db)) + "); nothing was changed");
    }
    const unsigned char* verdict = sqlite3_column_text(check.get(), 0);
    integrity = verdict ? reinterpret_cast<const char*>(verdict) : "";
  }
  Recovered recovered;
  Reader reader(db, report);
  if (integrity != "ok") reader.note("file", "integrity check: " + integrity);

  std::map<std::string, std::string> meta;
  {
    SqliteStatement read(db, "SELECT key, value FROM meta");
    int rc = SQLITE_DONE;
    if (read.ok()) {
      while ((rc = sqlite3_step(read.get())) == SQLITE_ROW) {
        const unsigned char* k = sqlite3_column_text(read.get(), 0);
        const unsigned char* v = sqlite3_column_text(read.get(), 1);
        if (k && v) meta[reinterpret_cast<const char*>(k)] = reinterpret_cast<const char*>(v);
      }
    }
    if (sqliteBusy(db)) {
      report->locked = true;
      return give_up("the memory is locked by another process; nothing was changed");
    }
    if (!read.ok() || rc != SQLITE_DONE) reader.note("meta", std::string("unreadable (") + sqlite3_errmsg(db) + ")");
  }
  std::uint64_t version = static_cast<std::uint64_t>(kQStoreSchemaVersion);
  if (!parseUnsigned(meta["schema_version"], 1000000, &version)) {
    version = static_cast<std::uint64_t>(kQStoreSchemaVersion);
    report->repaired_counters.push_back("schema_version");
  } else if (version > static_cast<std::uint64_t>(kQStoreSchemaVersion) || version == 0) {
    return give_up("schema version " + std::to_string(version) + " is not one this program knows (1 to " +
                   std::to_string(kQStoreSchemaVersion) + "): a newer bala may read it; nothing was changed");
  }

  std::string why;
  if (!reader.readScenes(&recovered, &why)) return give_up(why + "; nothing was changed");
  if (recovered.stored_scenes > 0 && recovered.memory.scenes.empty())
    return give_up("none of its " + std::to_string(recovered.stored_scenes) +
                   " stored scenes is intact; nothing was changed");
  if (!reader.readCells(&recovered) || (version >= 2 && !reader.readExemplars(&recovered)))
    return give_up("the memory is locked by another process; nothing was changed");
  repairCounters(meta, reader.maxSceneId(), &recovered, report);
  closeWithoutCheckpoint(db, had_wal);

  report->intact = integrity == "ok" && version == static_cast<std::uint64_t>(kQStoreSchemaVersion) &&
                   recovered.every_table_read && !recovered.renumbered && report->repaired_counters.empty() &&
                   report->scenes.dropped == 0 && report->cells.dropped == 0 && report->exemplars.dropped == 0;
  if (report->intact) return true;

  // The recovered memory, written through QStore (its schema, its checks) beside the original.
  const std::string repaired = asideName(path, "repairing");
  {
    QStore out;
    StoredMemory empty;
    OpenReport opened;
    MemoryChange change;
    change.new_scenes = recovered.memory.scenes;
    change.cells = recovered.memory.cells;
    change.exemplars = recovered.memory.exemplars;
    change.counters = recovered.memory.counters;
    std::string failure;
    if (!out.open(repaired, &empty, &opened, &failure) || !out.commit(change, &failure) || !out.checkpoint(&failure)) {
      out.close();
      for (const char* suffix : {"", "-wal", "-shm"}) fs::remove(repaired + suffix, ec);
      *error = "cannot write the repaired memory " + repaired + ": " + failure + "; nothing was changed";
      return false;
    }
  }
  const std::string aside = asideName(path, "corrupt");
  if (!replaceKeepingOriginal(path, repaired, aside, error)) return false;
  report->moved_to = aside;
  return true;
}

}  // namespace bala
