// Runs the aeos binary as a user would, for the CLI-level tests: exit code and combined output.
#pragma once
#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace aeos::testing {

struct RunResult {
  int code;
  std::string out;  // stdout and stderr together
};

/// `env` is prepended to the command line (e.g. "PATH=/nonexistent").
inline RunResult run_aeos(const std::string& args, const std::string& env = "") {
  const std::string cmd = env + " " + std::string(AEOS_BINARY) + " " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  const int status = pclose(p);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

}  // namespace aeos::testing
