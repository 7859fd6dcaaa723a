// Hostile input at the command line (docs/robustness.md): each class of bad input gets one
// sentence, exit code 2, no output file and nothing already written lost. Also determinism: the
// same command and seed give byte-identical files across runs and OpenMP thread counts.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tests/support/run_aeos.hpp"

namespace {

namespace fs = std::filesystem;
using aeos::testing::RunResult;

RunResult run(const std::string& args, const std::string& env = "") { return aeos::testing::run_aeos(args, env); }
bool run_shell_ok(const std::string& cmd) { return aeos::testing::run_shell(cmd).code == 0; }

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

class Robustness : public ::testing::Test {
 protected:
  fs::path dir;
  void SetUp() override {
    dir = fs::temp_directory_path() / ("aeos_robust_" + std::to_string(::getpid()) + "_" +
                                       ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  void TearDown() override { fs::remove_all(dir); }
  std::string p(const std::string& name) const { return (dir / name).string(); }
  size_t files() const {
    return static_cast<size_t>(std::distance(fs::directory_iterator(dir), fs::directory_iterator{}));
  }
};

// Regression (found while writing the bad-input table): CLI11 read "-1" as 2^64 - 1 and
// 18446744073709551616 as 2^64 - 1, so a typo silently gave another instance.
TEST_F(Robustness, SeedsOutsideUint64AreRefused) {
  const RunResult neg = run("generate --n 5 --seed -1 -o " + p("x.json"));
  EXPECT_EQ(neg.code, 2);
  EXPECT_EQ(neg.out,
            "--seed: Value -1 is not a seed (an integer in [0, 18446744073709551615])\n"
            "Run with --help for more information.\n");
  EXPECT_EQ(run("generate --n 5 --seed 18446744073709551616 -o " + p("x.json")).code, 2);
  EXPECT_EQ(run("generate --n 5 --seed 1e3 -o " + p("x.json")).code, 2);
  EXPECT_EQ(run("train --n 8 --episodes 2 --seed -2 -o " + p("m.pt")).code, 2);
  EXPECT_EQ(run("demo --no-video --seed -3 -o " + p("demo")).code, 2);
  EXPECT_EQ(files(), 0u);
  const RunResult max = run("generate --n 2 --seed 18446744073709551615 -o " + p("x.json"));
  EXPECT_EQ(max.code, 0) << max.out;
  EXPECT_NE(max.out.find("seed = 18446744073709551615"), std::string::npos) << max.out;
}

// Regression: NaN passed CLI::PositiveNumber (every comparison with NaN is false), so
// `schedule --time-limit nan` ran `exact` with no limit at all.
TEST_F(Robustness, NanAndInfiniteNumbersOnTheCommandLineAreRefused) {
  ASSERT_EQ(run("generate --n 5 -o " + p("i.json")).code, 0);
  const RunResult nan = run("schedule " + p("i.json") + " --algo exact --time-limit nan -o " + p("s.json"));
  EXPECT_EQ(nan.code, 2);
  EXPECT_EQ(nan.out, "--time-limit: Value nan is not a positive finite number\nRun with --help for more information.\n");
  EXPECT_EQ(run("schedule " + p("i.json") + " --algo exact --time-limit inf -o " + p("s.json")).code, 2);
  EXPECT_EQ(run("schedule " + p("i.json") + " --algo greedy --slew-power nan -o " + p("s.json")).code, 2);
  EXPECT_EQ(run("schedule " + p("i.json") + " --algo greedy --slew-power -1 -o " + p("s.json")).code, 2);
  EXPECT_FALSE(fs::exists(p("s.json")));
  const RunResult enan = run("evaluate --instances 1 --time-limit nan -o " + p("ev"));
  EXPECT_EQ(enan.code, 2);
  EXPECT_EQ(enan.out, "aeos: error: --time-limit: must be positive\n");
  EXPECT_EQ(run("evaluate --instances 1 --slew-power nan -o " + p("ev")).code, 2);
  EXPECT_FALSE(fs::exists(p("ev")));
}

// Regression: `render --slew-power nan` rendered (CLI::PositiveNumber lets NaN through), and a
// NaN --from reached the renderer as "need from <= to (got nan and 1623.79)".
TEST_F(Robustness, NanInRenderAndDemoOptionsIsRefusedBeforeAnythingIsWritten) {
  ASSERT_EQ(run("generate --n 5 -o " + p("i.json")).code, 0);
  ASSERT_EQ(run("schedule " + p("i.json") + " --algo greedy -o " + p("s.json")).code, 0);
  const std::string render = "render " + p("i.json") + " --schedule " + p("s.json") + " --out " + p("frames") + " ";
  for (const char* opt : {"--from nan", "--to inf", "--still nan", "--speed nan", "--speed -2", "--slew-power nan"}) {
    const RunResult r = run(render + opt);
    EXPECT_EQ(r.code, 2) << opt;
    const std::string name = std::string(opt).substr(0, std::string(opt).find(' '));
    EXPECT_EQ(r.out.rfind(name + ": Value ", 0), 0u) << opt << ": " << r.out;
  }
  EXPECT_EQ(run(render + "--from nan").out, "--from: Value nan is not a finite number\nRun with --help for more information.\n");
  EXPECT_FALSE(fs::exists(p("frames")));
  const RunResult demo = run("demo --speed nan -o " + p("demo"));
  EXPECT_EQ(demo.code, 2);
  EXPECT_EQ(demo.out, "--speed: Value nan is not a positive finite number\nRun with --help for more information.\n");
  EXPECT_FALSE(fs::exists(p("demo")));
}

// A read-only folder. Root writes through chmod, so as root the commands run as nobody
// (setpriv, util-linux); as anyone else they run as themselves.
TEST_F(Robustness, ReadOnlyFolderIsRefusedAndItsFilesAreKept) {
  std::string as_user;
  if (::geteuid() == 0) {
    if (!run_shell_ok("command -v setpriv")) GTEST_SKIP() << "root without setpriv";
    as_user = "setpriv --reuid=65534 --regid=65534 --clear-groups";
    // A checkout under a private home folder is out of nobody's reach: nothing to test then.
    if (!run_shell_ok(as_user + " " + std::string(AEOS_BINARY) + " --version"))
      GTEST_SKIP() << "nobody cannot run " << AEOS_BINARY;
  }
  const fs::path ro = dir / "ro";
  fs::create_directories(ro);
  std::ofstream(ro / "old.json") << "old";
  fs::permissions(dir, fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec |
                           fs::perms::others_read | fs::perms::others_exec);
  fs::permissions(ro, fs::perms::owner_read | fs::perms::owner_exec | fs::perms::group_read |
                          fs::perms::group_exec | fs::perms::others_read | fs::perms::others_exec);
  const RunResult gen = run("generate --n 5 -o " + (ro / "old.json").string(), as_user);
  EXPECT_EQ(gen.code, 2) << gen.out;
  EXPECT_EQ(gen.out, "aeos: error: " + (ro / "old.json").string() + ": cannot write (Permission denied)\n");
  const RunResult ev = run("evaluate --cases 1 --sizes 5 --instances 1 --algos greedy -o " + (ro / "ev").string(), as_user);
  EXPECT_EQ(ev.code, 2) << ev.out;
  EXPECT_NE(ev.out.find("Permission denied"), std::string::npos) << ev.out;
  const RunResult demo = run("demo --n 5 --no-video -o " + (ro / "demo").string(), as_user);
  EXPECT_EQ(demo.code, 2) << demo.out;
  EXPECT_NE(demo.out.find("Permission denied"), std::string::npos) << demo.out;
  // train checks before it trains (it used to fail at the end, on the model file).
  const RunResult train = run("train --n 8 --episodes 2000 -o " + (ro / "m.pt").string(), as_user);
  EXPECT_EQ(train.code, 2) << train.out;
  EXPECT_NE(train.out.find("aeos: error: " + (ro / "m.pt").string() + ": cannot write (Permission denied)"),
            std::string::npos) << train.out;
  EXPECT_EQ(train.out.find("episodes  "), std::string::npos) << train.out;  // no progress: nothing trained
  EXPECT_EQ(slurp(ro / "old.json"), "old");
  EXPECT_EQ(std::distance(fs::directory_iterator(ro), fs::directory_iterator{}), 1);
  fs::permissions(ro, fs::perms::owner_all);
}

// Regression: `evaluate --time-limit inf` ran, wrote "time_limit_s": null into config.json, and the
// same command could then never resume ("another configuration").
TEST_F(Robustness, InfiniteEvaluationTimeLimitIsRefusedBeforeAnythingIsWritten) {
  const RunResult r = run("evaluate --cases 1 --sizes 5 --instances 1 --time-limit inf -o " + p("ev"));
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.out, "aeos: error: --time-limit: must be a finite number of seconds\n");
  const RunResult w = run("evaluate --cases 1 --sizes 5 --instances 1 --slew-power inf -o " + p("ev"));
  EXPECT_EQ(w.code, 2);
  EXPECT_EQ(w.out, "aeos: error: --slew-power: must be a finite number of watts\n");
  EXPECT_FALSE(fs::exists(p("ev")));
}

TEST_F(Robustness, EmptyAndHugeNAreRefused) {
  const RunResult zero = run("generate --n 0 -o " + p("x.json"));
  EXPECT_EQ(zero.code, 2);
  EXPECT_EQ(zero.out, "--n: Value 0 not in range 1 to 100000\nRun with --help for more information.\n");
  const RunResult huge = run("generate --n 100001 -o " + p("x.json"));
  EXPECT_EQ(huge.code, 2);
  EXPECT_EQ(huge.out, "--n: Value 100001 not in range 1 to 100000\nRun with --help for more information.\n");
  EXPECT_EQ(run("generate --n 99999999999999999999 -o " + p("x.json")).code, 2);
  const RunResult sizes = run("evaluate --sizes 0 --instances 1 -o " + p("ev"));
  EXPECT_EQ(sizes.code, 2);
  EXPECT_EQ(sizes.out, "aeos: error: --sizes: 0 is outside [1, 5000]\n");
  EXPECT_EQ(files(), 0u);
}

TEST_F(Robustness, NonFiniteNumbersInFilesAreRefused) {
  ASSERT_EQ(run("generate --n 3 -o " + p("i.json")).code, 0);
  std::string text = slurp(p("i.json"));
  const size_t at = text.find("\"t_s\": ") + 7;
  text.replace(at, text.find(',', at) - at, "1e999");
  std::ofstream(p("inf.json")) << text;
  const RunResult r = run("inspect " + p("inf.json"));
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.out, "aeos: error: " + p("inf.json") + ": not valid JSON: number overflow parsing '1e999'\n");
}

TEST_F(Robustness, UnknownScheduleVersionIsRefused) {
  ASSERT_EQ(run("generate --n 3 -o " + p("i.json")).code, 0);
  ASSERT_EQ(run("schedule " + p("i.json") + " --algo greedy -o " + p("s.json")).code, 0);
  std::string text = slurp(p("s.json"));
  text.replace(text.find("aeos-schedule/1"), 15, "aeos-schedule/7");
  std::ofstream(p("v7.json")) << text;
  const RunResult r = run("check " + p("i.json") + " " + p("v7.json"));
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.out, "aeos: error: " + p("v7.json") +
                       ": key 'format': 'aeos-schedule/7' is not a format this build reads (expected "
                       "'aeos-schedule/1')\n");
}

TEST_F(Robustness, TruncatedEmptyAndMissingModelFilesAreRefused) {
  ASSERT_EQ(run("generate --n 5 -o " + p("i.json")).code, 0);
  const std::string shipped = slurp(std::string(AEOS_SOURCE_DIR) + "/assets/models/dqn-n40.pt");
  ASSERT_GT(shipped.size(), 5000u);
  std::ofstream(p("cut.pt"), std::ios::binary) << shipped.substr(0, 5000);
  std::ofstream(p("empty.pt"), std::ios::binary) << "";
  const RunResult cut = run("schedule " + p("i.json") + " --algo dqn --model " + p("cut.pt") + " -o " + p("s.json"));
  EXPECT_EQ(cut.code, 2);
  EXPECT_EQ(cut.out, "aeos: error: " + p("cut.pt") +
                         ": not an AEOS model file (torch cannot read it: PytorchStreamReader failed reading zip "
                         "archive: failed finding central directory)\n");
  const RunResult empty =
      run("schedule " + p("i.json") + " --algo dqn --model " + p("empty.pt") + " -o " + p("s.json"));
  EXPECT_EQ(empty.code, 2);
  EXPECT_NE(empty.out.find("not an AEOS model file"), std::string::npos) << empty.out;
  const RunResult missing =
      run("schedule " + p("i.json") + " --algo dqn --model " + p("none.pt") + " -o " + p("s.json"));
  EXPECT_EQ(missing.code, 2);
  EXPECT_EQ(missing.out, "aeos: error: " + p("none.pt") + ": no such model file\n");
  EXPECT_FALSE(fs::exists(p("s.json")));
}

// A full disk, simulated with a 4 KiB file-size limit (RLIMIT_FSIZE; SIGXFSZ ignored so write(2)
// fails with EFBIG): the write fails, the temporary file is removed, and the old file survives.
TEST_F(Robustness, FullDiskLeavesNoPartialFileAndKeepsTheOldOne) {
  ASSERT_EQ(run("generate --n 2 -o " + p("i.json")).code, 0);
  const std::string before = slurp(p("i.json"));
  const std::string cmd = "ulimit -f 4; trap '' XFSZ; " + std::string(AEOS_BINARY) + " generate --n 200 -o " +
                          p("i.json") + " 2>&1";
  FILE* f = popen(("sh -c \"" + cmd + "\"").c_str(), "r");
  ASSERT_NE(f, nullptr);
  std::string out;
  char buf[512];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, f)) > 0) out.append(buf, n);
  const int status = pclose(f);
  EXPECT_EQ(WEXITSTATUS(status), 2) << out;
  EXPECT_EQ(out, "aeos: error: " + p("i.json") + ": write failed (File too large)\n");
  EXPECT_EQ(slurp(p("i.json")), before);
  EXPECT_EQ(files(), 1u);  // no i.json.tmp.<pid> left
}

// A real full file system: a 64 KiB tmpfs (needs mount rights, so root in a VM or container that
// allows it; skipped elsewhere, where the ulimit test above stands in).
TEST_F(Robustness, RealFullFileSystemLeavesNoPartialFileAndKeepsTheOldOne) {
  const fs::path small = dir / "small";
  fs::create_directories(small);
  if (!run_shell_ok("mount -t tmpfs -o size=64k tmpfs " + small.string())) GTEST_SKIP() << "cannot mount a tmpfs here";
  const RunResult first = run("generate --n 2 -o " + (small / "i.json").string());  // no ASSERT: umount below
  const std::string before = slurp(small / "i.json");
  const RunResult gen = run("generate --n 300 -o " + (small / "i.json").string());
  const RunResult sch = run("schedule " + (small / "i.json").string() + " --algo greedy --csv " +
                            (small / "s.csv").string() + " -o " + (small / "s.json").string());
  std::ofstream(small / "fill") << std::string(60 * 1024, 'x');  // leave less than the schedule needs
  const RunResult full = run("schedule " + (small / "i.json").string() + " --algo greedy -o " + (small / "s2.json").string());
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(small)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  const std::string kept = slurp(small / "i.json");
  run_shell_ok("umount " + small.string());
  ASSERT_EQ(first.code, 0) << first.out;
  EXPECT_EQ(gen.code, 2) << gen.out;
  EXPECT_EQ(gen.out, "aeos: error: " + (small / "i.json").string() + ": write failed (No space left on device)\n");
  EXPECT_EQ(kept, before);
  EXPECT_EQ(sch.code, 0) << sch.out;  // the small instance still schedules into the space left
  EXPECT_EQ(full.code, 2) << full.out;
  EXPECT_NE(full.out.find("s2.json: write failed (No space left on device)"), std::string::npos) << full.out;
  EXPECT_EQ(names, (std::vector<std::string>{"fill", "i.json", "s.csv", "s.json"}));  // no temporary left
}

TEST_F(Robustness, OutputPathThatIsAFolderIsRefused) {
  fs::create_directories(dir / "out.json");
  const RunResult r = run("generate --n 3 -o " + p("out.json"));
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.out, "aeos: error: " + p("out.json") + ": cannot replace (Is a directory)\n");
  EXPECT_EQ(files(), 1u);
  EXPECT_TRUE(fs::is_empty(dir / "out.json"));
}

// Determinism: generate, schedule (every algorithm, the learned one with the shipped model included)
// and evaluate give the same bytes across runs and OMP_NUM_THREADS / --threads 1 and 2. The only field allowed to differ is a
// wall-clock time: solver.wall_s in schedule files and time_s in evaluation rows.
std::string without_wall_time(std::string s) {
  const std::string key = "\"wall_s\": ";
  for (size_t at = s.find(key); at != std::string::npos; at = s.find(key, at + 1)) {
    const size_t end = s.find_first_of(",\n}", at + key.size());
    s.replace(at + key.size(), end - at - key.size(), "T");
  }
  return s;
}

std::string csv_without_time(const std::string& text) {
  std::vector<std::string> rows;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) rows.push_back(line.substr(0, line.rfind(',')));
  return [&] {
    std::string out;
    for (const auto& r : rows) out += r + "\n";
    return out;
  }();
}

TEST_F(Robustness, SameCommandAndSeedGiveIdenticalFilesAcrossRunsAndThreadCounts) {
  const std::string scen = std::string(AEOS_SOURCE_DIR) + "/scenarios/case3.json";
  for (const char* t : {"1", "2"}) {
    for (const char* rep : {"a", "b"}) {
      const std::string tag = std::string(t) + rep;
      const std::string env = std::string("OMP_NUM_THREADS=") + t;
      ASSERT_EQ(run("generate --scenario " + scen + " --n 60 --seed 11 -o " + p("i" + tag + ".json"), env).code, 0);
      for (const char* algo : {"max-resolution", "max-targets", "greedy", "exact", "dqn"}) {
        const RunResult s = run("schedule " + p("i" + tag + ".json") + " --algo " + algo + " -o " +
                                    p(std::string(algo) + tag + ".json") + " --csv " + p(std::string(algo) + tag + ".csv"),
                                env);
        ASSERT_EQ(s.code, 0) << s.out;
      }
      const RunResult e = run("evaluate --cases 1,4 --sizes 20 --instances 4 --algos greedy,exact,dqn --threads " +
                                  std::string(t) + " -o " + p("ev" + tag),
                              env);
      ASSERT_EQ(e.code, 0) << e.out;
    }
  }
  const std::string inst = slurp(p("i1a.json"));
  ASSERT_FALSE(inst.empty());
  for (const char* tag : {"1b", "2a", "2b"}) {
    EXPECT_EQ(slurp(p(std::string("i") + tag + ".json")), inst) << tag;
    for (const char* algo : {"max-resolution", "max-targets", "greedy", "exact", "dqn"}) {
      const std::string a = std::string(algo);
      EXPECT_EQ(without_wall_time(slurp(p(a + tag + ".json"))), without_wall_time(slurp(p(a + "1a.json"))))
          << a << " " << tag;
      EXPECT_EQ(slurp(p(a + tag + ".csv")), slurp(p(a + "1a.csv"))) << a << " " << tag;
    }
    // Rows are journaled in completion order, which depends on the threads; compare them sorted.
    auto sorted_rows = [&](const std::string& t) {
      std::istringstream in(csv_without_time(slurp(dir / ("ev" + t) / "results.csv")));
      std::vector<std::string> rows;
      std::string line;
      while (std::getline(in, line)) rows.push_back(line);
      std::sort(rows.begin(), rows.end());
      return rows;
    };
    EXPECT_EQ(sorted_rows(tag), sorted_rows("1a")) << tag;
  }
}

}  // namespace

namespace {

// Crash-safe training: `aeos train` killed with SIGKILL right after its first checkpoint, then run
// again with --resume, ends with the same loss log (wall_s aside) and a model that schedules an
// instance exactly as the model of an uninterrupted run does.
TEST_F(Robustness, TrainKilledWithSigkillResumesToTheSameModel) {
  const std::string args = "train --n 8 --episodes 300 --checkpoint-every 10 --batch 16 ";
  ASSERT_EQ(run(args + "-o " + p("whole.pt")).code, 0);
  const std::string cut = p("cut.pt");
  const std::string cmd = std::string(AEOS_BINARY) + " " + args + "-o " + cut +
                          " >/dev/null 2>&1 & pid=$!; for i in $(seq 1 3000); do [ -f " + cut +
                          ".ckpt ] && break; sleep 0.01; done; kill -9 $pid; wait $pid";
  ASSERT_NE(std::system(cmd.c_str()), -1);
  ASSERT_TRUE(fs::exists(cut + ".ckpt")) << "killed before the first checkpoint";
  ASSERT_FALSE(fs::exists(cut)) << "the run finished before it was killed";
  const RunResult resumed = run(args + "-o " + cut + " --resume");
  ASSERT_EQ(resumed.code, 0) << resumed.out;
  EXPECT_NE(resumed.out.find("resumed at episode"), std::string::npos) << resumed.out;
  EXPECT_EQ(csv_without_time(slurp(cut + ".loss.csv")), csv_without_time(slurp(p("whole.pt.loss.csv"))));
  ASSERT_EQ(run("generate --n 30 --seed 5 -o " + p("i.json")).code, 0);
  for (const char* m : {"whole", "cut"})
    ASSERT_EQ(run("schedule " + p("i.json") + " --algo dqn --model " + p(std::string(m) + ".pt") + " -o " +
                  p(std::string(m) + ".json")).code, 0);
  EXPECT_EQ(without_wall_time(slurp(p("cut.json"))), without_wall_time(slurp(p("whole.json"))));
}

}  // namespace

namespace {

// Regression: `aeos evaluate --merge` (and a resume) counted every complete task of the journal,
// including tasks of another configuration, so a shard file replaced by another evaluation's rows
// could hide a missing instance and be summarised.
TEST_F(Robustness, MergeCountsOnlyTheTasksOfItsConfiguration) {
  const std::string args = "evaluate --sizes 10 --instances 2 --algos greedy,exact ";
  ASSERT_EQ(run(args + "--cases 1 --shard 1/2 -o " + p("many")).code, 0);
  ASSERT_EQ(run(args + "--cases 1 --shard 2/2 -o " + p("many")).code, 0);
  ASSERT_EQ(run(args + "--cases 4 -o " + p("other")).code, 0);
  // Shard 2's file now holds one complete task of the case-4 evaluation instead of its own.
  std::istringstream in(slurp(dir / "other" / "results.csv"));
  std::string header, first, line, text;
  std::getline(in, header);
  text = header + "\n";
  while (std::getline(in, line)) {
    const std::string task = line.substr(0, line.find(',', line.find(',', line.find(',') + 1) + 1));
    if (first.empty()) first = task;
    if (task == first) text += line + "\n";
  }
  std::ofstream(dir / "many" / "results-2-of-2.csv") << text;
  const RunResult m = run("evaluate --merge -o " + p("many"));
  EXPECT_EQ(m.code, 2) << m.out;
  EXPECT_NE(m.out.find("1 of 2 instances are missing from the shards"), std::string::npos) << m.out;
  EXPECT_FALSE(fs::exists(dir / "many" / "summary.md"));
}

}  // namespace
