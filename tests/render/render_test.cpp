// The renderer: pixels where the projection says a target, the satellite, a cloud cell and the
// plain background must appear; a golden image; charts; the land fill. In-process on OSMesa.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "core/geometry/constants.hpp"
#include "core/io/errors.hpp"
#include "core/scenario/scenario_json.hpp"
#include "core/schedule/graph.hpp"
#include "core/schedule/schedulers.hpp"
#include "render/canvas.hpp"
#include "render/charts.hpp"
#include "render/coastline.hpp"
#include "render/frame_writer.hpp"
#include "render/offscreen.hpp"
#include "render/scene.hpp"
#include "render/video.hpp"

namespace aeos::render {
namespace {

namespace fs = std::filesystem;

struct Rgb {
  int r, g, b;
};
Rgb hex(uint32_t h) { return {static_cast<int>((h >> 16) & 0xFF), static_cast<int>((h >> 8) & 0xFF), static_cast<int>(h & 0xFF)}; }
Rgb at(const Image& img, Px p) {
  const uint8_t* q = img.pixel(static_cast<int>(p.x), static_cast<int>(p.y));
  return {q[0], q[1], q[2]};
}
int dist(Rgb a, Rgb b) { return std::max({std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b)}); }
Rgb blend(Rgb u, Rgb o, int alpha) {
  auto c = [&](int a, int b) { return (a * (255 - alpha) + b * alpha + 127) / 255; };
  return {c(u.r, o.r), c(u.g, o.g), c(u.b, o.b)};
}

// The crafted scene: 30 targets of the default scenario, the exact schedule, at mid-pass.
struct Fixture {
  Instance inst = generate_instance(default_scenario(), 30, 11);
  SchedulingGraph graph{inst};
  Schedule sched = schedule_exact(graph);
  Scene scene{inst, sched, {100.0, "test"}};
};

constexpr int kW = 960, kH = 540;

TEST(Render, PixelsWhereTheProjectionPutsThem) {
  Fixture f;
  // A time at which some target is scheduled or imaged inside the zoomed view.
  const SceneLayout layout = SceneLayout::for_size(kW, kH);
  double t = -1;
  int target = -1;
  for (const Observation& o : f.sched.observations) {
    const double tt = o.node.t_s - 20.0;  // 20 s before its capture: "scheduled", near the satellite
    const StripView v = f.scene.zoom_view(layout, tt);
    const Px p = v.to_px(strip_km_of(f.inst.weather.frame, f.inst.targets[static_cast<size_t>(o.node.target)].center));
    const Px s = v.to_px(f.scene.satellite_strip_km(tt));
    if (std::hypot(p.x - s.x, p.y - s.y) > 40.0f) {
      t = tt;
      target = o.node.target;
      break;
    }
  }
  ASSERT_GE(target, 0);
  ASSERT_EQ(f.scene.state_at(target, t), TargetState::kScheduled);
  const Image img = render_still(f.scene, t, kW, kH);
  const Palette pal;
  const StripView v = f.scene.zoom_view(layout, t);
  const Px tp = v.to_px(strip_km_of(f.inst.weather.frame, f.inst.targets[static_cast<size_t>(target)].center));
  EXPECT_LE(dist(at(img, tp), hex(pal.scheduled)), 8) << "target " << target << " at " << tp.x << "," << tp.y;
  const Px sp = v.to_px(f.scene.satellite_strip_km(t));
  EXPECT_NEAR(sp.x, layout.zoom.center().x, 1.0);
  EXPECT_LE(dist(at(img, sp), hex(pal.satellite)), 8);

  // Cloudy pixels and clear-sky pixels, away from every drawn marker and outside the field
  // of regard, found from the weather model and the projection alone.
  const CloudField& cf = f.inst.weather.clouds;
  const TurbulenceField& tf = f.inst.weather.turbulence;
  const double k_cloud = cf.params.cell_km * kEarthRadiusKm / (kEarthRadiusKm + cf.params.altitude_km);
  const double k_turb = tf.params.cell_km * kEarthRadiusKm / (kEarthRadiusKm + tf.params.altitude_km);
  auto cloudy = [&](const StripKm& k) {
    return is_cloudy(cf, static_cast<int64_t>(std::floor(k.along / k_cloud)), static_cast<int64_t>(std::floor(k.cross / k_cloud)));
  };
  auto hot = [&](const StripKm& k) {
    return cn2_of_cell(tf, static_cast<int64_t>(std::floor(k.along / k_turb)), static_cast<int64_t>(std::floor(k.cross / k_turb))) >
           tf.params.cn2_max;
  };
  // The pixel and its neighbourhood (texture filtering reaches about a texel) agree on the
  // weather and on land/sea; *land tells which.
  auto uniform = [&](Px p, bool want_cloud, bool* land) {
    *land = land_mask().at(latlon_of(f.inst.weather.frame, v.from_px({p.x + 0.5f, p.y + 0.5f})));
    for (float dy = -2; dy <= 2; dy += 2)
      for (float dx = -2; dx <= 2; dx += 2) {
        const StripKm k = v.from_px({p.x + 0.5f + dx, p.y + 0.5f + dy});
        if (cloudy(k) != want_cloud || hot(k)) return false;
        for (float e = -6; e <= 6; e += 6)  // land/sea edges: the land mask is 5.6 km coarse
          if (land_mask().at(latlon_of(f.inst.weather.frame, v.from_px({p.x + 0.5f + dx + e, p.y + 0.5f + dy + e}))) != *land)
            return false;
      }
    return true;
  };
  auto clear_of_markers = [&](Px p) {
    if (std::hypot(p.x - sp.x, p.y - sp.y) < 260.0f * layout.scale || std::abs(p.x - sp.x) < 30.0f) return false;
    for (const Target& tg : f.inst.targets) {
      const Px q = v.to_px(strip_km_of(f.inst.weather.frame, tg.center));
      if (std::abs(q.x - p.x) < 30 && std::abs(q.y - p.y) < 30) return false;
    }
    return p.x > layout.zoom.x0 + 10 && p.x < layout.zoom.x1 - 10 && p.y > layout.zoom.y0 + 30 && p.y < layout.zoom.y1 - 40;
  };
  int checked_cloud = 0, checked_clear = 0;
  for (float y = layout.zoom.y0; y < layout.zoom.y1 && (checked_cloud < 3 || checked_clear < 3); y += 7)
    for (float x = layout.zoom.x0; x < layout.zoom.x1; x += 7) {
      const Px p{x, y};
      if (!clear_of_markers(p)) continue;
      bool land = false;
      if (checked_cloud < 3 && uniform(p, true, &land)) {
        EXPECT_LE(dist(at(img, p), blend(hex(land ? pal.land : pal.background), hex(pal.cloud), kCloudAlpha)), 10)
            << x << "," << y << (land ? " land" : " sea");
        ++checked_cloud;
      } else if (checked_clear < 3 && uniform(p, false, &land)) {
        EXPECT_LE(dist(at(img, p), hex(land ? pal.land : pal.background)), 6) << x << "," << y << (land ? " land" : " sea");
        ++checked_clear;
      }
    }
  EXPECT_EQ(checked_cloud, 3);
  EXPECT_EQ(checked_clear, 3);
}

TEST(Render, TargetStatesFollowTheScheduleAndTheWindows) {
  Fixture f;
  const Observation& o = f.sched.observations.front();
  EXPECT_EQ(f.scene.state_at(o.node.target, o.node.t_s - 1.0), TargetState::kScheduled);
  EXPECT_EQ(f.scene.state_at(o.node.target, o.node.t_s), o.node.profit > 0 ? TargetState::kUseful : TargetState::kDiscarded);
  for (int i = 0; i < f.inst.n_targets(); ++i) {
    if (f.scene.order_of(i) >= 0) continue;
    const Window& w = f.inst.targets[static_cast<size_t>(i)].window;
    EXPECT_EQ(f.scene.state_at(i, w.start_s - 1.0), TargetState::kWaiting);
    EXPECT_EQ(f.scene.state_at(i, 0.5 * (w.start_s + w.end_s)), TargetState::kInWindow);
    EXPECT_EQ(f.scene.state_at(i, w.end_s + 1.0), TargetState::kMissed);
  }
  const ScheduleMetrics m = f.scene.metrics_at(1e9);
  EXPECT_NEAR(m.profit, f.sched.total_profit(), 1e-9);
  EXPECT_EQ(f.scene.metrics_at(-1.0).n_scheduled, 0);
}

// A golden frame; tolerance for small anti-aliasing drift. AEOS_UPDATE_GOLDEN=1 rewrites it.
TEST(Render, GoldenFrame) {
  Fixture f;
  const Image img = render_still(f.scene, 700.0, 640, 360);
  const std::string golden = std::string(AEOS_SOURCE_DIR) + "/tests/data/render/golden-640x360.png";
  if (std::getenv("AEOS_UPDATE_GOLDEN") != nullptr) write_png(golden, img);
  const Image ref = read_png(golden);
  ASSERT_EQ(ref.width, img.width);
  ASSERT_EQ(ref.height, img.height);
  double sum = 0.0;
  long off = 0;
  for (size_t i = 0; i < img.rgba.size(); i += 4) {
    int d = 0;
    for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(img.rgba[i + c] - ref.rgba[i + c]));
    sum += d;
    off += d > 48;
  }
  const double n = static_cast<double>(img.rgba.size() / 4);
  EXPECT_LT(sum / n, 2.0);
  EXPECT_LT(static_cast<double>(off) / n, 0.005);
}

TEST(Render, FrameCountAndTimesAreFixedBySpeedAndFps) {
  VideoJob j;
  j.fps = 30, j.speed = 60, j.t_from_s = 0, j.t_to_s = 1623.79;
  EXPECT_EQ(video_frame_count(j), 812);
  j.fps = 2, j.speed = 5, j.t_from_s = 100, j.t_to_s = 110;
  EXPECT_EQ(video_frame_count(j), 5);
  EXPECT_DOUBLE_EQ(video_frame_time(j, 4), 110.0);
  j.png_dir = "x";
  EXPECT_FALSE(find_error_in_video_job(j));
  j.fps = 0;
  EXPECT_TRUE(find_error_in_video_job(j));
}

TEST(Render, ChartsDrawAndRefuseBadData) {
  LineChart c;
  c.title = "loss";
  c.series.push_back({"loss", {0, 1, 2, 3}, {4, 2, 1.5, 1}});
  const Image img = render_chart(c, 640, 360);
  long coloured = 0;
  const Rgb blue = hex(series_color(0));
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) coloured += dist(at(img, {static_cast<float>(x), static_cast<float>(y)}), blue) < 30;
  EXPECT_GT(coloured, 100);
  c.series[0].y.pop_back();
  EXPECT_THROW(render_chart(c, 320, 180), InputError);
  GroupedBarChart b;
  b.groups = {"N = 40"};
  b.series = {"a", "b"};
  b.values = {{1.0}, {2.0}};
  EXPECT_FALSE(find_error_in_chart(b));
  b.values.pop_back();
  EXPECT_TRUE(find_error_in_chart(b));
}

TEST(Render, LandFillFollowsTheCoastlines) {
  // A unit square with a square hole: 3x3 grid over [0, 3]^2, hole covers the middle cell.
  std::vector<std::vector<std::array<double, 2>>> rings = {{{0, 0}, {3, 0}, {3, 3}, {0, 3}},
                                                          {{1, 1}, {2, 1}, {2, 2}, {1, 2}}};
  const auto m = fill_rings(rings, 3, 3, 0.0, 1.0, 0.0, 1.0);
  int n = 0;
  for (uint8_t v : m) n += v;
  EXPECT_EQ(n, 8);
  EXPECT_EQ(m[4], 0);
  const LandMask& lm = land_mask();
  EXPECT_TRUE(lm.at({48.85, 2.35}));     // Paris
  EXPECT_TRUE(lm.at({-80.0, 0.0}));      // Antarctica
  EXPECT_TRUE(lm.at({66.0, 178.0}));     // Chukotka, across the antimeridian
  EXPECT_FALSE(lm.at({0.0, -30.0}));     // Atlantic
  EXPECT_FALSE(lm.at({0.0, -150.0}));    // Pacific
}

}  // namespace
}  // namespace aeos::render
