// A scene: an instance, a schedule and a time t drawn into the current GL context through an
// ImGui draw list. `Scene` holds what is derived from the core state once (no GL): target states,
// the ground track, running metrics. `SceneRenderer` holds the GL textures (land, clouds) and draws
// a frame; the same code serves the headless frames and the studio window.
//
// Panels (SceneLayout): heads-up line, zoomed view following the satellite (clouds, turbulence
// cells above the threshold, field of regard, ground track, targets by state with their order in
// the schedule, pointing lines), the world map, the legend, and the timeline strip.
#pragma once
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/scenario/instance.hpp"
#include "core/schedule/metrics.hpp"
#include "core/schedule/schedule.hpp"
#include "render/palette.hpp"
#include "render/projection.hpp"

struct ImDrawList;

namespace aeos::render {

class Canvas;
class Texture;

enum class TargetState { kWaiting, kInWindow, kScheduled, kUseful, kDiscarded, kMissed };
const char* target_state_name(TargetState s);
uint32_t target_state_color(const Palette& p, TargetState s);

struct SceneOptions {
  double slew_power_w = 100.0;  ///< for the running energy-waste metric
  std::string title;            ///< shown at the right of the heads-up line (e.g. scenario, N, seed)
};

/// How a frame looks at the scene. The defaults are the headless frames' view; the studio changes
/// them (pan, zoom, selection) without a second renderer.
struct FrameView {
  bool follow_satellite = true;  ///< zoomed view centred on the satellite's sub-point
  StripKm center;                ///< centre of the zoomed view when not following
  double zoom = 1.0;             ///< magnification of the zoomed view (1: the whole field of regard)
  /// Time span of the timeline; t1 <= t0 means [0, max(period, t)].
  double timeline_t0_s = 0.0, timeline_t1_s = 0.0;
  int selected_target = -1;  ///< ringed in every panel, its timeline lane lit
  int hovered_target = -1;   ///< thin ring
};

class Scene {
 public:
  /// The schedule must belong to the instance (as load_schedule_file checks).
  Scene(const Instance& instance, const Schedule& schedule, SceneOptions options = {});

  const Instance& instance() const { return *instance_; }
  const Schedule& schedule() const { return *schedule_; }
  const SceneOptions& options() const { return options_; }

  /// State of target i at t (see docs/rendering.md): scheduled targets are "scheduled" until their
  /// capture, then "useful" (profit > 0) or "discarded"; the others are "waiting" before their
  /// window, "in window" during it, "missed" after it.
  TargetState state_at(int target, double t_s) const;
  /// Position in the schedule (0-based) of target i's observation, or -1.
  int order_of(int target) const { return order_[static_cast<size_t>(target)]; }
  /// Metrics of the observations captured by t (t_obs <= t).
  ScheduleMetrics metrics_at(double t_s) const;
  /// Default time span of a video: [0, observation period].
  double t_end_s() const;

  /// The satellite's sub-point at t, in strip km and lat/lon.
  StripKm satellite_strip_km(double t_s) const;
  LatLon satellite_latlon(double t_s) const;
  /// The zoomed view at t for a layout: centred on the satellite.
  StripView zoom_view(const SceneLayout& layout, double t_s) const;
  /// Field of regard at t: the ground boundary of the attitude limits (cone and roll/pitch), as
  /// 72 points in strip km.
  std::vector<StripKm> field_of_regard(double t_s) const;

 private:
  const Instance* instance_;
  const Schedule* schedule_;
  SceneOptions options_;
  std::vector<int> order_;           ///< per target
  std::vector<StripKm> target_km_;   ///< per target
  friend class SceneRenderer;
};

/// GL-side of a scene for one canvas. The land/cloud raster covers the along-track span that the
/// zoomed view reaches over [t_from, t_to] and is built once (a fraction of a second for a whole
/// pass); times outside that span still draw, without land fill and clouds beyond it.
class SceneRenderer {
 public:
  SceneRenderer(Canvas& canvas, const Scene& scene, double t_from_s, double t_to_s);
  ~SceneRenderer();
  const SceneLayout& layout() const { return layout_; }
  const Palette& palette() const { return palette_; }
  WorldProjection world_projection() const { return {layout_.world}; }
  /// Draws the whole frame at t into the canvas's current frame.
  void draw(ImDrawList* dl, double t_s, const FrameView& view = {}) const;
  /// begin_frame + draw + end_frame.
  void render(double t_s, const FrameView& view = {}) const;
  /// The same frame into the rectangle at (x0, y0) of a target_w x target_h framebuffer (the
  /// studio window), see Canvas::end_frame_at.
  void render_at(int x0, int y0, int target_w, int target_h, double t_s, const FrameView& view) const;

  // Where things are in a frame (pure; the studio's mouse handling and the tests use them).
  /// The zoomed view at t for `view`.
  StripView zoom_view(double t_s, const FrameView& view) const;
  /// The timeline's time span [t0, t1] at t for `view`.
  std::pair<double, double> timeline_span(double t_s, const FrameView& view) const;
  /// Pixel column of time t on the timeline, and its inverse.
  float timeline_x(double t, double t_s, const FrameView& view) const;
  double timeline_t_at(float x, double t_s, const FrameView& view) const;
  /// The target under pixel p (zoomed view marker, world-map dot or timeline bar), or -1.
  int target_at(Px p, double t_s, const FrameView& view) const;

 private:
  void build_weather_raster(double t_from_s, double t_to_s);
  void draw_hud(ImDrawList* dl, double t_s) const;
  void draw_zoom(ImDrawList* dl, double t_s, const FrameView& view) const;
  void draw_world(ImDrawList* dl, double t_s, const FrameView& view) const;
  void draw_legend(ImDrawList* dl) const;
  void draw_timeline(ImDrawList* dl, double t_s, const FrameView& view) const;
  float marker_half_px(const StripView& v) const;
  /// Timeline geometry: the strip between `top` and `bottom`, lanes of `lane_h`.
  struct TimelineBox {
    float left, right, top, bottom, lane_h;
  };
  TimelineBox timeline_box() const;

  Canvas& canvas_;
  const Scene& scene_;
  SceneLayout layout_;
  Palette palette_;
  // Land and clouds in strip coordinates, one texel per cloud cell.
  std::unique_ptr<Texture> weather_tex_;
  int64_t raster_ix0_ = 0, raster_ix1_ = 0, raster_iy0_ = 0, raster_iy1_ = 0;  ///< cloud cells covered
  // Turbulence cells above the threshold over the raster span: hot_[(ix - tix0) * ny + (iy - tiy0)].
  std::vector<uint8_t> hot_;
  int64_t tix0_ = 0, tix1_ = 0, tiy0_ = 0, tiy1_ = 0;
  std::unique_ptr<Texture> world_land_tex_;  ///< land + coastlines, at the world panel's pixels
  int world_ox_ = 0, world_oy_ = 0;          ///< its top-left pixel
  std::vector<std::vector<StripKm>> coast_km_;         ///< coastline arcs in strip km (split at wraps)
  std::vector<std::array<double, 4>> coast_bbox_;      ///< along min/max, cross min/max
  std::vector<std::vector<Px>> coast_world_px_;        ///< coastline arcs on the world map (until baked)
  std::vector<double> track_t_;                        ///< ground-track sample times
  std::vector<StripKm> track_km_;
  std::vector<LatLon> track_ll_;
  std::vector<int> lane_;                              ///< timeline lane per target
  int lanes_ = 1;
};

}  // namespace aeos::render
