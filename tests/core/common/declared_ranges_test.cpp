// The ranges declared beside the config fields in the proto: checked with the one message
// format, named by their text-format path, and declared for every numeric field.
#include "core/common/declared_ranges.h"

#include <gtest/gtest.h>

#include <google/protobuf/descriptor.h>
#include <google/protobuf/text_format.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>
#include <vector>

#include "skillscope_config.pb.h"
#include "skillscope_range.pb.h"

namespace skillscope {
namespace {

namespace pb = google::protobuf;

config::Config parse(const std::string& text) {
  config::Config c;
  EXPECT_TRUE(pb::TextFormat::ParseFromString(text, &c)) << text;
  return c;
}

std::string error_of(const std::string& text) {
  const Status st = check_declared_ranges(parse(text), "", "v.pbtxt");
  return st ? std::string() : st.error().to_string();
}

TEST(DeclaredRanges, EveryDefaultIsInItsRange) {
  EXPECT_TRUE(check_declared_ranges(config::Config{}, "", "defaults"));
}

TEST(DeclaredRanges, AValueAboveTheMaximumIsNamedByItsPath) {
  const std::string e = error_of("skills { sda { delta: 1.5 } }");
  EXPECT_NE(e.find("v.pbtxt"), std::string::npos) << e;
  EXPECT_NE(e.find("skills.sda.delta = 1.5 is out of range: expected [0, 1]"), std::string::npos)
      << e;
}

TEST(DeclaredRanges, AnOpenMinimumRefusesTheBoundItself) {
  const std::string e = error_of("skills { robot { robot_radius: 0 } }");
  EXPECT_NE(e.find("skills.robot.robot_radius = 0 is out of range: expected (0, 0.5]"),
            std::string::npos)
      << e;
  EXPECT_EQ(error_of("skills { robot { robot_radius: 0.5 } }"), "");
}

TEST(DeclaredRanges, AClosedMinimumAcceptsTheBound) {
  EXPECT_EQ(error_of("skills { sda { delta: 0 } }"), "");
  EXPECT_NE(error_of("skills { sda { delta: -0.01 } }"), "");
}

TEST(DeclaredRanges, NonFiniteValuesAreRefused) {
  EXPECT_NE(error_of("analyzers { kick { window: nan } }").find("analyzers.kick.window"),
            std::string::npos);
  EXPECT_NE(error_of("fusion { ball_max_speed: inf }").find("fusion.ball_max_speed"),
            std::string::npos);
}

TEST(DeclaredRanges, AMissingMaximumIsUnbounded) {
  EXPECT_EQ(error_of("skills { carrier { chunk_frames: 4000000000 } }"), "");
  EXPECT_NE(error_of("skills { carrier { chunk_frames: 0 } }").find("skills.carrier.chunk_frames"),
            std::string::npos);
}

TEST(DeclaredRanges, IntegerFieldsAreChecked) {
  EXPECT_NE(error_of("sim { physics { velocity_iterations: 0 } }")
                .find("sim.physics.velocity_iterations"),
            std::string::npos);
}

TEST(DeclaredRanges, ThePrefixNamesASubMessage) {
  config::SdaConfig sda;
  sda.set_m_exit(-1);
  const Status st = check_declared_ranges(sda, "skills.sda.", "f");
  ASSERT_FALSE(st);
  EXPECT_NE(st.error().to_string().find("skills.sda.m_exit = -1"), std::string::npos);
}

TEST(DeclaredRanges, TheFirstViolationInDeclarationOrderIsReported) {
  const std::string e = error_of("skills { sda { delta: 2 m_exit: -1 } }");
  EXPECT_NE(e.find("skills.sda.delta"), std::string::npos) << e;
}

// Every numeric field of the configuration declares its range, so that no checker lists
// ranges of its own; seeds and the recorder's start time take any value on purpose.
void collect_undeclared(const pb::Descriptor* d, const std::string& prefix,
                        std::set<const pb::Descriptor*>& seen, std::vector<std::string>& out) {
  if (!seen.insert(d).second) return;
  for (int i = 0; i < d->field_count(); ++i) {
    const pb::FieldDescriptor* f = d->field(i);
    if (f->cpp_type() == pb::FieldDescriptor::CPPTYPE_MESSAGE) {
      collect_undeclared(f->message_type(), prefix + f->name() + ".", seen, out);
      continue;
    }
    const bool numeric = f->cpp_type() != pb::FieldDescriptor::CPPTYPE_BOOL &&
                         f->cpp_type() != pb::FieldDescriptor::CPPTYPE_STRING &&
                         f->cpp_type() != pb::FieldDescriptor::CPPTYPE_ENUM;
    if (numeric && !f->options().HasExtension(config::range)) out.push_back(prefix + f->name());
  }
}

TEST(DeclaredRanges, EveryNumericFieldDeclaresARange) {
  std::set<const pb::Descriptor*> seen;
  std::vector<std::string> undeclared;
  collect_undeclared(config::Config::descriptor(), "", seen, undeclared);
  // The walk finds an undeclared field: the seed has none on purpose.
  EXPECT_NE(std::find(undeclared.begin(), undeclared.end(), "skills.seed"), undeclared.end());
  const std::set<std::string> any_value = {"skills.seed"};
  std::vector<std::string> missing;
  for (const auto& name : undeclared) {
    if (!any_value.count(name)) missing.push_back(name);
  }
  EXPECT_TRUE(missing.empty()) << "no (range) declared for: " << ::testing::PrintToString(missing);
}

}  // namespace
}  // namespace skillscope
