#include "core/sim/tables.h"

#include <gtest/gtest.h>

namespace skillscope::sim {
namespace {

TEST(SimTables, Table3HasThePapersCellsAndRowsBesideItsFigures) {
  auto t = run_table(3, 2, 1, ExperimentParams{});
  ASSERT_TRUE(t.ok()) << t.error().to_string();
  ASSERT_EQ(t->cells.size(), 3u);
  ASSERT_EQ(t->rows.size(), 4u);
  EXPECT_EQ(t->rows[1].paper, (std::vector<int>{84, 48, 85}));
  for (const auto& r : t->rows) {
    ASSERT_EQ(r.successes.size(), 3u);
    for (int s : r.successes) EXPECT_TRUE(s >= 0 && s <= 2);
  }
  const std::string md = table_markdown(*t);
  EXPECT_NE(md.find("| D_R |"), std::string::npos);
  EXPECT_NE(md.find("(paper 85)"), std::string::npos);
  EXPECT_NE(md.find("| SDA |"), std::string::npos);
}

TEST(SimTables, EveryEpisodeOfACellIsASuccessOrAFailureWithItsCause) {
  auto t = run_table(3, 2, 1, ExperimentParams{});
  ASSERT_TRUE(t.ok()) << t.error().to_string();
  for (const auto& r : t->rows) {
    ASSERT_EQ(r.steals.size(), 3u);
    for (std::size_t i = 0; i < 3; ++i) {
      EXPECT_EQ(r.successes[i] + r.steals[i] + r.out_of_bounds[i] + r.timeouts[i], 2);
    }
  }
  const std::string md = table_causes_markdown(*t);
  EXPECT_NE(md.find("successes / steals / out of bounds / timeouts"), std::string::npos);
  EXPECT_NE(md.find("| D_M |"), std::string::npos);
}

TEST(SimTables, OnlyTablesTwoAndThreeExist) { EXPECT_FALSE(run_table(4, 1, 1, ExperimentParams{}).ok()); }

TEST(SimApproaches, EverySkillApproachHasAPolicy) {
  for (auto a : {Approach::kAlignNonDribbling, Approach::kDribblingRotate, Approach::kDribblingMove, Approach::kSda,
                 Approach::kKick}) {
    auto p = policy_for(a);
    ASSERT_TRUE(p.ok()) << approach_name(a);
    EXPECT_TRUE((*p)(ExperimentParams{}) != nullptr);
  }
}

}  // namespace
}  // namespace skillscope::sim
