// aeos train: Algorithm 1 on random case-1 instances, with a progress bar, a loss CSV, resumable
// checkpoints, and the model file at the end.
#include <cstdio>
#include <algorithm>
#include <filesystem>
#include <sstream>

#include "app/cli/commands.hpp"
#include "app/cli/validators.hpp"
#include "app/cli/progress.hpp"
#include "core/io/errors.hpp"
#include "core/io/files.hpp"
#include "core/learn/dqn.hpp"
#include "core/learn/model_meta.hpp"
#include "core/scenario/json_reader.hpp"
#include "render/charts.hpp"

namespace aeos::cli {

namespace {

// The loss and return curves of a run, from its CSV (which covers resumed runs too), with a
// 100-episode running mean over the noisy per-episode values.
void write_training_charts(const std::string& model) {
  std::istringstream in(read_text_file(model + ".loss.csv"));
  std::string line;
  std::getline(in, line);  // header
  std::vector<double> ep, loss, ret;
  while (std::getline(in, line)) {
    double v[7];
    if (std::sscanf(line.c_str(), "%lf,%lf,%lf,%lf,%lf,%lf,%lf", &v[0], &v[1], &v[2], &v[3], &v[4], &v[5], &v[6]) != 7)
      continue;
    ep.push_back(v[0]), ret.push_back(v[3]), loss.push_back(v[4]);
  }
  auto running_mean = [](const std::vector<double>& y) {
    std::vector<double> m(y.size());
    double sum = 0.0;
    for (size_t i = 0; i < y.size(); ++i) {
      sum += y[i];
      if (i >= 100) sum -= y[i - 100];
      m[i] = sum / static_cast<double>(std::min<size_t>(i + 1, 100));
    }
    return m;
  };
  render::LineChart lc{"Training loss (mean MSE per minibatch, by episode)", "episode", "loss", {}, false};
  lc.series.push_back({"per episode", ep, loss});
  lc.series.push_back({"100-episode mean", ep, running_mean(loss)});
  render::write_chart_png(model + ".loss.png", lc);
  render::LineChart rc{"Episode return (profit, plus the penalty of each spoiled image)", "episode", "return", {}, false};
  rc.series.push_back({"per episode", ep, ret});
  rc.series.push_back({"100-episode mean", ep, running_mean(ret)});
  render::write_chart_png(model + ".return.png", rc);
}

}  // namespace

Runner add_train(CLI::App& app) {
  auto c = std::make_shared<TrainConfig>();
  CLI::App* sub = app.add_subcommand("train", "Train the GAT-DQN scheduler (Algorithm 1)");
  sub->add_option("--n", c->n, "Targets per training instance")->default_val(40);
  sub->add_option("--episodes", c->episodes, "Training episodes (Table II: 5000)")->default_val(5000);
  sub->add_option("--preset", c->preset, "paper (Table II, the paper's features)")->default_val("paper");
  sub->add_option("--seed", c->seed, "Seed of the network, the instances and the exploration")->default_val(1)->check(seed_validator());
  sub->add_option("--threads", c->threads, "1: serial; 2: the two halves of each minibatch run side by side (same numbers, faster on 2 cores)")->default_val(1);
  sub->add_option("--case", c->scenario_case, "Scenario of the training instances (paper: 1)")->default_val(1);
  sub->add_option("--batch", c->batch_size, "Minibatch size (Table II: 64)")->default_val(64);
  sub->add_option("--lr", c->learning_rate, "Learning rate (Table II: 5e-5)")->default_val(5e-5);
  sub->add_option("--replay", c->replay_capacity, "Replay memory, transitions")->default_val(20000);
  sub->add_option("--penalty", c->penalty, "Reward of an image spoiled by the weather (the paper gives none)")
      ->default_val(-0.1);
  sub->add_option("--checkpoint-every", c->checkpoint_every, "Episodes between checkpoints")->default_val(100);
  sub->add_option("-o,--output", c->output, "Model file to write")->required();
  sub->add_flag("--resume", c->resume, "Continue from OUTPUT.ckpt if it exists");
  auto plot_only = std::make_shared<bool>(false);
  sub->add_flag("--plot-only", *plot_only, "Only redraw the loss and return charts from OUTPUT.loss.csv");
  return [c, plot_only] {
    if (*plot_only) {
      write_training_charts(c->output);
      std::printf("wrote %s.loss.png and %s.return.png\n", c->output.c_str(), c->output.c_str());
      return 0;
    }
    if (auto e = find_error_in_train_config(*c)) throw InputError(*e);
    std::fprintf(stderr, "training %s: N = %d, %d episodes, preset %s, seed %llu, %d torch threads\n",
                 c->output.c_str(), c->n, c->episodes, c->preset.c_str(), static_cast<unsigned long long>(c->seed),
                 c->threads);
    ProgressBar bar(c->episodes, "episodes");
    bool first = true;
    const TrainSummary s = train_dqn(*c, [&](const EpisodeLog& e) {
      if (first && e.episode > 1) bar.resume_from(e.episode - 1);  // resumed: the earlier episodes are done
      first = false;
      char note[128];
      std::snprintf(note, sizeof note, "eps %.3f  loss %.5f  return %.2f", e.epsilon, e.mean_loss, e.episode_return);
      bar.advance(1, note);
    });
    write_training_charts(c->output);
    std::printf("wrote %s (and %s.loss.csv, .loss.png, .return.png): %d episodes, %lld transitions, %.1f s (%.1f s in all runs), "
                "%.0f transitions/s, final loss %.5f, %d threads%s\n",
                c->output.c_str(), c->output.c_str(), s.episodes, s.transitions, s.wall_s, s.total_wall_s,
                s.transitions_per_s, s.final_loss, s.threads,
                s.resumed_from_episode ? (", resumed at episode " + std::to_string(s.resumed_from_episode)).c_str()
                                       : "");
    return 0;
  };
}

}  // namespace aeos::cli

namespace aeos::cli {

// aeos models: the metadata of model files, as the manifest that ships beside them; --check
// compares a manifest with the model files it lists (CTest runs it on assets/models/).
Runner add_models(CLI::App& app) {
  struct Options {
    std::vector<std::string> files;
    std::string output, check;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand("models", "Print (or write) the manifest of trained model files, or check one");
  auto* files = sub->add_option("files", opt->files, "Model files");
  auto* check = sub->add_option("--check", opt->check, "Manifest to compare with the model files it lists (exit 1 if they differ)");
  sub->add_option("-o,--output", opt->output, "Write the manifest JSON here instead of printing it")->excludes(check);
  files->excludes(check);
  return [opt] {
    namespace fs = std::filesystem;
    if (!opt->check.empty()) {
      const std::vector<ManifestEntry> listed =
          manifest_from_json(parse_json_text(read_text_file(opt->check), opt->check), opt->check);
      int differ = 0;
      for (const ManifestEntry& e : listed) {
        const std::string path = (fs::path(opt->check).parent_path() / e.file).string();
        const DqnModelInfo actual = DqnPolicy::load(path)->info();
        if (actual == e.info) continue;
        ++differ;
        const Json want = manifest_to_json({e})["models"][0], got = manifest_to_json({{e.file, actual}})["models"][0];
        for (const auto& [key, value] : want.items())
          if (got[key] != value)
            std::fprintf(stderr, "%s: %s: '%s' is %s in the manifest but %s in the model file\n", opt->check.c_str(),
                         e.file.c_str(), key.c_str(), value.dump().c_str(), got[key].dump().c_str());
      }
      if (differ > 0) return 1;
      std::printf("%s: %zu models, each matching its file\n", opt->check.c_str(), listed.size());
      return 0;
    }
    if (opt->files.empty()) throw InputError("models: give model files, or --check MANIFEST");
    std::vector<ManifestEntry> list;
    for (const std::string& f : opt->files) list.push_back({fs::path(f).filename().string(), DqnPolicy::load(f)->info()});
    const Json manifest = manifest_to_json(list);
    if (opt->output.empty()) {
      std::printf("%s\n", manifest.dump(2).c_str());
    } else {
      write_file_atomic(opt->output, manifest.dump(2) + "\n");
      std::printf("wrote %s (%zu models)\n", opt->output.c_str(), opt->files.size());
    }
    return 0;
  };
}

}  // namespace aeos::cli
