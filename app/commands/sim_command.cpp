// `skillscope sim exp1|exp2 --opponent drive|clear --dT MM --approach A --episodes N
// --seed S [--record DIR] [--json] [--config F]`: the paper's passing-with-marking experiments.
#include <chrono>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "app/commands/commands.h"
#include "app/commands/option_checks.h"
#include "app/commands/sim_run_config.h"
#include "core/sim/approaches.h"
#include "core/sim/episode_runner.h"
#include "core/sim/sim_recorder.h"

namespace skillscope::app {
namespace {

struct SimArgs {
  std::string experiment, opponent = "drive", approach = "kick", record_dir, config;
  double d_t_mm = 0;
  int episodes = 100;
  std::uint64_t seed = 1;
  bool json = false;
};

int run_sim(const SimArgs& a) {
  using namespace sim;
  const Experiment exp = a.experiment == "exp1" ? Experiment::kExp1 : Experiment::kExp2;
  const TakerMode opp = a.opponent == "drive" ? TakerMode::kDriveToBall : TakerMode::kClearBall;
  const auto approach = approach_from_name(a.approach);
  if (!approach) {
    std::cerr << "skillscope sim: unknown approach '" << a.approach << "'\n";
    return kExitUsage;
  }
  const auto cfg = load_sim_run_config(a.config, "skillscope sim");
  if (!cfg) return kExitFailed;
  auto policy = policy_for(*approach, cfg->skills);
  if (!policy) {
    std::cerr << "skillscope sim: " << policy.error().to_string() << "\n";
    return kExitFailed;
  }
  const ExperimentParams& params = cfg->sim.experiment;
  const double d_t = a.d_t_mm / 1000.0;
  if (!a.record_dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(a.record_dir, ec);
    if (ec) {
      std::cerr << "skillscope sim: " << a.record_dir << ": " << ec.message() << "\n";
      return kExitFailed;
    }
  }

  const auto t0 = std::chrono::steady_clock::now();
  CellResult cell;
  for (int i = 0; i < a.episodes; ++i) {
    const EpisodeSpec spec{exp, opp, d_t, a.seed, static_cast<std::uint64_t>(i)};
    auto rho = policy.value()(params);
    std::optional<SimRecorder> rec;
    if (!a.record_dir.empty()) {
      rec.emplace(a.record_dir + "/" + episode_log_name(spec, rho->name()), cfg->sim.recorder);
    }
    EpisodeResult r = run_episode(spec, *rho, params, rec ? &*rec : nullptr);
    if (rec && !rec->status().ok()) {
      std::cerr << "skillscope sim: " << rec->status().error().to_string() << "\n";
      return kExitFailed;
    }
    ++cell.episodes;
    cell.successes += r.outcome == Outcome::kSuccess;
    cell.steals += r.outcome == Outcome::kSteal;
    cell.out_of_bounds += r.outcome == Outcome::kOutOfBounds;
    cell.timeouts += r.outcome == Outcome::kTimeout;
    cell.results.push_back(std::move(r));
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  if (a.json) {
    nlohmann::ordered_json j = {{"experiment", a.experiment},
                                {"opponent", a.opponent},
                                {"d_T_mm", a.d_t_mm},
                                {"approach", a.approach},
                                {"seed", a.seed},
                                {"episodes", cell.episodes},
                                {"successes", cell.successes},
                                {"steals", cell.steals},
                                {"out_of_bounds", cell.out_of_bounds},
                                {"timeouts", cell.timeouts},
                                {"wall_time_s", wall}};
    nlohmann::ordered_json eps = nlohmann::ordered_json::array();
    for (const auto& r : cell.results) {
      eps.push_back({{"episode", r.spec.episode},
                     {"outcome", outcome_name(r.outcome)},
                     {"duration_s", r.duration}});
    }
    j["results"] = eps;
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << a.experiment << " opponent=" << a.opponent << " dT=" << a.d_t_mm
              << "mm approach=" << a.approach << " seed=" << a.seed << ": " << cell.successes << "/"
              << cell.episodes << " successes (steals " << cell.steals << ", out of bounds "
              << cell.out_of_bounds << ", timeouts " << cell.timeouts << ")\n";
    if (!a.record_dir.empty()) {
      std::cout << "recorded " << cell.episodes << " logs with ground truth in " << a.record_dir
                << "\n";
    }
  }
  return kExitOk;
}

}  // namespace

void add_sim_command(CLI::App& app, int& exit_code) {
  auto* sim = app.add_subcommand(
      "sim", "Simulation: the paper's passing-with-marking experiments (section 4.2), matches");
  sim->require_subcommand(1);
  for (const char* name : {"exp1", "exp2"}) {
    auto* cmd = sim->add_subcommand(
        name, std::string(name) == "exp1"
                  ? "EXP1: rho faces the ball and T, which blocks the first pass"
                  : "EXP2: rho faces away from T with the ball near its dribbler");
    auto a = std::make_shared<SimArgs>();
    a->experiment = name;
    cmd->add_option("--opponent", a->opponent, "Taker behaviour: drive (to ball) or clear (ball)")
        ->check(CLI::IsMember({"drive", "clear"}));
    cmd->add_option("--dT", a->d_t_mm,
                    "Taker's start distance to the ball, mm (paper: "
                    "260, 360, 460, 860 in exp1; 590, 690 in exp2)")
        ->required()
        ->check(finite_range(120.0, 4000.0));
    cmd->add_option("--approach", a->approach, "Passer approach: and, dr, dm, sda or kick")
        ->check(CLI::IsMember({"and", "dr", "dm", "sda", "kick"}));
    cmd->add_option("--episodes", a->episodes, "Episodes in the cell")
        ->check(CLI::Range(1, 100000));
    cmd->add_option("--seed", a->seed, "Seed of the start perturbations and all noise");
    cmd->add_option("--record", a->record_dir,
                    "Write every episode as an SSL log plus ground-truth JSON into this folder");
    cmd->add_flag("--json", a->json, "Print the cell's results as JSON");
    cmd->add_option("--config", a->config,
                    "Configuration (.pbtxt): its skills part tunes the approach (a skill variant), "
                    "its sim part the simulator");
    cmd->callback([a, &exit_code] { exit_code = run_sim(*a); });
  }
  add_sim_match_command(*sim, exit_code);
  add_sim_table_commands(*sim, exit_code);
}

}  // namespace skillscope::app
