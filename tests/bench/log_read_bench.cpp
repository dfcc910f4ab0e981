// Reading and parsing a one-hour-equivalent log, plain and gzip, against `gzip -dc` and
// `igzip -dc` and against parsing alone, all measured in the same run.
#include <sys/stat.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "core/log/byte_source.h"
#include "core/log/log_reader.h"
#include "core/log/log_writer.h"
#include "core/log/message_decoder.h"
#include "ssl_vision_wrapper.pb.h"
#include "tests/support/synthetic_match.h"

namespace {
using namespace skillscope;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

struct Pass {
  double seconds = 0;
  std::uint64_t records = 0, bytes = 0;
};

Pass read_log(const std::string& path, bool parse) {
  Pass p;
  const auto t0 = Clock::now();
  auto r = log::LogReader::open(path);
  if (!r) {
    std::cerr << r.error().to_string() << "\n";
    std::exit(1);
  }
  log::MessageDecoder dec;
  std::uint64_t sink = 0;
  while (auto rec = r->next()) {
    ++p.records;
    if (parse) {
      auto m = dec.decode(*rec, path);
      sink += m.ok() ? m.value().index() : 0;
    } else {
      sink += rec->payload.size();
    }
  }
  p.seconds = seconds_since(t0);
  p.bytes = r->position();
  if (sink == 42) std::cerr << "";
  return p;
}

double time_command(const std::string& cmd) {
  const auto t0 = Clock::now();
  const int rc = std::system(cmd.c_str());
  const double s = seconds_since(t0);
  return rc == 0 ? s : -1;
}

// Parsing alone: the first n vision payloads held in memory, one reused message.
double parse_only_rate(const std::string& path, std::size_t n) {
  std::vector<std::string> payloads;
  auto r = log::LogReader::open(path);
  while (payloads.size() < n) {
    auto rec = r->next();
    if (!rec) break;
    if (rec->type == 4) payloads.emplace_back(rec->payload.begin(), rec->payload.end());
  }
  SSL_WrapperPacket msg;
  const auto t0 = Clock::now();
  std::uint64_t ok = 0;
  for (int rep = 0; rep < 3; ++rep)
    for (const auto& p : payloads) ok += msg.ParseFromArray(p.data(), static_cast<int>(p.size()));
  return static_cast<double>(ok) / seconds_since(t0);
}

void row(const char* name, const Pass& p) {
  std::printf("%-28s %8.3f s %10.2f M records/s %8.1f MB/s\n", name, p.seconds,
              p.records / p.seconds / 1e6, p.bytes / p.seconds / 1e6);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Log reading benchmark"};
  double minutes = 60;
  std::string dir = "/tmp/skillscope-bench";
  app.add_option("--minutes", minutes, "Length of the synthetic log");
  app.add_option("--dir", dir, "Where the generated logs are kept between runs");
  CLI11_PARSE(app, argc, argv);

  std::filesystem::create_directories(dir);
  const std::string tag = std::to_string(static_cast<int>(minutes));
  const std::string plain = dir + "/synthetic-" + tag + "min.log";
  const std::string gz = plain + ".gz";
  if (!std::filesystem::exists(plain) || !std::filesystem::exists(gz)) {
    std::cout << "generating " << plain << " and " << gz << " ...\n";
    auto w1 = log::LogWriter::create(plain, log::Compression::kNone);
    testing::SyntheticMatchOptions opt;
    opt.duration_s = minutes * 60;
    if (!w1 || !testing::write_synthetic_match(*w1, opt) || !w1->close()) return 1;
    const std::string cmd = "gzip -6 -c '" + plain + "' > '" + gz + "'";
    if (std::system(cmd.c_str()) != 0) return 1;
  }
  std::cout << "plain " << std::filesystem::file_size(plain) / 1e6 << " MB, gzip "
            << std::filesystem::file_size(gz) / 1e6
            << " MB; inflate backend: " << (log::gzip_uses_isal() ? "ISA-L" : "zlib") << "\n";
  // Warm the page cache so that every pass reads from memory.
  read_log(plain, false);
  time_command("cat '" + gz + "' > /dev/null");

  const Pass plain_iter = read_log(plain, false);
  const Pass plain_parse = read_log(plain, true);
  const Pass gz_iter = read_log(gz, false);
  const Pass gz_parse = read_log(gz, true);
  const double gzip_dc = time_command("gzip -dc '" + gz + "' > /dev/null");
  const double igzip_dc = time_command("igzip -dc '" + gz + "' > /dev/null 2>&1");
  const double parse_rate = parse_only_rate(plain, 300000);

  row("plain, iterate", plain_iter);
  row("plain, iterate + parse", plain_parse);
  row("gzip, iterate", gz_iter);
  row("gzip, iterate + parse", gz_parse);
  std::printf("%-28s %8.3f s\n", "gzip -dc", gzip_dc);
  if (igzip_dc > 0) std::printf("%-28s %8.3f s\n", "igzip -dc", igzip_dc);
  std::printf("%-28s %10.2f M records/s (reused message, payloads in memory)\n", "parse only",
              parse_rate / 1e6);
  std::printf("\nratios (lower is better):\n");
  std::printf("  gzip iterate+parse / gzip -dc : %.2f\n", gz_parse.seconds / gzip_dc);
  if (igzip_dc > 0)
    std::printf("  gzip iterate+parse / igzip -dc: %.2f   (goal <= 1.2)\n",
                gz_parse.seconds / igzip_dc);
  std::printf("  plain iterate+parse rate / parse-only rate: %.2f\n",
              plain_parse.records / plain_parse.seconds / parse_rate);
  std::printf("  plain iterate+parse: %.2f M records/s   (goal >= 5)\n",
              plain_parse.records / plain_parse.seconds / 1e6);
  return 0;
}
