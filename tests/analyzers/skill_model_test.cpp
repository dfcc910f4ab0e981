// The observed-skill model's reader and evaluator (analyzers/skill_model.*): the built-in
// model gives the trainer's own probabilities, and bad model files are refused with the
// field named.
#include "analyzers/skill_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace skillscope::analyzers {
namespace {

std::string features_json() {
  std::string s = "[";
  for (std::size_t i = 0; i < kSkillFeatureCount; ++i)
    s += std::string(i ? "," : "") + "\"" + kSkillFeatureNames[i] + "\"";
  return s + "]";
}

// A one-split forest: duration (feature 0) <= 1 is K, else D_R.
std::string model_json(const std::string& tree) {
  return R"({"format":"skillscope-skill-trees/1","kind":"forest","features":)" + features_json() +
         R"(,"classes":["K","AnotD","DR","DM"],"trees":[)" + tree + "]}";
}
const std::string kSplit =
    R"({"feature":[0,-1,-1],"threshold":[1.0,0,0],"left":[1,-1,-1],"right":[2,-1,-1],)"
    R"("value":[[0.5,0,0.5,0],[0.9,0.1,0,0],[0,0,0.8,0.2]]})";

TEST(SkillModel, BuiltInModelReproducesTheTrainersProbabilities) {
  const SkillModel& m = SkillModel::built_in();
  ASSERT_GT(m.tree_count(), 0u);
  ASSERT_FALSE(m.checks().empty());
  for (const auto& c : m.checks()) {
    const auto p = m.predict(c.x);
    double sum = 0;
    for (std::size_t k = 0; k < SkillModel::kClasses; ++k) {
      EXPECT_NEAR(p.p[k], c.p[k], 1e-4);
      sum += p.p[k];
    }
    EXPECT_NEAR(sum, 1.0, 1e-9);
  }
}

TEST(SkillModel, PredictsTheLikeliestClassWithItsProbability) {
  auto m = SkillModel::parse(model_json(kSplit), "split.json");
  ASSERT_TRUE(m.ok()) << m.error().to_string();
  SkillFeatures x;
  x[SkillFeature::kDuration] = 0.5;
  auto p = m->predict(x);
  EXPECT_EQ(p.skill, ObservedSkill::kKick);
  EXPECT_DOUBLE_EQ(p.probability, 0.9);
  x[SkillFeature::kDuration] = 2;
  p = m->predict(x);
  EXPECT_EQ(p.skill, ObservedSkill::kDribblingRotate);
  EXPECT_NEAR(p.probability, 0.8, 1e-12);
  // Exactly at the threshold goes left, as in the trainer.
  x[SkillFeature::kDuration] = 1.0;
  EXPECT_EQ(m->predict(x).skill, ObservedSkill::kKick);
}

TEST(SkillModel, BoostedModelTakesTheSoftmaxOfBasePlusLeaves) {
  std::string j = model_json(kSplit);
  j.replace(j.find("\"forest\""), 8, "\"boosted\",\"base\":[0,0,1,0]");
  auto m = SkillModel::parse(j, "boosted.json");
  ASSERT_TRUE(m.ok()) << m.error().to_string();
  SkillFeatures x;  // duration 0: the left leaf, raw scores 0.9, 0.1, 1, 0
  const auto p = m->predict(x);
  EXPECT_EQ(p.skill, ObservedSkill::kDribblingRotate);
  const double z = std::exp(0.9) + std::exp(0.1) + std::exp(1.0) + 1.0;
  EXPECT_NEAR(p.p[0], std::exp(0.9) / z, 1e-12);
}

void expect_refused(const std::string& json, const std::string& says) {
  auto m = SkillModel::parse(json, "bad.json");
  ASSERT_FALSE(m.ok()) << says;
  EXPECT_EQ(m.error().source, "bad.json");
  EXPECT_NE(m.error().message.find(says), std::string::npos) << m.error().message;
}

TEST(SkillModel, RefusesTextThatIsNotJsonWithItsOffset) {
  auto m = SkillModel::parse("{\"format\": ", "bad.json");
  ASSERT_FALSE(m.ok());
  EXPECT_TRUE(m.error().offset.has_value());
  EXPECT_EQ(m.error().code, ErrorCode::kDamaged);
}

TEST(SkillModel, RefusesAnotherFormatOrOtherFeaturesOrClasses) {
  std::string j = model_json(kSplit);
  expect_refused(std::string(j).replace(j.find("trees/1"), 7, "trees/9"), "model.format");
  std::string f = j;
  f.replace(f.find("\"approach\""), 10, "\"approach2\"");
  expect_refused(f, "model.features[1]: expected approach");
  std::string c = j;
  c.replace(c.find("\"DM\""), 4, "\"XX\"");
  expect_refused(c, "model.classes[3]");
  expect_refused(R"({"format":"skillscope-skill-trees/1"})", "model.features: missing");
}

TEST(SkillModel, RefusesTreesThatCouldLoopOrReadOutsideTheirNodes) {
  expect_refused(model_json(R"({"feature":[0,-1,-1],"threshold":[1,0,0],"left":[0,-1,-1],)"
                            R"("right":[2,-1,-1],"value":[[1,0,0,0],[1,0,0,0],[1,0,0,0]]})"),
                 "model.trees[0] node 0: child out of range");
  expect_refused(model_json(R"({"feature":[0,-1,-1],"threshold":[1,0,0],"left":[1,-1,-1],)"
                            R"("right":[7,-1,-1],"value":[[1,0,0,0],[1,0,0,0],[1,0,0,0]]})"),
                 "child out of range");
  expect_refused(model_json(R"({"feature":[99,-1,-1],"threshold":[1,0,0],"left":[1,-1,-1],)"
                            R"("right":[2,-1,-1],"value":[[1,0,0,0],[1,0,0,0],[1,0,0,0]]})"),
                 "feature out of range");
  expect_refused(model_json(R"({"feature":[-1],"threshold":[0],"left":[-1],"right":[-1],)"
                            R"("value":[[1,0,0]]})"),
                 "one value per class");
  expect_refused(model_json(R"({"feature":[-1,-1],"threshold":[0],"left":[-1],"right":[-1],)"
                            R"("value":[[1,0,0,0]]})"),
                 "differ in length");
  expect_refused(model_json(""), "model.trees: needs 1 to");
}

TEST(SkillModel, RefusesNestingDeeperThanAModel) {
  expect_refused(std::string(100000, '[') + std::string(100000, ']'), "nested deeper");
}

}  // namespace
}  // namespace skillscope::analyzers
