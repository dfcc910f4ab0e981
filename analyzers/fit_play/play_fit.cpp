#include "analyzers/fit_play/play_fit.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>

namespace skillscope::analyzers::fit_play {
namespace {

constexpr int kMinSpells = 8;          // classified spells a rate or distance needs
constexpr int kMinFreeKicks = 3;       // the opponents' free kicks free_kick_distance needs
constexpr int kMinBlocks = 10;         // motion blocks the limits need
constexpr double kMarkingShare = 0.3;  // supporter frames marking: above, the team marks
// The limits are the fastest blocks: this quantile of the blocks' top speed and acceleration.
constexpr double kLimitQuantile = 0.9;
// m: a press and a block distance this close cannot sort the spells on the goal line.
constexpr double kLineSeparation = 0.2;

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const auto hi = std::min(v.size() - 1, lo + 1);
  return v[lo] + (pos - static_cast<double>(lo)) * (v[hi] - v[lo]);
}
double median(std::vector<double> v) { return quantile(std::move(v), 0.5); }

// Statistics of the spells; nullopt where the spells do not tell it.
struct SpellStats {
  std::optional<double> press_rate, press_distance, block_distance, tackle_rate, tackle_delay,
      marking_share, mark_distance;
  int classified = 0, pressed = 0, blocked = 0, tackled = 0, tackle_eligible = 0;
};

SpellStats spell_stats(const std::vector<const SpellSample*>& spells, const FitOptions& o) {
  SpellStats st;
  std::vector<double> press_d, block_d, delays;
  long support = 0, marking = 0;
  std::vector<double> marks;
  // The spells that only stood on the line from the ball to the goal: pressed or blocked
  // by which of the two distances (from the spells that told them apart) is nearer.
  for (const SpellSample* s : spells) {
    if (!s->voted() || !s->distance) continue;
    if (s->pressed()) press_d.push_back(*s->distance);
    if (s->blocked()) block_d.push_back(*s->distance);
  }
  std::optional<double> line_press, line_block;
  if (press_d.size() >= 3 && block_d.size() >= 3) {
    line_press = median(press_d);
    line_block = median(block_d);
    if (std::abs(*line_press - *line_block) < kLineSeparation) line_press = line_block = {};
  }
  press_d.clear();
  block_d.clear();
  for (const SpellSample* s : spells) {
    support += s->support_frames;
    marking += s->marking_frames;
    for (float m : s->mark_distances) marks.push_back(m);
    const bool line_only = !s->voted() && s->line_distance && line_press;
    const bool line_pressed = line_only && std::abs(*s->line_distance - *line_press) <
                                               std::abs(*s->line_distance - *line_block);
    const std::optional<double> dist = line_only ? s->line_distance : s->distance;
    if (s->pressed() || line_pressed) {
      ++st.pressed;
      if (dist) press_d.push_back(*dist);
      if (s->tackle_after) delays.push_back(*s->tackle_after);
    } else if (s->blocked() || line_only) {
      ++st.blocked;
      if (dist) block_d.push_back(*dist);
    }
  }
  st.classified = st.pressed + st.blocked;
  if (st.classified >= kMinSpells) st.press_rate = static_cast<double>(st.pressed) / st.classified;
  if (static_cast<int>(press_d.size()) >= kMinSpells) st.press_distance = median(press_d);
  if (static_cast<int>(block_d.size()) >= kMinSpells) st.block_distance = median(block_d);
  if (static_cast<int>(delays.size()) >= 3) {
    st.tackle_delay = median(delays);
    // Pressed spells that lasted long enough to show a tackle: tackled ones, and the
    // others that outlived the delay by a margin (the shorter ones tell nothing).
    const double enough = *st.tackle_delay + 0.25;
    for (const SpellSample* s : spells) {
      if (!s->pressed()) continue;
      if (s->tackle_after) {
        ++st.tackled;
        ++st.tackle_eligible;
      } else if (s->duration >= enough) {
        ++st.tackle_eligible;
      }
    }
    if (st.tackle_eligible >= kMinSpells)
      st.tackle_rate = static_cast<double>(st.tackled) / st.tackle_eligible;
  } else if (st.pressed >= kMinSpells) {
    // Pressed spells and never a tackle: a rate of 0 when enough of them lasted.
    for (const SpellSample* s : spells) {
      if (s->pressed() && s->duration >= 2.0) ++st.tackle_eligible;
    }
    if (st.tackle_eligible >= kMinSpells) st.tackle_rate = 0;
  }
  (void)o;
  if (support > 0) st.marking_share = static_cast<double>(marking) / static_cast<double>(support);
  if (marks.size() >= 30) st.mark_distance = median(marks);
  return st;
}

// Standard error and 95% interval of `stat` over resamples of `n` items.
struct Spread {
  double se = 0, lo = 0, hi = 0;
};
// Standard error and 95% percentile interval of bootstrap values.
Spread spread_of(std::vector<double> values) {
  Spread s;
  if (values.size() < 2) return s;
  double mean = 0;
  for (double v : values) mean += v;
  mean /= static_cast<double>(values.size());
  double ss = 0;
  for (double v : values) ss += (v - mean) * (v - mean);
  s.se = std::sqrt(ss / static_cast<double>(values.size() - 1));
  s.lo = quantile(values, 0.025);
  s.hi = quantile(values, 0.975);
  return s;
}

// `reps` resamples (with replacement) of `n` items, each as its indices.
template <typename F>
void resamples(std::size_t n, int reps, std::uint64_t seed, F each) {
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<std::size_t> pick(0, n - 1);
  std::vector<std::size_t> idx(n);
  for (int r = 0; r < reps; ++r) {
    for (auto& i : idx) i = pick(rng);
    each(idx);
  }
}

Spread bootstrap(
    std::size_t n, int reps, std::uint64_t seed,
    const std::function<std::optional<double>(const std::vector<std::size_t>&)>& stat) {
  std::vector<double> values;
  resamples(n, reps, seed, [&](const std::vector<std::size_t>& idx) {
    if (auto v = stat(idx)) values.push_back(*v);
  });
  return spread_of(std::move(values));
}

ParamFit param(const std::string& field, const std::string& unit) {
  ParamFit p;
  p.field = field;
  p.unit = unit;
  return p;
}

}  // namespace

const ParamFit* TeamFit::find(const std::string& field) const {
  for (const auto& p : params) {
    if (p.field == field) return &p;
  }
  return nullptr;
}

TeamFit fit_team(const TeamSamples& s, world::TeamColor team, const FitOptions& o) {
  TeamFit fit;
  fit.team = team;
  fit.spells = static_cast<int>(s.spells.size());
  fit.opponent_episodes = s.opponent_episodes;
  if (s.spells.empty()) {
    fit.problem = s.opponent_episodes == 0
                      ? std::string(
                            "the opponents never held the ball in running play: no "
                            "spell of theirs to see this team defend")
                      : std::string(
                            "the opponents' episodes never had a holder within "
                            "holder_distance of the ball: no spell to see this team defend");
  }
  std::vector<const SpellSample*> all;
  for (const auto& sp : s.spells) all.push_back(&sp);
  const SpellStats st = spell_stats(all, o);
  // The spells' statistics on each resample, drawn once for every spell parameter.
  std::vector<SpellStats> boot;
  if (!all.empty()) {
    std::vector<const SpellSample*> v(all.size());
    resamples(all.size(), o.bootstrap, o.seed + 1, [&](const std::vector<std::size_t>& idx) {
      for (std::size_t i = 0; i < idx.size(); ++i) v[i] = all[idx[i]];
      boot.push_back(spell_stats(v, o));
    });
  }
  auto spell_spread = [&](std::optional<double> SpellStats::*member) {
    std::vector<double> values;
    for (const auto& b : boot) {
      if (b.*member) values.push_back(*(b.*member));
    }
    return spread_of(std::move(values));
  };
  // One spell statistic as a parameter: the value, or why not; the spread by bootstrap.
  auto from_spells = [&](ParamFit p, std::optional<double> value,
                         std::optional<double> SpellStats::*member, int samples,
                         const std::string& how, const std::string& why_not) {
    p.samples = samples;
    if (!value) {
      p.note = why_not;
      return p;
    }
    p.value = value;
    p.note = how;
    const Spread sp = spell_spread(member);
    p.se = sp.se;
    p.lo = sp.lo;
    p.hi = sp.hi;
    return p;
  };
  const std::string few = "too few spells of the opponents' possession (" +
                          std::to_string(s.spells.size()) + ", of which " +
                          std::to_string(st.classified) + " classified)";
  fit.params.push_back(from_spells(param("press_rate", ""), st.press_rate, &SpellStats::press_rate,
                                   st.classified,
                                   "share of the opponents' spells in which the nearest field "
                                   "player stood beyond the ball from the holder or tackled",
                                   few));
  // block_distance: see free_kick_distance below, which decides it.
  const ParamFit open_block =
      from_spells(param("block_distance", "m"), st.block_distance, &SpellStats::block_distance,
                  st.blocked, "median distance to the ball in the blocked spells of open play",
                  "fewer than " + std::to_string(kMinSpells) + " blocked spells (" +
                      std::to_string(st.blocked) + ")");
  fit.params.push_back(open_block);
  const std::size_t block_at = fit.params.size() - 1;
  // marking: a yes or no from the share of supporter frames spent marking.
  {
    ParamFit p = param("marking", "bool");
    if (st.marking_share) {
      p.value = *st.marking_share > kMarkingShare ? 1.0 : 0.0;
      const Spread sp = spell_spread(&SpellStats::marking_share);
      p.se = sp.se;
      p.lo = sp.lo;
      p.hi = sp.hi;
      char buf[160];
      std::snprintf(buf, sizeof buf,
                    "supporters stood between an opponent and the ball in %.0f%% of their "
                    "frames (interval: that share; marking above %.0f%%)",
                    100 * *st.marking_share, 100 * kMarkingShare);
      p.note = buf;
    } else {
      p.note = "no supporter seen while the opponents held the ball";
    }
    p.samples = fit.spells;
    fit.params.push_back(p);
  }
  const ParamFit* marking = &fit.params.back();
  const bool marks = marking->value && *marking->value > 0.5;
  fit.params.push_back(
      from_spells(param("mark_distance", "m"), marks ? st.mark_distance : std::nullopt,
                  &SpellStats::mark_distance, fit.spells,
                  "median distance from a marker to the opponent it marks",
                  marks ? "too few marking frames clear of the ball" : "the team does not mark"));
  {
    ParamFit p = param("holder_distance", "m");
    p.note =
        "the analyzers' possession decides who holds the ball; the log does not show "
        "the distance the team's play reacts at";
    fit.params.push_back(p);
  }
  fit.params.push_back(from_spells(param("press_distance", "m"), st.press_distance,
                                   &SpellStats::press_distance, st.pressed,
                                   "median distance to the ball of the presser before any tackle",
                                   "fewer than " + std::to_string(kMinSpells) +
                                       " pressed spells (" + std::to_string(st.pressed) + ")"));
  fit.params.push_back(from_spells(
      param("tackle_rate", ""), st.tackle_rate, &SpellStats::tackle_rate, st.tackle_eligible,
      "share of the pressed spells that lasted past the delay in which the presser went in",
      st.pressed < kMinSpells ? "too few pressed spells"
                              : "too few pressed spells lasted past the tackle delay"));
  fit.params.push_back(from_spells(
      param("tackle_delay", "s"), st.tackle_delay, &SpellStats::tackle_delay, st.tackled,
      "median time from the spell's start to the presser leaving its place for the ball",
      "fewer than 3 tackles seen"));
  // free_kick_distance: at the opponents' free kicks the nearest field player stands at
  // the larger of the block distance and the free kick distance (its block spot, kept
  // out to the free kick distance). In open play the blocker rarely gets to its spot
  // before the spell ends, so only the larger of the two is measured: it is written as
  // the block distance, and the free kick distance is left out (at most that).
  {
    ParamFit p = param("free_kick_distance", "m");
    p.samples = static_cast<int>(s.free_kicks.size());
    if (p.samples >= kMinFreeKicks) {
      const Spread sp = bootstrap(s.free_kicks.size(), o.bootstrap, o.seed + 200,
                                  [&](const std::vector<std::size_t>& idx) {
                                    std::vector<double> v;
                                    for (std::size_t i : idx) v.push_back(s.free_kicks[i]);
                                    return std::optional<double>(median(v));
                                  });
      const double stand = median(s.free_kicks);
      char buf[200];
      ParamFit& block = fit.params[block_at];
      std::snprintf(buf, sizeof buf,
                    "at most %.3f m: at the opponents' free kicks the nearest field player "
                    "stood there, the larger of this and the block distance",
                    stand);
      p.note = buf;
      std::string open =
          block.value
              ? " (open play's blocked spells: " + std::to_string(*block.value).substr(0, 5) +
                    " m, biased short: the blocker rarely settles)"
              : "";
      block = param("block_distance", "m");
      block.value = stand;
      block.se = sp.se;
      block.lo = sp.lo;
      block.hi = sp.hi;
      block.samples = p.samples;
      block.note =
          "median distance of the nearest field player to the ball at the opponents' "
          "free kicks, its block spot kept out to the free kick distance: the larger "
          "of the two" +
          open;
    } else {
      p.note = "fewer than " + std::to_string(kMinFreeKicks) + " free kicks of the opponents (" +
               std::to_string(p.samples) + ")";
      ParamFit& block = fit.params[block_at];
      if (block.value) {
        block.written = false;
        block.note +=
            "; biased short on simulated matches (the blocker rarely settles), not "
            "written without free kicks to check it";
      }
    }
    fit.params.push_back(p);
  }
  for (const char* f :
       {"free_kick_moved", "placement_speed", "placement_release", "placement_back_off"}) {
    ParamFit p = param(f, std::string(f) == "placement_speed" ? "m/s" : "m");
    p.note = std::string(f) == "free_kick_moved" ? "below what vision resolves from the ball's rest"
                                                 : "ball placement is not fitted";
    fit.params.push_back(p);
  }
  // Motion limits: the fastest blocks of the team's robots.
  auto limit = [&](const char* field, const char* unit, const std::vector<float>& tops,
                   std::uint64_t salt2, const char* how) {
    ParamFit p = param(field, unit);
    p.samples = static_cast<int>(tops.size());
    if (p.samples < kMinBlocks) {
      p.note = "fewer than " + std::to_string(kMinBlocks) + " blocks of running play";
      return p;
    }
    std::vector<double> v(tops.begin(), tops.end());
    p.value = quantile(v, kLimitQuantile);
    const Spread sp =
        bootstrap(v.size(), o.bootstrap, o.seed + salt2, [&](const std::vector<std::size_t>& idx) {
          std::vector<double> w;
          for (std::size_t i : idx) w.push_back(v[i]);
          return std::optional<double>(quantile(w, kLimitQuantile));
        });
    p.se = sp.se;
    p.lo = sp.lo;
    p.hi = sp.hi;
    p.note = how;
    return p;
  };
  fit.params.push_back(limit("max_speed", "m/s", s.top_speeds, 300,
                             "90th percentile of the robots' top speed per block of running play "
                             "off the ball"));
  fit.params.push_back(limit("max_accel", "m/s^2", s.top_accels, 400,
                             "90th percentile of the robots' top acceleration per block of "
                             "running play off the ball"));
  // The spell classification mixes pressing and blocking where the holder aims at the
  // defenders' goal, and a press spot from a block spot where neither settles: on simulated
  // matches of known play these come out pulled toward the middle (docs/analyzers.md).
  for (auto& p : fit.params) {
    if (!p.value) continue;
    if (p.field == "press_rate" || p.field == "tackle_rate" || p.field == "tackle_delay") {
      p.written = false;
      p.note += "; shown, not written: off by more than its tolerance on simulated matches";
    }
  }
  if (fit.problem) {
    // Nothing of its defending without a spell; the motion limits alone are not a fit.
    for (auto& p : fit.params) {
      if (!p.value) continue;
      p.value.reset();
      p.note = *fit.problem;
    }
  }
  return fit;
}

}  // namespace skillscope::analyzers::fit_play
