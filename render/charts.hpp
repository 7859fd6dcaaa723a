// Charts drawn by the same ImGui path as the scenes, for reports and for the CLI commands that
// write figures beside their CSVs (aeos evaluate: grouped bars; aeos train: the loss curve).
//
//   render::LineChart c{.title = "Training loss", .x_label = "update", .y_label = "loss"};
//   c.series.push_back({"loss", xs, ys});
//   render::write_chart_png("out/loss.png", c);          // 1280x720 by default, OSMesa
//
// Colours: series_color(i) (Okabe-Ito, colour-blind safe), on a white background.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "render/offscreen.hpp"
#include "render/projection.hpp"

struct ImDrawList;

namespace aeos::render {

class Canvas;

struct LineSeries {
  std::string name;
  std::vector<double> x, y;  ///< same length; non-finite points are skipped
};

struct LineChart {
  std::string title, x_label, y_label;
  std::vector<LineSeries> series;
  bool log_y = false;  ///< logarithmic y axis (all y must be > 0 then; others are skipped)
};

/// Bars grouped by category (e.g. N = 40, 60, 80, 100), one bar per series (e.g. algorithm) in
/// each group; optional symmetric error bars (e.g. 95 % intervals).
struct GroupedBarChart {
  std::string title, y_label, x_label;
  std::vector<std::string> groups;
  std::vector<std::string> series;
  std::vector<std::vector<double>> values;  ///< [series][group]
  std::vector<std::vector<double>> errors;  ///< empty, or [series][group] half-widths
  std::optional<double> y_max;              ///< fixed top of the axis (e.g. 100 for %)
};

/// A histogram of values in equal bins over [lo, hi] (computed from the data when lo >= hi).
struct Histogram {
  std::string title, x_label, y_label = "count";
  std::vector<double> values;
  int bins = 20;
  double lo = 0.0, hi = 0.0;
};

/// Problems with a chart's data, as a sentence (mismatched lengths, no data), or nothing.
std::optional<std::string> find_error_in_chart(const LineChart& c);
std::optional<std::string> find_error_in_chart(const GroupedBarChart& c);
std::optional<std::string> find_error_in_chart(const Histogram& c);

/// Draw into the canvas's current frame, inside `area`.
void draw_chart(ImDrawList* dl, const Canvas& canvas, const Rect& area, const LineChart& c);
void draw_chart(ImDrawList* dl, const Canvas& canvas, const Rect& area, const GroupedBarChart& c);
void draw_chart(ImDrawList* dl, const Canvas& canvas, const Rect& area, const Histogram& c);

/// Render a chart offscreen (its own context) into an image; throws InputError for bad data and
/// OutputError when no GL context can be made.
Image render_chart(const LineChart& c, int width = 1280, int height = 720, GlProvider gl = GlProvider::kOsMesa);
Image render_chart(const GroupedBarChart& c, int width = 1280, int height = 720, GlProvider gl = GlProvider::kOsMesa);
Image render_chart(const Histogram& c, int width = 1280, int height = 720, GlProvider gl = GlProvider::kOsMesa);
/// render_chart + write_png (atomic).
void write_chart_png(const std::string& path, const LineChart& c, int width = 1280, int height = 720,
                     GlProvider gl = GlProvider::kOsMesa);
void write_chart_png(const std::string& path, const GroupedBarChart& c, int width = 1280, int height = 720,
                     GlProvider gl = GlProvider::kOsMesa);
void write_chart_png(const std::string& path, const Histogram& c, int width = 1280, int height = 720,
                     GlProvider gl = GlProvider::kOsMesa);

}  // namespace aeos::render
