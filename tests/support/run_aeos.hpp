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

/// Runs a shell command line; stderr joins stdout.
inline RunResult run_shell(const std::string& cmd) {
  FILE* p = popen((cmd + " 2>&1").c_str(), "r");
  std::string out;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  const int status = pclose(p);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

/// `env` is prepended to the command line (e.g. "PATH=/nonexistent").
inline RunResult run_aeos(const std::string& args, const std::string& env = "") {
  return run_shell(env + " " + std::string(AEOS_BINARY) + " " + args);
}

}  // namespace aeos::testing
