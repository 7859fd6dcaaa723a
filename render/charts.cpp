// Chart drawing: axes with "nice" ticks, line series, grouped bars with error bars, histograms.
#include "render/charts.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>

#include "core/io/errors.hpp"
#include "render/canvas.hpp"
#include "render/draw_util.hpp"
#include "render/palette.hpp"

namespace aeos::render {

uint32_t series_color(int i) {
  static const uint32_t kColors[] = {okabe_ito::kBlue,       okabe_ito::kOrange,  okabe_ito::kBluishGreen,
                                     okabe_ito::kVermillion, okabe_ito::kReddishPurple, okabe_ito::kSkyBlue,
                                     okabe_ito::kYellow,     0x000000};
  return kColors[static_cast<size_t>(i) % 8];
}

namespace {

constexpr uint32_t kInk = 0x222222, kGrid = 0xE3E3E3, kInkDim = 0x555555;

double nice_step(double range, int target_ticks) {
  const double raw = range / std::max(1, target_ticks);
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / mag;
  return (f < 1.5 ? 1.0 : f < 3.0 ? 2.0 : f < 7.0 ? 5.0 : 10.0) * mag;
}

std::string tick_label(double v, double step) {
  if (std::abs(v) < step * 1e-6) v = 0.0;
  const int decimals = step >= 1.0 ? 0 : static_cast<int>(std::ceil(-std::log10(step) - 1e-9));
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", std::min(decimals, 6), v);
  return buf;
}

struct Axes {
  Rect plot;
  double x0, x1, y0, y1;
  bool log_y = false;
  float X(double x) const { return plot.x0 + static_cast<float>((x - x0) / (x1 - x0)) * plot.w(); }
  float Y(double y) const {
    const double v = log_y ? (std::log10(y) - std::log10(y0)) / (std::log10(y1) - std::log10(y0)) : (y - y0) / (y1 - y0);
    return plot.y1 - static_cast<float>(v) * plot.h();
  }
};

// Title, axis labels, frame; returns the plot rectangle.
Rect frame(ImDrawList* dl, const Canvas& cv, const Rect& area, const std::string& title, const std::string& xl,
           const std::string& yl, float legend_w) {
  const float s = cv.scale();
  dl->AddRectFilled(ImVec2(area.x0, area.y0), ImVec2(area.x1, area.y1), rgb(0xFFFFFF));
  draw_text(dl, cv.font(FontSize::kLarge), cv.font_px(FontSize::kLarge), 0.5f * (area.x0 + area.x1 - legend_w),
            area.y0 + 10.0f * s, rgb(kInk), title, Align::kCenter);
  Rect p{area.x0 + 80.0f * s, area.y0 + 24.0f * s + cv.font_px(FontSize::kLarge), area.x1 - 24.0f * s - legend_w,
         area.y1 - 30.0f * s - 2.0f * cv.font_px(FontSize::kNormal)};
  draw_text(dl, cv.font(FontSize::kNormal), cv.font_px(FontSize::kNormal), 0.5f * (p.x0 + p.x1),
            area.y1 - 8.0f * s - cv.font_px(FontSize::kNormal), rgb(kInk), xl, Align::kCenter);
  // y label: horizontal, above the axis (ImGui has no rotated text).
  draw_text(dl, cv.font(FontSize::kNormal), cv.font_px(FontSize::kNormal), area.x0 + 10.0f * s,
            p.y0 - cv.font_px(FontSize::kNormal) - 6.0f * s, rgb(kInk), yl);
  return p;
}

void y_ticks(ImDrawList* dl, const Canvas& cv, const Axes& a) {
  const float s = cv.scale();
  ImFont* f = cv.font(FontSize::kSmall);
  const float px = cv.font_px(FontSize::kSmall);
  if (a.log_y) {
    for (double d = std::pow(10.0, std::floor(std::log10(a.y0))); d <= a.y1 * 1.0001; d *= 10.0) {
      if (d < a.y0 * 0.9999) continue;
      const float y = a.Y(d);
      dl->AddLine(ImVec2(a.plot.x0, y), ImVec2(a.plot.x1, y), rgb(kGrid), 1.0f * s);
      char buf[32];
      std::snprintf(buf, sizeof buf, "%g", d);
      draw_text(dl, f, px, a.plot.x0 - 6.0f * s, y - 0.5f * px, rgb(kInkDim), buf, Align::kRight);
    }
    return;
  }
  const double step = nice_step(a.y1 - a.y0, 6);
  for (double v = std::ceil(a.y0 / step - 1e-9) * step; v <= a.y1 + step * 1e-6; v += step) {
    const float y = a.Y(v);
    dl->AddLine(ImVec2(a.plot.x0, y), ImVec2(a.plot.x1, y), rgb(kGrid), 1.0f * s);
    draw_text(dl, f, px, a.plot.x0 - 6.0f * s, y - 0.5f * px, rgb(kInkDim), tick_label(v, step), Align::kRight);
  }
}

void legend(ImDrawList* dl, const Canvas& cv, float x, float y, const std::vector<std::string>& names) {
  const float s = cv.scale();
  ImFont* f = cv.font(FontSize::kNormal);
  const float px = cv.font_px(FontSize::kNormal);
  for (size_t i = 0; i < names.size(); ++i) {
    const float yy = y + static_cast<float>(i) * px * 1.6f;
    dl->AddRectFilled(ImVec2(x, yy + 0.15f * px), ImVec2(x + 0.8f * px * 1.3f, yy + 0.95f * px),
                      rgb(series_color(static_cast<int>(i))));
    draw_text(dl, f, px, x + 1.5f * px, yy, rgb(kInk), names[i]);
  }
  (void)s;
}

float legend_width(const Canvas& cv, const std::vector<std::string>& names) {
  float w = 0.0f;
  for (const auto& n : names)
    w = std::max(w, cv.font(FontSize::kNormal)->CalcTextSizeA(cv.font_px(FontSize::kNormal), 1e9f, 0.0f, n.c_str()).x);
  return names.empty() ? 0.0f : w + 2.5f * cv.font_px(FontSize::kNormal) + 10.0f * cv.scale();
}

}  // namespace

std::optional<std::string> find_error_in_chart(const LineChart& c) {
  if (c.series.empty()) return "no series";
  for (const auto& s : c.series)
    if (s.x.size() != s.y.size())
      return "series '" + s.name + "' has " + std::to_string(s.x.size()) + " x and " + std::to_string(s.y.size()) + " y values";
  return std::nullopt;
}

std::optional<std::string> find_error_in_chart(const GroupedBarChart& c) {
  if (c.groups.empty() || c.series.empty()) return "no groups or no series";
  if (c.values.size() != c.series.size()) return "values must have one row per series";
  for (const auto& row : c.values)
    if (row.size() != c.groups.size()) return "each series needs one value per group";
  if (!c.errors.empty() && (c.errors.size() != c.series.size())) return "errors must be empty or shaped like values";
  for (const auto& row : c.errors)
    if (row.size() != c.groups.size()) return "errors must be empty or shaped like values";
  return std::nullopt;
}

std::optional<std::string> find_error_in_chart(const Histogram&) { return std::nullopt; }

void draw_chart(ImDrawList* dl, const Canvas& cv, const Rect& area, const LineChart& c) {
  const float s = cv.scale();
  std::vector<std::string> names;
  for (const auto& ser : c.series) names.push_back(ser.name);
  const float lw = c.series.size() > 1 ? legend_width(cv, names) : 0.0f;
  Axes a;
  a.plot = frame(dl, cv, area, c.title, c.x_label, c.y_label, lw);
  a.log_y = c.log_y;
  a.x0 = a.y0 = 1e300;
  a.x1 = a.y1 = -1e300;
  for (const auto& ser : c.series)
    for (size_t i = 0; i < ser.x.size(); ++i) {
      if (!std::isfinite(ser.x[i]) || !std::isfinite(ser.y[i]) || (c.log_y && ser.y[i] <= 0)) continue;
      a.x0 = std::min(a.x0, ser.x[i]), a.x1 = std::max(a.x1, ser.x[i]);
      a.y0 = std::min(a.y0, ser.y[i]), a.y1 = std::max(a.y1, ser.y[i]);
    }
  if (a.x0 > a.x1) a.x0 = 0, a.x1 = 1, a.y0 = c.log_y ? 1 : 0, a.y1 = c.log_y ? 10 : 1;
  if (a.x1 == a.x0) a.x1 = a.x0 + 1;
  if (c.log_y) {
    a.y0 = std::pow(10.0, std::floor(std::log10(a.y0)));
    a.y1 = std::pow(10.0, std::ceil(std::log10(a.y1)));
    if (a.y1 <= a.y0) a.y1 = a.y0 * 10;
  } else {
    if (a.y0 > 0 && a.y0 < 0.5 * a.y1) a.y0 = 0;
    const double pad = (a.y1 - a.y0) * 0.05 + (a.y1 == a.y0 ? 1.0 : 0.0);
    a.y1 += pad;
    if (a.y0 != 0) a.y0 -= pad;
  }
  y_ticks(dl, cv, a);
  const double xs = nice_step(a.x1 - a.x0, 8);
  ImFont* f = cv.font(FontSize::kSmall);
  const float px = cv.font_px(FontSize::kSmall);
  for (double v = std::ceil(a.x0 / xs - 1e-9) * xs; v <= a.x1 + xs * 1e-6; v += xs) {
    const float x = a.X(v);
    dl->AddLine(ImVec2(x, a.plot.y0), ImVec2(x, a.plot.y1), rgb(kGrid), 1.0f * s);
    draw_text(dl, f, px, x, a.plot.y1 + 5.0f * s, rgb(kInkDim), tick_label(v, xs), Align::kCenter);
  }
  dl->PushClipRect(ImVec2(a.plot.x0, a.plot.y0), ImVec2(a.plot.x1, a.plot.y1), true);
  for (size_t k = 0; k < c.series.size(); ++k) {
    const auto& ser = c.series[k];
    std::vector<ImVec2> pts;
    for (size_t i = 0; i < ser.x.size(); ++i) {
      if (!std::isfinite(ser.x[i]) || !std::isfinite(ser.y[i]) || (c.log_y && ser.y[i] <= 0)) continue;
      const ImVec2 q(a.X(ser.x[i]), a.Y(ser.y[i]));
      if (pts.empty() || std::abs(q.x - pts.back().x) + std::abs(q.y - pts.back().y) > 0.7f || i + 1 == ser.x.size())
        pts.push_back(q);
    }
    if (pts.size() == 1) dl->AddCircleFilled(pts[0], 3.0f * s, rgb(series_color(static_cast<int>(k))));
    if (pts.size() >= 2)
      dl->AddPolyline(pts.data(), static_cast<int>(pts.size()), rgb(series_color(static_cast<int>(k))), 0, 2.0f * s);
  }
  dl->PopClipRect();
  dl->AddRect(ImVec2(a.plot.x0, a.plot.y0), ImVec2(a.plot.x1, a.plot.y1), rgb(kInk), 0.0f, 0, 1.0f * s);
  if (lw > 0) legend(dl, cv, a.plot.x1 + 16.0f * s, a.plot.y0, names);
}

void draw_chart(ImDrawList* dl, const Canvas& cv, const Rect& area, const GroupedBarChart& c) {
  const float s = cv.scale();
  const float lw = legend_width(cv, c.series);
  Axes a;
  a.plot = frame(dl, cv, area, c.title, c.x_label, c.y_label, lw);
  a.x0 = 0, a.x1 = static_cast<double>(c.groups.size());
  a.y0 = 0, a.y1 = 0;
  for (size_t k = 0; k < c.values.size(); ++k)
    for (size_t g = 0; g < c.groups.size(); ++g)
      a.y1 = std::max(a.y1, c.values[k][g] + (c.errors.empty() ? 0.0 : c.errors[k][g]));
  a.y1 = c.y_max ? *c.y_max : (a.y1 <= 0 ? 1.0 : a.y1 * 1.08);
  y_ticks(dl, cv, a);
  ImFont* f = cv.font(FontSize::kNormal);
  const float px = cv.font_px(FontSize::kNormal);
  const double ns = static_cast<double>(c.series.size());
  for (size_t g = 0; g < c.groups.size(); ++g) {
    draw_text(dl, f, px, a.X(static_cast<double>(g) + 0.5), a.plot.y1 + 5.0f * s, rgb(kInk), c.groups[g], Align::kCenter);
    for (size_t k = 0; k < c.series.size(); ++k) {
      const double bx0 = static_cast<double>(g) + 0.1 + 0.8 * static_cast<double>(k) / ns;
      const double bx1 = bx0 + 0.8 / ns;
      const double v = c.values[k][g];
      if (!std::isfinite(v)) continue;
      dl->AddRectFilled(ImVec2(a.X(bx0) + 1.0f * s, a.Y(std::min(v, a.y1))), ImVec2(a.X(bx1) - 1.0f * s, a.Y(0)),
                        rgb(series_color(static_cast<int>(k))));
      if (!c.errors.empty() && c.errors[k][g] > 0) {
        const float xm = 0.5f * (a.X(bx0) + a.X(bx1));
        const float ya = a.Y(std::max(0.0, v - c.errors[k][g])), yb = a.Y(std::min(a.y1, v + c.errors[k][g]));
        dl->AddLine(ImVec2(xm, ya), ImVec2(xm, yb), rgb(kInk), 1.5f * s);
        dl->AddLine(ImVec2(xm - 4 * s, ya), ImVec2(xm + 4 * s, ya), rgb(kInk), 1.5f * s);
        dl->AddLine(ImVec2(xm - 4 * s, yb), ImVec2(xm + 4 * s, yb), rgb(kInk), 1.5f * s);
      }
    }
  }
  dl->AddRect(ImVec2(a.plot.x0, a.plot.y0), ImVec2(a.plot.x1, a.plot.y1), rgb(kInk), 0.0f, 0, 1.0f * s);
  legend(dl, cv, a.plot.x1 + 16.0f * s, a.plot.y0, c.series);
}

void draw_chart(ImDrawList* dl, const Canvas& cv, const Rect& area, const Histogram& c) {
  double lo = c.lo, hi = c.hi;
  if (lo >= hi) {
    lo = 1e300, hi = -1e300;
    for (double v : c.values)
      if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
    if (lo > hi) lo = 0, hi = 1;
    if (lo == hi) hi = lo + 1;
  }
  const int bins = std::max(1, c.bins);
  std::vector<double> counts(static_cast<size_t>(bins), 0.0);
  for (double v : c.values) {
    if (!std::isfinite(v) || v < lo || v > hi) continue;
    const int b = std::min(bins - 1, static_cast<int>((v - lo) / (hi - lo) * bins));
    counts[static_cast<size_t>(b)] += 1;
  }
  const float s = cv.scale();
  Axes a;
  a.plot = frame(dl, cv, area, c.title, c.x_label, c.y_label, 0.0f);
  a.x0 = lo, a.x1 = hi, a.y0 = 0;
  a.y1 = std::max(1.0, *std::max_element(counts.begin(), counts.end()) * 1.08);
  y_ticks(dl, cv, a);
  const double xs = nice_step(hi - lo, 8);
  ImFont* f = cv.font(FontSize::kSmall);
  const float px = cv.font_px(FontSize::kSmall);
  for (double v = std::ceil(lo / xs - 1e-9) * xs; v <= hi + xs * 1e-6; v += xs)
    draw_text(dl, f, px, a.X(v), a.plot.y1 + 5.0f * s, rgb(kInkDim), tick_label(v, xs), Align::kCenter);
  for (int b = 0; b < bins; ++b) {
    const double x0 = lo + (hi - lo) * b / bins, x1 = lo + (hi - lo) * (b + 1) / bins;
    dl->AddRectFilled(ImVec2(a.X(x0) + 0.5f * s, a.Y(counts[static_cast<size_t>(b)])), ImVec2(a.X(x1) - 0.5f * s, a.Y(0)),
                      rgb(series_color(0)));
  }
  dl->AddRect(ImVec2(a.plot.x0, a.plot.y0), ImVec2(a.plot.x1, a.plot.y1), rgb(kInk), 0.0f, 0, 1.0f * s);
}

}  // namespace aeos::render
