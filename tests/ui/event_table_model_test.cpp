// The events panel's table model: the observed skill's confidence has its own column,
// sorts, and a low-confidence label is shown grey.
#include "ui/event_table_model.h"

#include <gtest/gtest.h>

#include <QColor>

#include "analyzers/table1.h"

namespace skillscope::ui {
namespace {

int column_titled(const EventTableModel& m, const QString& title) {
  for (int c = 0; c < m.columnCount(); ++c)
    if (m.headerData(c, Qt::Horizontal, Qt::DisplayRole).toString() == title) return c;
  return -1;
}

TEST(EventTableModel, ShowsTheSkillsConfidenceAndGreysALowOne) {
  replay::EventRow sure, unsure, kick;
  sure.kind = unsure.kind = replay::RowKind::kEpisode;
  sure.skill = "DR";
  sure.skill_confidence = 0.91;
  unsure.skill = "DM";
  unsure.skill_confidence = 0.42;
  unsure.t = 1;
  kick.kind = replay::RowKind::kKick;  // ended no episode: no confidence
  kick.t = 2;
  EventTableModel m;
  m.set_rows(std::make_shared<const std::vector<replay::EventRow>>(
                 std::vector<replay::EventRow>{sure, unsure, kick}),
             {0, 1, 2});
  const int conf = column_titled(m, "conf"), skill = column_titled(m, "skill");
  ASSERT_GE(conf, 0);
  ASSERT_GE(skill, 0);
  EXPECT_EQ(m.data(m.index(0, conf), Qt::DisplayRole).toString(), "0.91");
  EXPECT_EQ(m.data(m.index(1, conf), Qt::DisplayRole).toString(), "0.42");
  EXPECT_EQ(m.data(m.index(2, conf), Qt::DisplayRole).toString(), "");
  EXPECT_FALSE(m.data(m.index(0, skill), Qt::ForegroundRole).isValid());
  EXPECT_EQ(m.data(m.index(1, skill), Qt::ForegroundRole).value<QColor>(), QColor(Qt::gray));
  EXPECT_EQ(m.data(m.index(1, conf), Qt::ForegroundRole).value<QColor>(), QColor(Qt::gray));
  // Sorting by confidence, ascending: no confidence first, then 0.42, 0.91.
  m.sort(conf, Qt::AscendingOrder);
  EXPECT_EQ(m.row_at(0)->kind, replay::RowKind::kKick);
  EXPECT_EQ(m.row_at(1)->skill, "DM");
  EXPECT_EQ(m.row_at(2)->skill, "DR");
  EXPECT_LT(0.42, analyzers::kLowConfidence);
}

}  // namespace
}  // namespace skillscope::ui
