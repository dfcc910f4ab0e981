#include "tests/analyzers/replay/panel_fixture.h"

#include "analyzers/log_analysis.h"
#include "core/config/project_config.h"
#include "tests/analyzers/replay/replay_test_support.h"

namespace skillscope::testing {
namespace {

std::unique_ptr<StoredSample> make() {
  auto s = std::make_unique<StoredSample>();
  auto cfg = project::load_project_config("");
  EXPECT_TRUE(cfg.ok());
  analyzers::LogAnalysisOptions opt;
  opt.config = cfg->analyzers;
  opt.skills = cfg->skills;
  opt.world.fusion = cfg->fusion;
  auto la = analyzers::analyze_log(sample_log(), opt);
  EXPECT_TRUE(la.ok());
  s->db_path = s->dir.file("sample.db");
  auto db = analyzers::store::Database::open(s->db_path);
  EXPECT_TRUE(db.ok());
  auto id = analyzers::store::write_run(*db, la->log, {cfg->hash, "test"}, la->result, la->threats);
  EXPECT_TRUE(id.ok());
  s->run_id = *id;
  auto run = analyzers::store::read_run_of_log(*db, sample_log(), cfg->hash);
  EXPECT_TRUE(run.ok() && run->has_value());
  s->run = std::move(**run);
  s->yellow = la->log.yellow_team;
  s->blue = la->log.blue_team;
  const auto frames = linear_pass(sample_log(), &s->origin);
  replay::LaneBuilder builder(s->origin, cfg->analyzers);
  for (const auto& f : frames) builder.add_frame(f);
  builder.set_events(s->run.result, s->run.threats);
  s->lanes = builder.snapshot();
  return s;
}

}  // namespace

const StoredSample& stored_sample() {
  static const std::unique_ptr<StoredSample> s = make();
  return *s;
}

}  // namespace skillscope::testing
