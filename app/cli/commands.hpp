// The subcommands of `aeos`: each registers its options on the CLI11 app and returns a runner.
#pragma once
#include <CLI/CLI.hpp>
#include <functional>

namespace aeos::cli {

using Runner = std::function<int()>;

Runner add_generate(CLI::App& app);
Runner add_inspect(CLI::App& app);
Runner add_schedule(CLI::App& app);
Runner add_check(CLI::App& app);
Runner add_evaluate(CLI::App& app);
Runner add_render(CLI::App& app);
Runner add_demo(CLI::App& app);
Runner add_train(CLI::App& app);
Runner add_models(CLI::App& app);

}  // namespace aeos::cli
