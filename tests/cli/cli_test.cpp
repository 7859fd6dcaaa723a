// The aeos binary as a user runs it: exit codes, messages, and no output left behind on errors.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace {

namespace fs = std::filesystem;

struct RunResult {
  int code;
  std::string out;  // stdout and stderr together
};

RunResult run(const std::string& args) {
  const std::string cmd = std::string(AEOS_BINARY) + " " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  const int status = pclose(p);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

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
