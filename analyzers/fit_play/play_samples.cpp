#include "analyzers/fit_play/play_samples.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

namespace skillscope::analyzers::fit_play {
namespace {

using world::TeamColor;
using V = Eigen::Vector2d;

// Frames in a row the holder may lose the ball before its spell ends (vision drops one).
constexpr int kSpellGap = 3;
// Frames where the holder's kick line and the way to the goal are this aligned (cosine)
// cannot tell pressing from blocking: both stand in the same place.
constexpr double kAmbiguous = 0.85;
// A supporter marks: within kMarkReach of an opponent and this aligned with the line from
// it to the ball (cosine).
constexpr double kMarkAlign = 0.9;
constexpr double kMarkReach = 1.2;  // m

V pos(const RecordedRobot& r) { return {r.x, r.y}; }
V ball(const RecordedFrame& f) { return {f.bx, f.by}; }

double median(std::vector<double> v) {
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  if (v.size() % 2 == 1) return *mid;
  return 0.5 * (*mid + *std::max_element(v.begin(), mid));
}

std::uint32_t keeper_of(const RecordedFrame& f, TeamColor c) {
  return c == TeamColor::kYellow ? f.yellow_keeper : f.blue_keeper;
}

// +1 when `team` defends the goal at positive x: the referee's flag, else the side its
// keeper stood on over the log; nullopt when neither is known.
std::optional<int> defended_side(const PlayRecord& rec, TeamColor team) {
  double keeper_x = 0;
  int seen = 0;
  for (const auto& f : rec.frames()) {
    if (f.blue_on_positive_half) {
      const bool blue_pos = *f.blue_on_positive_half;
      return (team == TeamColor::kBlue) == blue_pos ? 1 : -1;
    }
    const RecordedRobot* r = rec.robots_of(f);
    for (std::uint32_t i = 0; i < f.robot_count; ++i) {
      if (r[i].team == team && r[i].id == keeper_of(f, team)) {
        keeper_x += r[i].x;
        ++seen;
      }
    }
  }
  if (seen == 0 || keeper_x == 0) return std::nullopt;
  return keeper_x > 0 ? 1 : -1;
}

// The opponent `holder` holds the ball in frame f: within holder_distance of it and
// nearer than every robot of `team`.
bool holds(const PlayRecord& rec, const RecordedFrame& f, TeamColor team, std::uint32_t holder,
           double holder_distance) {
  if (!f.running || !f.has_ball) return false;
  const RecordedRobot* r = rec.robots_of(f);
  double mine = 1e9, theirs = 1e9;
  for (std::uint32_t i = 0; i < f.robot_count; ++i) {
    const double d = (pos(r[i]) - ball(f)).norm();
    if (r[i].team == team) mine = std::min(mine, d);
    if (r[i].team != team && r[i].id == holder) theirs = d;
  }
  return theirs <= holder_distance && theirs < mine;
}

// m/s: a defender moving this little relative to the holder keeps its station (pressing
// or blocking it), not on its way somewhere.
constexpr double kStation = 0.5;
// Frames in a row a presser must have stood off on the ball's far side before closing in
// counts as a tackle (going round the holder to its place passes the ball too).
constexpr int kStoodOff = 6;
// m, centre to ball: a defender nearer is in the scrum for the ball (two robots' bodies
// and the ball), neither pressing nor blocking from a distance.
constexpr double kClearOfScrum = 0.27;

void spell_sample(const PlayRecord& rec, std::size_t first, std::size_t end, TeamColor team,
                  std::uint32_t holder, const V& own_goal, const FitOptions& o, SpellSample& s) {
  const auto& frames = rec.frames();
  const double t0 = frames[first].t;
  std::vector<double> settled, on_line;
  int off_run = 0;                     // frames in a row the defender stood off on the press side
  std::optional<double> stood_off_at;  // the last of them, frame time
  for (std::size_t i = first; i < end; ++i) {
    const RecordedFrame& f = frames[i];
    const RecordedRobot* r = rec.robots_of(f);
    const V b = ball(f);
    const RecordedRobot* holder_bot = nullptr;
    const RecordedRobot* d = nullptr;  // the defending field player nearest the ball
    for (std::uint32_t k = 0; k < f.robot_count; ++k) {
      if (r[k].team != team && r[k].id == holder) holder_bot = &r[k];
      if (r[k].team == team && r[k].id != keeper_of(f, team) &&
          (!d || (pos(r[k]) - b).norm() < (pos(*d) - b).norm()))
        d = &r[k];
    }
    if (!holder_bot || !d) continue;
    const V rel = pos(*d) - b;
    const double dist = rel.norm();
    const V kick = b - pos(*holder_bot), goal = own_goal - b;
    if (kick.norm() < 1e-6 || goal.norm() < 1e-6 || dist < 1e-6) continue;
    const V uk = kick.normalized(), ug = goal.normalized(), ur = rel.normalized();
    const bool press_side = ur.dot(uk) > 0.5;
    if (!s.tackle_after) {
      if (press_side && dist >= o.tackle_reach + 0.07) {
        if (++off_run >= kStoodOff) stood_off_at = f.t;
      } else if (dist < o.tackle_reach && stood_off_at) {
        s.tackle_after = *stood_off_at - t0;
      } else if (dist >= o.tackle_reach + 0.07) {
        off_run = 0;
        stood_off_at.reset();
      }
    }
    const double since = f.t - t0;
    if (since < o.settle || s.tackle_after) continue;
    const V relative_vel = V(d->vx, d->vy) - V(holder_bot->vx, holder_bot->vy);
    const bool clear = dist >= kClearOfScrum;
    if (clear && relative_vel.norm() < kStation && uk.dot(ug) >= kAmbiguous &&
        ur.dot(uk) > kAmbiguous) {
      on_line.push_back(dist);  // pressing and blocking stand on the same line here
    } else if (clear && relative_vel.norm() < kStation) {
      if (ur.dot(uk) > ur.dot(ug)) {
        ++s.press_votes;
      } else {
        ++s.block_votes;
      }
      settled.push_back(dist);
    }
    // Marking: each supporter against the opponent field player nearest it.
    for (std::uint32_t k = 0; k < f.robot_count; ++k) {
      const RecordedRobot& sup = r[k];
      if (sup.team != team || &sup == d || sup.id == keeper_of(f, team)) continue;
      const RecordedRobot* mark = nullptr;
      for (std::uint32_t j = 0; j < f.robot_count; ++j) {
        const RecordedRobot& opp = r[j];
        if (opp.team == team || opp.id == holder || opp.id == keeper_of(f, opp.team)) continue;
        if (!mark || (pos(opp) - pos(sup)).norm() < (pos(*mark) - pos(sup)).norm()) mark = &opp;
      }
      if (!mark) continue;
      const V to_ball = b - pos(*mark), to_sup = pos(sup) - pos(*mark);
      if (to_ball.norm() < 0.3) continue;
      ++s.support_frames;
      const double n = to_sup.norm();
      if (n > kMarkReach || n < 1e-6 || to_sup.dot(to_ball) / (n * to_ball.norm()) < kMarkAlign)
        continue;
      ++s.marking_frames;
      // Only where the marker is not held back to half the way to the ball.
      if (n < 0.5 * to_ball.norm() - 0.05) s.mark_distances.push_back(static_cast<float>(n));
    }
  }
  s.duration = frames[end - 1].t - t0;
  if (!settled.empty()) s.distance = median(settled);
  if (!on_line.empty()) s.line_distance = median(on_line);
}

void spells(const PlayRecord& rec, const AnalysisResult& result, TeamColor team,
            const FitOptions& o, TeamSamples& out) {
  const auto side = defended_side(rec, team);
  const double half = rec.field_length() > 0 ? rec.field_length() / 2 : 4.5;
  if (!side) return;
  const V own_goal(*side * half, 0);
  const auto& frames = rec.frames();
  for (const auto& e : result.episodes) {
    if (e.robot.team == team || e.set_piece) continue;
    ++out.opponent_episodes;
    std::size_t i = rec.index_at(rec.seconds(e.start));
    const std::size_t stop = std::min(frames.size(), rec.index_at(rec.seconds(e.end)) + 1);
    while (i < stop && !holds(rec, frames[i], team, e.robot.id, o.holder_distance)) ++i;
    if (i >= stop) continue;
    std::size_t j = i + 1;
    for (int misses = 0; j < stop; ++j) {
      misses = holds(rec, frames[j], team, e.robot.id, o.holder_distance) ? 0 : misses + 1;
      if (misses >= kSpellGap) {
        j -= static_cast<std::size_t>(misses - 1);
        break;
      }
    }
    if (j - i < 2) continue;
    SpellSample s;
    spell_sample(rec, i, j, team, e.robot.id, own_goal, o, s);
    out.spells.push_back(std::move(s));
  }
}

bool their_free_kick(world::Command c, TeamColor team) {
  using world::Command;
  if (team == TeamColor::kBlue)
    return c == Command::kDirectFreeYellow || c == Command::kIndirectFreeYellow;
  return c == Command::kDirectFreeBlue || c == Command::kIndirectFreeBlue;
}

void free_kicks(const PlayRecord& rec, TeamColor team, TeamSamples& out) {
  const auto& frames = rec.frames();
  constexpr double kMoved = 0.08;   // m: the ball is in play (vision noise allowed for)
  constexpr double kSettled = 1.0;  // s the robots have had to take their places
  for (std::size_t i = 0; i < frames.size(); ++i) {
    if (!their_free_kick(frames[i].command, team) || !frames[i].running || !frames[i].has_ball ||
        (i > 0 && frames[i - 1].command == frames[i].command))
      continue;
    const V spot = ball(frames[i]);
    std::size_t last = i;
    for (std::size_t j = i; j < frames.size() && frames[j].command == frames[i].command &&
                            frames[j].has_ball && (ball(frames[j]) - spot).norm() < kMoved;
         ++j)
      last = j;
    const RecordedFrame& f = frames[last];
    if (f.t - frames[i].command_t < kSettled) continue;
    double nearest = 1e9;
    const RecordedRobot* r = rec.robots_of(f);
    for (std::uint32_t k = 0; k < f.robot_count; ++k) {
      if (r[k].team == team && r[k].id != keeper_of(f, team))
        nearest = std::min(nearest, (pos(r[k]) - spot).norm());
    }
    if (nearest < 1e8) out.free_kicks.push_back(nearest);
  }
}

// Acceleration: the time a robot takes to speed up from kRunFrom to kRunTo m/s (off the
// ball, at most kRunTime), a run at the limit from near rest.
constexpr double kRunFrom = 0.4, kRunTo = 1.4, kRunTime = 2.0;

void motion(const PlayRecord& rec, TeamColor team, const FitOptions& o, TeamSamples& out) {
  struct Track {
    double last_t = -1e9, time = 0;
    float top_speed = 0;
    std::optional<double> slow_at;  // the last frame time it was slower than kRunFrom
    double last_speed = 0;
  };
  std::map<std::uint32_t, Track> tracks;
  auto close_block = [&](Track& k) {
    if (k.time >= 0.5 * o.motion_block) out.top_speeds.push_back(k.top_speed);
    k.time = 0;
    k.top_speed = 0;
  };
  for (const auto& f : rec.frames()) {
    if (!f.running || !f.has_ball) continue;
    const RecordedRobot* r = rec.robots_of(f);
    for (std::uint32_t k = 0; k < f.robot_count; ++k) {
      if (r[k].team != team) continue;
      Track& tr = tracks[r[k].id];
      const double gap = f.t - tr.last_t;
      if (gap > 0.2 || gap <= 0) tr.slow_at.reset();
      if (gap > 0 && gap < 0.2) tr.time += gap;
      tr.last_t = f.t;
      const double speed = V(r[k].vx, r[k].vy).norm();
      const bool clear = (pos(r[k]) - ball(f)).norm() >= o.motion_ball_clearance;
      if (!clear) tr.slow_at.reset();
      if (clear) tr.top_speed = std::max(tr.top_speed, static_cast<float>(speed));
      if (speed < kRunFrom && clear) {
        tr.slow_at = f.t;
      } else if (speed >= kRunTo && tr.last_speed < kRunTo && tr.slow_at) {
        const double took = f.t - *tr.slow_at;
        if (took > 0 && took <= kRunTime)
          out.top_accels.push_back(static_cast<float>((kRunTo - kRunFrom) / took));
        tr.slow_at.reset();
      }
      tr.last_speed = speed;
      if (tr.time >= o.motion_block) close_block(tr);
    }
  }
  for (auto& [id, tr] : tracks) close_block(tr);
}

}  // namespace

void collect_samples(const PlayRecord& record, const AnalysisResult& result, TeamColor team,
                     const FitOptions& options, TeamSamples& out) {
  spells(record, result, team, options, out);
  free_kicks(record, team, out);
  motion(record, team, options, out);
}

}  // namespace skillscope::analyzers::fit_play
