// `skillscope cut LOG --from SEC --to SEC -o OUT`: a time window as a sub-log.
#include <iostream>

#include "app/commands/commands.h"
#include "app/commands/option_checks.h"
#include "core/log/log_cut.h"

namespace skillscope::app {

void add_cut_command(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("cut", "Write a time window of a log as a valid sub-log");
  struct Args {
    std::string in, out;
    double from = 0;
    std::optional<double> to;
    bool gzip = false, plain = false, no_context = false;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("LOG", a->in, "Input log (plain or gzip)")->required();
  cmd->add_option("--from", a->from, "Window start, seconds after the first record")
      ->check(non_negative_finite());
  cmd->add_option("--to", a->to, "Window end (inclusive), seconds after the first record")
      ->check(non_negative_finite());
  cmd->add_option("-o,--output", a->out, "Output log")->required();
  auto* gz = cmd->add_flag("--gzip", a->gzip, "Compress the output (default: as the input)");
  cmd->add_flag("--plain", a->plain, "Do not compress the output")->excludes(gz);
  cmd->add_flag("--no-context", a->no_context,
                "Do not carry the last geometry and referee message from before the window");
  cmd->callback([a, &exit_code] {
    log::CutOptions opt;
    opt.from_s = a->from;
    opt.to_s = a->to;
    if (a->gzip) opt.compression = log::Compression::kGzip;
    if (a->plain) opt.compression = log::Compression::kNone;
    opt.carry_context = !a->no_context;
    auto r = log::cut_log(a->in, a->out, opt);
    if (!r) {
      std::cerr << "skillscope cut: " << r.error().to_string() << "\n";
      exit_code = exit_code_for(r.error());
      return;
    }
    if (r->input_problem) std::cerr << "skillscope cut: " << r->input_problem->to_string() << "\n";
    std::cout << "wrote " << r->records_written << " records (+" << r->context_records
              << " context) to " << a->out << "\n";
    exit_code =
        r->input_problem && r->input_problem->severity == Severity::kError ? kExitFailed : kExitOk;
  });
}

}  // namespace skillscope::app
