#include "tests/support/run_command.h"

#include <sys/wait.h>

#include <cstdio>
#include <stdexcept>

#include "tests/support/log_builder.h"
#include "tests/support/temp_dir.h"

namespace skillscope::testing {

std::string shell_quote(const std::string& arg) {
  std::string q = "'";
  for (char c : arg) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

CommandResult run_command(const std::string& command_line) {
  TempDir dir;
  const std::string err_path = dir.file("stderr");
  const std::string full = command_line + " 2>" + shell_quote(err_path);
  std::FILE* p = ::popen(full.c_str(), "r");
  if (!p) throw std::runtime_error("popen failed: " + command_line);
  CommandResult r;
  char buf[4096];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) r.out.append(buf, n);
  const int status = ::pclose(p);
  r.exit_code =
      WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
  r.err = read_file(err_path);
  return r;
}

}  // namespace skillscope::testing
