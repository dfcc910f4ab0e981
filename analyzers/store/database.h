// A thin RAII layer over SQLite: open with the schema, prepared statements, errors as Result.
#pragma once

#include <sqlite3.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "core/common/result.h"

namespace skillscope::analyzers::store {

class Statement {
 public:
  Statement() = default;
  Statement(sqlite3_stmt* s, std::string db_path) : s_(s, &sqlite3_finalize), path_(std::move(db_path)) {}

  Statement& bind(int i, std::int64_t v) { sqlite3_bind_int64(s_.get(), i, v); return *this; }
  Statement& bind(int i, int v) { sqlite3_bind_int64(s_.get(), i, v); return *this; }
  Statement& bind(int i, std::uint32_t v) { sqlite3_bind_int64(s_.get(), i, v); return *this; }
  Statement& bind(int i, bool v) { sqlite3_bind_int64(s_.get(), i, v ? 1 : 0); return *this; }
  Statement& bind(int i, double v) { sqlite3_bind_double(s_.get(), i, v); return *this; }
  Statement& bind(int i, const std::string& v) {
    sqlite3_bind_text(s_.get(), i, v.c_str(), static_cast<int>(v.size()), SQLITE_TRANSIENT);
    return *this;
  }
  Statement& bind(int i, const char* v) { return bind(i, std::string(v)); }
  template <typename T>
  Statement& bind(int i, const std::optional<T>& v) {
    if (v) return bind(i, *v);
    sqlite3_bind_null(s_.get(), i);
    return *this;
  }

  // true while a row is available; an error names the statement.
  Result<bool> step();
  // Runs to completion and resets for reuse.
  Status run();
  void reset() { sqlite3_reset(s_.get()); sqlite3_clear_bindings(s_.get()); }

  std::int64_t int64(int col) const { return sqlite3_column_int64(s_.get(), col); }
  double real(int col) const { return sqlite3_column_double(s_.get(), col); }
  bool is_null(int col) const { return sqlite3_column_type(s_.get(), col) == SQLITE_NULL; }
  std::string text(int col) const;
  int columns() const { return sqlite3_column_count(s_.get()); }
  std::string column_name(int col) const { return sqlite3_column_name(s_.get(), col); }
  bool is_integer(int col) const { return sqlite3_column_type(s_.get(), col) == SQLITE_INTEGER; }
  bool is_real(int col) const { return sqlite3_column_type(s_.get(), col) == SQLITE_FLOAT; }

 private:
  std::unique_ptr<sqlite3_stmt, int (*)(sqlite3_stmt*)> s_{nullptr, &sqlite3_finalize};
  std::string path_;
};

class Database {
 public:
  // Opens (creating if needed) and brings the schema to the current version; WAL mode,
  // foreign keys on. Refuses a database of a newer schema version.
  static Result<Database> open(const std::string& path);

  Status exec(const std::string& sql);
  Result<Statement> prepare(const std::string& sql);
  std::int64_t last_insert_id() const { return sqlite3_last_insert_rowid(db_.get()); }
  const std::string& path() const { return path_; }

 private:
  Database() = default;
  std::unique_ptr<sqlite3, int (*)(sqlite3*)> db_{nullptr, &sqlite3_close};
  std::string path_;
};

}  // namespace skillscope::analyzers::store
