// A thin RAII layer over SQLite: open with the schema, prepared statements, errors as Result.
#pragma once

#include <sqlite3.h>

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "core/common/result.h"

namespace skillscope::analyzers::store {

class Statement {
 public:
  Statement() = default;
  Statement(sqlite3_stmt* s, std::string db_path)
      : s_(s, &sqlite3_finalize), path_(std::move(db_path)) {}

  // A failed bind (a wrong index, out of memory) is kept and returned by the next step()
  // or run(), so that chained binds need no check each.
  Statement& bind(int i, std::int64_t v) { return checked(i, sqlite3_bind_int64(s_.get(), i, v)); }
  Statement& bind(int i, int v) { return checked(i, sqlite3_bind_int64(s_.get(), i, v)); }
  Statement& bind(int i, std::uint32_t v) { return checked(i, sqlite3_bind_int64(s_.get(), i, v)); }
  Statement& bind(int i, bool v) { return checked(i, sqlite3_bind_int64(s_.get(), i, v ? 1 : 0)); }
  Statement& bind(int i, double v) { return checked(i, sqlite3_bind_double(s_.get(), i, v)); }
  Statement& bind(int i, const std::string& v) {
    return checked(
        i, sqlite3_bind_text(s_.get(), i, v.c_str(), static_cast<int>(v.size()), SQLITE_TRANSIENT));
  }
  Statement& bind(int i, const char* v) { return bind(i, std::string(v)); }
  template <typename T>
  Statement& bind(int i, const std::optional<T>& v) {
    if (v) return bind(i, *v);
    return checked(i, sqlite3_bind_null(s_.get(), i));
  }

  // true while a row is available; an error names the statement (and a failed bind).
  Result<bool> step();
  // Runs to completion and resets for reuse.
  Status run();
  // The statement's own errors were returned by step(); reset only rewinds it.
  void reset() {
    (void)sqlite3_reset(s_.get());
    (void)sqlite3_clear_bindings(s_.get());
    bind_error_.reset();
  }

  std::int64_t int64(int col) const { return sqlite3_column_int64(s_.get(), col); }
  double real(int col) const { return sqlite3_column_double(s_.get(), col); }
  bool is_null(int col) const { return sqlite3_column_type(s_.get(), col) == SQLITE_NULL; }
  std::string text(int col) const;
  int columns() const { return sqlite3_column_count(s_.get()); }
  std::string column_name(int col) const { return sqlite3_column_name(s_.get(), col); }
  bool is_integer(int col) const { return sqlite3_column_type(s_.get(), col) == SQLITE_INTEGER; }
  bool is_real(int col) const { return sqlite3_column_type(s_.get(), col) == SQLITE_FLOAT; }

 private:
  Statement& checked(int i, int rc);

  std::unique_ptr<sqlite3_stmt, int (*)(sqlite3_stmt*)> s_{nullptr, &sqlite3_finalize};
  std::string path_;
  std::optional<Error> bind_error_;
};

// PRAGMA application_id of a skillscope database ("SKSC"): a SQLite file without it (and
// not an unmarked database of schema version 1 or 2) is another program's and refused.
inline constexpr std::int32_t kApplicationId = 0x534B5343;

class Database {
 public:
  // Opens (creating if needed) and brings the schema to the current version; WAL mode,
  // foreign keys on. Refuses a database of a newer schema version and a SQLite file that
  // is not a skillscope database. Concurrent openers wait for each other (busy timeout;
  // the schema is created in a BEGIN IMMEDIATE transaction, retried while busy).
  static Result<Database> open(const std::string& path);
  // Opens an existing database for reading: never writes to it or its folder (no journal
  // mode change, no schema created). A missing file, a foreign file and a newer schema are
  // errors; an older schema is read through temporary views of the current version.
  static Result<Database> open_read_only(const std::string& path);

  Status exec(const std::string& sql);
  // body() inside BEGIN IMMEDIATE ... COMMIT; on failure rolled back, so nothing of it
  // stays. While the database stays busy (other writers, each wait bounded by the busy
  // timeout) the whole transaction is started again, up to 6 times with a growing pause.
  // The one write path: every writer of the store goes through it.
  Status write_transaction(const std::function<Status()>& body);
  // write_transaction of one SQL text.
  Status exec_immediate(const std::string& sql);
  Result<Statement> prepare(const std::string& sql);
  // Whether the database holds a table of that name (false when the query fails: an
  // older schema without the table reads as having none).
  bool has_table(const std::string& name);
  std::int64_t last_insert_id() const { return sqlite3_last_insert_rowid(db_.get()); }
  const std::string& path() const { return path_; }

 private:
  Database() = default;
  // Checks the application id and schema version; creates or migrates when writable.
  Status prepare_schema(bool writable, bool temp_views = true);
  // prepare_schema(false) unless the file is new (empty).
  Status prepare_schema_check_only();
  // Creates or migrates the schema inside BEGIN IMMEDIATE, retried while busy.
  Status exec_immediate_checked();
  std::unique_ptr<sqlite3, int (*)(sqlite3*)> db_{nullptr, &sqlite3_close};
  std::string path_;
};

}  // namespace skillscope::analyzers::store
