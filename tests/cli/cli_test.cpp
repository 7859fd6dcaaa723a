// The aeos binary as a user runs it: exit codes, messages, and no output left behind on errors.
#include <gtest/gtest.h>

#include "tests/support/run_aeos.hpp"
#include <sys/stat.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <algorithm>
#include <vector>

namespace {

namespace fs = std::filesystem;

using aeos::testing::RunResult;
RunResult run(const std::string& args) { return aeos::testing::run_aeos(args); }

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

class Cli : public ::testing::Test {
 protected:
  fs::path dir;
  void SetUp() override {
    dir = fs::temp_directory_path() / ("aeos_cli_" + std::to_string(::getpid()) + "_" +
                                       ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  void TearDown() override { fs::remove_all(dir); }
  std::string bad(const std::string& name) { return std::string(AEOS_SOURCE_DIR) + "/tests/data/bad/" + name; }
};

TEST_F(Cli, GenerateThenInspectTheDefaultScenario) {
  const fs::path out = dir / "inst.json";
  const RunResult g = run("generate --n 40 --seed 3 -o " + out.string());
  ASSERT_EQ(g.code, 0) << g.out;
  EXPECT_NE(g.out.find("N = 40"), std::string::npos);
  const RunResult i = run("inspect " + out.string());
  ASSERT_EQ(i.code, 0) << i.out;
  EXPECT_NE(i.out.find("windows       min"), std::string::npos);
  EXPECT_NE(i.out.find("f = 1 at"), std::string::npos);
  const RunResult j = run("inspect --json " + out.string());
  ASSERT_EQ(j.code, 0) << j.out;
  EXPECT_NE(j.out.find("\"n_targets\": 40"), std::string::npos);
  // Only the instance is left in the folder: no temporary files.
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator{}), 1);
}

TEST_F(Cli, SameSeedGivesByteIdenticalFiles) {
  ASSERT_EQ(run("generate --scenario " + std::string(AEOS_SOURCE_DIR) + "/scenarios/case2.json --n 50 --seed 9 -o " +
                (dir / "a.json").string()).code, 0);
  ASSERT_EQ(run("generate --scenario " + std::string(AEOS_SOURCE_DIR) + "/scenarios/case2.json --n 50 --seed 9 -o " +
                (dir / "b.json").string()).code, 0);
  EXPECT_EQ(slurp(dir / "a.json"), slurp(dir / "b.json"));
}

TEST_F(Cli, BadScenarioExitsTwoWithTheMessageAndWritesNothing) {
  const fs::path out = dir / "inst.json";
  const RunResult r = run("generate --scenario " + bad("p_clouds_1_5.json") + " -o " + out.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.out, "aeos: error: " + bad("p_clouds_1_5.json") +
                       ": key 'clouds.p_clouds': 1.5 is outside [0, 1] (fraction of cloudy cells)\n");
  EXPECT_FALSE(fs::exists(out));
  EXPECT_TRUE(fs::is_empty(dir));
}

TEST_F(Cli, BadFlagsExitTwo) {
  const fs::path out = dir / "inst.json";
  EXPECT_EQ(run("generate --n 0 -o " + out.string()).code, 2);
  EXPECT_EQ(run("generate --n abc -o " + out.string()).code, 2);
  EXPECT_EQ(run("generate --n 10").code, 2);  // -o is required
  EXPECT_EQ(run("frobnicate").code, 2);
  EXPECT_EQ(run("").code, 2);
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(Cli, UnwritableOutputExitsTwo) {
  const RunResult r = run("generate --n 5 -o " + (dir / "no/such/dir/inst.json").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("cannot write"), std::string::npos);
}

TEST_F(Cli, ExistingOutputSurvivesAFailedRun) {
  const fs::path out = dir / "inst.json";
  ASSERT_EQ(run("generate --n 5 -o " + out.string()).code, 0);
  const std::string before = slurp(out);
  EXPECT_EQ(run("generate --scenario " + bad("truncated.json") + " -o " + out.string()).code, 2);
  EXPECT_EQ(slurp(out), before);
}

TEST_F(Cli, InspectRefusesBrokenInstances) {
  const fs::path out = dir / "inst.json";
  ASSERT_EQ(run("generate --n 5 -o " + out.string()).code, 0);
  const std::string text = slurp(out);
  std::ofstream(dir / "cut.json") << text.substr(0, text.size() / 3);
  const RunResult r = run("inspect " + (dir / "cut.json").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("cut.json: not valid JSON: parse error"), std::string::npos) << r.out;
  const RunResult s = run("inspect " + std::string(AEOS_SOURCE_DIR) + "/scenarios/default.json");
  EXPECT_EQ(s.code, 2);
  EXPECT_NE(s.out.find("key 'format': 'aeos-scenario/1' is not a format this build reads"), std::string::npos)
      << s.out;
  EXPECT_EQ(run("inspect " + (dir / "missing.json").string()).code, 2);
}

TEST_F(Cli, HelpAndVersionExitZero) {
  EXPECT_EQ(run("--help").code, 0);
  EXPECT_EQ(run("generate --help").code, 0);
  EXPECT_EQ(run("--version").code, 0);
}

}  // namespace

namespace {

std::vector<std::string> rows_without_time(const fs::path& csv) {
  std::vector<std::string> rows;
  std::istringstream in(slurp(csv));
  std::string line;
  while (std::getline(in, line)) rows.push_back(line.substr(0, line.rfind(',')));  // drop time_s
  std::sort(rows.begin(), rows.end());
  return rows;
}

TEST_F(Cli, ScheduleWritesJsonAndCsvAndCheckAcceptsIt) {
  const std::string inst = (dir / "inst.json").string();
  ASSERT_EQ(run("generate --scenario " + std::string(AEOS_SOURCE_DIR) + "/scenarios/case4.json --n 60 --seed 2 -o " +
                inst).code, 0);
  for (const char* algo : {"max-resolution", "max-targets", "greedy", "exact"}) {
    const std::string out = (dir / (std::string(algo) + ".json")).string();
    const RunResult r = run("schedule " + inst + " --algo " + algo + " -o " + out + " --csv " + out + ".csv");
    ASSERT_EQ(r.code, 0) << r.out;
    EXPECT_NE(r.out.find("% of it"), std::string::npos) << r.out;
    EXPECT_NE(slurp(out).find("\"format\": \"aeos-schedule/1\""), std::string::npos);
    EXPECT_EQ(slurp(out + ".csv").rfind("index,target,node,t_s,roll_deg", 0), 0u);
    const RunResult c = run("check " + inst + " " + out);
    EXPECT_EQ(c.code, 0) << c.out;
    EXPECT_NE(c.out.find("feasible"), std::string::npos);
  }
}


TEST_F(Cli, ExactPastItsTimeLimitSaysHowFarItGotAndStillWritesAFeasibleSchedule) {
  // N = 600 takes exact well over 1 ms to prove (about 0.1 s here), so a 1 ms limit stops it.
  const std::string inst = (dir / "inst.json").string(), out = (dir / "exact.json").string();
  ASSERT_EQ(run("generate --n 600 --seed 3 -o " + inst).code, 0);
  const RunResult r = run("schedule " + inst + " --algo exact --time-limit 0.001 -o " + out);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("optimum not proven: exact stopped at its time limit (0.001 s) after "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("upper bound"), std::string::npos) << r.out;
  EXPECT_NE(slurp(out).find("\"proven_optimal\": false"), std::string::npos);
  EXPECT_EQ(run("check " + inst + " " + out).code, 0);
}
TEST_F(Cli, ScheduleAndCheckRefuseBadInput) {
  const std::string a = (dir / "a.json").string(), b = (dir / "b.json").string();
  ASSERT_EQ(run("generate --n 20 --seed 1 -o " + a).code, 0);
  ASSERT_EQ(run("generate --n 20 --seed 2 -o " + b).code, 0);
  const RunResult unknown = run("schedule " + a + " --algo dijkstra -o " + (dir / "s.json").string());
  EXPECT_EQ(unknown.code, 2);
  EXPECT_EQ(unknown.out,
            "aeos: error: unknown algorithm 'dijkstra' (known: max-resolution, max-targets, greedy, exact, dqn)\n");
  EXPECT_FALSE(fs::exists(dir / "s.json"));
  ASSERT_EQ(run("schedule " + a + " --algo exact -o " + (dir / "s.json").string()).code, 0);
  const RunResult other = run("check " + b + " " + (dir / "s.json").string());
  EXPECT_EQ(other.code, 2);
  EXPECT_NE(other.out.find("key 'instance.fingerprint': this schedule belongs to another instance"), std::string::npos)
      << other.out;
  // An instance file of a future format version.
  std::string text = slurp(a);
  text.replace(text.find("aeos-instance/1"), 15, "aeos-instance/2");
  std::ofstream(dir / "v2.json") << text;
  const RunResult v2 = run("schedule " + (dir / "v2.json").string() + " --algo greedy -o " + (dir / "t.json").string());
  EXPECT_EQ(v2.code, 2);
  EXPECT_NE(v2.out.find("'aeos-instance/2' is not a format this build reads"), std::string::npos) << v2.out;
  EXPECT_FALSE(fs::exists(dir / "t.json"));
  // A schedule whose capture was moved is caught by the independent check: exit 1.
  std::string s = slurp(dir / "s.json");
  const size_t p = s.find("\"t_s\": ") + 7;
  s.insert(p, "1");
  std::ofstream(dir / "moved.json") << s;
  const RunResult moved = run("check " + a + " " + (dir / "moved.json").string());
  EXPECT_EQ(moved.code, 1) << moved.out;
}

TEST_F(Cli, EvaluateRefusesBadOptions) {
  const std::string out = (dir / "ev").string();
  const RunResult shard = run("evaluate --instances 2 --shard 3/2 -o " + out);
  EXPECT_EQ(shard.code, 2);
  EXPECT_EQ(shard.out, "aeos: error: --shard 3/2: expected K/M with 1 <= K <= M\n");
  const RunResult algo = run("evaluate --instances 2 --algos greedy,magic -o " + out);
  EXPECT_EQ(algo.code, 2);
  EXPECT_NE(algo.out.find("--algos: unknown algorithm 'magic'"), std::string::npos);
  EXPECT_EQ(run("evaluate --instances 2 --cases 5 -o " + out).code, 2);
  EXPECT_FALSE(fs::exists(out));
  std::ofstream(dir / "file") << "x";
  const RunResult unwritable = run("evaluate --instances 2 -o " + (dir / "file" / "sub").string());
  EXPECT_EQ(unwritable.code, 2);
  EXPECT_NE(unwritable.out.find("cannot create the output folder"), std::string::npos) << unwritable.out;
}

TEST_F(Cli, EvaluateResumesAfterSigkillWithoutLosingOrDoublingInstances) {
  const std::string args = "evaluate --cases 2,4 --sizes 100 --instances 150 --algos max-resolution,greedy,exact ";
  const fs::path whole = dir / "whole", cut = dir / "cut";
  ASSERT_EQ(run(args + "-o " + whole.string()).code, 0);
  // Start the same run, kill it hard mid-way, then resume it.
  // Kill it as soon as ten instances (30 rows) are journaled, whatever the machine's speed.
  const std::string csv = (cut / "results.csv").string();
  const std::string cmd = std::string(AEOS_BINARY) + " " + args + "--threads 1 -o " + cut.string() +
                          " 2>/dev/null & pid=$!; for i in $(seq 1 2000); do "
                          "[ \"$(cat " + csv + " 2>/dev/null | wc -l)\" -gt 30 ] && break; sleep 0.01; done; "
                          "kill -9 $pid; wait $pid";
  ASSERT_NE(std::system(cmd.c_str()), -1);
  const size_t lines_after_kill = rows_without_time(cut / "results.csv").size();
  EXPECT_GT(lines_after_kill, 1u) << "the run was killed before it finished any instance";
  EXPECT_LT(lines_after_kill, 1u + 300u * 3u) << "the run finished before it was killed";
  const RunResult resumed = run(args + "-o " + cut.string());
  ASSERT_EQ(resumed.code, 0) << resumed.out;
  EXPECT_NE(resumed.out.find("resuming"), std::string::npos);
  EXPECT_EQ(rows_without_time(cut / "results.csv"), rows_without_time(whole / "results.csv"));
  EXPECT_TRUE(fs::exists(cut / "summary.md"));
  // Resuming with other options is refused.
  EXPECT_EQ(run("evaluate --cases 2 --sizes 100 --instances 150 -o " + cut.string()).code, 2);
}

TEST_F(Cli, ShardsMergeIntoTheSameResultsAsOneRun) {
  const std::string args = "evaluate --cases 1,3 --sizes 30,50 --instances 6 ";
  ASSERT_EQ(run(args + "-o " + (dir / "one").string()).code, 0);
  for (int k = 1; k <= 3; ++k)
    ASSERT_EQ(run(args + "--shard " + std::to_string(k) + "/3 -o " + (dir / "many").string()).code, 0);
  const RunResult m = run("evaluate --merge -o " + (dir / "many").string());
  ASSERT_EQ(m.code, 0) << m.out;
  EXPECT_EQ(rows_without_time(dir / "many" / "results.csv"), rows_without_time(dir / "one" / "results.csv"));
  // A missing shard is reported, not silently summarised.
  fs::remove(dir / "many" / "results-2-of-3.csv");
  const RunResult gap = run("evaluate --merge -o " + (dir / "many").string());
  EXPECT_EQ(gap.code, 2);
  EXPECT_NE(gap.out.find("instances are missing from the shards"), std::string::npos) << gap.out;
}

}  // namespace

namespace {

TEST_F(Cli, TrainWritesAModelThatScheduleUsesAndBadModelsAreRefused) {
  const std::string model = (dir / "m.pt").string();
  const RunResult t = run("train --n 8 --episodes 12 --checkpoint-every 5 --batch 16 -o " + model);
  ASSERT_EQ(t.code, 0) << t.out;
  EXPECT_NE(t.out.find("1 torch threads"), std::string::npos) << t.out;
  EXPECT_TRUE(fs::exists(model));
  EXPECT_FALSE(fs::exists(model + ".ckpt"));  // removed once the model is written
  EXPECT_EQ(slurp(model + ".loss.csv").rfind("episode,epsilon,steps,return,mean_loss", 0), 0u);
  const std::string inst = (dir / "inst.json").string();
  ASSERT_EQ(run("generate --n 30 --seed 4 -o " + inst).code, 0);
  const RunResult s = run("schedule " + inst + " --algo dqn --model " + model + " -o " + (dir / "s.json").string());
  ASSERT_EQ(s.code, 0) << s.out;
  EXPECT_NE(s.out.find("dqn: "), std::string::npos);
  EXPECT_EQ(run("check " + inst + " " + (dir / "s.json").string()).code, 0);
  // An instance file is no model.
  const RunResult bad = run("schedule " + inst + " --algo dqn --model " + inst + " -o " + (dir / "t.json").string());
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.out.find("not an AEOS model file"), std::string::npos) << bad.out;
  EXPECT_FALSE(fs::exists(dir / "t.json"));
  EXPECT_EQ(run("train --n 8 --episodes 0 -o " + model).code, 2);
  EXPECT_EQ(run("train --n 8 --preset fancy -o " + model).code, 2);
}

TEST_F(Cli, CompareSetsModelsSideBySideAndRefusesOtherGrids) {
  const std::string models = std::string(AEOS_SOURCE_DIR) + "/assets/models/";
  const std::string grid = "evaluate --cases 1 --sizes 6,8 --instances 2 --algos dqn,exact ";
  const fs::path a = dir / "dqn-n40", b = dir / "dqn-n60", other = dir / "other", plain = dir / "plain";
  ASSERT_EQ(run(grid + "--model " + models + "dqn-n40.pt -o " + a.string()).code, 0);
  ASSERT_EQ(run(grid + "--model " + models + "dqn-n60.pt -o " + b.string()).code, 0);
  const RunResult c = run("evaluate --compare " + a.string() + "," + b.string() + "/ -o " + (dir / "cmp").string());
  ASSERT_EQ(c.code, 0) << c.out;
  // 2 sizes x 2 instances: each model's dqn rows under its folder's name, exact once.
  const std::string rows = slurp(dir / "cmp" / "results.csv");
  auto count = [&](const std::string& key) {
    size_t k = 0;
    for (size_t at = rows.find(key); at != std::string::npos; at = rows.find(key, at + 1)) ++k;
    return k;
  };
  EXPECT_EQ(count(",dqn-n40,"), 4u);
  EXPECT_EQ(count(",dqn-n60,"), 4u);
  EXPECT_EQ(count(",exact,"), 4u);
  EXPECT_EQ(count(",dqn,"), 0u);
  EXPECT_NE(slurp(dir / "cmp" / "summary.md").find("| 1 | 8 | dqn-n60 |"), std::string::npos);
  EXPECT_TRUE(fs::exists(dir / "cmp" / "profit-case1.png"));
  // The dqn-n40 rows are that evaluation's dqn rows, relabelled.
  std::istringstream own(slurp(a / "results.csv"));
  int relabelled = 0;
  for (std::string line; std::getline(own, line);) {
    const size_t at = line.find(",dqn,");
    if (at == std::string::npos) continue;
    EXPECT_NE(rows.find(line.replace(at, 5, ",dqn-n40,")), std::string::npos) << line;
    ++relabelled;
  }
  EXPECT_EQ(relabelled, 4);

  ASSERT_EQ(run("evaluate --cases 1 --sizes 6 --instances 2 --algos dqn,exact -o " + other.string()).code, 0);
  const RunResult grids = run("evaluate --compare " + a.string() + "," + other.string() + " -o " + (dir / "x").string());
  EXPECT_EQ(grids.code, 2);
  EXPECT_NE(grids.out.find("other/config.json: its grid (cases, sizes, instances, time limit, slew power) differs"),
            std::string::npos) << grids.out;
  ASSERT_EQ(run("evaluate --cases 1 --sizes 6,8 --instances 2 --algos greedy,exact -o " + plain.string()).code, 0);
  const RunResult nodqn = run("evaluate --compare " + a.string() + "," + plain.string() + " -o " + (dir / "x").string());
  EXPECT_EQ(nodqn.code, 2);
  EXPECT_NE(nodqn.out.find("plain/config.json: this evaluation has no dqn rows to compare"), std::string::npos) << nodqn.out;
  const RunResult one = run("evaluate --compare " + a.string() + " -o " + (dir / "x").string());
  EXPECT_EQ(one.code, 2);
  EXPECT_NE(one.out.find("--compare: give at least two evaluation folders"), std::string::npos) << one.out;
  const RunResult twice = run("evaluate --compare " + a.string() + "," + a.string() + " -o " + (dir / "x").string());
  EXPECT_EQ(twice.code, 2);
  EXPECT_NE(twice.out.find("two folders are named 'dqn-n40'"), std::string::npos) << twice.out;
  EXPECT_FALSE(fs::exists(dir / "x"));
}

TEST_F(Cli, ShippedManifestMatchesTheShippedModelsAndADifferenceIsNamed) {
  const std::string models = std::string(AEOS_SOURCE_DIR) + "/assets/models";
  const RunResult ok = run("models --check " + models + "/manifest.json");
  ASSERT_EQ(ok.code, 0) << ok.out;
  EXPECT_NE(ok.out.find("each matching its file"), std::string::npos) << ok.out;
  // A manifest beside a copy of the N = 40 model, with its loss changed and its commit, and one
  // that is not valid.
  fs::copy_file(models + "/dqn-n40.pt", dir / "dqn-n40.pt");
  std::string text = slurp(models + "/manifest.json");
  const size_t at = text.find("\"final_loss\": ");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, text.find(',', at) - at, "\"final_loss\": 9.5");
  std::ofstream(dir / "manifest.json") << text.substr(0, text.find("\n    },") + 1) << "    }\n  ]\n}\n";
  const RunResult differ = run("models --check " + (dir / "manifest.json").string());
  EXPECT_EQ(differ.code, 1) << differ.out;
  EXPECT_NE(differ.out.find("dqn-n40.pt: 'final_loss' is 9.5 in the manifest but 0.248"), std::string::npos) << differ.out;
  std::ofstream(dir / "bad.json") << R"({"format": "aeos-models/2", "models": [{"file": "../x.pt"}]})";
  const RunResult bad = run("models --check " + (dir / "bad.json").string());
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.out.find("key 'models[0].file': '../x.pt' is not a plain file name"), std::string::npos) << bad.out;
}

}  // namespace
