// libFuzzer target: the aeos command line. The input is split at NUL bytes into argv[1..]; the
// real subcommands and options are registered and parsed (app/cli/command_line.hpp), nothing is run.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "app/cli/command_line.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size > 4096) return 0;
  std::vector<std::string> args{"aeos"};
  std::string cur;
  for (size_t i = 0; i < size; ++i) {
    if (data[i] == 0) {
      args.push_back(cur);
      cur.clear();
    } else {
      cur.push_back(static_cast<char>(data[i]));
    }
  }
  args.push_back(cur);
  if (args.size() > 64) return 0;
  std::vector<const char*> argv;
  for (const auto& a : args) argv.push_back(a.c_str());
  const auto cl = aeos::cli::make_command_line();
  aeos::cli::Runner run;
  (void)aeos::cli::parse_command_line(*cl, static_cast<int>(argv.size()), argv.data(), &run);
  return 0;
}
