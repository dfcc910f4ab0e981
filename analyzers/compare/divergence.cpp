#include "analyzers/compare/divergence.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

namespace skillscope::analyzers {
namespace {

using Key = std::tuple<std::uint64_t, world::TeamColor, std::uint32_t>;
Key key_of(const VariantDecision& d) { return {d.frame_index, d.team, d.robot}; }

// Sorted by (frame, team, robot): run_decisions emits in frame order, and a frame may one
// day carry a decision per team.
std::vector<const VariantDecision*> sorted(const std::vector<VariantDecision>& rows) {
  std::vector<const VariantDecision*> out;
  out.reserve(rows.size());
  for (const auto& r : rows) out.push_back(&r);
  std::stable_sort(out.begin(), out.end(),
                   [](auto* a, auto* b) { return key_of(*a) < key_of(*b); });
  return out;
}

bool longer(const DivergentSpan& a, const DivergentSpan& b) {
  if (a.duration() != b.duration()) return a.duration() > b.duration();
  if (a.frames != b.frames) return a.frames > b.frames;
  if (a.start != b.start) return a.start < b.start;
  return std::tie(a.team, a.robot) < std::tie(b.team, b.robot);
}

// Open spans per carrier; a span is closed by an agreeing frame or a gap.
class SpanBuilder {
 public:
  explicit SpanBuilder(double merge_gap_s) : gap_(merge_gap_s) {}

  void agree(const VariantDecision& d) { close(RobotId{d.team, d.robot}); }
  void differ(const VariantDecision* base, const VariantDecision* var, bool command = false) {
    const VariantDecision& d = base ? *base : *var;
    const RobotId id{d.team, d.robot};
    auto it = open_.find(id);
    if (it != open_.end() && d.t_rel - it->second.t_end > gap_) {
      done_.push_back(it->second);
      open_.erase(it);
      it = open_.end();
    }
    if (it == open_.end()) {
      DivergentSpan s;
      s.team = d.team;
      s.robot = d.robot;
      s.first_frame = d.frame_index;
      s.start = d.time;
      s.t_start = d.t_rel;
      if (base) s.baseline = *base;
      if (var) s.variant = *var;
      s.command = true;
      it = open_.emplace(id, s).first;
    }
    DivergentSpan& s = it->second;
    s.command = s.command && command;
    s.last_frame = d.frame_index;
    s.end = d.time;
    s.t_end = d.t_rel;
    ++s.frames;
  }
  std::vector<DivergentSpan> finish() {
    for (auto& [id, s] : open_) done_.push_back(s);
    open_.clear();
    std::sort(done_.begin(), done_.end(), longer);
    return std::move(done_);
  }

 private:
  void close(const RobotId& id) {
    auto it = open_.find(id);
    if (it == open_.end()) return;
    done_.push_back(it->second);
    open_.erase(it);
  }
  double gap_;
  std::map<RobotId, DivergentSpan> open_;
  std::vector<DivergentSpan> done_;
};

}  // namespace

bool commands_differ(const CommandSummary& a, const CommandSummary& b, const CommandTolerance& t) {
  if (a.dribbler != b.dribbler || a.kick_speed.has_value() != b.kick_speed.has_value() ||
      a.velocity.has_value() != b.velocity.has_value() ||
      a.angular_velocity.has_value() != b.angular_velocity.has_value())
    return true;
  if ((a.target - b.target).norm() > t.target) return true;
  if (std::abs(std::remainder(a.angle - b.angle, 2 * M_PI)) > t.angle) return true;
  if (a.kick_speed && std::abs(*a.kick_speed - *b.kick_speed) > t.kick_speed) return true;
  if (a.velocity && (*a.velocity - *b.velocity).norm() > t.velocity) return true;
  return a.angular_velocity &&
         std::abs(*a.angular_velocity - *b.angular_velocity) > t.angular_velocity;
}

VariantDecision to_variant_decision(const skills::DecisionRow& row, bool with_command) {
  VariantDecision v;
  if (with_command) {
    CommandSummary c;
    c.target = row.command.target_location;
    c.angle = row.command.target_angle;
    c.dribbler = row.command.dribbler;
    c.kick_speed = row.command.kick_speed;
    if (row.command.velocity) c.velocity = *row.command.velocity;
    c.angular_velocity = row.command.angular_velocity;
    v.command = c;
  }
  v.frame_index = row.frame_index;
  v.time = row.time;
  v.t_rel = row.t_rel;
  v.team = row.team;
  v.robot = row.robot;
  v.skill = row.decision.skill;
  v.branch = row.decision.branch;
  v.restricted = row.decision.restricted;
  v.e = row.decision.evaluation.e;
  v.aligned = row.decision.alignment.aligned;
  v.threat = row.decision.threat.threat;
  v.d_rho = row.decision.threat.d_rho;
  v.d_t = row.decision.threat.d_t;
  return v;
}

std::size_t choice_index(const std::optional<skills::Skill>& s) {
  return s ? static_cast<std::size_t>(*s) : kNoChoice;
}

const char* choice_name(std::size_t index) {
  if (index >= kNoChoice) return "none";
  return skills::skill_name(static_cast<skills::Skill>(index));
}

double DecisionComparison::agreement() const {
  return carrier_frames == 0
             ? 1.0
             : static_cast<double>(agree_frames) / static_cast<double>(carrier_frames);
}

void DecisionComparison::add(const DecisionComparison& o) {
  carrier_frames += o.carrier_frames;
  both_frames += o.both_frames;
  agree_frames += o.agree_frames;
  command_frames += o.command_frames;
  baseline_restricted += o.baseline_restricted;
  variant_restricted += o.variant_restricted;
  for (std::size_t i = 0; i < kChoiceCount; ++i)
    for (std::size_t j = 0; j < kChoiceCount; ++j) confusion[i][j] += o.confusion[i][j];
  for (std::size_t i = 0; i < 4; ++i)
    for (std::size_t j = 0; j < 4; ++j) branches[i][j] += o.branches[i][j];
  std::vector<DivergentSpan> merged;
  merged.reserve(spans.size() + o.spans.size());
  std::merge(spans.begin(), spans.end(), o.spans.begin(), o.spans.end(), std::back_inserter(merged),
             longer);
  spans = std::move(merged);
}

DecisionComparison compare_decisions(const std::vector<VariantDecision>& baseline,
                                     const std::vector<VariantDecision>& variant,
                                     double merge_gap_s, std::optional<CommandTolerance> commands) {
  DecisionComparison c;
  SpanBuilder spans(merge_gap_s);
  const auto a = sorted(baseline), b = sorted(variant);
  std::size_t i = 0, j = 0;
  while (i < a.size() || j < b.size()) {
    const VariantDecision* x = nullptr;
    const VariantDecision* y = nullptr;
    if (j == b.size() || (i < a.size() && key_of(*a[i]) < key_of(*b[j]))) {
      x = a[i++];
    } else if (i == a.size() || key_of(*b[j]) < key_of(*a[i])) {
      y = b[j++];
    } else {
      x = a[i++];
      y = b[j++];
    }
    ++c.carrier_frames;
    if (x && x->restricted) ++c.baseline_restricted;
    if (y && y->restricted) ++c.variant_restricted;
    const auto sx = x ? std::optional(x->skill) : std::nullopt;
    const auto sy = y ? std::optional(y->skill) : std::nullopt;
    ++c.confusion[choice_index(sx)][choice_index(sy)];
    if (x && y) {
      ++c.both_frames;
      ++c.branches[static_cast<std::size_t>(x->branch)][static_cast<std::size_t>(y->branch)];
    }
    if (sx == sy) {
      ++c.agree_frames;
      if (commands && x->command && y->command &&
          commands_differ(*x->command, *y->command, *commands)) {
        ++c.command_frames;
        spans.differ(x, y, true);
      } else {
        spans.agree(*x);
      }
    } else {
      spans.differ(x, y);
    }
  }
  c.spans = spans.finish();
  return c;
}

std::vector<VariantDecision> decide_frames(const std::vector<world::WorldFrame>& frames,
                                           const skills::SkillsConfig& cfg,
                                           std::optional<world::TeamColor> team) {
  std::size_t next = 0;
  skills::FrameSource source = [&](world::WorldFrame& out) {
    if (next == frames.size()) return false;
    out = frames[next++];
    return true;
  };
  skills::DecisionRunOptions opt;
  opt.team = team;
  opt.commands = false;
  std::vector<VariantDecision> rows;
  skills::run_decisions(
      source, skills::PlannerTargets{}, cfg, opt,
      [&](const skills::DecisionRow& r) { rows.push_back(to_variant_decision(r)); });
  return rows;
}

DecisionComparison compare_frames(const std::vector<world::WorldFrame>& frames,
                                  const skills::SkillsConfig& baseline,
                                  const skills::SkillsConfig& variant, double merge_gap_s,
                                  std::optional<world::TeamColor> team) {
  return compare_decisions(decide_frames(frames, baseline, team),
                           decide_frames(frames, variant, team), merge_gap_s);
}

}  // namespace skillscope::analyzers
