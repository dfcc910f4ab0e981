// The Markdown of `skillscope sim table2|table3` (app/commands/sim_table_format.h).
#include "app/commands/sim_table_format.h"

#include <gtest/gtest.h>

namespace skillscope::testing {
namespace {

TEST(SimTableFormat, Table3ShowsEveryRowBesideThePapersFigures) {
  auto t = sim::run_table(3, 2, 1, sim::ExperimentParams{});
  ASSERT_TRUE(t.ok()) << t.error().to_string();
  const std::string md = app::table_markdown(*t);
  EXPECT_NE(md.find("| D_R |"), std::string::npos);
  EXPECT_NE(md.find("(paper 85)"), std::string::npos);
  EXPECT_NE(md.find("| SDA |"), std::string::npos);
}

TEST(SimTableFormat, CausesTableNamesEveryCauseOfFailure) {
  auto t = sim::run_table(3, 2, 1, sim::ExperimentParams{});
  ASSERT_TRUE(t.ok()) << t.error().to_string();
  const std::string md = app::table_causes_markdown(*t);
  EXPECT_NE(md.find("successes / steals / out of bounds / timeouts"), std::string::npos);
  EXPECT_NE(md.find("| D_M |"), std::string::npos);
}

}  // namespace
}  // namespace skillscope::testing
