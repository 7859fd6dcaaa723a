#include "app/cli/command_line.hpp"

#include "core/learn/dqn.hpp"

namespace aeos::cli {

std::unique_ptr<CommandLine> make_command_line() {
  aeos::register_dqn_scheduler();  // "dqn" joins every scheduler list
  auto cl = std::make_unique<CommandLine>();
  CLI::App& app = cl->app;
  app.set_version_flag("--version", "aeos 0.1.0");
  app.require_subcommand(1);
  auto add = [&](Runner (*fn)(CLI::App&)) {
    const size_t before = app.get_subcommands({}).size();
    Runner r = fn(app);
    cl->runners[app.get_subcommands({})[before]] = std::move(r);
  };
  add(add_generate);
  add(add_inspect);
  add(add_schedule);
  add(add_check);
  add(add_evaluate);
  add(add_render);
  add(add_demo);
  add(add_train);
  add(add_models);
  return cl;
}

std::optional<int> parse_command_line(CommandLine& cl, int argc, const char* const* argv, Runner* chosen) {
  CLI::App& app = cl.app;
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
  for (auto& [sub, run] : cl.runners) {
    if (sub->parsed()) {
      *chosen = run;
      return std::nullopt;
    }
  }
  return 2;  // require_subcommand(1) makes this unreachable
}

}  // namespace aeos::cli
