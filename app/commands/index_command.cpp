// `skillscope index LOG -o OUT`: an uncompressed copy of LOG with an index trailer.
#include <iostream>

#include "app/commands/commands.h"
#include "core/log/log_index.h"

namespace skillscope::app {

void add_index_command(CLI::App& app, int& exit_code) {
  auto* cmd =
      app.add_subcommand("index", "Write an uncompressed copy of a log with an index trailer");
  auto in = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  cmd->add_option("LOG", *in, "Input log (plain or gzip)")->required();
  cmd->add_option("-o,--output", *out, "Output log (uncompressed)")->required();
  cmd->callback([in, out, &exit_code] {
    auto r = log::write_indexed_copy(*in, *out);
    if (!r) {
      std::cerr << "skillscope index: " << r.error().to_string() << "\n";
      exit_code = kExitFailed;
      return;
    }
    if (r->input_problem)
      std::cerr << "skillscope index: " << r->input_problem->to_string() << "\n";
    std::cout << "indexed " << r->records << " records into " << *out << "\n";
    exit_code =
        r->input_problem && r->input_problem->severity == Severity::kError ? kExitFailed : kExitOk;
  });
}

}  // namespace skillscope::app
