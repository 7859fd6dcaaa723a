// aeos: the headless command-line tool. Parses the command line, runs one subcommand, and turns
// every error into one sentence on stderr and an exit code: 2 for bad input or unwritable output,
// 1 for an internal failure.
#include <CLI/CLI.hpp>
#include <iostream>
#include <map>

#include "app/cli/commands.hpp"
#include "core/io/errors.hpp"
#include "core/learn/dqn.hpp"

int main(int argc, char** argv) {
  aeos::register_dqn_scheduler();  // "dqn" joins every scheduler list
  CLI::App app{"AEOS Planner: agile Earth observation satellite scheduling"};
  app.set_version_flag("--version", "aeos 0.1.0");
  app.require_subcommand(1);
  std::map<CLI::App*, aeos::cli::Runner> runners;
  auto add = [&](aeos::cli::Runner (*fn)(CLI::App&)) {
    const size_t before = app.get_subcommands({}).size();
    aeos::cli::Runner r = fn(app);
    runners[app.get_subcommands({})[before]] = std::move(r);
  };
  add(aeos::cli::add_generate);
  add(aeos::cli::add_inspect);
  add(aeos::cli::add_schedule);
  add(aeos::cli::add_check);
  add(aeos::cli::add_evaluate);
  add(aeos::cli::add_render);
  add(aeos::cli::add_demo);
  add(aeos::cli::add_train);
  add(aeos::cli::add_models);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;
  }

  try {
    for (auto& [sub, run] : runners)
      if (sub->parsed()) return run();
    return 2;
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
