// aeos: the headless command-line tool. Parses the command line, runs one subcommand, and turns
// every error into one sentence on stderr and an exit code: 2 for bad input or unwritable output,
// 1 for an internal failure.
#include <iostream>

#include "app/cli/command_line.hpp"
#include "core/io/errors.hpp"

int main(int argc, char** argv) {
  const auto cl = aeos::cli::make_command_line();
  aeos::cli::Runner run;
  if (const auto code = aeos::cli::parse_command_line(*cl, argc, argv, &run)) return *code;

  try {
    return run();
  } catch (const aeos::InputError& e) {
    std::cerr << "aeos: error: " << e.what() << "\n";
    return 2;
  } catch (const aeos::OutputError& e) {
    std::cerr << "aeos: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "aeos: internal error: " << e.what() << "\n";
    return 1;
  }
}
