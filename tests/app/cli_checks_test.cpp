// Every command checks its input the same way: numbers, configs, windows, exit codes.
#include <sqlite3.h>

#include <gtest/gtest.h>

#include <google/protobuf/descriptor.h>

#include <algorithm>
#include <fstream>
#include <functional>

#include "skillscope_config.pb.h"
#include "tests/support/log_builder.h"
#include "tests/support/messages.h"
#include "tests/support/run_command.h"
#include "tests/support/temp_dir.h"

namespace skillscope {
namespace {

using testing::LogBuilder;
using testing::run_command;
using testing::shell_quote;
using testing::TempDir;
constexpr std::int64_t kT0 = 1'700'000'000'000'000'000;

std::string bin() { return shell_quote(SKILLSCOPE_BIN); }

std::string small_log(const TempDir& dir) {
  LogBuilder b;
  b.record(kT0, log::MessageType::kVision2014, testing::make_geometry());
  for (int i = 0; i < 60; ++i) {
    b.record(kT0 + i * 16'666'667LL, log::MessageType::kVision2014,
             testing::make_vision(testing::make_detection_frame(0, i, i / 60.0, {{0, 0}})));
  }
  return b.write(dir.file("m.log"));
}

// A log whose every payload after the first frames is well framed but undecodable.
std::string garbage_log(const TempDir& dir, int records) {
  LogBuilder b;
  b.record(kT0, log::MessageType::kVision2014, testing::make_geometry());
  for (int i = 0; i < records; ++i) b.record(kT0 + i * 1'000'000LL, 4, std::string(40, '\xff'));
  return b.write(dir.file("garbage.log"));
}

std::string write_text(const TempDir& dir, const std::string& name, const std::string& text) {
  const std::string p = dir.file(name);
  std::ofstream(p) << text;
  return p;
}

TEST(CliChecks, NanAndInfinityAreUsageErrorsForEveryNumericOption) {
  TempDir dir;
  const std::string log = shell_quote(small_log(dir));
  const std::string out = shell_quote(dir.file("o.log"));
  const std::vector<std::string> cases = {
      " cut " + log + " --from nan -o " + out,
      " cut " + log + " --to inf -o " + out,
      " frames " + log + " --from nan",
      " frames " + log + " --to -inf",
      " decisions " + log + " --from nan",
      " decisions " + log + " --to inf",
      " sim exp1 --opponent drive --dT nan --approach kick --episodes 1",
      " sim match --duration nan -o " + out + " --truth " + shell_quote(dir.file("t.json")),
  };
  for (const auto& c : cases) {
    auto r = run_command(bin() + c);
    EXPECT_EQ(r.exit_code, 2) << c << "\n" << r.err;
    EXPECT_NE(r.err.find("finite"), std::string::npos) << c << "\n" << r.err;
  }
}

TEST(CliChecks, RangeErrorsPrintTheirBoundsReadably) {
  TempDir dir;
  auto r = run_command(bin() + " frames " + shell_quote(small_log(dir)) + " --from -1");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err.find("179769313486231570"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(">= 0"), std::string::npos) << r.err;
  r = run_command(bin() + " sim exp1 --opponent drive --dT 5000 --approach kick --episodes 1");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("[120, 4000]"), std::string::npos) << r.err;
}

TEST(CliChecks, AWindowEndingBeforeItStartsIsAUsageErrorInEveryCommand) {
  TempDir dir;
  const std::string log = shell_quote(small_log(dir));
  for (const std::string& c :
       std::vector<std::string>{" decisions " + log, " frames " + log,
                                " cut " + log + " -o " + shell_quote(dir.file("o.log"))}) {
    auto r = run_command(bin() + c + " --from 10 --to 5");
    EXPECT_EQ(r.exit_code, 2) << c << "\n" << r.err;
  }
}

TEST(CliChecks, ABadWorldSourceIsAUsageErrorInEveryCommandAndPath) {
  TempDir dir;
  const std::string log = shell_quote(small_log(dir));
  const std::string db = shell_quote(dir.file("a.db"));
  for (const std::string& c : std::vector<std::string>{" frames " + log, " decisions " + log,
                                                       " decisions " + log + " --target hindsight",
                                                       " analyze -q " + log + " --db " + db}) {
    auto r = run_command(bin() + c + " --world bogus");
    EXPECT_EQ(r.exit_code, 2) << c << "\n" << r.err;
    EXPECT_NE(r.err.find("--world"), std::string::npos) << r.err;
  }
}

TEST(CliChecks, AFolderIsNotAConfigFile) {
  TempDir dir;
  const std::string folder = shell_quote(dir.file(""));
  auto r = run_command(bin() + " config --check " + folder);
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_NE(r.err.find("is a directory"), std::string::npos) << r.err;
  r = run_command(bin() + " analyze -q " + shell_quote(small_log(dir)) + " --db " +
                  shell_quote(dir.file("a.db")) + " --config " + folder);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("is a directory"), std::string::npos) << r.err;
}

TEST(CliChecks, AConfigThatCheckRejectsIsRejectedByEveryCommand) {
  TempDir dir;
  const std::string cfg =
      shell_quote(write_text(dir, "bad.pbtxt", "sim { dribbler { width: -1 } }\n"));
  const std::string log = shell_quote(small_log(dir));
  for (const std::string& c : std::vector<std::string>{
           " config --check " + cfg,
           " analyze -q " + log + " --db " + shell_quote(dir.file("a.db")) + " --config " + cfg,
           " decisions " + log + " --config " + cfg, " fit-play " + log + " --config " + cfg,
           " sim exp1 --opponent drive --dT 500 --approach kick --episodes 1 --config " + cfg}) {
    auto r = run_command(bin() + c);
    EXPECT_EQ(r.exit_code, 1) << c;
    EXPECT_NE(r.err.find("sim.dribbler.width"), std::string::npos) << c << "\n" << r.err;
  }
}

// Every floating-point field of the config, set to NaN, is refused by name.
TEST(CliChecks, EveryConfigFieldRejectsNan) {
  TempDir dir;
  namespace pb = google::protobuf;
  std::vector<std::pair<std::string, std::string>> fields;  // path, text
  std::function<void(const pb::Descriptor*, const std::string&, const std::string&,
                     const std::string&)>
      walk = [&](const pb::Descriptor* d, const std::string& prefix, const std::string& open,
                 const std::string& close) {
        for (int i = 0; i < d->field_count(); ++i) {
          const pb::FieldDescriptor* f = d->field(i);
          if (f->is_repeated()) continue;
          if (f->type() == pb::FieldDescriptor::TYPE_MESSAGE) {
            walk(f->message_type(), prefix + f->name() + ".", open + f->name() + " { ",
                 " }" + close);
          } else if (f->cpp_type() == pb::FieldDescriptor::CPPTYPE_DOUBLE ||
                     f->cpp_type() == pb::FieldDescriptor::CPPTYPE_FLOAT) {
            fields.emplace_back(prefix + f->name(), open + f->name() + ": nan" + close);
          }
        }
      };
  walk(config::Config::descriptor(), "", "", "");
  ASSERT_GT(fields.size(), 50u);
  std::string accepted;
  for (const auto& [path, text] : fields) {
    const auto file = write_text(dir, "nan.pbtxt", text + "\n");
    auto r = run_command(bin() + " config --check " + shell_quote(file));
    if (r.exit_code != 1 || r.err.find(path) == std::string::npos) accepted += path + " ";
  }
  EXPECT_EQ(accepted, "") << "fields that took NaN or were not named";
}

TEST(CliChecks, UndecodablePayloadsFailEveryCommandThatReadsThem) {
  TempDir dir;
  const std::string log = shell_quote(garbage_log(dir, 300));
  for (const std::string& c :
       std::vector<std::string>{" info " + log, " frames " + log, " decisions " + log,
                                " analyze -q " + log + " --db " + shell_quote(dir.file("a.db"))}) {
    auto r = run_command(bin() + c);
    EXPECT_EQ(r.exit_code, 1) << c << "\n" << r.err.substr(0, 500);
    const auto lines = std::count(r.err.begin(), r.err.end(), '\n');
    EXPECT_LE(lines, 25) << c << ": the problems are summarised, not one line per record";
  }
}

TEST(CliChecks, AnalyzeErrorsCarryNoTerminalCodesWhenStderrIsNotATerminal) {
  TempDir dir;
  auto r = run_command(bin() + " analyze " + shell_quote(garbage_log(dir, 30)) + " --db " +
                       shell_quote(dir.file("a.db")));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("does not parse"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find('\033'), std::string::npos);
  EXPECT_EQ(r.err.find('\r'), std::string::npos);
}

TEST(CliChecks, FramesMarksAWarningOnce) {
  TempDir dir;
  LogBuilder b;
  b.record(kT0, log::MessageType::kVision2014, testing::make_geometry());
  b.record_header(kT0 + 1000, 4, 100);  // cut short
  auto r = run_command(bin() + " frames " + shell_quote(b.write(dir.file("cut.log"))));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("warning: "), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("warning: warning:"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("warning:", r.err.find("warning:") + 1), std::string::npos) << r.err;
}

TEST(CliChecks, StatsForAnUnknownTeamNamesTheKnownOnesAndExits2) {
  TempDir dir;
  LogBuilder b;
  b.record(kT0, log::MessageType::kVision2014, testing::make_geometry());
  b.record(kT0 + 1000, log::MessageType::kRefbox2013,
           testing::make_referee(1, Referee::NORMAL_FIRST_HALF, Referee::NORMAL_START, 3, "Alpha",
                                 "Beta", 0, 0));
  for (int i = 0; i < 60; ++i) {
    b.record(kT0 + 2000 + i * 16'666'667LL, log::MessageType::kVision2014,
             testing::make_vision(testing::make_detection_frame(0, i, i / 60.0, {{0, 0}})));
  }
  const std::string db = shell_quote(dir.file("a.db"));
  ASSERT_EQ(
      run_command(bin() + " analyze -q " + shell_quote(b.write(dir.file("m.log"))) + " --db " + db)
          .exit_code,
      0);
  auto r = run_command(bin() + " stats --db " + db + " --team purple");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("purple"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("Alpha"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("yellow"), std::string::npos) << r.err;
  EXPECT_EQ(run_command(bin() + " stats --db " + db + " --team Alpha").exit_code, 0);
}

TEST(CliChecks, StatsRefusesAForeignSqliteFileWithoutChangingIt) {
  TempDir dir;
  const std::string path = dir.file("other.db");
  {
    sqlite3* raw = nullptr;
    ASSERT_EQ(sqlite3_open(path.c_str(), &raw), SQLITE_OK);
    ASSERT_EQ(sqlite3_exec(raw, "CREATE TABLE notes(x)", nullptr, nullptr, nullptr), SQLITE_OK);
    sqlite3_close(raw);
  }
  const auto before = testing::read_file(path);
  auto r = run_command(bin() + " stats --db " + shell_quote(path));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("not a skillscope analysis database"), std::string::npos) << r.err;
  EXPECT_EQ(testing::read_file(path), before);
}

}  // namespace
}  // namespace skillscope
