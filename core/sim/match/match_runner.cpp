#include "core/sim/match/match_runner.h"

#include <algorithm>
#include <cmath>
#include <fstream>

#include "core/common/angles.h"
#include "core/sim/match/crash_watch.h"
#include "core/sim/match/match_truth.h"
#include "core/sim/match/team_controller.h"

namespace skillscope::sim {
namespace {
bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// m between the ball and the nearest robot's body (what ball placement asks to be clear).
double ball_clearance(const world::WorldFrame& f, double robot_radius, double ball_radius) {
  double gap = 1e9;
  if (!f.ball) return gap;
  for (const auto& r : f.robots)
    gap = std::min(gap, (r.pos - f.ball->pos).norm() - robot_radius - ball_radius);
  return gap;
}
}  // namespace

world::FieldGeometry division_field(Division d) {
  return d == Division::kA ? world::FieldGeometry::division_a()
                           : world::FieldGeometry::division_b();
}

int max_robots_per_team(Division d) { return d == Division::kA ? 11 : 6; }

const char* division_name(Division d) { return d == Division::kA ? "A" : "B"; }

Result<MatchSummary> run_match(const MatchParams& p, const skills::SkillsConfig& skills,
                               const std::string& log_path, const std::string& truth_path) {
  return run_match(p, skills, skills, log_path, truth_path);
}

Result<MatchSummary> run_match(const MatchParams& p, const skills::SkillsConfig& yellow,
                               const skills::SkillsConfig& blue, const std::string& log_path,
                               const std::string& truth_path) {
  if (p.robots_per_team < 1 || p.robots_per_team > max_robots_per_team(p.division)) {
    return Error::of(ErrorCode::kInvalidArgument, "robots per team", std::nullopt,
                     std::string("a division ") + division_name(p.division) + " team has 1 to " +
                         std::to_string(max_robots_per_team(p.division)) + " robots");
  }
  if (p.recorder.cameras.count != 4 && p.recorder.cameras.count != 8)
    return Error::of(ErrorCode::kInvalidArgument, "cameras", std::nullopt,
                     "the simulated vision has 4 or 8 cameras");
  if (!(p.duration > 0) || !std::isfinite(p.duration))
    return Error::of(ErrorCode::kInvalidArgument, "match duration", std::nullopt,
                     "the match needs a positive, finite duration");
  SimWorld world(p.sim, p.field);
  MatchReferee referee(p.field, p.rules);
  std::vector<TeamController> teams;
  for (auto c : {world::TeamColor::kYellow, world::TeamColor::kBlue}) {
    skills::SkillsConfig sk = c == world::TeamColor::kYellow ? yellow : blue;
    // The skills' draws (ERRT) follow the match seed and the team's own skills.seed.
    sk.seed = mix_seed(stream_seed(p.seed, 0, Stream::kMatchSkills), sk.seed);
    TeamParams tp = p.team;
    tp.play = c == world::TeamColor::kYellow ? p.yellow_play : p.blue_play;
    teams.emplace_back(c, p.robots_per_team, p.sim, sk, p.field, p.seed, tp);
  }
  // The seed moves every robot a little from its formation spot, so that matches differ.
  Random start_rng = Random::stream(p.seed, 0, Stream::kMatchStart);
  for (const auto& t : teams) {
    for (const auto& [ref, pos] : t.start_positions()) {
      const Eigen::Vector2d jitter(start_rng.uniform(-p.start_jitter, p.start_jitter),
                                   start_rng.uniform(-p.start_jitter, p.start_jitter));
      const double heading = (ref.team == world::TeamColor::kBlue ? 0.0 : kPi) +
                             start_rng.uniform(-p.start_heading_jitter, p.start_heading_jitter);
      world.add_robot(ref, pos + jitter, heading);
      const TeamPlay& play = ref.team == world::TeamColor::kYellow ? p.yellow_play : p.blue_play;
      if (play.max_speed || play.max_accel)
        world.set_robot_limits(ref, play.max_speed, play.max_accel);
    }
  }
  world.place_ball(Eigen::Vector2d::Zero());
  world.set_referee(referee.state());

  RecorderParams rp = p.recorder;
  rp.gzip = ends_with(log_path, ".gz");
  rp.write_ground_truth = false;  // the match writes its own
  SimRecorder recorder(log_path, rp);
  if (auto s = recorder.begin(world, p.seed, 0); !s) return s.error();
  MatchTruth truth(p.truth);
  CrashWatch crashes(p.sim.robot.radius, p.rules.crash_speed, p.rules.crash_cooldown);

  const int substeps = std::max(1, static_cast<int>(std::lround(p.control_dt / p.sim.physics_dt)));
  // When the teams switched sides (half time): s, and whether blue then defends +x.
  std::vector<std::pair<double, bool>> side_switches;
  double t = 0;
  while (t < p.duration) {
    const auto before = world.frame();
    const double clearance = ball_clearance(before, p.sim.robot.radius, p.sim.ball.radius);
    const bool blue_positive = referee.state().blue_on_positive_half.value_or(false);
    if (auto place = referee.update(t, world.ball(), truth.last_touch(), clearance))
      world.place_ball(*place);
    if (referee.state().blue_on_positive_half.value_or(false) != blue_positive)
      side_switches.emplace_back(t, !blue_positive);
    if (referee.phase() == MatchPhase::kRunning) {
      for (const auto& c : crashes.update(t, before))
        referee.crash(t, c.violator, c.victim, c.where, c.speed);
    }
    truth.on_calls(referee.take_calls());
    world.set_referee(referee.state());
    const auto now = world.frame();
    std::vector<std::pair<RobotId, RobotCommand>> commands;
    for (auto& team : teams) {
      for (auto& c : team.control(now, referee, t)) commands.push_back(std::move(c));
    }
    for (const auto& [ref, cmd] : commands) world.set_command(ref, cmd);
    truth.on_commands(t, p.control_dt, commands, now, world.ball_on_dribbler());
    for (int i = 0; i < substeps; ++i) {
      world.step();
      const auto events = world.take_events();
      truth.on_events(events, world.ball().pos);
      if (auto s = recorder.step(world, events); !s) return s.error();
    }
    t = world.time();
  }
  truth.finish(t);
  if (auto s = recorder.finish(world, nullptr); !s) return s.error();

  nlohmann::ordered_json j = {
      {"format", "skillscope-sim-match-truth/1"},
      {"log", log_path},
      {"seed", p.seed},
      {"duration_s", p.duration},
      {"robots_per_team", p.robots_per_team},
      {"field", {{"length_m", p.field.length}, {"width_m", p.field.width}}},
      {"teams", {{"yellow", referee.state().yellow.name}, {"blue", referee.state().blue.name}}},
      {"blue_defends", "negative_x"},
      {"score", {{"yellow", referee.state().yellow.score}, {"blue", referee.state().blue.score}}}};
  // Division B under four cameras, the format's first setup, leaves these out (its files
  // stay as they were).
  if (p.division != Division::kB || rp.cameras.count != 4) {
    j["division"] = division_name(p.division);
    j["cameras"] = rp.cameras.count;
  }
  // A match that reached half time: when the sides switched (blue_defends is the first
  // half's side), and the stage the match ended in.
  if (!side_switches.empty()) {
    nlohmann::ordered_json sw = nlohmann::ordered_json::array();
    for (const auto& [at, positive] : side_switches)
      sw.push_back({{"t_ns", (rp.start + Duration::seconds(at)).ns()},
                    {"blue_defends", positive ? "positive_x" : "negative_x"}});
    j["side_switches"] = sw;
    j["final_stage"] = world::stage_name(referee.state().stage);
  }
  const auto body = truth.to_json(rp.start);
  for (const auto& [k, v] : body.items()) j[k] = v;
  std::ofstream out(truth_path);
  out << j.dump(1) << "\n";
  if (!out) return Error{truth_path, std::nullopt, "cannot write the ground truth"};

  MatchSummary s;
  s.yellow_goals = static_cast<int>(referee.state().yellow.score);
  s.blue_goals = static_cast<int>(referee.state().blue.score);
  s.kicks = static_cast<int>(truth.kicks().size());
  s.completed = truth.count(world::PassOutcome::kCompleted);
  s.intercepted = truth.count(world::PassOutcome::kIntercepted);
  s.outs = truth.count(world::PassOutcome::kOutTouchLine) +
           truth.count(world::PassOutcome::kOutGoalLine);
  s.steals = truth.steals();
  s.physics_steps = world.steps();
  return s;
}

}  // namespace skillscope::sim
