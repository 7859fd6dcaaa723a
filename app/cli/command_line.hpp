// The whole `aeos` command line as an object, so it can be parsed without running anything or
// leaving the process (main.cpp, and the argument fuzzer in tests/fuzz).
#pragma once
#include <CLI/CLI.hpp>
#include <map>
#include <memory>
#include <optional>

#include "app/cli/commands.hpp"

namespace aeos::cli {

struct CommandLine {
  CLI::App app{"AEOS Planner: agile Earth observation satellite scheduling"};
  std::map<CLI::App*, Runner> runners;
};

/// Every subcommand registered (and "dqn" in the scheduler list).
std::unique_ptr<CommandLine> make_command_line();

/// Parses argv. On success returns nothing and sets *chosen to the parsed subcommand's runner;
/// otherwise prints what CLI11 prints (help, version or the error) and returns the exit code
/// (0 for help and version, 2 for a bad command line).
std::optional<int> parse_command_line(CommandLine& cl, int argc, const char* const* argv, Runner* chosen);

}  // namespace aeos::cli
