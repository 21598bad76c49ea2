// Small SQLite helpers shared by the q_learner memory (q_store.cpp) and its repair
// (memory_repair.cpp).
#pragma once

#include <sqlite3.h>

#include <cerrno>
#include <cstdint>
#include <cstdlib>
#include <string>

namespace bala {

// RAII for a prepared statement used once (ok() false when it cannot be prepared: no such table).
class SqliteStatement {
 public:
  SqliteStatement(sqlite3* db, const char* sql) { rc_ = sqlite3_prepare_v2(db, sql, -1, &stmt_, nullptr); }
  ~SqliteStatement() { sqlite3_finalize(stmt_); }
  SqliteStatement(const SqliteStatement&) = delete;
  SqliteStatement& operator=(const SqliteStatement&) = delete;
  bool ok() const { return rc_ == SQLITE_OK; }
  sqlite3_stmt* get() const { return stmt_; }

 private:
  sqlite3_stmt* stmt_ = nullptr;
  int rc_ = SQLITE_ERROR;
};

// The last error on db was another connection's lock (busy or locked), not damage.
inline bool sqliteBusy(sqlite3* db) {
  const int code = sqlite3_extended_errcode(db) & 0xff;
  return code == SQLITE_BUSY || code == SQLITE_LOCKED;
}

// A decimal counter of at most 20 digits and at most max (the meta table's values).
inline bool parseUnsigned(const std::string& text, std::uint64_t max, std::uint64_t* out) {
  if (text.empty() || text.size() > 20) return false;
  for (char c : text)
    if (c < '0' || c > '9') return false;
  errno = 0;
  const unsigned long long v = std::strtoull(text.c_str(), nullptr, 10);
  if (errno != 0 || v > max) return false;
  *out = v;
  return true;
}

}  // namespace bala
