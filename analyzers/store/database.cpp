#include "analyzers/store/database.h"

#include "analyzers/store/schema.h"

namespace skillscope::analyzers::store {

Result<bool> Statement::step() {
  const int rc = sqlite3_step(s_.get());
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) return false;
  sqlite3* db = sqlite3_db_handle(s_.get());
  return Error{path_, std::nullopt, std::string("SQL failed: ") + sqlite3_errmsg(db) + " in: " + sqlite3_sql(s_.get())};
}

Status Statement::run() {
  for (;;) {
    auto r = step();
    if (!r) {
      reset();
      return r.error();
    }
    if (!r.value()) break;
  }
  reset();
  return Status::Ok();
}

std::string Statement::text(int col) const {
  const unsigned char* t = sqlite3_column_text(s_.get(), col);
  return t ? std::string(reinterpret_cast<const char*>(t)) : std::string();
}

Result<Database> Database::open(const std::string& path) {
  sqlite3* raw = nullptr;
  const int rc = sqlite3_open_v2(path.c_str(), &raw, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, nullptr);
  Database db;
  db.db_.reset(raw);
  db.path_ = path;
  if (rc != SQLITE_OK) {
    return Error{path, std::nullopt, std::string("cannot open the database: ") + (raw ? sqlite3_errmsg(raw) : "out of memory")};
  }
  sqlite3_busy_timeout(raw, 10000);
  if (auto s = db.exec("PRAGMA journal_mode=WAL; PRAGMA foreign_keys=ON; PRAGMA synchronous=NORMAL;"); !s) return s.error();
  auto v = db.prepare("PRAGMA user_version");
  if (!v) return v.error();
  auto row = v->step();
  if (!row) return row.error();
  const std::int64_t version = v->int64(0);
  if (version > kSchemaVersion) {
    return Error{path, std::nullopt, "database schema version " + std::to_string(version) +
                                         " is newer than this skillscope understands (" +
                                         std::to_string(kSchemaVersion) + ")"};
  }
  if (version == 0) {
    if (auto s = db.exec(std::string("BEGIN;") + kSchemaSql + kViewsSql + "PRAGMA user_version=" +
                         std::to_string(kSchemaVersion) + ";COMMIT;");
        !s) {
      return s.error();
    }
  } else if (version < kSchemaVersion) {
    // Version 1 has today's tables; only the views changed since.
    if (auto s = db.exec(std::string("BEGIN;") + kDropViewsSql + kViewsSql + "PRAGMA user_version=" +
                         std::to_string(kSchemaVersion) + ";COMMIT;");
        !s) {
      return Error{path, std::nullopt, "cannot migrate the database from schema version " + std::to_string(version) +
                                           ": " + s.error().message};
    }
  }
  return db;
}

Status Database::exec(const std::string& sql) {
  char* err = nullptr;
  if (sqlite3_exec(db_.get(), sql.c_str(), nullptr, nullptr, &err) != SQLITE_OK) {
    std::string msg = err ? err : "unknown error";
    sqlite3_free(err);
    return Error{path_, std::nullopt, "SQL failed: " + msg};
  }
  return Status::Ok();
}

Result<Statement> Database::prepare(const std::string& sql) {
  sqlite3_stmt* s = nullptr;
  if (sqlite3_prepare_v2(db_.get(), sql.c_str(), -1, &s, nullptr) != SQLITE_OK) {
    return Error{path_, std::nullopt, std::string("SQL failed to prepare: ") + sqlite3_errmsg(db_.get())};
  }
  return Statement(s, path_);
}

}  // namespace skillscope::analyzers::store
