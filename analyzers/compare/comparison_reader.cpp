#include "analyzers/compare/comparison_reader.h"

#include <string_view>

namespace skillscope::analyzers {
namespace {

constexpr const char* kComparisonSql =
    "SELECT c.id, c.baseline_name, c.variant_name, c.team, c.carrier_frames, c.both_frames, "
    "c.agree_frames FROM comparisons c JOIN logs l ON l.id = c.log_id WHERE l.content_hash = ?1 "
    "AND c.baseline_hash = ?2 AND c.variant_hash = ?3 AND c.team = ?4";

constexpr const char* kSpansSql =
    "SELECT id, team, robot, first_frame, last_frame, frames, start_t_ns, end_t_ns, "
    "baseline_skill, variant_skill, baseline_branch, variant_branch, e_baseline, e_variant, "
    "a_baseline, a_variant, p_baseline, p_variant, d_rho, d_t FROM divergences WHERE "
    "comparison_id = ?1 ORDER BY rank";

std::optional<skills::Skill> skill_of(std::string_view name) {
  for (auto s : {skills::Skill::kKick, skills::Skill::kAlignNonDribbling,
                 skills::Skill::kDribbleRotate, skills::Skill::kDribbleMove}) {
    if (name == skills::skill_name(s)) return s;
  }
  return std::nullopt;
}

std::optional<skills::SdaBranch> branch_of(std::string_view name) {
  for (auto b : {skills::SdaBranch::kLowSuccess, skills::SdaBranch::kAligned,
                 skills::SdaBranch::kThreat, skills::SdaBranch::kNoThreat}) {
    if (name == skills::sda_branch_reason(b)) return b;
  }
  return std::nullopt;
}

// One side of a stored span: columns skill, branch, e, a, p at those indices.
Result<std::optional<VariantDecision>> side(const store::Statement& q, const DivergentSpan& s,
                                            int skill_col, int branch_col, int e_col, int a_col,
                                            int p_col, const std::string& where,
                                            const std::string& prefix) {
  const std::string name = q.text(skill_col);
  if (name == "none") return std::optional<VariantDecision>();
  const auto skill = skill_of(name);
  if (!skill)
    return Error{where, std::nullopt, "column " + prefix + "_skill: unknown skill '" + name + "'"};
  VariantDecision d;
  d.frame_index = s.first_frame;
  d.time = s.start;
  d.t_rel = s.t_start;
  d.team = s.team;
  d.robot = s.robot;
  d.skill = *skill;
  if (!q.is_null(branch_col)) {
    const std::string b = q.text(branch_col);
    const auto branch = branch_of(b);
    if (!branch)
      return Error{where, std::nullopt, "column " + prefix + "_branch: unknown branch '" + b + "'"};
    d.branch = *branch;
  }
  d.e = q.real(e_col);
  d.aligned = q.int64(a_col) != 0;
  d.threat = q.int64(p_col) != 0;
  d.d_rho = q.real(18);
  if (!q.is_null(19)) d.d_t = q.real(19);
  return std::optional<VariantDecision>(d);
}

}  // namespace

Result<std::optional<StoredComparison>> read_comparison(store::Database& db,
                                                        const std::string& content_hash,
                                                        const std::string& baseline_hash,
                                                        const std::string& variant_hash,
                                                        const std::string& team, Timestamp origin) {
  if (!db.has_table("comparisons")) return std::optional<StoredComparison>();
  auto c = db.prepare(kComparisonSql);
  if (!c) return c.error();
  c->bind(1, content_hash).bind(2, baseline_hash).bind(3, variant_hash).bind(4, team);
  auto row = c->step();
  if (!row) return row.error();
  if (!row.value()) return std::optional<StoredComparison>();
  StoredComparison out;
  out.id = c->int64(0);
  out.baseline_name = c->text(1);
  out.variant_name = c->text(2);
  out.team = c->text(3);
  out.carrier_frames = static_cast<std::uint64_t>(c->int64(4));
  out.both_frames = static_cast<std::uint64_t>(c->int64(5));
  out.agree_frames = static_cast<std::uint64_t>(c->int64(6));

  auto q = db.prepare(kSpansSql);
  if (!q) return q.error();
  q->bind(1, out.id);
  for (;;) {
    auto r = q->step();
    if (!r) return r.error();
    if (!r.value()) break;
    const std::string where = db.path() + ": divergences row " + std::to_string(q->int64(0));
    DivergentSpan s;
    const std::string team_text = q->text(1);
    if (team_text != "yellow" && team_text != "blue")
      return Error{where, std::nullopt, "column team: unknown team '" + team_text + "'"};
    s.team = team_text == "yellow" ? world::TeamColor::kYellow : world::TeamColor::kBlue;
    s.robot = static_cast<std::uint32_t>(q->int64(2));
    s.first_frame = static_cast<std::uint64_t>(q->int64(3));
    s.last_frame = static_cast<std::uint64_t>(q->int64(4));
    s.frames = static_cast<std::uint64_t>(q->int64(5));
    s.start = Timestamp::from_ns(q->int64(6));
    s.end = Timestamp::from_ns(q->int64(7));
    s.t_start = (s.start - origin).to_seconds();
    s.t_end = (s.end - origin).to_seconds();
    auto b = side(*q, s, 8, 10, 12, 14, 16, where, "baseline");
    if (!b) return b.error();
    auto v = side(*q, s, 9, 11, 13, 15, 17, where, "variant");
    if (!v) return v.error();
    s.baseline = *b;
    s.variant = *v;
    out.spans.push_back(std::move(s));
  }
  return std::optional<StoredComparison>(std::move(out));
}

}  // namespace skillscope::analyzers
