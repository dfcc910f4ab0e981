#include "analyzers/store/database.h"

#include <chrono>
#include <cstdio>
#include <thread>

#include "analyzers/store/schema.h"

namespace skillscope::analyzers::store {
namespace {

// How long a writer waits for a lock inside SQLite before it reports busy, and how often
// a busy transaction is started again after that.
constexpr int kBusyTimeoutMs = 20000;
constexpr int kBusyRetries = 6;

ErrorCode code_of(int rc) {
  switch (rc & 0xff) {
    case SQLITE_BUSY:
    case SQLITE_LOCKED: return ErrorCode::kBusy;
    case SQLITE_FULL:
    case SQLITE_IOERR:
    case SQLITE_READONLY:
    case SQLITE_CANTOPEN:
    case SQLITE_PERM: return ErrorCode::kIo;
    case SQLITE_NOTADB: return ErrorCode::kForeign;
    case SQLITE_CORRUPT: return ErrorCode::kDamaged;
    default: return ErrorCode::kFailed;
  }
}

std::string hex32(std::int64_t v) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%08x", static_cast<unsigned>(v));
  return buf;
}

// file: URI of a path, for SQLite's immutable=1 (read-only folders).
std::string file_uri(const std::string& path) {
  std::string out = "file:";
  for (char c : path) {
    if (c == '%' || c == '?' || c == '#') {
      char buf[4];
      std::snprintf(buf, sizeof buf, "%%%02X", static_cast<unsigned char>(c));
      out += buf;
    } else {
      out += c;
    }
  }
  return out + "?immutable=1";
}

void backoff(int attempt) {
  std::this_thread::sleep_for(std::chrono::milliseconds(50 * (attempt + 1)));
}

}  // namespace

Statement& Statement::checked(int i, int rc) {
  if (rc != SQLITE_OK && !bind_error_) {
    sqlite3* db = sqlite3_db_handle(s_.get());
    bind_error_ =
        Error::of(code_of(rc), path_, std::nullopt,
                  "SQL bind of parameter " + std::to_string(i) + " failed: " + sqlite3_errstr(rc) +
                      " in: " + (db ? sqlite3_sql(s_.get()) : "?"));
  }
  return *this;
}

Result<bool> Statement::step() {
  if (bind_error_) return *bind_error_;
  const int rc = sqlite3_step(s_.get());
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) return false;
  sqlite3* db = sqlite3_db_handle(s_.get());
  return Error::of(
      code_of(sqlite3_extended_errcode(db)), path_, std::nullopt,
      std::string("SQL failed: ") + sqlite3_errmsg(db) + " in: " + sqlite3_sql(s_.get()));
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

Status Database::prepare_schema(bool writable, bool temp_views) {
  // One statement, so one read transaction: four separate reads could straddle another
  // process's commit of a new schema and see its tables without its application id.
  auto q = prepare(
      "SELECT (SELECT application_id FROM pragma_application_id), (SELECT user_version FROM "
      "pragma_user_version), "
      "(SELECT COUNT(*) FROM sqlite_master), (SELECT COUNT(*) FROM sqlite_master WHERE type = "
      "'table' AND name IN "
      "('logs', 'runs', 'episodes'))");
  if (!q) return q.error();
  auto row = q->step();
  if (!row) return row.error();
  const std::int64_t app_id = q->int64(0), version = q->int64(1), objects = q->int64(2),
                     ours = q->int64(3);
  q = Statement();  // ends the read before any write below

  const bool empty = objects == 0 && version == 0 && app_id == 0;
  // Databases written before the application id existed: versions 1 and 2, our tables.
  const bool unmarked_ours = app_id == 0 && version >= 1 && version <= kSchemaVersion && ours == 3;
  if (!empty && app_id != kApplicationId && !unmarked_ours) {
    return Error::of(ErrorCode::kForeign, path_, std::nullopt,
                     "not a skillscope analysis database (application_id " + hex32(app_id) +
                         ", user_version " + std::to_string(version) + ", " +
                         std::to_string(objects) +
                         " schema objects); refusing to read or change it");
  }
  if (version > kSchemaVersion) {
    return Error::of(ErrorCode::kUnsupported, path_, std::nullopt,
                     "database schema version " + std::to_string(version) +
                         " is newer than this skillscope understands (" +
                         std::to_string(kSchemaVersion) + ")");
  }
  if (!writable) {
    if (empty)
      return Error::of(ErrorCode::kNotFound, path_, std::nullopt,
                       "empty database: nothing analysed yet");
    if (temp_views && version < kSchemaVersion) {
      // Read an older database through today's views, without migrating it.
      std::string views = kViewsSql;
      for (std::size_t at = 0; (at = views.find("CREATE VIEW", at)) != std::string::npos;
           at += 16) {
        views.replace(at, 11, "CREATE TEMP VIEW");
      }
      if (auto s = exec(views); !s) return s;
    }
    return Status::Ok();
  }
  if (app_id == kApplicationId && version == kSchemaVersion) return Status::Ok();
  return exec_immediate_checked();
}

Status Database::exec_immediate_checked() {
  // Another process may have created or migrated the database since it was read above:
  // decide again inside the write lock.
  Status s = write_transaction([&]() -> Status {
    auto q = prepare(
        "SELECT (SELECT COUNT(*) FROM sqlite_master), (SELECT user_version FROM "
        "pragma_user_version)");
    if (!q) return q.error();
    auto row = q->step();
    if (!row) return row.error();
    const std::int64_t objects = q->int64(0), version = q->int64(1);
    q = Statement();
    std::string sql;
    if (objects == 0) {
      sql = std::string(kSchemaSql) + kCompareSql + kRolloutsSql + kViewsSql;
    } else if (version < kSchemaVersion) {
      // Versions 1 to 4 have today's run tables but for episodes.confidence (version 5);
      // the views changed, the comparison tables (versions 1, 2) and the rollouts table
      // (versions 1 to 3) are new.
      sql = std::string(kDropViewsSql) + kViewsSql + kCompareSql + kRolloutsSql;
      auto c =
          prepare("SELECT COUNT(*) FROM pragma_table_info('episodes') WHERE name = 'confidence'");
      if (!c) return c.error();
      auto has = c->step();
      if (!has) return has.error();
      if (*has && c->int64(0) == 0) sql += kEpisodeConfidenceSql;
    }
    sql += "PRAGMA user_version=" + std::to_string(kSchemaVersion) +
           ";PRAGMA application_id=" + std::to_string(kApplicationId) + ";";
    return exec(sql);
  });
  if (s) return s;
  Error e = s.error();
  e.message = "cannot create or migrate the database schema: " + e.message;
  return e;
}

Result<Database> Database::open(const std::string& path) {
  sqlite3* raw = nullptr;
  const int rc =
      sqlite3_open_v2(path.c_str(), &raw, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, nullptr);
  Database db;
  db.db_.reset(raw);
  db.path_ = path;
  if (rc != SQLITE_OK) {
    return Error::of(
        code_of(rc), path, std::nullopt,
        std::string("cannot open the database: ") + (raw ? sqlite3_errmsg(raw) : "out of memory"));
  }
  (void)sqlite3_extended_result_codes(raw, 1);
  if (const int b = sqlite3_busy_timeout(raw, kBusyTimeoutMs); b != SQLITE_OK) {
    return Error::of(code_of(b), path, std::nullopt,
                     std::string("cannot set the busy timeout: ") + sqlite3_errstr(b));
  }
  // Check what the file is before changing anything in it.
  if (auto s = db.prepare_schema_check_only(); !s) return s.error();
  for (int attempt = 0;; ++attempt) {
    Status s = db.exec("PRAGMA journal_mode=WAL");
    if (s) break;
    if (s.error().code != ErrorCode::kBusy || attempt + 1 >= kBusyRetries) return s.error();
    backoff(attempt);
  }
  if (auto s = db.exec("PRAGMA foreign_keys=ON; PRAGMA synchronous=NORMAL;"); !s) return s.error();
  if (auto s = db.prepare_schema(true); !s) return s.error();
  return db;
}

Status Database::prepare_schema_check_only() {
  // The same checks as prepare_schema(false) but an empty (new) file is fine.
  auto q = prepare(
      "SELECT (SELECT COUNT(*) FROM sqlite_master), (SELECT application_id FROM "
      "pragma_application_id)");
  if (!q) return q.error();
  auto row = q->step();
  if (!row) return row.error();
  if (q->int64(0) == 0 && q->int64(1) == 0) return Status::Ok();
  q = Statement();
  return prepare_schema(false, false);
}

Result<Database> Database::open_read_only(const std::string& path) {
  sqlite3* raw = nullptr;
  int rc = sqlite3_open_v2(path.c_str(), &raw, SQLITE_OPEN_READONLY, nullptr);
  Database db;
  db.db_.reset(raw);
  db.path_ = path;
  if (rc != SQLITE_OK) {
    return Error::of(
        rc == SQLITE_CANTOPEN ? ErrorCode::kNotFound : code_of(rc), path, std::nullopt,
        std::string("cannot open the database: ") + (raw ? sqlite3_errmsg(raw) : "out of memory"));
  }
  (void)sqlite3_extended_result_codes(raw, 1);
  (void)sqlite3_busy_timeout(raw, kBusyTimeoutMs);
  Status s = db.prepare_schema(false);
  if (!s && s.error().code == ErrorCode::kIo) {
    // A WAL database in a folder we cannot write to (its -shm file cannot be created):
    // read it as an immutable file; a clean shutdown left nothing in its -wal.
    db.db_.reset();
    raw = nullptr;
    rc = sqlite3_open_v2(file_uri(path).c_str(), &raw, SQLITE_OPEN_READONLY | SQLITE_OPEN_URI,
                         nullptr);
    db.db_.reset(raw);
    if (rc != SQLITE_OK) return s.error();
    s = db.prepare_schema(false);
  }
  if (!s) return s.error();
  return db;
}

Status Database::exec(const std::string& sql) {
  char* err = nullptr;
  if (const int rc = sqlite3_exec(db_.get(), sql.c_str(), nullptr, nullptr, &err);
      rc != SQLITE_OK) {
    std::string msg = err ? err : sqlite3_errstr(rc);
    sqlite3_free(err);
    return Error::of(code_of(sqlite3_extended_errcode(db_.get())), path_, std::nullopt,
                     "SQL failed: " + msg);
  }
  return Status::Ok();
}

Status Database::write_transaction(const std::function<Status()>& body) {
  for (int attempt = 0;; ++attempt) {
    Status s = exec("BEGIN IMMEDIATE");
    if (s) s = body();
    if (s) s = exec("COMMIT");
    if (s) return s;
    (void)exec("ROLLBACK");
    if (s.error().code != ErrorCode::kBusy || attempt + 1 >= kBusyRetries) return s;
    backoff(attempt);
  }
}

Status Database::exec_immediate(const std::string& sql) {
  return write_transaction([&] { return exec(sql); });
}

bool Database::has_table(const std::string& name) {
  auto q = prepare("SELECT COUNT(*) FROM sqlite_master WHERE type = 'table' AND name = ?1");
  if (!q) return false;
  q->bind(1, name);
  auto row = q->step();
  return row && row.value() && q->int64(0) > 0;
}

Result<Statement> Database::prepare(const std::string& sql) {
  sqlite3_stmt* s = nullptr;
  if (const int rc = sqlite3_prepare_v2(db_.get(), sql.c_str(), -1, &s, nullptr); rc != SQLITE_OK) {
    return Error::of(code_of(sqlite3_extended_errcode(db_.get())), path_, std::nullopt,
                     std::string("SQL failed to prepare: ") + sqlite3_errmsg(db_.get()));
  }
  return Statement(s, path_);
}

}  // namespace skillscope::analyzers::store
