// The learned scheduler: the GAT layer against a hand computation, action masking, model files,
// and a short training run that must beat the untrained network (fixed seeds).
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/io/errors.hpp"
#include "core/learn/batch.hpp"
#include "core/learn/dqn.hpp"
#include "core/learn/model_file.hpp"
#include "core/learn/network.hpp"
#include "core/schedule/check.hpp"
#include "core/schedule/environment.hpp"
#include "core/scenario/scenario_json.hpp"

namespace aeos {
namespace {

namespace fs = std::filesystem;

TEST(Gat, MatchesAHandComputedAttentionOnThreeNodes) {
  // Node 0 attends to {0, 1, 2}, node 1 to {1, 2}, node 2 to itself.
  const float x[3][2] = {{1.0f, 0.0f}, {0.0f, 1.0f}, {1.0f, 1.0f}};
  const float w[2][2] = {{0.5f, -1.0f}, {2.0f, 0.25f}};  // out = W x
  const float a_src[2] = {1.0f, -0.5f}, a_dst[2] = {0.3f, 0.8f};
  const bool adj[3][3] = {{true, true, true}, {false, true, true}, {false, false, true}};

  learn::GatLayer gat(2, 2, 1, true);
  {
    torch::NoGradGuard g;
    gat->W->weight.copy_(torch::tensor({w[0][0], w[0][1], w[1][0], w[1][1]}).view({2, 2}));
    gat->a_src.copy_(torch::tensor({a_src[0], a_src[1]}).view({1, 2}));
    gat->a_dst.copy_(torch::tensor({a_dst[0], a_dst[1]}).view({1, 2}));
  }
  std::vector<float> xs, bias;
  for (auto& r : x) xs.insert(xs.end(), {r[0], r[1]});
  for (auto& r : adj)
    for (bool b : r) bias.push_back(b ? 0.0f : -1e9f);
  const torch::Tensor out = gat->forward(torch::tensor(xs).view({1, 3, 2}), torch::tensor(bias).view({1, 1, 3, 3}));

  // By hand: Wh_i = W x_i; e_ij = LeakyReLU_0.2(a_src . Wh_i + a_dst . Wh_j); softmax over j; sum.
  float wh[3][2];
  for (int i = 0; i < 3; ++i)
    for (int o = 0; o < 2; ++o) wh[i][o] = w[o][0] * x[i][0] + w[o][1] * x[i][1];
  for (int i = 0; i < 3; ++i) {
    double e[3], z = 0.0;
    for (int j = 0; j < 3; ++j) {
      const double s = a_src[0] * wh[i][0] + a_src[1] * wh[i][1] + a_dst[0] * wh[j][0] + a_dst[1] * wh[j][1];
      e[j] = adj[i][j] ? std::exp(s > 0 ? s : 0.2 * s) : 0.0;
      z += e[j];
    }
    for (int o = 0; o < 2; ++o) {
      double v = 0.0;
      for (int j = 0; j < 3; ++j) v += e[j] / z * wh[j][o];
      EXPECT_NEAR(out[0][i][o].item<float>(), v, 1e-5) << i << " " << o;
    }
  }
  // Node 2 only sees itself: its output is its own transformed features.
  EXPECT_NEAR(out[0][2][0].item<float>(), wh[2][0], 1e-6);
}

TEST(Gat, PaddingDoesNotChangeTheRealNodes) {
  torch::manual_seed(3);
  learn::QNetwork net(learn::NetConfig{});
  const Instance inst = generate_instance(case_scenario(1), 12, 4);
  const SchedulingGraph g(inst);
  Environment env(g);
  learn::StateView small{&g, -1, env.available()};
  env.step(env.available()[3]);
  learn::StateView smaller{&g, env.last(), env.available()};
  torch::NoGradGuard ng;
  const learn::Batch alone = learn::make_batch({&smaller}, learn::FeatureSet::kPaper);
  const learn::Batch both = learn::make_batch({&small, &smaller}, learn::FeatureSet::kPaper);
  const torch::Tensor qa = net->forward(alone.x, alone.bias)[0];
  const torch::Tensor qb = net->forward(both.x, both.bias)[1].slice(0, 0, qa.size(0));
  EXPECT_TRUE(torch::allclose(qa, qb, 1e-5, 1e-6));
}

TEST(Gat, AttentionInRowBlocksEqualsTheDenseForward) {
  // The large-N inference path (issue 7) must be the dense network, reordered: uneven blocks,
  // two heads so the concatenation and the mean are both exercised, after one step so the state
  // has a real last node.
  torch::manual_seed(5);
  learn::QNetwork net(learn::NetConfig{3, 8, 2});
  const Instance inst = generate_instance(case_scenario(1), 60, 9);
  const SchedulingGraph g(inst);
  Environment env(g);
  env.step(env.available()[2]);
  const learn::StateView s{&g, env.last(), env.available()};
  ASSERT_GT(s.available.size(), 40u);
  torch::NoGradGuard ng;
  const learn::Batch b = learn::make_batch({&s}, learn::FeatureSet::kPaper);
  const learn::Batch nb = learn::make_batch({&s}, learn::FeatureSet::kPaper, false);
  EXPECT_FALSE(nb.bias.defined());
  ASSERT_TRUE(torch::equal(b.x, nb.x));
  const torch::Tensor dense = net->forward(b.x, b.bias);
  const torch::Tensor rows =
      net->forward_rows(nb.x, [&](int64_t r0, int64_t r1) { return learn::make_bias_rows(s, r0, r1); }, 17);
  ASSERT_EQ(rows.sizes(), dense.sizes());
  EXPECT_TRUE(torch::allclose(rows, dense, 1e-5, 1e-6)) << (rows - dense).abs().max().item<float>();
  // And the bias rows are the dense bias's rows.
  EXPECT_TRUE(torch::equal(learn::make_bias_rows(s, 5, 30), b.bias.slice(2, 5, 30)));
}

class ModelFiles : public ::testing::Test {
 protected:
  fs::path dir = fs::temp_directory_path() / ("aeos_learn_" + std::to_string(::getpid()));
  void SetUp() override { fs::create_directories(dir); }
  void TearDown() override { fs::remove_all(dir); }
  std::string error_of(const std::string& path) {
    try {
      DqnPolicy::load(path);
    } catch (const InputError& e) {
      return e.what();
    }
    return "<no error>";
  }
  std::string trained(int n, int episodes, double lr, uint64_t seed, const std::string& name) {
    TrainConfig c;
    c.n = n;
    c.episodes = episodes;
    c.seed = seed;
    c.learning_rate = lr;
    c.epsilon_decay = 0.99;
    c.batch_size = 32;
    c.replay_capacity = 2000;
    c.output = (dir / name).string();
    train_dqn(c, nullptr);
    return c.output;
  }
};

TEST_F(ModelFiles, UntrainedPolicyOnlyTakesAvailableNodes) {
  const std::string path = trained(10, 1, 1e-3, 5, "untrained.pt");
  const auto policy = DqnPolicy::load(path);
  EXPECT_EQ(policy->info().preset, "paper");
  EXPECT_EQ(policy->info().features, 3);
  for (int c = 1; c <= 4; ++c)
    for (uint64_t seed = 1; seed <= 5; ++seed) {
      const Instance inst = generate_instance(case_scenario(c), 30, seed);
      const SchedulingGraph g(inst);
      const Schedule s = policy->schedule(g);
      EXPECT_TRUE(check_schedule(inst, s).empty());
      EXPECT_FALSE(s.observations.empty());
    }
}

TEST_F(ModelFiles, BadModelFilesAreRefusedWithTheirReason) {
  const std::string good = trained(10, 1, 1e-3, 5, "good.pt");
  EXPECT_EQ(error_of((dir / "none.pt").string()), (dir / "none.pt").string() + ": no such model file");
  std::ofstream(dir / "foreign.pt") << "{\"format\": \"aeos-instance/1\"}";
  EXPECT_EQ(error_of((dir / "foreign.pt").string()).rfind((dir / "foreign.pt").string() +
                                                              ": not an AEOS model file (torch cannot read it", 0),
            0u);
  std::string bytes;
  {
    std::ifstream in(good, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  std::ofstream(dir / "cut.pt", std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  EXPECT_NE(error_of((dir / "cut.pt").string()).find(": not an AEOS model file"), std::string::npos);
  // A torch archive without our metadata, and one whose weights do not fit its metadata.
  {
    learn::QNetwork net(learn::NetConfig{});
    torch::serialize::OutputArchive a;
    net->save(a);
    a.save_to((dir / "bare.pt").string());
  }
  EXPECT_EQ(error_of((dir / "bare.pt").string()),
            (dir / "bare.pt").string() + ": not an AEOS model file (it has no aeos_meta record)");
  {
    learn::QNetwork wide(learn::NetConfig{3, 64, 1});
    DqnModelInfo info;
    info.preset = "paper", info.features = 3, info.hidden = 32, info.heads = 1, info.train_n = 10;
    learn::save_model((dir / "mismatch.pt").string(), wide, info);
  }
  EXPECT_NE(error_of((dir / "mismatch.pt").string())
                .find("the weights do not match the architecture its metadata declares"),
            std::string::npos);
  {
    learn::QNetwork net(learn::NetConfig{5, 32, 1});
    DqnModelInfo info;
    info.preset = "paper", info.features = 5, info.hidden = 32, info.heads = 1;
    learn::save_model((dir / "features.pt").string(), net, info);
  }
  EXPECT_EQ(error_of((dir / "features.pt").string()),
            (dir / "features.pt").string() + " (aeos_meta): key 'features': 5 node features, but preset 'paper' uses 3");
}

// A training log without its last column (the wall time).
std::string log_without_time(const std::string& csv) {
  std::ifstream in(csv);
  std::string line, out;
  while (std::getline(in, line)) out += line.substr(0, line.rfind(',')) + "\n";
  return out;
}

// A training run small enough for a unit test: 8 targets, fast exploration decay, batch 16.
TrainConfig tiny_training(int episodes, uint64_t seed) {
  TrainConfig c;
  c.n = 8;
  c.episodes = episodes;
  c.seed = seed;
  c.learning_rate = 1e-3;
  c.epsilon_decay = 0.95;
  c.batch_size = 16;
  return c;
}

TEST_F(ModelFiles, AnInterruptedRunResumedFromItsCheckpointEndsWhereAnUninterruptedOneEnds) {
  TrainConfig c = tiny_training(40, 21);
  c.replay_capacity = 200;  // small, so the ring buffer wraps before the interruption
  c.checkpoint_every = 10;
  c.output = (dir / "whole.pt").string();
  train_dqn(c, nullptr);

  TrainConfig cut = c;
  cut.output = (dir / "cut.pt").string();
  struct Interrupted {};
  EXPECT_THROW(train_dqn(cut, [](const EpisodeLog& e) {
                 if (e.episode == 25) throw Interrupted{};  // dies between checkpoints 20 and 30
               }),
               Interrupted);
  ASSERT_TRUE(fs::exists(cut.output + ".ckpt"));
  ASSERT_FALSE(fs::exists(cut.output));
  cut.resume = true;
  const TrainSummary resumed = train_dqn(cut, nullptr);
  EXPECT_EQ(resumed.resumed_from_episode, 20);
  EXPECT_EQ(resumed.episodes, 40);

  // Same log (but for wall times) and the same greedy schedules.
  EXPECT_EQ(log_without_time(cut.output + ".loss.csv"), log_without_time(c.output + ".loss.csv"));
  const auto a = DqnPolicy::load(c.output), b = DqnPolicy::load(cut.output);
  for (uint64_t seed = 0; seed < 10; ++seed) {
    const Instance inst = generate_instance(case_scenario(2), 20, (uint64_t{1} << 62) + seed);
    const SchedulingGraph g(inst);
    EXPECT_EQ(a->schedule(g).observations, b->schedule(g).observations);
  }
}

TEST_F(ModelFiles, TwoThreadsTrainToExactlyTheSameNumbersAsOne) {
  TrainConfig c = tiny_training(30, 5);
  c.replay_capacity = 300;
  c.output = (dir / "one.pt").string();
  train_dqn(c, nullptr);
  TrainConfig two = c;
  two.threads = 2;
  two.output = (dir / "two.pt").string();
  EXPECT_EQ(train_dqn(two, nullptr).threads, 2);
  EXPECT_EQ(log_without_time(two.output + ".loss.csv"), log_without_time(c.output + ".loss.csv"));
}

TEST_F(ModelFiles, ShortTrainingBeatsTheUntrainedNetwork) {
  // Tiny family: 8 targets, case 1. Same init seed; one model barely trained, one 250 episodes.
  const auto before = DqnPolicy::load(trained(8, 1, 2e-3, 11, "before.pt"));
  const auto after = DqnPolicy::load(trained(8, 250, 2e-3, 11, "after.pt"));
  double r_before = 0.0, r_after = 0.0;
  for (uint64_t seed = 0; seed < 60; ++seed) {
    const Instance inst = generate_instance(case_scenario(1), 8, (uint64_t{1} << 62) + seed);  // unseen
    const SchedulingGraph g(inst);
    for (auto [policy, sum] : {std::pair{before.get(), &r_before}, std::pair{after.get(), &r_after}}) {
      const Schedule s = policy->schedule(g);
      for (const Observation& o : s.observations) *sum += o.node.profit > 0 ? o.node.profit : -0.1;
    }
  }
  std::printf("mean return over 60 unseen instances: untrained %.3f, trained %.3f\n", r_before / 60, r_after / 60);
  EXPECT_GT(r_after, r_before * 1.15 + 1.0) << "before " << r_before << " after " << r_after;
}

}  // namespace
}  // namespace aeos
