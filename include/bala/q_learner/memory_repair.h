// Repair of a q_learner memory that fails its checks (QStore::open): every intact row is read
// back one by one into a new database, so one bad cell costs that cell, not the scenes. The
// damaged original is kept beside it as <path>.corrupt-<time>; a file that is not a readable
// SQLite database is left as it is.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace bala {

// Rows of one table: carried over to the repaired memory, or left out (with why in notes).
struct RowTally {
  std::size_t kept = 0;
  std::size_t dropped = 0;
};

struct RepairReport {
  bool locked = false;  // another process holds the file's lock: nothing was read or changed
  bool intact = false;  // every row and counter was valid: the file was left as it was
  RowTally scenes, cells, exemplars;
  std::vector<std::string> repaired_counters;  // meta counters that were missing, malformed or too low
  std::vector<std::string> notes;              // why rows were dropped or renumbered (the first few of each table)
  std::size_t notes_left_out = 0;
  std::string moved_to;  // where the damaged original was kept (empty when nothing was changed)

  // "scenes 35 kept, 0 dropped; Q cells 1204 kept, 1 dropped; ..." and the notes, one a line.
  std::string summary() const;
};

// Reads what can be read of the memory at path and, when at least its scenes table could be
// read (and every stored scene is not lost), writes the intact rows to a new database that
// atomically replaces path; the original (with its -wal/-shm) is moved to report->moved_to.
// Kept: scenes with a valid id, name and counters (in their column order, renumbered 0..n-1);
// Q cells with a valid state id, a kept scene and a finite value in [0, 1] (a value outside is
// dropped, not clamped: the update rule never writes one, so it is damage, not a confidence);
// exemplars of a kept scene that are finite and of the most common length (slots renumbered);
// meta counters, raised above every id in use when they are missing, malformed or too low.
// False, with path unchanged, when the file is not a readable SQLite database or q_learner
// memory, when it is locked, when its schema is newer than this program's, or when it held
// scenes and none is intact (error says why). True and report->intact when nothing was wrong.
bool repairMemory(const std::string& path, RepairReport* report, std::string* error);

}  // namespace bala
