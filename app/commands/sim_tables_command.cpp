// `skillscope sim table2|table3 [--episodes N] [--seed S] [--causes] [--config F]`: the paper's
// Tables 2 and 3 in simulation, every approach plus the SDA, beside the paper's figures, as
// Markdown.
#include <iostream>

#include "app/commands/commands.h"
#include "app/commands/sim_run_config.h"
#include "app/commands/sim_table_format.h"

namespace skillscope::app {

void add_sim_table_commands(CLI::App& sim, int& exit_code) {
  for (int number : {2, 3}) {
    auto* cmd = sim.add_subcommand(
        "table" + std::to_string(number),
        number == 2 ? "The paper's Table 2 (EXP1) for every approach and the SDA"
                    : "The paper's Table 3 (EXP2) for every approach and the SDA");
    auto episodes = std::make_shared<int>(100);
    auto seed = std::make_shared<std::uint64_t>(1);
    auto causes = std::make_shared<bool>(false);
    auto config = std::make_shared<std::string>();
    cmd->add_option("--episodes", *episodes, "Episodes per cell")->check(CLI::Range(1, 100000));
    cmd->add_option("--seed", *seed, "Seed of the start perturbations and all noise");
    cmd->add_flag("--causes", *causes,
                  "Also print every cell's failures by cause (steals, out of bounds, timeouts)");
    cmd->add_option(
        "--config", *config,
        "Configuration (.pbtxt): its skills part tunes the approaches (a skill variant), "
        "its sim part the simulator");
    cmd->callback([number, episodes, seed, causes, config, &exit_code] {
      const auto cfg =
          load_sim_run_config(*config, "skillscope sim table" + std::to_string(number));
      if (!cfg) {
        exit_code = kExitFailed;
        return;
      }
      auto t = sim::run_table(number, *episodes, *seed, cfg->sim.experiment, cfg->skills);
      if (!t) {
        std::cerr << "skillscope sim table" << number << ": " << t.error().to_string() << "\n";
        exit_code = kExitFailed;
        return;
      }
      std::cout << table_markdown(*t);
      if (*causes) std::cout << "\n" << table_causes_markdown(*t);
      exit_code = kExitOk;
    });
  }
}

}  // namespace skillscope::app
