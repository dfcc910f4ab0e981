#include "analyzers/skill_model.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "analyzers/skill_model_data.h"

namespace skillscope::analyzers {
namespace {

using nlohmann::json;

constexpr std::array<const char*, SkillModel::kClasses> kClassNames = {"K", "AnotD", "DR", "DM"};
constexpr std::array<ObservedSkill, SkillModel::kClasses> kClassSkills = {
    ObservedSkill::kKick, ObservedSkill::kAlignNonDribbling, ObservedSkill::kDribblingRotate,
    ObservedSkill::kDribblingMove};

// A model file that does not hold what it must: names the field.
struct Bad : std::runtime_error {
  using std::runtime_error::runtime_error;
};

const json& field(const json& j, const char* name, const std::string& where) {
  if (!j.is_object() || !j.contains(name)) throw Bad(where + "." + name + ": missing");
  return j.at(name);
}

std::vector<double> numbers(const json& j, const std::string& where, std::size_t max) {
  if (!j.is_array()) throw Bad(where + ": not an array");
  if (j.size() > max) throw Bad(where + ": more than " + std::to_string(max) + " entries");
  std::vector<double> out;
  out.reserve(j.size());
  for (const auto& v : j) {
    if (!v.is_number()) throw Bad(where + ": not a number");
    const double d = v.get<double>();
    if (!std::isfinite(d)) throw Bad(where + ": not finite");
    out.push_back(d);
  }
  return out;
}

std::array<double, SkillModel::kClasses> class_values(const json& j, const std::string& where) {
  const auto v = numbers(j, where, SkillModel::kClasses);
  if (v.size() != SkillModel::kClasses) throw Bad(where + ": needs one value per class");
  std::array<double, SkillModel::kClasses> out{};
  std::copy(v.begin(), v.end(), out.begin());
  return out;
}

SkillFeatures feature_row(const json& j, const std::string& where) {
  const auto v = numbers(j, where, kSkillFeatureCount);
  if (v.size() != kSkillFeatureCount) throw Bad(where + ": needs one value per feature");
  SkillFeatures x;
  std::copy(v.begin(), v.end(), x.v.begin());
  return x;
}

// The trainer compares features as 32-bit floats with its 64-bit thresholds: so do we, or
// a feature exactly at a threshold could take the other branch.
double as_trained(double v) { return static_cast<double>(static_cast<float>(v)); }

}  // namespace

Result<SkillModel> SkillModel::parse(std::string_view text, const std::string& source) {
  if (text.size() > kMaxBytes)
    return Error::of(ErrorCode::kOutOfRange, source, std::nullopt, "model larger than 64 MiB");
  // nlohmann's parser recurses per nesting level: a model is 4 levels deep, so refuse
  // anything deeper before parsing.
  int depth = 0;
  bool in_string = false, escaped = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char ch = text[i];
    if (in_string) {
      if (escaped)
        escaped = false;
      else if (ch == '\\')
        escaped = true;
      else if (ch == '"')
        in_string = false;
    } else if (ch == '"') {
      in_string = true;
    } else if (ch == '[' || ch == '{') {
      if (++depth > 8)
        return Error::of(ErrorCode::kDamaged, source, i, "nested deeper than a model is");
    } else if (ch == ']' || ch == '}') {
      --depth;
    }
  }
  json j;
  try {
    j = json::parse(text);
  } catch (const json::parse_error& e) {
    return Error::of(ErrorCode::kDamaged, source, static_cast<std::uint64_t>(e.byte),
                     std::string("not JSON: ") + e.what());
  }
  SkillModel m;
  try {
    const json& format = field(j, "format", "model");
    if (!format.is_string() || format.get<std::string>() != "skillscope-skill-trees/1")
      throw Bad("model.format: not skillscope-skill-trees/1");
    const json& features = field(j, "features", "model");
    if (!features.is_array() || features.size() != kSkillFeatureCount)
      throw Bad("model.features: needs the " + std::to_string(kSkillFeatureCount) +
                " features of this build");
    for (std::size_t i = 0; i < kSkillFeatureCount; ++i)
      if (!features[i].is_string() || features[i].get<std::string>() != kSkillFeatureNames[i])
        throw Bad("model.features[" + std::to_string(i) + "]: expected " + kSkillFeatureNames[i]);
    const json& classes = field(j, "classes", "model");
    if (!classes.is_array() || classes.size() != kClasses)
      throw Bad("model.classes: needs K, AnotD, DR, DM");
    for (std::size_t i = 0; i < kClasses; ++i)
      if (!classes[i].is_string() || classes[i].get<std::string>() != kClassNames[i])
        throw Bad("model.classes[" + std::to_string(i) + "]: expected " + kClassNames[i]);
    const json& kind = field(j, "kind", "model");
    if (kind == "forest")
      m.kind_ = Kind::kForest;
    else if (kind == "boosted")
      m.kind_ = Kind::kBoosted;
    else
      throw Bad("model.kind: neither forest nor boosted");
    if (m.kind_ == Kind::kBoosted) m.base_ = class_values(field(j, "base", "model"), "model.base");
    const json& trees = field(j, "trees", "model");
    if (!trees.is_array() || trees.empty() || trees.size() > kMaxTrees)
      throw Bad("model.trees: needs 1 to " + std::to_string(kMaxTrees) + " trees");
    for (std::size_t t = 0; t < trees.size(); ++t) {
      const std::string where = "model.trees[" + std::to_string(t) + "]";
      Tree tree;
      const auto feat = numbers(field(trees[t], "feature", where), where + ".feature", kMaxNodes);
      const auto thr =
          numbers(field(trees[t], "threshold", where), where + ".threshold", kMaxNodes);
      const auto left = numbers(field(trees[t], "left", where), where + ".left", kMaxNodes);
      const auto right = numbers(field(trees[t], "right", where), where + ".right", kMaxNodes);
      const json& value = field(trees[t], "value", where);
      const std::size_t n = feat.size();
      if (n == 0 || thr.size() != n || left.size() != n || right.size() != n || !value.is_array() ||
          value.size() != n)
        throw Bad(where + ": feature, threshold, left, right and value differ in length");
      for (std::size_t i = 0; i < n; ++i) {
        const std::string node = where + " node " + std::to_string(i);
        const bool leaf = feat[i] < 0;
        if (!leaf && feat[i] >= static_cast<double>(kSkillFeatureCount))
          throw Bad(node + ": feature out of range");
        // Children come after their parent: every walk ends within n steps.
        if (!leaf && (left[i] <= static_cast<double>(i) || right[i] <= static_cast<double>(i) ||
                      left[i] >= static_cast<double>(n) || right[i] >= static_cast<double>(n)))
          throw Bad(node + ": child out of range");
        tree.feature.push_back(leaf ? -1 : static_cast<std::int32_t>(feat[i]));
        tree.threshold.push_back(thr[i]);
        tree.left.push_back(leaf ? -1 : static_cast<std::int32_t>(left[i]));
        tree.right.push_back(leaf ? -1 : static_cast<std::int32_t>(right[i]));
        tree.value.push_back(class_values(value[i], node + " value"));
      }
      m.trees_.push_back(std::move(tree));
    }
    if (j.contains("checks")) {
      const json& checks = j.at("checks");
      if (!checks.is_array() || checks.size() > 1000) throw Bad("model.checks: up to 1000 rows");
      for (std::size_t i = 0; i < checks.size(); ++i) {
        const std::string where = "model.checks[" + std::to_string(i) + "]";
        m.checks_.push_back({feature_row(field(checks[i], "x", where), where + ".x"),
                             class_values(field(checks[i], "p", where), where + ".p")});
      }
    }
  } catch (const Bad& e) {
    return Error::of(ErrorCode::kDamaged, source, std::nullopt, e.what());
  }
  return m;
}

const SkillModel& SkillModel::built_in() {
  static const SkillModel model = [] {
    auto m = parse(kBuiltInSkillModel, "built-in model (analyzers/models/observed_skill.json)");
    // The build embeds a model this code parses (tests/analyzers/skill_model_test.cpp).
    if (!m.ok()) throw std::runtime_error(m.error().to_string());
    return std::move(m).value();
  }();
  return model;
}

SkillModel::Prediction SkillModel::predict(const SkillFeatures& x) const {
  std::array<double, kClasses> sum{};
  for (const Tree& t : trees_) {
    std::size_t i = 0;
    while (t.feature[i] >= 0)
      i = static_cast<std::size_t>(
          as_trained(x.v[static_cast<std::size_t>(t.feature[i])]) <= t.threshold[i] ? t.left[i]
                                                                                    : t.right[i]);
    for (std::size_t c = 0; c < kClasses; ++c) sum[c] += t.value[i][c];
  }
  Prediction p;
  if (kind_ == Kind::kForest) {
    double total = 0;
    for (double v : sum) total += v;
    for (std::size_t c = 0; c < kClasses; ++c) p.p[c] = total > 0 ? sum[c] / total : 0.25;
  } else {
    double top = -1e300;
    for (std::size_t c = 0; c < kClasses; ++c) top = std::max(top, base_[c] + sum[c]);
    double total = 0;
    for (std::size_t c = 0; c < kClasses; ++c) total += p.p[c] = std::exp(base_[c] + sum[c] - top);
    for (double& v : p.p) v /= total;
  }
  std::size_t best = 0;
  for (std::size_t c = 1; c < kClasses; ++c)
    if (p.p[c] > p.p[best]) best = c;
  p.skill = kClassSkills[best];
  p.probability = p.p[best];
  return p;
}

}  // namespace skillscope::analyzers
