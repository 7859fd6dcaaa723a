// `aeos render` and `aeos demo` as a user runs them: frame counts, both GL providers, a missing
// ffmpeg, bad input (exit 2, nothing written).
#include <gtest/gtest.h>

#include "tests/support/run_aeos.hpp"
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>

#include "render/frame_writer.hpp"

namespace {

namespace fs = std::filesystem;

using aeos::testing::RunResult;
RunResult run(const std::string& args, const std::string& env = "") { return aeos::testing::run_aeos(args, env); }

int count_files(const fs::path& d, const std::string& prefix) {
  int n = 0;
  if (!fs::exists(d)) return 0;
  for (const auto& e : fs::directory_iterator(d)) n += e.path().filename().string().rfind(prefix, 0) == 0;
  return n;
}

class RenderCli : public ::testing::Test {
 protected:
  static fs::path dir;
  static void SetUpTestSuite() {
    dir = fs::temp_directory_path() / ("aeos_render_cli_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    ASSERT_EQ(run("generate --n 20 --seed 5 -o " + (dir / "inst.json").string()).code, 0);
    ASSERT_EQ(run("schedule " + (dir / "inst.json").string() + " --algo greedy -o " + (dir / "s.json").string()).code, 0);
  }
  static void TearDownTestSuite() { fs::remove_all(dir); }
  std::string base() const { return "render " + (dir / "inst.json").string() + " --schedule " + (dir / "s.json").string(); }
};
fs::path RenderCli::dir;

TEST_F(RenderCli, WritesExactlyTheExpectedFrames) {
  const fs::path out = dir / "frames";
  const RunResult r = run(base() + " --out " + out.string() + " --size 320x180 --fps 2 --speed 5 --from 100 --to 110");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_EQ(count_files(out, "frame-"), 5);
  EXPECT_EQ(count_files(out, ".frames-tmp"), 0);
  EXPECT_TRUE(fs::exists(out / "frame-000004.png"));
  EXPECT_EQ(aeos::render::read_png((out / "frame-000000.png").string()).width, 320);
}

TEST_F(RenderCli, BothGlProvidersGiveTheSameStill) {
  for (const char* gl : {"osmesa", "egl"}) {
    const RunResult r = run(base() + " --still 500 --size 320x180 --gl " + gl + " --out " + (dir / gl).string());
    ASSERT_EQ(r.code, 0) << gl << ": " << r.out;
  }
  const auto a = aeos::render::read_png((dir / "osmesa" / "still.png").string());
  const auto b = aeos::render::read_png((dir / "egl" / "still.png").string());
  ASSERT_EQ(a.rgba.size(), b.rgba.size());
  long differ = 0;
  for (size_t i = 0; i < a.rgba.size(); ++i) differ += std::abs(a.rgba[i] - b.rgba[i]) > 16;
  EXPECT_LT(differ, static_cast<long>(a.rgba.size() / 200));
}

TEST_F(RenderCli, Mp4WhenFfmpegIsThere) {
  if (!aeos::render::find_ffmpeg()) GTEST_SKIP() << "ffmpeg not installed";
  const fs::path mp4 = dir / "v.mp4";
  const RunResult r = run(base() + " --mp4 " + mp4.string() + " --size 320x180 --fps 5 --speed 20 --from 0 --to 20");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_GT(fs::file_size(mp4), 1000u);
  EXPECT_EQ(count_files(dir, "v.mp4.tmp"), 0);
}

TEST_F(RenderCli, MissingFfmpegIsAClearErrorAndWritesNothing) {
  const fs::path empty = dir / "empty-bin";
  fs::create_directories(empty);
  const fs::path out = dir / "noffmpeg";
  const RunResult r = run(base() + " --out " + out.string() + " --mp4 " + (dir / "x.mp4").string() +
                              " --size 320x180 --from 0 --to 10",
                          "PATH=" + empty.string());
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("ffmpeg is not on the PATH"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir / "x.mp4"));
  EXPECT_EQ(count_files(out, "frame-"), 0);
}

TEST_F(RenderCli, BadInputExitsTwoWithASentence) {
  struct Case {
    std::string args, message;
  } cases[] = {
      {" --out " + (dir / "b1").string() + " --size 12", "--size '12': expected WIDTHxHEIGHT"},
      {" --out " + (dir / "b2").string() + " --gl vulkan", "expected 'osmesa' or 'egl'"},
      {" --out " + (dir / "b3").string() + " --from 50 --to 10", "need from <= to"},
      {" --out " + (dir / "b4").string() + " --fps 0", "--fps 0 is out of range"},
      {" --mp4 " + (dir / "odd.mp4").string() + " --size 321x180", "even width and height"},
  };
  for (const Case& c : cases) {
    const RunResult r = run(base() + c.args);
    EXPECT_EQ(r.code, 2) << c.args << ": " << r.out;
    EXPECT_NE(r.out.find(c.message), std::string::npos) << r.out;
  }
  EXPECT_EQ(count_files(dir / "b1", "frame-"), 0);
  EXPECT_FALSE(fs::exists(dir / "odd.mp4"));
  const RunResult r = run("render " + (dir / "nope.json").string() + " --schedule " + (dir / "s.json").string() +
                          " --out " + (dir / "b5").string());
  EXPECT_EQ(r.code, 2);
}


TEST(EvaluateCharts, WrittenBesideTheSummary) {
  const fs::path d = fs::temp_directory_path() / ("aeos_eval_charts_" + std::to_string(::getpid()));
  fs::remove_all(d);
  const RunResult r = run("evaluate --cases 1 --sizes 40 --instances 2 -o " + d.string());
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_TRUE(fs::exists(d / "summary.md"));
  EXPECT_EQ(aeos::render::read_png((d / "profit-case1.png").string()).width, 1280);
  EXPECT_TRUE(fs::exists(d / "precision-case1.png"));
  fs::remove_all(d);
}

}  // namespace
