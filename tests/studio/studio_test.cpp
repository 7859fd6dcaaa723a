// The studio as a user runs it: scripted under Xvfb (a real GLFW window, Mesa's llvmpipe), ending
// cleanly, with a screenshot whose pixels show the map, a target colour and the timeline, and with
// exports that the independent checker accepts. Label `studio`; the tests share one X server lock.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "core/scenario/scenario_json.hpp"
#include "core/schedule/schedulers.hpp"
#include "render/frame_writer.hpp"
#include "tests/support/run_aeos.hpp"

namespace {

namespace fs = std::filesystem;

using Shell = aeos::testing::RunResult;

// xvfb-run -a can lose the race for a display number to another X server starting at the same
// moment ("xvfb-run: error: Xvfb failed to start"); that is the harness, not the studio: retry.
Shell sh(const std::string& cmd) {
  Shell r = aeos::testing::run_shell(cmd);
  for (int k = 0; k < 2 && r.out.find("xvfb-run: error") != std::string::npos; ++k) r = aeos::testing::run_shell(cmd);
  return r;
}

std::string studio(const std::string& args, bool with_x = true) {
  const std::string x = with_x ? "xvfb-run -a -s '-screen 0 1600x900x24' " : "";
  return "cd " AEOS_SOURCE_DIR " && " + x + AEOS_STUDIO + std::string(" ") + args;
}

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("aeos-studio-test-" + name + "-" + std::to_string(getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The test script with its output folder filled in.
fs::path script_in(const fs::path& dir) {
  std::string s = read(fs::path(AEOS_SOURCE_DIR) / "tests/data/studio/steps.json");
  for (size_t k; (k = s.find("@OUT@")) != std::string::npos;) s.replace(k, 5, dir.string());
  const fs::path out = dir / "steps.json";
  std::ofstream(out) << s;
  return out;
}

bool near(const uint8_t* px, uint32_t rgb, int tol) {
  return std::abs(px[0] - static_cast<int>((rgb >> 16) & 0xFF)) <= tol &&
         std::abs(px[1] - static_cast<int>((rgb >> 8) & 0xFF)) <= tol && std::abs(px[2] - static_cast<int>(rgb & 0xFF)) <= tol;
}

TEST(Studio, ScriptedRunEndsCleanlyAndTheScreenshotShowsMapTargetsAndTimeline) {
  const fs::path dir = fresh_dir("shot");
  const fs::path png = dir / "studio.png";
  const Shell r = sh(studio("--script " + script_in(dir).string() + " --screenshot " + png.string() +
                          " --exit --size 1600x900"));
  ASSERT_EQ(r.code, 0) << r.out;
  const aeos::render::Image img = aeos::render::read_png(png.string());
  ASSERT_EQ(img.width, 1600);
  ASSERT_EQ(img.height, 900);
  // The scene sits right of the 430 px panel column. Its world map shows land (#33403A) in the top
  // right; greedy's captures by t = 900 s are "imaged, useful" green (#009E73) markers and
  // timeline diamonds; the time cursor is a vertical yellow (#F0E442) line in the bottom third.
  int land = 0, useful = 0;
  for (int y = 40; y < 300; ++y)
    for (int x = 1100; x < 1600; ++x) land += near(img.pixel(x, y), 0x33403A, 6);
  for (int y = 0; y < 900; ++y)
    for (int x = 430; x < 1600; ++x) useful += near(img.pixel(x, y), 0x009E73, 4);
  int best_column = 0;
  for (int x = 430; x < 1600; ++x) {
    int run = 0, best = 0;
    for (int y = 600; y < 900; ++y) {
      run = near(img.pixel(x, y), 0xF0E442, 8) ? run + 1 : 0;
      best = std::max(best, run);
    }
    best_column = std::max(best_column, best);
  }
  EXPECT_GT(land, 2000) << "no land on the world map";
  EXPECT_GT(useful, 200) << "no useful-capture markers";
  EXPECT_GT(best_column, 80) << "no timeline cursor";
  // The panel column is ImGui's dark window, not the scene.
  int dark = 0;
  for (int y = 450; y < 900; y += 3)
    for (int x = 0; x < 420; x += 3) {
      const uint8_t* p = img.pixel(x, y);
      dark += p[0] < 40 && p[1] < 40 && p[2] < 50;
    }
  EXPECT_GT(dark, 150 * 140 / 2);
}

TEST(Studio, ExportsFromTheStudioPassTheIndependentCheck) {
  const fs::path dir = fresh_dir("export");
  const Shell r = sh(studio("--script " + script_in(dir).string() + " --exit --size 1280x720"));
  ASSERT_EQ(r.code, 0) << r.out;
  const Shell c = sh(std::string(AEOS_BINARY) + " check " + (dir / "instance.json").string() + " " +
                   (dir / "greedy.json").string());
  EXPECT_EQ(c.code, 0) << c.out;
  const std::string csv = read(dir / "greedy.csv");
  EXPECT_NE(csv.find('\n'), std::string::npos);
  for (const auto& e : fs::directory_iterator(dir))
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << "left a temp file: " << e.path();
}

TEST(Studio, AnUnknownScriptStepIsRefusedWithExit2BeforeAnyWindow) {
  const fs::path dir = fresh_dir("badscript");
  std::ofstream(dir / "bad.json") << R"({"format": "aeos-studio-script/1", "steps": [{"time": 5}, {"teleport": 1}]})";
  const Shell r = sh(studio("--script " + (dir / "bad.json").string() + " --exit", false));
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("steps[1]"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("unknown step 'teleport'"), std::string::npos) << r.out;
}

TEST(Studio, ABadScenarioFileIsRefusedWithItsKeyAndExit2) {
  const Shell r = sh(studio("tests/data/bad/p_clouds_1_5.json --exit", false));
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("p_clouds_1_5.json"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("clouds.p_clouds"), std::string::npos) << r.out;
}

TEST(Studio, AFailingStepStopsTheScriptWithExit2) {
  const fs::path dir = fresh_dir("failstep");
  std::ofstream(dir / "s.json") << R"({"format": "aeos-studio-script/1", "steps": [{"show": {"a": "exact"}}]})";
  const Shell r = sh(studio("--script " + (dir / "s.json").string() + " --exit --size 800x600"));
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("no schedule 'exact'"), std::string::npos) << r.out;
}

TEST(Studio, SettingsRememberTheWindowSizeAndTheLastFile) {
  const fs::path dir = fresh_dir("settings");
  std::ofstream(dir / "s.json") << R"({"format": "aeos-studio-script/1", "steps": [{"load": "scenarios/case2.json"}]})";
  const fs::path settings = dir / "cfg" / "settings.json";
  const Shell r = sh(studio("--script " + (dir / "s.json").string() + " --settings " + settings.string() +
                          " --exit --size 1024x700"));
  ASSERT_EQ(r.code, 0) << r.out;
  const std::string text = read(settings);
  EXPECT_NE(text.find("\"width\": 1024"), std::string::npos) << text;
  EXPECT_NE(text.find("\"height\": 700"), std::string::npos) << text;
  EXPECT_NE(text.find("scenarios/case2.json"), std::string::npos) << text;
  // A second run without --size opens at the remembered size.
  std::ofstream(dir / "t.json") << R"({"format": "aeos-studio-script/1", "steps": [{"frames": 2}]})";
  const fs::path png = dir / "t.png";
  const Shell r2 = sh(studio("--script " + (dir / "t.json").string() + " --settings " + settings.string() +
                           " --screenshot " + png.string() + " --exit"));
  ASSERT_EQ(r2.code, 0) << r2.out;
  const aeos::render::Image img = aeos::render::read_png(png.string());
  EXPECT_EQ(img.width, 1024);
  EXPECT_EQ(img.height, 700);
}

TEST(Studio, VideoExportOfASegmentWritesAnMp4AndNoLeftovers) {
  const fs::path dir = fresh_dir("video");
  const fs::path mp4 = dir / "v.mp4";
  std::ofstream(dir / "s.json") << R"({"format": "aeos-studio-script/1", "steps": [{"generate": {"n": 40, "seed": 2}},
    {"run": "greedy"}, {"export_video": {"path": ")" << mp4.string()
                                << R"(", "from": 100, "to": 160, "speed": 30, "width": 320, "height": 180}}]})";
  const Shell r = sh(studio("--script " + (dir / "s.json").string() + " --exit --size 800x600"));
  ASSERT_EQ(r.code, 0) << r.out;
  const std::string bytes = read(mp4);
  ASSERT_GT(bytes.size(), 1000u);
  EXPECT_EQ(bytes.substr(4, 4), "ftyp");  // an ISO media file
  for (const auto& e : fs::directory_iterator(fs::temp_directory_path()))
    EXPECT_EQ(e.path().filename().string().find("aeos-studio-") == 0 &&
                  e.path().filename().string().find("-video") != std::string::npos &&
                  e.path().filename().string().find("test") == std::string::npos,
              false)
        << "left " << e.path();
}

// The studio's cancel button sets SchedulerOptions::cancel; exact must stop and return nothing.
TEST(Studio, ExactStopsWhenItsCancelFlagIsSet) {
  const aeos::Instance inst = aeos::generate_instance(aeos::default_scenario(), 100, 3);
  const aeos::SchedulingGraph g(inst);
  std::atomic<bool> cancel{true};
  aeos::SchedulerOptions opt;
  opt.cancel = &cancel;
  EXPECT_THROW(aeos::schedule_exact(g, opt), aeos::Cancelled);
  cancel = false;
  EXPECT_TRUE(aeos::schedule_exact(g, opt).report.proven_optimal);
}

}  // namespace
