// Algorithm 1: DQN training of the GAT Q-network on random case-1 instances, with the epsilon-greedy
// rule as the paper's text states it (random action with probability epsilon; Algorithm 1's line 9
// inverts the test, see ../shared/NOTES.md), one minibatch update per environment step once the
// replay memory holds a batch, MSE loss, Adam at Table II's learning rate, no target network.
//
// A transition is stored as (episode, last action, available set, action, reward, done); the next
// state is derived: available' = successors(action) & available minus the action's target (edges
// are transitive, docs/model.md section 13). The minibatch runs as padded batched forwards over the
// sampled states and their next states (chunks of states of similar size; see update()).
#include <torch/torch.h>

#include <malloc.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <future>
#include <sstream>

#include "core/io/errors.hpp"
#include "core/io/files.hpp"
#include "core/learn/batch.hpp"
#include "core/learn/dqn.hpp"
#include "core/learn/model_file.hpp"
#include "core/learn/network.hpp"
#include "core/schedule/environment.hpp"
#include "core/scenario/json_reader.hpp"
#include "core/scenario/scenario_json.hpp"
#include "core/util/rng.hpp"

#ifndef AEOS_GIT_COMMIT
#define AEOS_GIT_COMMIT "unknown"
#endif

namespace aeos {

namespace {

using learn::Batch;
using learn::StateView;

struct Episode {
  int index = 0;
  Instance instance;
  std::unique_ptr<SchedulingGraph> graph;  // refers to `instance`: Episode never moves
};

std::shared_ptr<Episode> make_episode(const Scenario& s, const TrainConfig& c, int index) {
  auto ep = std::make_shared<Episode>();
  ep->index = index;
  ep->instance = generate_instance(s, c.n, training_seed(c.seed, index));
  ep->graph = std::make_unique<SchedulingGraph>(ep->instance);
  return ep;
}

struct Transition {
  std::shared_ptr<Episode> episode;
  int last = -1, action = 0;
  float reward = 0.0f;
  bool done = false;
  Bitset available;
};

std::vector<int> bits_to_list(const Bitset& bits) {
  std::vector<int> out;
  bits.for_each([&](int v) { out.push_back(v); });
  return out;
}

StateView state_of(const Transition& t) { return {t.episode->graph.get(), t.last, bits_to_list(t.available)}; }

StateView next_state_of(const Transition& t) {
  const SchedulingGraph& g = *t.episode->graph;
  Bitset next = t.available;
  auto& words = next.words();
  const auto& succ = g.successors(t.action).words();
  for (size_t w = 0; w < words.size(); ++w) words[w] &= succ[w];
  const auto [lo, hi] = g.target_nodes(g.instance().nodes[static_cast<size_t>(t.action)].target);
  for (int v = lo; v < hi; ++v) next.reset(v);
  return {&g, t.action, bits_to_list(next)};
}

int greedy_action(learn::QNetwork& net, const StateView& s, learn::FeatureSet f) {
  torch::NoGradGuard no_grad;
  const Batch b = learn::make_batch({&s}, f);
  const torch::Tensor q = net->forward(b.x, b.bias).masked_fill(b.actions.logical_not(), -1e30f);
  const int64_t pos = q.argmax(1).item<int64_t>();
  return s.available[static_cast<size_t>(pos - 1)];
}

// Orders minibatch slots by state size, so each padded chunk holds states of similar size.
void sort_by_size(const std::vector<StateView>& states, std::vector<size_t>& idx) {
  std::stable_sort(idx.begin(), idx.end(),
                   [&](size_t a, size_t z) { return states[a].available.size() < states[z].available.size(); });
}

// States per padded forward within a minibatch: 8 and 16 measured the same here (within the 10 %
// run-to-run noise), 64 in one chunk was 35 % slower.
constexpr size_t kChunk = 8;

// Every forward and backward allocates and frees tensors of a few hundred kB; above glibc's default
// mmap threshold each one is a fresh mapping and a storm of page faults (11 % of training time,
// measured with perf). Keeping them on the heap raised throughput from 49 to 61-70 transitions/s.
void keep_tensor_buffers_on_heap() {
  mallopt(M_MMAP_THRESHOLD, 256 << 20);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  mallopt(M_TOP_PAD, 64 << 20);
}

struct Trainer {
  const TrainConfig& c;
  Scenario scenario;
  learn::FeatureSet features;
  learn::QNetwork net{nullptr};
  std::unique_ptr<torch::optim::Adam> opt;
  Rng rng;
  std::vector<Transition> memory;
  size_t memory_pos = 0;
  int episode = 0;  // episodes finished
  double epsilon;
  long long updates = 0, transitions = 0;
  double previous_wall_s = 0.0;  // wall time of earlier runs of this training
  std::vector<EpisodeLog> log;

  explicit Trainer(const TrainConfig& cfg)
      : c(cfg), scenario(case_scenario(cfg.scenario_case)), features(learn::preset_features(cfg.preset)),
        rng(cfg.seed), epsilon(cfg.epsilon0) {
    torch::manual_seed(cfg.seed);
    net = learn::QNetwork(learn::NetConfig{learn::feature_count(features), c.hidden, c.heads});
    opt = std::make_unique<torch::optim::Adam>(net->parameters(), torch::optim::AdamOptions(c.learning_rate));
    memory.reserve(static_cast<size_t>(c.replay_capacity));
  }

  void remember(Transition t) {
    if (memory.size() < static_cast<size_t>(c.replay_capacity)) {
      memory.push_back(std::move(t));
    } else {
      memory[memory_pos] = std::move(t);
    }
    memory_pos = (memory_pos + 1) % static_cast<size_t>(c.replay_capacity);
  }

  // One minibatch update. The 64 sampled transitions are sorted by state size and dealt
  // alternately into two halves of equal work. Each half computes its Q targets (no gradient),
  // its online Q values in padded chunks of kChunk states (so a handful of large start states do
  // not pad all of them to their size) and the gradient of its share of the loss,
  // sum (Q - target)^2 / 64, with autograd::grad: nothing is accumulated into the weights' .grad
  // while the other half runs. The two gradients are then added in a fixed order and Adam steps
  // once, so the update is the MSE over the whole minibatch, and one thread (halves in turn) and
  // two (halves side by side) give the same numbers.
  struct Half {
    std::vector<size_t> idx;  // minibatch slots, in increasing state size
    std::vector<torch::Tensor> grads;
    double loss = 0.0;
  };

  // Padded chunks of kChunk states from `idx` (indices into `states`), in order.
  template <class Fn>
  void for_chunks(const std::vector<StateView>& states, const std::vector<size_t>& idx, Fn&& fn) const {
    for (size_t lo = 0; lo < idx.size(); lo += kChunk) {
      const size_t hi = std::min(idx.size(), lo + kChunk);
      std::vector<const StateView*> part;
      for (size_t i = lo; i < hi; ++i) part.push_back(&states[idx[i]]);
      fn(learn::make_batch(part, features), lo, hi);
    }
  }

  void run_half(Half& h, const std::vector<StateView>& s, const std::vector<StateView>& sn,
                const std::vector<int64_t>& pos, const std::vector<char>& has_next, std::vector<float>& target) {
    if (h.idx.empty()) return;  // a minibatch of one
    {  // targets r + gamma max_a' Q(s', a') read the current weights and need no gradient
      torch::NoGradGuard no_grad;
      std::vector<size_t> next;
      for (size_t k : h.idx)
        if (has_next[k]) next.push_back(k);
      sort_by_size(sn, next);
      for_chunks(sn, next, [&](const Batch& nb, size_t lo, size_t hi) {
        const torch::Tensor qmax =
            net->forward(nb.x, nb.bias).masked_fill(nb.actions.logical_not(), -1e30f).amax(1).contiguous();
        const float* q = qmax.data_ptr<float>();
        for (size_t i = lo; i < hi; ++i) target[next[i]] += static_cast<float>(c.gamma) * q[i - lo];
      });
    }
    std::vector<torch::Tensor> q_parts;
    for_chunks(s, h.idx, [&](const Batch& sb, size_t lo, size_t hi) {
      std::vector<int64_t> part_pos;
      for (size_t i = lo; i < hi; ++i) part_pos.push_back(pos[h.idx[i]]);
      const torch::Tensor q = net->forward(sb.x, sb.bias);
      q_parts.push_back(q.gather(1, torch::tensor(part_pos, torch::kInt64).unsqueeze(1)).squeeze(1));
    });
    std::vector<float> tgt;
    for (size_t k : h.idx) tgt.push_back(target[k]);
    const torch::Tensor t = torch::from_blob(tgt.data(), {static_cast<int64_t>(tgt.size())}, torch::kFloat32);
    const torch::Tensor loss = (torch::cat(q_parts) - t).pow(2).sum() / static_cast<double>(c.batch_size);
    h.grads = torch::autograd::grad({loss}, net->parameters());
    h.loss = loss.item<double>();
  }

  double update() {
    const auto b = static_cast<size_t>(c.batch_size);
    std::vector<StateView> s(b), sn(b);
    std::vector<int64_t> pos(b);
    std::vector<float> target(b);
    std::vector<char> has_next(b);
    for (size_t k = 0; k < b; ++k) {
      const Transition& t = memory[static_cast<size_t>(rng.uniform01() * static_cast<double>(memory.size()))];
      s[k] = state_of(t);
      pos[k] = learn::position_of(s[k], t.action);
      target[k] = t.reward;
      sn[k] = next_state_of(t);
      has_next[k] = !t.done && !sn[k].available.empty();
    }
    std::vector<size_t> order(b);
    for (size_t k = 0; k < b; ++k) order[k] = k;
    sort_by_size(s, order);
    Half half[2];
    for (size_t i = 0; i < b; ++i) half[i % 2].idx.push_back(order[i]);
    auto run = [&](Half& h) { run_half(h, s, sn, pos, has_next, target); };
    if (c.threads >= 2) {
      std::future<void> other = std::async(std::launch::async, run, std::ref(half[1]));
      run(half[0]);
      other.get();
    } else {
      run(half[0]);
      run(half[1]);
    }
    const auto params = net->parameters();
    for (size_t p = 0; p < params.size(); ++p) {
      torch::Tensor g = half[0].grads[p];
      if (!half[1].idx.empty()) g = g + half[1].grads[p];
      params[p].mutable_grad() = g;
    }
    opt->step();
    ++updates;
    return half[0].loss + half[1].loss;
  }

  EpisodeLog run_episode(double wall_start_s, std::chrono::steady_clock::time_point t0) {
    const auto ep = make_episode(scenario, c, episode);
    Environment env(*ep->graph, EnvConfig{c.penalty});
    EpisodeLog e;
    e.episode = episode + 1;
    e.epsilon = epsilon;
    double loss_sum = 0.0;
    int loss_n = 0;
    while (!env.done()) {
      StateView s{ep->graph.get(), env.last(), env.available()};
      int action;
      if (rng.uniform01() < epsilon) {
        action = s.available[static_cast<size_t>(rng.uniform01() * static_cast<double>(s.available.size()))];
      } else {
        action = greedy_action(net, s, features);
      }
      Transition t;
      t.episode = ep;
      t.last = env.last();
      t.available = env.available_mask();
      t.action = action;
      const auto step = env.step(action);
      t.reward = static_cast<float>(step.reward);
      t.done = step.done;
      remember(std::move(t));
      ++transitions;
      ++e.steps;
      e.episode_return += step.reward;
      if (memory.size() >= static_cast<size_t>(c.batch_size)) loss_sum += update(), ++loss_n;
    }
    e.mean_loss = loss_n ? loss_sum / loss_n : 0.0;
    e.updates = updates;
    e.wall_s = wall_start_s + std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ++episode;
    if (epsilon > c.epsilon_min) epsilon = std::max(c.epsilon_min, epsilon * c.epsilon_decay);
    return e;
  }

  // --- checkpoints: everything needed to continue exactly where the run stopped ---------------
  // The settings in the model files' words and order, so checkpoints of earlier builds still resume.
  Json config_json() const {
    Json j = {{"n", c.n}, {"preset", c.preset}, {"seed", c.seed}};
    const Json settings = train_settings_to_json(c);  // named: items() of a temporary would dangle
    for (const auto& [key, value] : settings.items()) j[key] = value;
    j["hidden"] = c.hidden, j["heads"] = c.heads, j["threads"] = c.threads;
    return j;
  }

  void save_checkpoint(const std::string& path, double wall_s) {
    torch::serialize::OutputArchive archive, model, optim;
    net->save(model);
    opt->save(optim);
    archive.write("model", model);
    archive.write("optimizer", optim);
    std::ostringstream rng_state;
    rng_state << rng.engine();
    Json logj = Json::array();
    for (const EpisodeLog& e : log)
      logj.push_back({e.episode, e.epsilon, e.steps, e.episode_return, e.mean_loss, e.updates, e.wall_s});
    const Json state = {{"config", config_json()}, {"episode", episode},   {"epsilon", epsilon},
                        {"updates", updates},      {"transitions", transitions}, {"rng", rng_state.str()},
                        {"memory_pos", memory_pos}, {"wall_s", wall_s},     {"log", logj}};
    archive.write("aeos_train_state", c10::IValue(state.dump()));
    const auto m = static_cast<int64_t>(memory.size());
    const int64_t words = m ? static_cast<int64_t>(memory[0].available.words().size()) : 0;
    torch::Tensor ints = torch::zeros({m, 4}, torch::kInt64), avail = torch::zeros({m, words}, torch::kInt64);
    torch::Tensor rewards = torch::zeros({m}, torch::kFloat32);
    auto ia = ints.accessor<int64_t, 2>();
    auto aa = avail.accessor<int64_t, 2>();
    auto ra = rewards.accessor<float, 1>();
    for (int64_t k = 0; k < m; ++k) {
      const Transition& t = memory[static_cast<size_t>(k)];
      ia[k][0] = t.episode->index, ia[k][1] = t.last, ia[k][2] = t.action, ia[k][3] = t.done;
      for (int64_t w = 0; w < words; ++w) aa[k][w] = static_cast<int64_t>(t.available.words()[static_cast<size_t>(w)]);
      ra[k] = t.reward;
    }
    archive.write("replay_ints", ints);
    archive.write("replay_available", avail);
    archive.write("replay_rewards", rewards);
    const std::string tmp = path + ".tmp";
    archive.save_to(tmp);
    std::filesystem::rename(tmp, path);
  }

  void load_checkpoint(const std::string& path) {
    torch::serialize::InputArchive archive, model, optim;
    try {
      archive.load_from(path);
    } catch (const c10::Error& e) {
      throw InputError(path + ": not a training checkpoint (" + std::string(e.what_without_backtrace()).substr(0, 120) +
                       ")");
    }
    c10::IValue sv;
    if (!archive.try_read("aeos_train_state", sv) || !sv.isString())
      throw InputError(path + ": not a training checkpoint (no aeos_train_state record)");
    const Json state = parse_json_text(sv.toStringRef(), path);
    Json want = config_json(), have = state.at("config");
    // The thread count changes only the speed, never a number, so a run may resume with another.
    want.erase("threads");
    have.erase("threads");
    if (want != have)
      throw InputError(path + ": the checkpoint was made with other settings (" + have.dump() +
                       "); use the same options to resume, or another -o");
    archive.read("model", model);
    archive.read("optimizer", optim);
    net->load(model);
    opt->load(optim);
    episode = state.at("episode").get<int>();
    epsilon = state.at("epsilon").get<double>();
    updates = state.at("updates").get<long long>();
    transitions = state.at("transitions").get<long long>();
    memory_pos = state.at("memory_pos").get<size_t>();
    previous_wall_s = state.at("wall_s").get<double>();
    std::istringstream rs(state.at("rng").get<std::string>());
    rs >> rng.engine();
    for (const Json& e : state.at("log"))
      log.push_back({e[0].get<int>(), e[1].get<double>(), e[2].get<int>(), e[3].get<double>(), e[4].get<double>(),
                     e[5].get<long long>(), e[6].get<double>()});
    torch::Tensor ints, avail, rewards;
    archive.read("replay_ints", ints);
    archive.read("replay_available", avail);
    archive.read("replay_rewards", rewards);
    std::map<int, std::shared_ptr<Episode>> episodes;
    auto ia = ints.accessor<int64_t, 2>();
    auto aa = avail.accessor<int64_t, 2>();
    auto ra = rewards.accessor<float, 1>();
    memory.clear();
    for (int64_t k = 0; k < ints.size(0); ++k) {
      const int idx = static_cast<int>(ia[k][0]);
      auto& ep = episodes[idx];
      if (!ep) ep = make_episode(scenario, c, idx);
      Transition t;
      t.episode = ep;
      t.last = static_cast<int>(ia[k][1]), t.action = static_cast<int>(ia[k][2]), t.done = ia[k][3] != 0;
      t.available = Bitset(ep->graph->size());
      auto& words = t.available.words();
      if (static_cast<int64_t>(words.size()) != avail.size(1))
        throw InputError(path + ": replay memory does not fit the regenerated instances");
      for (int64_t w = 0; w < avail.size(1); ++w) words[static_cast<size_t>(w)] = static_cast<uint64_t>(aa[k][w]);
      t.reward = ra[k];
      memory.push_back(std::move(t));
    }
  }
};

std::string loss_csv(const std::vector<EpisodeLog>& log) {
  std::string s = "episode,epsilon,steps,return,mean_loss,updates,wall_s\n";
  char buf[256];
  for (const EpisodeLog& e : log) {
    std::snprintf(buf, sizeof buf, "%d,%.6f,%d,%.6f,%.8f,%lld,%.3f\n", e.episode, e.epsilon, e.steps,
                  e.episode_return, e.mean_loss, e.updates, e.wall_s);
    s += buf;
  }
  return s;
}

}  // namespace

TrainSummary train_dqn(const TrainConfig& c, const std::function<void(const EpisodeLog&)>& on_episode) {
  if (auto e = find_error_in_train_config(c)) throw InputError(*e);
  check_writable(c.output);  // before hours of training, not after
  // Two or more threads run the two halves of each minibatch side by side (update()); every op runs
  // on one thread either way, which measured fastest for these small matrices.
  learn::set_compute_threads(1);
  keep_tensor_buffers_on_heap();
  Trainer tr(c);
  const std::string ckpt = c.output + ".ckpt";
  TrainSummary sum;
  if (c.resume && std::filesystem::exists(ckpt)) {
    tr.load_checkpoint(ckpt);
    sum.resumed_from_episode = tr.episode;
  }
  const auto t0 = std::chrono::steady_clock::now();
  const long long transitions0 = tr.transitions;
  auto wall = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  while (tr.episode < c.episodes) {
    const EpisodeLog e = tr.run_episode(tr.previous_wall_s, t0);
    tr.log.push_back(e);
    if (on_episode) on_episode(e);
    if (tr.episode % c.checkpoint_every == 0 && tr.episode < c.episodes) {
      tr.save_checkpoint(ckpt, tr.previous_wall_s + wall());
      write_file_atomic(c.output + ".loss.csv", loss_csv(tr.log));
    }
  }
  sum.episodes = tr.episode;
  sum.wall_s = wall();
  sum.total_wall_s = tr.previous_wall_s + sum.wall_s;
  sum.transitions = tr.transitions;
  sum.transitions_per_s = sum.wall_s > 0 ? static_cast<double>(tr.transitions - transitions0) / sum.wall_s : 0.0;
  sum.threads = c.threads;
  double tail = 0.0;
  int tail_n = 0;
  for (size_t k = tr.log.size() > 100 ? tr.log.size() - 100 : 0; k < tr.log.size(); ++k)
    tail += tr.log[k].mean_loss, ++tail_n;
  sum.final_loss = tail_n ? tail / tail_n : 0.0;

  DqnModelInfo info;
  info.preset = c.preset;
  info.features = learn::feature_count(tr.features);
  info.hidden = c.hidden;
  info.heads = c.heads;
  info.train_n = c.n;
  info.train_episodes = tr.episode;
  info.train_seed = c.seed;
  info.settings = c;
  info.train_wall_s = sum.total_wall_s;
  info.final_loss = sum.final_loss;
  info.commit = AEOS_GIT_COMMIT;
  learn::save_model(c.output, tr.net, info);
  write_file_atomic(c.output + ".loss.csv", loss_csv(tr.log));
  std::filesystem::remove(ckpt);
  return sum;
}

}  // namespace aeos
