// Writes a synthetic match log of a chosen length (plain, or gzip for a .gz name).
#include <CLI/CLI.hpp>
#include <iostream>

#include "core/log/log_writer.h"
#include "tests/support/synthetic_match.h"

int main(int argc, char** argv) {
  using namespace skillscope;
  CLI::App app{"Write a synthetic SSL match log (4 cameras, 6 + 6 robots, referee at 10 Hz)"};
  double minutes = 1;
  std::string out;
  std::uint64_t seed = 1;
  app.add_option("--minutes", minutes, "Length of the log")->check(CLI::PositiveNumber);
  app.add_option("--seed", seed, "Noise seed");
  app.add_option("-o,--output", out, "Output path; gzip when it ends in .gz")->required();
  CLI11_PARSE(app, argc, argv);
  const bool gz = out.size() > 3 && out.compare(out.size() - 3, 3, ".gz") == 0;
  auto w = log::LogWriter::create(out, gz ? log::Compression::kGzip : log::Compression::kNone);
  if (!w) {
    std::cerr << w.error().to_string() << "\n";
    return 1;
  }
  testing::SyntheticMatchOptions opt;
  opt.duration_s = minutes * 60;
  opt.seed = seed;
  auto stats = testing::write_synthetic_match(*w, opt);
  if (!stats) {
    std::cerr << stats.error().to_string() << "\n";
    return 1;
  }
  if (auto s = w->close(); !s) {
    std::cerr << s.error().to_string() << "\n";
    return 1;
  }
  std::cout << "wrote " << stats->vision_records << " vision and " << stats->referee_records
            << " referee records to " << out << "\n";
  return 0;
}
