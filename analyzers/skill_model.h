// The observed-skill model: an ensemble of decision trees over an episode's features
// (skill_features.h), trained on the simulator's ground truth by
// scripts/train-skill-model.py and kept as JSON data (analyzers/models/). docs/analyzers.md
// ("Observed skill") describes the format, the features and the seeds it was trained on.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "analyzers/events.h"
#include "analyzers/skill_features.h"
#include "core/common/result.h"

namespace skillscope::analyzers {

class SkillModel {
 public:
  static constexpr std::size_t kClasses = 4;  // K, A-not-D, D_R, D_M: ObservedSkill's order
  // Bounds on what a model file may hold (a parser of outside input bounds its sizes).
  static constexpr std::size_t kMaxTrees = 4096, kMaxNodes = 1u << 16, kMaxBytes = 64u << 20;

  struct Prediction {
    ObservedSkill skill = ObservedSkill::kNone;
    double probability = 0;            // of `skill`: the label's confidence
    std::array<double, kClasses> p{};  // every class's, summing to 1
  };

  // Parses a model; `source` names it in errors (a path, or "built-in model").
  static Result<SkillModel> parse(std::string_view json, const std::string& source);
  // The model built into the analyzers (analyzers/models/observed_skill.json).
  static const SkillModel& built_in();

  Prediction predict(const SkillFeatures& x) const;
  // The model's own check rows (features and the trainer's probabilities), for tests.
  struct Check {
    SkillFeatures x;
    std::array<double, kClasses> p{};
  };
  const std::vector<Check>& checks() const { return checks_; }
  std::size_t tree_count() const { return trees_.size(); }

 private:
  struct Tree {
    // Per node: the feature tested (-1 at a leaf), its threshold (go left when x <= it),
    // the children (indices after the node's own), and the leaf's class values.
    std::vector<std::int32_t> feature, left, right;
    std::vector<double> threshold;
    std::vector<std::array<double, kClasses>> value;
  };
  enum class Kind { kForest, kBoosted };  // mean of leaf shares; softmax of base + sums
  Kind kind_ = Kind::kForest;
  std::array<double, kClasses> base_{};
  std::vector<Tree> trees_;
  std::vector<Check> checks_;
};

}  // namespace skillscope::analyzers
