// The events panel's filters are kept between runs (QSettings), like the layout and the
// overlays: a new panel starts with the filter the last one had.
#include <gtest/gtest.h>

#include <QSettings>

#include "ui/events_panel.h"

namespace skillscope::ui {
namespace {

class EventsFilters : public ::testing::Test {
 protected:
  void SetUp() override { QSettings().remove("events"); }
  void TearDown() override { QSettings().remove("events"); }
};

TEST_F(EventsFilters, ANewPanelStartsWithTheLastPanelsFilterAndQuery) {
  {
    EventsPanel p;
    p.team_box()->setCurrentIndex(p.team_box()->findText("blue"));
    p.kind_box()->setCurrentIndex(p.kind_box()->findText("pass"));
    ASSERT_TRUE(p.set_query("outcome = intercepted and threat_at_start"));
  }
  EventsPanel again;
  EXPECT_EQ(again.team_box()->currentText(), "blue");
  EXPECT_EQ(again.kind_box()->currentText(), "pass");
  EXPECT_EQ(again.filter().team, world::TeamColor::kBlue);
  ASSERT_EQ(again.filter().kinds.size(), 1u);
  EXPECT_TRUE(again.query_error().isEmpty());
  // The query is applied, not only shown: it filters as the one typed did.
  replay::EventRow pass;
  pass.kind = again.filter().kinds.front();
  pass.team = world::TeamColor::kBlue;
  pass.outcome = "intercepted";
  pass.threat_at_start = true;
  auto other = pass;
  other.outcome = "completed";
  EXPECT_EQ(replay::filter_rows({pass, other}, again.filter()).size(), 1u);
}

TEST_F(EventsFilters, FreshSettingsGiveNoFilterAndAStoredBadQueryIsShownWithItsError) {
  {
    EventsPanel p;
    EXPECT_EQ(p.team_box()->currentIndex(), 0);
    EXPECT_EQ(p.kind_box()->currentIndex(), 0);
    EXPECT_FALSE(p.filter().team.has_value());
  }
  QSettings().setValue("events/query", "speed > 3");
  QSettings().setValue("events/team", "no such team");
  EventsPanel p;
  EXPECT_FALSE(p.query_error().isEmpty());
  EXPECT_TRUE(p.query_error().contains("speed")) << p.query_error().toStdString();
  EXPECT_EQ(p.team_box()->currentIndex(), 0);  // an unknown stored item: any team
}

}  // namespace
}  // namespace skillscope::ui
