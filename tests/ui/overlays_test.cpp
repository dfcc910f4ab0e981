#include "ui/overlays.h"

#include <gtest/gtest.h>

namespace skillscope::ui {
namespace {

TEST(OverlaySet, ParsesAListOfKeys) {
  const auto s = OverlaySet::parse("skill,threat,path");
  ASSERT_TRUE(s);
  EXPECT_TRUE(s->has(Overlay::kSkill));
  EXPECT_TRUE(s->has(Overlay::kThreat));
  EXPECT_TRUE(s->has(Overlay::kPath));
  EXPECT_FALSE(s->has(Overlay::kTrail));
  EXPECT_EQ(s->to_string(), "skill,threat,path");
}

TEST(OverlaySet, AllAndNoneAreKeywords) {
  for (const auto& i : overlay_infos()) EXPECT_TRUE(OverlaySet::parse("all")->has(i.overlay));
  EXPECT_EQ(*OverlaySet::parse("none"), OverlaySet::none());
  EXPECT_EQ(OverlaySet::parse(OverlaySet::all().to_string()), OverlaySet::all());
}

TEST(OverlaySet, AnUnknownKeyIsNamed) {
  std::string bad;
  EXPECT_FALSE(OverlaySet::parse("skill,laser", &bad));
  EXPECT_EQ(bad, "laser");
}

}  // namespace
}  // namespace skillscope::ui
