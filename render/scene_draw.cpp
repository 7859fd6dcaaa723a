// SceneRenderer: the GL-side of a scene and the drawing of every panel.
// [SECTION] weather raster  [SECTION] panels: hud, zoom, world, legend, timeline
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <thread>

#include "core/geometry/constants.hpp"
#include "core/geometry/orbit.hpp"
#include "render/canvas.hpp"
#include "render/coastline.hpp"
#include "render/draw_util.hpp"
#include "render/gl/gl_api.hpp"
#include "render/scene.hpp"

namespace aeos::render {

namespace {

// Behind the panels: a shade darker than the ocean (the clear colour, so no extra full-frame fill).
constexpr uint32_t kPanelBackground = 0x070F18;

uint32_t blend_rgb(uint32_t under, uint32_t over, int alpha) {
  uint32_t out = 0;
  for (int sh = 0; sh <= 16; sh += 8) {
    const int u = static_cast<int>((under >> sh) & 0xFF), o = static_cast<int>((over >> sh) & 0xFF);
    out |= static_cast<uint32_t>((u * (255 - alpha) + o * alpha + 127) / 255) << sh;
  }
  return out;
}

void put_rgb(uint8_t* px, uint32_t hex) {
  px[0] = static_cast<uint8_t>((hex >> 16) & 0xFF);
  px[1] = static_cast<uint8_t>((hex >> 8) & 0xFF);
  px[2] = static_cast<uint8_t>(hex & 0xFF);
  px[3] = 255;
}

template <class F>
void parallel_rows(int rows, F&& f) {
  const int n = std::clamp(static_cast<int>(std::thread::hardware_concurrency()), 1, 4);
  std::vector<std::thread> th;
  for (int k = 0; k < n; ++k)
    th.emplace_back([&, k] {
      for (int r = k; r < rows; r += n) f(r);
    });
  for (auto& t : th) t.join();
}

// Markers: filled for scheduled and imaged, hollow for the others, crossed for spoiled and missed,
// so states are told apart by shape as well as colour.
void draw_target_marker(ImDrawList* dl, ImVec2 c, float h, TargetState st, const Palette& p, float s) {
  const ImVec2 a(c.x - h, c.y - h), b(c.x + h, c.y + h);
  const uint32_t col = rgb(target_state_color(p, st));
  const uint32_t dark = rgb(0x101418);
  switch (st) {
    case TargetState::kWaiting:
      dl->AddRect(a, b, dark, 0.0f, 0, 3.2f * s);
      dl->AddRect(a, b, col, 0.0f, 0, 1.4f * s);
      break;
    case TargetState::kInWindow:
      dl->AddRect(a, b, dark, 0.0f, 0, 4.4f * s);
      dl->AddRect(a, b, col, 0.0f, 0, 2.6f * s);
      break;
    case TargetState::kScheduled:
    case TargetState::kUseful:
      dl->AddRectFilled(a, b, col);
      dl->AddRect(ImVec2(a.x - 0.5f, a.y - 0.5f), ImVec2(b.x + 0.5f, b.y + 0.5f), dark, 0.0f, 0, 1.0f * s);
      break;
    case TargetState::kDiscarded:
      dl->AddRectFilled(a, b, col);
      dl->AddLine(ImVec2(a.x + 1.5f * s, a.y + 1.5f * s), ImVec2(b.x - 1.5f * s, b.y - 1.5f * s), dark, 1.6f * s);
      dl->AddLine(ImVec2(a.x + 1.5f * s, b.y - 1.5f * s), ImVec2(b.x - 1.5f * s, a.y + 1.5f * s), dark, 1.6f * s);
      break;
    case TargetState::kMissed:
      dl->AddRectFilled(a, b, rgb(0x101418, 160));
      dl->AddRect(a, b, col, 0.0f, 0, 1.4f * s);
      dl->AddLine(a, b, col, 1.4f * s);
      dl->AddLine(ImVec2(a.x, b.y), ImVec2(b.x, a.y), col, 1.4f * s);
      break;
  }
}

// A polyline cut to the runs of segments that touch `clip` grown by `margin`: a long coastline or
// track of which only a stretch is in view costs only that stretch. Every segment ImGui gets is
// a triangle pair (or four) that software GL sets up even where it is clipped away; off-view
// coastline points were 15 000 of the studio's 26 000 vertices a frame (issue 6).
void add_polyline_clipped(ImDrawList* dl, const std::vector<ImVec2>& pts, const Rect& clip, float margin,
                          uint32_t col, float thickness) {
  std::vector<ImVec2> run;
  auto flush = [&] {
    if (run.size() >= 2) dl->AddPolyline(run.data(), static_cast<int>(run.size()), col, 0, thickness);
    run.clear();
  };
  for (size_t i = 1; i < pts.size(); ++i) {
    const ImVec2 a = pts[i - 1], b = pts[i];
    const bool touches = std::max(a.x, b.x) >= clip.x0 - margin && std::min(a.x, b.x) <= clip.x1 + margin &&
                         std::max(a.y, b.y) >= clip.y0 - margin && std::min(a.y, b.y) <= clip.y1 + margin;
    if (!touches) {
      flush();
      continue;
    }
    if (run.empty()) run.push_back(a);
    run.push_back(b);
  }
  flush();
}

// An image whose texels are all opaque, drawn with blending off: the same pixels, and software GL
// then writes them without reading the framebuffer back.
void add_opaque_image(ImDrawList* dl, ImTextureID tex, ImVec2 a, ImVec2 b) {
  dl->AddCallback([](const ImDrawList*, const ImDrawCmd*) { glDisable(GL_BLEND); }, nullptr);
  dl->AddImage(tex, a, b);
  dl->AddCallback(ImDrawCallback_ResetRenderState, nullptr);
}

void draw_panel_frame(ImDrawList* dl, const Rect& r, const Palette& p, float s) {
  dl->AddRect(ImVec2(r.x0, r.y0), ImVec2(r.x1, r.y1), rgb(p.panel_frame), 0.0f, 0, 1.0f * s);
}

void draw_panel_title(ImDrawList* dl, Canvas& cv, const Rect& r, const Palette& p, const std::string& title) {
  const float s = cv.scale();
  ImFont* f = cv.font(FontSize::kSmall);
  const float px = cv.font_px(FontSize::kSmall);
  const ImVec2 sz = f->CalcTextSizeA(px, 1e9f, 0.0f, title.c_str());
  dl->AddRectFilled(ImVec2(r.x0, r.y0), ImVec2(r.x0 + sz.x + 12.0f * s, r.y0 + sz.y + 6.0f * s), rgb(0x000000, 150));
  draw_text(dl, f, px, r.x0 + 6.0f * s, r.y0 + 3.0f * s, rgb(p.text), title);
}

const std::vector<uint8_t>& world_land_rgba(const Palette& p, int* w, int* h) {
  static const int kW = 1440, kH = 720;
  static const std::vector<uint8_t> img = [&] {
    const LandMask& m = land_mask();
    const int f = m.width / kW;
    std::vector<uint8_t> out(static_cast<size_t>(kW) * kH * 4);
    parallel_rows(kH, [&](int r) {
      for (int c = 0; c < kW; ++c) {
        int n = 0;
        for (int dy = 0; dy < f; ++dy)
          for (int dx = 0; dx < f; ++dx)
            n += m.land[static_cast<size_t>(r * f + dy) * static_cast<size_t>(m.width) + static_cast<size_t>(c * f + dx)];
        put_rgb(&out[(static_cast<size_t>(r) * kW + static_cast<size_t>(c)) * 4],
                blend_rgb(p.background, p.land, n * 255 / (f * f)));
      }
    });
    return out;
  }();
  *w = kW;
  *h = kH;
  return img;
}

// The world map's static layer at the panel's own pixel grid: land (bilinear from the 1440 x 720
// raster) and the coastlines as anti-aliased lines of `line_px` (coverage by distance to each
// segment, the largest per pixel, blended once). Drawn as one image it replaces about 55 000
// polyline vertices per frame, a third of the studio's frame time under llvmpipe (issue 6).
std::vector<uint8_t> bake_world_base(const Palette& p, int ox, int oy, int w, int h, const Rect& r,
                                     const std::vector<std::vector<Px>>& arcs, float line_px) {
  int lw = 0, lh = 0;
  const std::vector<uint8_t>& land = world_land_rgba(p, &lw, &lh);
  std::vector<uint8_t> out(static_cast<size_t>(w) * static_cast<size_t>(h) * 4, 255);
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      // Texel centre in land-raster coordinates (texel centres at +0.5), clamped at the edges.
      const double u = (ox + i + 0.5 - r.x0) / r.w() * lw - 0.5, v = (oy + j + 0.5 - r.y0) / r.h() * lh - 0.5;
      const int u0 = std::clamp(static_cast<int>(std::floor(u)), 0, lw - 1), v0 = std::clamp(static_cast<int>(std::floor(v)), 0, lh - 1);
      const int u1 = std::min(u0 + 1, lw - 1), v1 = std::min(v0 + 1, lh - 1);
      const double fu = std::clamp(u - u0, 0.0, 1.0), fv = std::clamp(v - v0, 0.0, 1.0);
      uint8_t* o = &out[(static_cast<size_t>(j) * static_cast<size_t>(w) + static_cast<size_t>(i)) * 4];
      for (int c = 0; c < 3; ++c) {
        auto L = [&](int x, int y) { return static_cast<double>(land[(static_cast<size_t>(y) * static_cast<size_t>(lw) + static_cast<size_t>(x)) * 4 + static_cast<size_t>(c)]); };
        const double val = (1 - fv) * ((1 - fu) * L(u0, v0) + fu * L(u1, v0)) + fv * ((1 - fu) * L(u0, v1) + fu * L(u1, v1));
        o[c] = static_cast<uint8_t>(std::lround(val));
      }
    }
  std::vector<float> cover(static_cast<size_t>(w) * static_cast<size_t>(h), 0.0f);
  const float half = 0.5f * line_px, reach = half + 1.0f;
  for (const auto& arc : arcs)
    for (size_t k = 1; k < arc.size(); ++k) {
      const float ax = arc[k - 1].x - static_cast<float>(ox), ay = arc[k - 1].y - static_cast<float>(oy);
      const float bx = arc[k].x - static_cast<float>(ox), by = arc[k].y - static_cast<float>(oy);
      const float dx = bx - ax, dy = by - ay, len2 = dx * dx + dy * dy;
      const int i0 = std::max(0, static_cast<int>(std::floor(std::min(ax, bx) - reach)));
      const int i1 = std::min(w - 1, static_cast<int>(std::ceil(std::max(ax, bx) + reach)));
      const int j0 = std::max(0, static_cast<int>(std::floor(std::min(ay, by) - reach)));
      const int j1 = std::min(h - 1, static_cast<int>(std::ceil(std::max(ay, by) + reach)));
      for (int j = j0; j <= j1; ++j)
        for (int i = i0; i <= i1; ++i) {
          const float px = static_cast<float>(i) + 0.5f, py = static_cast<float>(j) + 0.5f;
          const float tt = len2 > 0.0f ? std::clamp(((px - ax) * dx + (py - ay) * dy) / len2, 0.0f, 1.0f) : 0.0f;
          const float ex = ax + tt * dx - px, ey = ay + tt * dy - py;
          const float cov = std::clamp(half + 0.5f - std::sqrt(ex * ex + ey * ey), 0.0f, 1.0f) * std::min(1.0f, line_px);
          float& c = cover[static_cast<size_t>(j) * static_cast<size_t>(w) + static_cast<size_t>(i)];
          c = std::max(c, cov);
        }
    }
  for (size_t q = 0; q < cover.size(); ++q) {
    if (cover[q] <= 0.0f) continue;
    uint8_t* o = &out[q * 4];
    const uint32_t under = (static_cast<uint32_t>(o[0]) << 16) | (static_cast<uint32_t>(o[1]) << 8) | o[2];
    put_rgb(o, blend_rgb(under, p.coastline, static_cast<int>(std::lround(255.0f * cover[q]))));
  }
  return out;
}

}  // namespace

// [SECTION] weather raster ---------------------------------------------------------------------

SceneRenderer::SceneRenderer(Canvas& canvas, const Scene& scene, double t_from_s, double t_to_s)
    : canvas_(canvas), scene_(scene), layout_(SceneLayout::for_size(canvas.width(), canvas.height())) {
  const Instance& inst = scene.instance();
  const StripFrame& frame = inst.weather.frame;
  // Ground track every 5 s over the whole observation period and the requested span.
  const double t0 = std::min(0.0, t_from_s), t1 = std::max(scene.t_end_s(), t_to_s);
  for (double t = t0;; t += 5.0) {
    const double tt = std::min(t, t1);
    track_t_.push_back(tt);
    track_ll_.push_back(scene.satellite_latlon(tt));
    track_km_.push_back(scene.satellite_strip_km(tt));
    if (tt >= t1) break;
  }
  // Coastlines in strip km (for the zoomed view) and on the world map (simplified to ~1 px).
  const WorldProjection wp{layout_.world};
  for (const auto& arc : coastlines().arcs) {
    std::vector<StripKm> piece;
    auto flush = [&] {
      if (piece.size() >= 2) {
        std::array<double, 4> bb{1e300, -1e300, 1e300, -1e300};
        for (const StripKm& k : piece) {
          bb[0] = std::min(bb[0], k.along), bb[1] = std::max(bb[1], k.along);
          bb[2] = std::min(bb[2], k.cross), bb[3] = std::max(bb[3], k.cross);
        }
        if (bb[2] < 3000.0 && bb[3] > -3000.0) {
          coast_km_.push_back(piece);
          coast_bbox_.push_back(bb);
        }
      }
      piece.clear();
    };
    for (const LatLon& ll : arc) {
      const StripKm k = strip_km_of(frame, ll);
      if (!piece.empty() && std::abs(k.along - piece.back().along) > 1000.0) flush();
      piece.push_back(k);
    }
    flush();
    std::vector<Px> px;
    for (size_t i = 0; i < arc.size(); ++i) {
      const Px q = wp.to_px(arc[i]);
      if (i > 0 && std::abs(arc[i].lon_deg - arc[i - 1].lon_deg) > 180.0) {
        if (px.size() >= 2) coast_world_px_.push_back(px);
        px.clear();
      }
      if (px.empty() || std::abs(q.x - px.back().x) + std::abs(q.y - px.back().y) > 0.8f || i + 1 == arc.size())
        px.push_back(q);
    }
    if (px.size() >= 2) coast_world_px_.push_back(px);
  }
  {
    const Rect& r = layout_.world;
    world_ox_ = static_cast<int>(std::floor(r.x0));
    world_oy_ = static_cast<int>(std::floor(r.y0));
    const int w = static_cast<int>(std::ceil(r.x1)) - world_ox_, h = static_cast<int>(std::ceil(r.y1)) - world_oy_;
    const std::vector<uint8_t> base = bake_world_base(palette_, world_ox_, world_oy_, w, h, r, coast_world_px_, 1.0f * layout_.scale);
    world_land_tex_ = std::make_unique<Texture>(w, h, base.data(), false);
    coast_world_px_.clear();  // baked
  }
  // Timeline lanes: each window in the first lane free by its start (windows are sorted by start).
  std::vector<double> lane_end;
  for (const Target& tg : inst.targets) {
    size_t l = 0;
    while (l < lane_end.size() && lane_end[l] + 2.0 > tg.window.start_s) ++l;
    if (l == lane_end.size()) lane_end.push_back(0.0);
    lane_end[l] = tg.window.end_s;
    lane_.push_back(static_cast<int>(l));
  }
  lanes_ = std::max<int>(1, static_cast<int>(lane_end.size()));
  build_weather_raster(t_from_s, t_to_s);
}

SceneRenderer::~SceneRenderer() = default;

void SceneRenderer::build_weather_raster(double t_from_s, double t_to_s) {
  const Instance& inst = scene_.instance();
  const StripFrame& frame = inst.weather.frame;
  const double kpp = layout_.zoom_km_per_px();
  const double half_along = 0.5 * layout_.zoom.h() * kpp + 30.0, half_cross = 0.5 * layout_.zoom.w() * kpp + 30.0;
  double a0 = 1e300, a1 = -1e300, c0 = 1e300, c1 = -1e300;
  for (double t = t_from_s;; t += 10.0) {
    const StripKm k = scene_.satellite_strip_km(std::min(t, t_to_s));
    a0 = std::min(a0, k.along - half_along), a1 = std::max(a1, k.along + half_along);
    c0 = std::min(c0, k.cross - half_cross), c1 = std::max(c1, k.cross + half_cross);
    if (t >= t_to_s) break;
  }
  const CloudField& cf = inst.weather.clouds;
  const TurbulenceField& tf = inst.weather.turbulence;
  const double r_cloud = kEarthRadiusKm + cf.params.altitude_km, r_turb = kEarthRadiusKm + tf.params.altitude_km;
  const double k_cloud = cf.params.cell_km * kEarthRadiusKm / r_cloud;  // ground km per cloud cell
  const double k_turb = tf.params.cell_km * kEarthRadiusKm / r_turb;
  constexpr int64_t kMaxCells = 16000;
  auto cells = [&](double lo, double hi, int64_t* i0, int64_t* i1) {
    *i0 = static_cast<int64_t>(std::floor(lo / k_cloud));
    *i1 = static_cast<int64_t>(std::floor(hi / k_cloud));
    if (*i1 - *i0 + 1 > kMaxCells) {  // very long spans: keep the middle (the texture limit)
      const int64_t mid = (*i0 + *i1) / 2;
      *i0 = mid - kMaxCells / 2, *i1 = mid + kMaxCells / 2 - 1;
    }
  };
  cells(a0, a1, &raster_ix0_, &raster_ix1_);
  cells(c0, c1, &raster_iy0_, &raster_iy1_);
  // Turbulence cells above the threshold over the same span.
  tix0_ = static_cast<int64_t>(std::floor(raster_ix0_ * k_cloud / k_turb)) - 1;
  tix1_ = static_cast<int64_t>(std::floor((raster_ix1_ + 1) * k_cloud / k_turb)) + 1;
  tiy0_ = static_cast<int64_t>(std::floor(raster_iy0_ * k_cloud / k_turb)) - 1;
  tiy1_ = static_cast<int64_t>(std::floor((raster_iy1_ + 1) * k_cloud / k_turb)) + 1;
  const int64_t tny = tiy1_ - tiy0_ + 1;
  hot_.assign(static_cast<size_t>((tix1_ - tix0_ + 1) * tny), 0);
  parallel_rows(static_cast<int>(tix1_ - tix0_ + 1), [&](int r) {
    for (int64_t iy = tiy0_; iy <= tiy1_; ++iy)
      hot_[static_cast<size_t>(r * tny + (iy - tiy0_))] = cn2_of_cell(tf, tix0_ + r, iy) > tf.params.cn2_max;
  });
  // Texel (row, col) is cloud cell (ix1 - row, iy1 - col): top = furthest along, left = +cross.
  const int w = static_cast<int>(raster_iy1_ - raster_iy0_ + 1), h = static_cast<int>(raster_ix1_ - raster_ix0_ + 1);
  std::vector<uint8_t> img(static_cast<size_t>(w) * static_cast<size_t>(h) * 4);
  const LandMask& land = land_mask();
  constexpr int kStep = 8;  // lat/lon computed every 8 cells and interpolated (the map is smooth)
  const int gw = w / kStep + 2, gh = h / kStep + 2;
  std::vector<LatLon> grid(static_cast<size_t>(gw) * static_cast<size_t>(gh));
  parallel_rows(gh, [&](int gr) {
    for (int gc = 0; gc < gw; ++gc) {
      const double along = (static_cast<double>(raster_ix1_ - gr * kStep) + 0.5) * k_cloud;
      const double cross = (static_cast<double>(raster_iy1_ - gc * kStep) + 0.5) * k_cloud;
      grid[static_cast<size_t>(gr * gw + gc)] = latlon_of(frame, {along, cross});
    }
  });
  parallel_rows(h, [&](int row) {
    const int64_t ix = raster_ix1_ - row;
    const int gr = row / kStep;
    const double fr = static_cast<double>(row % kStep) / kStep;
    const int64_t tix = static_cast<int64_t>(std::floor((static_cast<double>(ix) + 0.5) * k_cloud / k_turb));
    for (int col = 0; col < w; ++col) {
      const int64_t iy = raster_iy1_ - col;
      const int gc = col / kStep;
      const double fc = static_cast<double>(col % kStep) / kStep;
      auto g = [&](int r, int c) { return grid[static_cast<size_t>(r * gw + c)]; };
      const LatLon p00 = g(gr, gc), p01 = g(gr, gc + 1), p10 = g(gr + 1, gc), p11 = g(gr + 1, gc + 1);
      auto lerp_lon = [](double a, double b, double f) {
        const double d = wrap_deg_180(b - a);
        return a + f * d;
      };
      const double lat = (1 - fr) * ((1 - fc) * p00.lat_deg + fc * p01.lat_deg) + fr * ((1 - fc) * p10.lat_deg + fc * p11.lat_deg);
      const double lon = lerp_lon(lerp_lon(p00.lon_deg, p01.lon_deg, fc), lerp_lon(p10.lon_deg, p11.lon_deg, fc), fr);
      uint32_t c = land.at({lat, wrap_deg_180(lon)}) ? palette_.land : palette_.background;
      const int64_t tiy = static_cast<int64_t>(std::floor((static_cast<double>(iy) + 0.5) * k_cloud / k_turb));
      if (hot_[static_cast<size_t>((tix - tix0_) * tny + (tiy - tiy0_))]) c = blend_rgb(c, palette_.turbulence, kTurbulenceAlpha);
      if (is_cloudy(cf, ix, iy)) c = blend_rgb(c, palette_.cloud, kCloudAlpha);
      put_rgb(&img[(static_cast<size_t>(row) * static_cast<size_t>(w) + static_cast<size_t>(col)) * 4], c);
    }
  });
  weather_tex_ = std::make_unique<Texture>(w, h, img.data(), true);
}

// [SECTION] panels -----------------------------------------------------------------------------

void SceneRenderer::render(double t_s, const FrameView& view) const {
  ImDrawList* dl = canvas_.begin_frame();
  draw(dl, t_s, view);
  canvas_.end_frame(kPanelBackground);
}

void SceneRenderer::render_at(int x0, int y0, int target_w, int target_h, double t_s, const FrameView& view) const {
  ImDrawList* dl = canvas_.begin_frame();
  draw(dl, t_s, view);
  canvas_.end_frame_at(x0, y0, target_w, target_h, kPanelBackground);
}

void SceneRenderer::draw(ImDrawList* dl, double t_s, const FrameView& view) const {
  draw_zoom(dl, t_s, view);
  draw_world(dl, t_s, view);
  draw_legend(dl);
  draw_timeline(dl, t_s, view);
  draw_hud(dl, t_s);
}

StripView SceneRenderer::zoom_view(double t_s, const FrameView& view) const {
  StripView v = scene_.zoom_view(layout_, t_s);
  if (!view.follow_satellite) v.center = view.center;
  if (view.zoom > 0.0) v.km_per_px /= view.zoom;
  return v;
}

std::pair<double, double> SceneRenderer::timeline_span(double t_s, const FrameView& view) const {
  if (view.timeline_t1_s > view.timeline_t0_s) return {view.timeline_t0_s, view.timeline_t1_s};
  return {0.0, std::max(scene_.t_end_s(), t_s)};
}

SceneRenderer::TimelineBox SceneRenderer::timeline_box() const {
  const float s = layout_.scale;
  const Rect& r = layout_.timeline;
  const float px = canvas_.font_px(FontSize::kSmall);
  TimelineBox b{r.x0 + 8.0f * s, r.x1 - 8.0f * s, r.y0 + px + 8.0f * s, r.y1 - px - 8.0f * s, 0.0f};
  b.lane_h = (b.bottom - b.top) / static_cast<float>(lanes_);
  return b;
}

float SceneRenderer::timeline_x(double t, double t_s, const FrameView& view) const {
  const auto [a, z] = timeline_span(t_s, view);
  const TimelineBox b = timeline_box();
  return b.left + static_cast<float>((t - a) / (z - a)) * (b.right - b.left);
}

double SceneRenderer::timeline_t_at(float x, double t_s, const FrameView& view) const {
  const auto [a, z] = timeline_span(t_s, view);
  const TimelineBox b = timeline_box();
  return a + static_cast<double>((x - b.left) / (b.right - b.left)) * (z - a);
}

float SceneRenderer::marker_half_px(const StripView& v) const {
  return std::max(5.0f * layout_.scale,
                  static_cast<float>(0.5 * scene_.instance().scenario.targets.side_km / v.km_per_px));
}

int SceneRenderer::target_at(Px p, double t_s, const FrameView& view) const {
  const Instance& inst = scene_.instance();
  int best = -1;
  float best_d = 1e30f;
  auto consider = [&](int i, float d, float reach) {
    if (d <= reach && d < best_d) best = i, best_d = d;
  };
  if (layout_.zoom.contains(p)) {
    const StripView v = zoom_view(t_s, view);
    const float reach = marker_half_px(v) + 3.0f * layout_.scale;
    for (int i = 0; i < inst.n_targets(); ++i) {
      const Px c = v.to_px(scene_.target_km_[static_cast<size_t>(i)]);
      consider(i, std::max(std::abs(c.x - p.x), std::abs(c.y - p.y)), reach);
    }
  } else if (layout_.world.contains(p)) {
    const WorldProjection wp{layout_.world};
    for (int i = 0; i < inst.n_targets(); ++i) {
      const Px c = wp.to_px(inst.targets[static_cast<size_t>(i)].center);
      consider(i, std::hypot(c.x - p.x, c.y - p.y), 4.0f * layout_.scale);
    }
  } else if (layout_.timeline.contains(p)) {
    const TimelineBox b = timeline_box();
    const int lane = static_cast<int>(std::floor((p.y - b.top) / b.lane_h));
    const float slack = 3.0f * layout_.scale;
    for (int i = 0; i < inst.n_targets(); ++i) {
      if (lane_[static_cast<size_t>(i)] != lane) continue;
      const Window& w = inst.targets[static_cast<size_t>(i)].window;
      const float x0 = timeline_x(w.start_s, t_s, view), x1 = timeline_x(w.end_s, t_s, view);
      const float d = p.x < x0 ? x0 - p.x : p.x > x1 ? p.x - x1 : 0.0f;
      consider(i, d, slack);
    }
  }
  return best;
}

void SceneRenderer::draw_hud(ImDrawList* dl, double t_s) const {
  const float s = layout_.scale;
  const Rect& r = layout_.hud;
  dl->AddRectFilled(ImVec2(r.x0, r.y0), ImVec2(r.x1, r.y1), rgb(0x000000));
  const ScheduleMetrics m = scene_.metrics_at(t_s);
  const Schedule& sch = scene_.schedule();
  char buf[512];
  const int mm = static_cast<int>(t_s / 60.0), ss = static_cast<int>(t_s) % 60;
  std::snprintf(buf, sizeof buf,
                "t = %7.1f s (%02d:%02d)   %s   profit %.2f of %.2f   precision %.0f %%   discarded %d   "
                "energy waste %.1f kJ   images %d/%zu",
                t_s, mm, ss, sch.algorithm.c_str(), m.profit, sch.total_profit(), 100.0 * m.precision, m.discarded,
                m.wasted_energy_j / 1000.0, m.n_scheduled, sch.observations.size());
  const float fy = r.y0 + 0.5f * (r.h() - canvas_.font_px(FontSize::kNormal));
  draw_text(dl, canvas_.font(FontSize::kNormal), canvas_.font_px(FontSize::kNormal), r.x0 + 10.0f * s, fy,
            rgb(palette_.text), buf);
  const float text_w = canvas_.font(FontSize::kNormal)->CalcTextSizeA(canvas_.font_px(FontSize::kNormal), 1e9f, 0.0f, buf).x;
  const float title_w = canvas_.font(FontSize::kSmall)
                            ->CalcTextSizeA(canvas_.font_px(FontSize::kSmall), 1e9f, 0.0f, scene_.options().title.c_str())
                            .x;
  if (!scene_.options().title.empty() && r.x0 + 30.0f * s + text_w + title_w < r.x1)  // only where it fits
    draw_text(dl, canvas_.font(FontSize::kSmall), canvas_.font_px(FontSize::kSmall), r.x1 - 10.0f * s,
              r.y0 + 0.5f * (r.h() - canvas_.font_px(FontSize::kSmall)), rgb(palette_.text_dim), scene_.options().title,
              Align::kRight);
}

void SceneRenderer::draw_zoom(ImDrawList* dl, double t_s, const FrameView& view) const {
  const float s = layout_.scale;
  const Rect& r = layout_.zoom;
  const Instance& inst = scene_.instance();
  const StripView v = zoom_view(t_s, view);
  auto P = [&](const StripKm& k) { return iv(v.to_px(k)); };
  dl->PushClipRect(ImVec2(r.x0, r.y0), ImVec2(r.x1, r.y1), true);
  // Land, turbulence and clouds: one texture in strip coordinates.
  const double k_cloud = inst.weather.clouds.params.cell_km * kEarthRadiusKm /
                         (kEarthRadiusKm + inst.weather.clouds.params.altitude_km);
  // Ocean only where the raster does not reach (it covers the whole view during its span, and
  // software GL pays for every filled pixel).
  const bool covered = v.along_min() >= static_cast<double>(raster_ix0_) * k_cloud &&
                       v.along_max() <= static_cast<double>(raster_ix1_ + 1) * k_cloud &&
                       v.cross_min() >= static_cast<double>(raster_iy0_) * k_cloud &&
                       v.cross_max() <= static_cast<double>(raster_iy1_ + 1) * k_cloud;
  if (!covered) dl->AddRectFilled(ImVec2(r.x0, r.y0), ImVec2(r.x1, r.y1), rgb(palette_.background));
  add_opaque_image(dl, weather_tex_->id(),
               P({static_cast<double>(raster_ix1_ + 1) * k_cloud, static_cast<double>(raster_iy1_ + 1) * k_cloud}),
               P({static_cast<double>(raster_ix0_) * k_cloud, static_cast<double>(raster_iy0_) * k_cloud}));
  // Coastlines.
  std::vector<ImVec2> pts;
  for (size_t i = 0; i < coast_km_.size(); ++i) {
    const auto& bb = coast_bbox_[i];
    if (bb[1] < v.along_min() || bb[0] > v.along_max() || bb[3] < v.cross_min() || bb[2] > v.cross_max()) continue;
    pts.clear();
    for (const StripKm& k : coast_km_[i]) {
      const ImVec2 q = P(k);
      if (pts.empty() || std::abs(q.x - pts.back().x) + std::abs(q.y - pts.back().y) > 2.0f) pts.push_back(q);
    }
    // A whole-pixel width takes ImGui's textured anti-aliased line path: 2 vertices a point
    // instead of 4, which matters for the hundreds of coastline points in view.
    add_polyline_clipped(dl, pts, r, 4.0f * s, rgb(palette_.coastline), std::max(1.0f, std::round(s)));
  }
  // Field of regard: the outline only. A tinted fill costs a blended pass over a quarter of the
  // panel each frame under software GL (about 1 ms of the studio's 16 ms budget, issue 6).
  pts.clear();
  for (const StripKm& k : scene_.field_of_regard(t_s)) pts.push_back(P(k));
  dl->AddPolyline(pts.data(), static_cast<int>(pts.size()), rgb(palette_.field_of_regard, 230), ImDrawFlags_Closed,
                  2.0f * s);
  // Ground track: flown solid, coming dashed.
  pts.clear();
  for (size_t i = 0; i < track_t_.size() && track_t_[i] <= t_s; ++i) pts.push_back(P(track_km_[i]));
  const ImVec2 sat = P(scene_.satellite_strip_km(t_s));
  pts.push_back(sat);
  add_polyline_clipped(dl, pts, r, 8.0f * s, rgb(0x000000, 200), 4.5f * s);
  add_polyline_clipped(dl, pts, r, 8.0f * s, rgb(palette_.track_flown), 2.5f * s);
  pts.clear();
  pts.push_back(sat);
  for (size_t i = 0; i < track_t_.size(); ++i) {
    if (track_t_[i] <= t_s) continue;
    pts.push_back(P(track_km_[i]));
    if (pts.back().y < r.y0 - 50.0f) break;
  }
  // Dashes along the coming track, at a fixed spacing along its length.
  for (int pass = 0; pass < 2; ++pass) {
    float carry = 0.0f;
    for (size_t i = 1; i < pts.size(); ++i) {
      const float dx = pts[i].x - pts[i - 1].x, dy = pts[i].y - pts[i - 1].y;
      const float len = std::sqrt(dx * dx + dy * dy);
      const float period = 14.0f * s, dash = 8.0f * s;
      for (float u = -carry; u < len; u += period) {
        const float a = std::max(0.0f, u), b = std::min(len, u + dash);
        if (b <= a) continue;
        const ImVec2 p0(pts[i - 1].x + dx * a / len, pts[i - 1].y + dy * a / len);
        const ImVec2 p1(pts[i - 1].x + dx * b / len, pts[i - 1].y + dy * b / len);
        if (pass == 0) dl->AddLine(p0, p1, rgb(0x000000, 200), 4.0f * s);
        else dl->AddLine(p0, p1, rgb(palette_.track_coming), 2.0f * s);
      }
      carry = std::fmod(carry + len, 14.0f * s);
    }
  }
  // Pointing lines of past captures (faint), and the latest one bright while it is recent.
  const Schedule& sch = scene_.schedule();
  const Observation* latest = nullptr;
  for (const Observation& o : sch.observations) {
    if (o.node.t_s > t_s) break;
    latest = &o;
    const ImVec2 from = P(scene_.satellite_strip_km(o.node.t_s));
    dl->AddLine(from, P(scene_.target_km_[static_cast<size_t>(o.node.target)]), rgb(palette_.pointing, 70), 1.0f * s);
  }
  if (latest != nullptr && t_s - latest->node.t_s < 6.0)
    dl->AddLine(sat, P(scene_.target_km_[static_cast<size_t>(latest->node.target)]), rgb(palette_.pointing, 255),
                2.5f * s);
  // Next capture: dashed pointing line.
  for (const Observation& o : sch.observations)
    if (o.node.t_s > t_s) {
      draw_dashed(dl, sat, P(scene_.target_km_[static_cast<size_t>(o.node.target)]), rgb(palette_.pointing, 160),
                  1.4f * s, 5.0f * s, 4.0f * s);
      break;
    }
  // Targets (marker size: the true 5 km square, at least 8 design pixels), then their order labels
  // where they fit without overlapping another.
  const float half = marker_half_px(v);
  std::vector<Rect> placed;
  ImFont* fsm = canvas_.font(FontSize::kSmall);
  const float fpx = canvas_.font_px(FontSize::kSmall);
  for (int i = 0; i < inst.n_targets(); ++i) {
    const ImVec2 c = P(scene_.target_km_[static_cast<size_t>(i)]);
    if (c.x < r.x0 - 20 || c.x > r.x1 + 20 || c.y < r.y0 - 20 || c.y > r.y1 + 20) continue;
    draw_target_marker(dl, c, half, scene_.state_at(i, t_s), palette_, s);
    placed.push_back({c.x - half, c.y - half, c.x + half, c.y + half});
  }
  for (int i = 0; i < inst.n_targets(); ++i) {
    const int k = scene_.order_of(i);
    if (k < 0) continue;
    const ImVec2 c = P(scene_.target_km_[static_cast<size_t>(i)]);
    if (!layout_.zoom.contains({c.x, c.y})) continue;
    const std::string label = std::to_string(k + 1);
    const ImVec2 sz = fsm->CalcTextSizeA(fpx, 1e9f, 0.0f, label.c_str());
    const Rect lr{c.x + half + 2.0f * s, c.y - half - sz.y + 2.0f * s, c.x + half + 2.0f * s + sz.x, c.y - half + 2.0f * s};
    bool free = true;
    for (const Rect& o : placed)
      if (lr.x0 < o.x1 && lr.x1 > o.x0 && lr.y0 < o.y1 && lr.y1 > o.y0) free = false;
    if (!free) continue;
    placed.push_back(lr);
    dl->AddRectFilled(ImVec2(lr.x0 - 1, lr.y0), ImVec2(lr.x1 + 1, lr.y1), rgb(0x000000, 140));
    draw_text(dl, fsm, fpx, lr.x0, lr.y0, rgb(palette_.text), label);
  }
  // Selection and hover rings.
  for (int i : {view.hovered_target, view.selected_target}) {
    if (i < 0 || i >= inst.n_targets()) continue;
    const ImVec2 c = P(scene_.target_km_[static_cast<size_t>(i)]);
    const bool sel = i == view.selected_target;
    dl->AddCircle(c, half * 1.6f + 6.0f * s, rgb(0x000000), 32, (sel ? 5.0f : 3.5f) * s);
    dl->AddCircle(c, half * 1.6f + 6.0f * s, rgb(palette_.cursor, sel ? 255 : 180), 32, (sel ? 2.5f : 1.5f) * s);
  }
  // Satellite.
  dl->AddCircleFilled(sat, 7.0f * s, rgb(0x000000), 24);
  dl->AddCircleFilled(sat, 5.5f * s, rgb(palette_.satellite), 24);
  dl->PopClipRect();
  draw_panel_frame(dl, r, palette_, s);
  draw_panel_title(dl, canvas_, r, palette_,
                   std::string(view.follow_satellite ? "Following the satellite" : "Free view") +
                       ": flight direction up, " + fmt("%.1f", v.km_per_px) + " km/px");
  // Scale bar, 200 km.
  const float bar = static_cast<float>(200.0 / v.km_per_px);
  const ImVec2 b0(r.x1 - 16.0f * s - bar, r.y1 - 14.0f * s);
  dl->AddRectFilled(ImVec2(b0.x - 6 * s, b0.y - canvas_.font_px(FontSize::kSmall) - 8 * s), ImVec2(r.x1 - 10 * s, r.y1 - 6 * s),
                    rgb(0x000000, 150));
  dl->AddLine(b0, ImVec2(b0.x + bar, b0.y), rgb(palette_.text), 2.0f * s);
  draw_text(dl, fsm, fpx, b0.x + 0.5f * bar, b0.y - fpx - 4.0f * s, rgb(palette_.text), "200 km", Align::kCenter);
}

void SceneRenderer::draw_world(ImDrawList* dl, double t_s, const FrameView& view) const {
  const float s = layout_.scale;
  const Rect& r = layout_.world;
  const WorldProjection wp{r};
  dl->PushClipRect(ImVec2(r.x0, r.y0), ImVec2(r.x1, r.y1), true);
  // Land and coastlines: one image, texel for pixel (baked in the constructor).
  add_opaque_image(dl, world_land_tex_->id(), ImVec2(static_cast<float>(world_ox_), static_cast<float>(world_oy_)),
               ImVec2(static_cast<float>(world_ox_ + world_land_tex_->width()),
                      static_cast<float>(world_oy_ + world_land_tex_->height())));
  for (int lon = -180; lon <= 180; lon += 30) {
    const float x = wp.to_px({0.0, static_cast<double>(lon)}).x;
    dl->AddLine(ImVec2(x, r.y0), ImVec2(x, r.y1), rgb(palette_.graticule, 255), lon == 0 ? 1.5f * s : 1.0f * s);
  }
  for (int lat = -60; lat <= 60; lat += 30) {
    const float y = wp.to_px({static_cast<double>(lat), 0.0}).y;
    dl->AddLine(ImVec2(r.x0, y), ImVec2(r.x1, y), rgb(palette_.graticule, 255), lat == 0 ? 1.5f * s : 1.0f * s);
  }
  std::vector<ImVec2> pts;
  // Ground track, flown and coming (split where it crosses the antimeridian).
  auto track = [&](bool flown) {
    pts.clear();
    for (size_t i = 0; i < track_t_.size(); ++i) {
      if ((track_t_[i] <= t_s) != flown) continue;
      if (!pts.empty() && std::abs(iv(wp.to_px(track_ll_[i])).x - pts.back().x) > 0.5f * r.w()) {
        dl->AddPolyline(pts.data(), static_cast<int>(pts.size()), rgb(flown ? palette_.track_flown : palette_.track_coming, flown ? 255 : 150),
                        0, (flown ? 2.0f : 1.2f) * s);
        pts.clear();
      }
      pts.push_back(iv(wp.to_px(track_ll_[i])));
    }
    if (flown) pts.push_back(iv(wp.to_px(scene_.satellite_latlon(t_s))));
    if (pts.size() >= 2)
      dl->AddPolyline(pts.data(), static_cast<int>(pts.size()), rgb(flown ? palette_.track_flown : palette_.track_coming, flown ? 255 : 150), 0,
                      (flown ? 2.0f : 1.2f) * s);
  };
  track(false);
  track(true);
  // Targets as dots (simpler markers when zoomed out).
  const Instance& inst = scene_.instance();
  for (int i = 0; i < inst.n_targets(); ++i)
    dl->AddCircleFilled(iv(wp.to_px(inst.targets[static_cast<size_t>(i)].center)), 1.8f * s,
                        rgb(target_state_color(palette_, scene_.state_at(i, t_s))), 8);
  if (view.selected_target >= 0 && view.selected_target < inst.n_targets()) {
    const ImVec2 c = iv(wp.to_px(inst.targets[static_cast<size_t>(view.selected_target)].center));
    dl->AddCircle(c, 5.0f * s, rgb(palette_.cursor), 16, 2.0f * s);
  }
  // Footprint of the zoomed view.
  const StripView v = zoom_view(t_s, view);
  pts.clear();
  const Rect& z = layout_.zoom;
  for (int k = 0; k < 4; ++k)
    for (int j = 0; j < 8; ++j) {
      const float f = static_cast<float>(j) / 8.0f;
      const Px corners[4] = {{z.x0, z.y0}, {z.x1, z.y0}, {z.x1, z.y1}, {z.x0, z.y1}};
      const Px a = corners[k], b = corners[(k + 1) % 4];
      pts.push_back(iv(wp.to_px(latlon_of(inst.weather.frame, v.from_px({a.x + f * (b.x - a.x), a.y + f * (b.y - a.y)})))));
    }
  dl->AddPolyline(pts.data(), static_cast<int>(pts.size()), rgb(palette_.cursor, 230), ImDrawFlags_Closed, 1.5f * s);
  const ImVec2 sat = iv(wp.to_px(scene_.satellite_latlon(t_s)));
  dl->AddCircleFilled(sat, 4.5f * s, rgb(0x000000), 16);
  dl->AddCircleFilled(sat, 3.2f * s, rgb(palette_.satellite), 16);
  dl->PopClipRect();
  draw_panel_frame(dl, r, palette_, s);
  draw_panel_title(dl, canvas_, r, palette_, "World (equirectangular); box: zoomed view");
}

void SceneRenderer::draw_legend(ImDrawList* dl) const {
  const float s = layout_.scale;
  const Rect& r = layout_.legend;
  ImFont* f = canvas_.font(FontSize::kSmall);
  const float px = canvas_.font_px(FontSize::kSmall);
  const float row = px * 1.45f, sw = 0.75f * px;
  float col_w = 0.5f * r.w();
  float x = r.x0 + 6.0f * s, y = r.y0 + 4.0f * s;
  // Two columns where the longest state name fits in one, else one column.
  float label_w = 0.0f;
  for (TargetState st : {TargetState::kDiscarded, TargetState::kMissed})
    label_w = std::max(label_w, f->CalcTextSizeA(px, 1e9f, 0.0f, target_state_name(st)).x);
  const bool one_column = 6.0f * s + 2.4f * sw + label_w > col_w;
  draw_text(dl, canvas_.font(FontSize::kNormal), canvas_.font_px(FontSize::kNormal), x, y, rgb(palette_.text), "Legend");
  y += canvas_.font_px(FontSize::kNormal) * 1.5f;
  const float y_top = y;
  const TargetState states[] = {TargetState::kWaiting,   TargetState::kInWindow,  TargetState::kScheduled,
                                TargetState::kUseful,    TargetState::kDiscarded, TargetState::kMissed};
  for (TargetState st : states) {
    draw_target_marker(dl, ImVec2(x + sw, y + 0.5f * row), 0.5f * sw + 1.0f * s, st, palette_, s);
    draw_text(dl, f, px, x + 2.4f * sw, y + 0.5f * (row - px), rgb(palette_.text), target_state_name(st));
    y += row;
  }
  if (!one_column) {
    x += col_w;
    y = y_top;
  }
  auto swatch = [&](uint32_t col, const char* label) {
    dl->AddRectFilled(ImVec2(x + 0.3f * sw, y + 0.5f * row - 0.6f * sw), ImVec2(x + 1.7f * sw, y + 0.5f * row + 0.6f * sw), col);
    draw_text(dl, f, px, x + 2.4f * sw, y + 0.5f * (row - px), rgb(palette_.text), label);
    y += row;
  };
  auto line = [&](uint32_t col, bool dashed, const char* label) {
    const ImVec2 a(x, y + 0.5f * row), b(x + 2.0f * sw, y + 0.5f * row);
    if (dashed) draw_dashed(dl, a, b, col, 1.6f * s, 4.0f * s, 3.0f * s);
    else dl->AddLine(a, b, col, 2.0f * s);
    draw_text(dl, f, px, x + 2.4f * sw, y + 0.5f * (row - px), rgb(palette_.text), label);
    y += row;
  };
  swatch(rgb(blend_rgb(palette_.background, palette_.cloud, kCloudAlpha)), "cloud (10 km layer)");
  swatch(rgb(blend_rgb(palette_.background, palette_.turbulence, kTurbulenceAlpha)), "turbulence above Cn2 max");
  swatch(rgb(palette_.land), "land");
  line(rgb(palette_.field_of_regard), false, "field of regard");
  line(rgb(palette_.track_flown), false, "ground track, flown");
  line(rgb(palette_.track_coming), true, "ground track, coming");
  line(rgb(palette_.pointing), false, "pointing at capture (n = order)");
  draw_panel_frame(dl, r, palette_, s);
}

void SceneRenderer::draw_timeline(ImDrawList* dl, double t_s, const FrameView& view) const {
  const float s = layout_.scale;
  const Rect& r = layout_.timeline;
  const Instance& inst = scene_.instance();
  // No background fill: the frame's clear colour is the panel background (software GL pays for
  // every blended pixel, and this panel is a sixth of the frame).
  dl->PushClipRect(ImVec2(r.x0, r.y0), ImVec2(r.x1, r.y1), true);
  ImFont* f = canvas_.font(FontSize::kSmall);
  const float px = canvas_.font_px(FontSize::kSmall);
  const std::pair<double, double> span = timeline_span(t_s, view);
  const double t_a = span.first, t_z = span.second;  // named, not bound: clang 14 cannot capture bindings
  const TimelineBox box = timeline_box();
  const float left = box.left, right = box.right, top = box.top, bottom = box.bottom;
  auto X = [&](double t) { return left + static_cast<float>((t - t_a) / (t_z - t_a)) * (right - left); };
  draw_text(dl, f, px, r.x0 + 6.0f * s, r.y0 + 3.0f * s, rgb(palette_.text),
            "Timeline: visible windows (bars), candidate times (ticks), chosen captures (diamonds), t (cursor)");
  // Time axis: labelled major ticks at a round step giving at most 9 labels, minor ticks halfway.
  double major = 1.0;
  for (double m : {1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 5000.0}) {
    major = m;
    if ((t_z - t_a) / m <= 9.0) break;
  }
  const double minor = 0.5 * major;
  for (double tk = std::ceil(t_a / minor) * minor; tk <= t_z + 1e-9; tk += minor) {
    const float x = X(tk);
    const bool is_major = std::fmod(std::abs(tk) + 1e-9, major) < 1e-6;
    dl->AddLine(ImVec2(x, bottom), ImVec2(x, bottom + (is_major ? 5.0f : 3.0f) * s), rgb(palette_.text_dim), 1.0f * s);
    if (is_major) draw_text(dl, f, px, x, bottom + 5.0f * s, rgb(palette_.text_dim), fmt("%.0f s", tk), Align::kCenter);
  }
  dl->AddLine(ImVec2(left, bottom), ImVec2(right, bottom), rgb(palette_.text_dim), 1.0f * s);
  // Flown part shaded.
  dl->AddRectFilled(ImVec2(std::max(left, X(t_a)), top), ImVec2(std::min(right, X(t_s)), bottom), rgb(0xFFFFFF, 14));
  const float lane_h = box.lane_h;
  if (view.selected_target >= 0 && view.selected_target < inst.n_targets()) {
    const float y = top + static_cast<float>(lane_[static_cast<size_t>(view.selected_target)]) * lane_h;
    dl->AddRectFilled(ImVec2(left, y), ImVec2(right, y + lane_h), rgb(palette_.cursor, 40));
  }
  const float bar_h = std::max(2.0f, 0.55f * lane_h);
  for (int i = 0; i < inst.n_targets(); ++i) {
    const Target& tg = inst.targets[static_cast<size_t>(i)];
    const float y = top + (static_cast<float>(lane_[static_cast<size_t>(i)]) + 0.5f) * lane_h;
    const TargetState st = scene_.state_at(i, t_s);
    dl->AddRectFilled(ImVec2(X(tg.window.start_s), y - 0.5f * bar_h), ImVec2(X(tg.window.end_s), y + 0.5f * bar_h),
                      rgb(target_state_color(palette_, st), st == TargetState::kWaiting ? 150 : 210));
  }
  // Candidate times.
  for (const Node& n : inst.nodes) {
    const float y = top + (static_cast<float>(lane_[static_cast<size_t>(n.target)]) + 0.5f) * lane_h;
    const float x = X(n.t_s);
    dl->AddLine(ImVec2(x, y - 0.5f * bar_h), ImVec2(x, y + 0.5f * bar_h), rgb(0x000000, 200), std::max(1.0f, 0.8f * s));
  }
  // Chosen captures: diamonds, filled for useful, crossed-colour for discarded.
  const float d = std::max(3.0f * s, std::min(0.5f * lane_h + 1.0f, 6.0f * s));
  for (const Observation& o : scene_.schedule().observations) {
    const float y = top + (static_cast<float>(lane_[static_cast<size_t>(o.node.target)]) + 0.5f) * lane_h;
    const ImVec2 c(X(o.node.t_s), y);
    const uint32_t col = rgb(o.node.t_s > t_s ? palette_.scheduled : o.node.profit > 0 ? palette_.useful : palette_.discarded);
    const ImVec2 q[4] = {ImVec2(c.x, c.y - d), ImVec2(c.x + d, c.y), ImVec2(c.x, c.y + d), ImVec2(c.x - d, c.y)};
    dl->AddConvexPolyFilled(q, 4, col);
    dl->AddPolyline(q, 4, rgb(0x000000), ImDrawFlags_Closed, 1.0f * s);
  }
  if (view.selected_target >= 0 && view.selected_target < inst.n_targets()) {
    const Target& tg = inst.targets[static_cast<size_t>(view.selected_target)];
    const float y = top + (static_cast<float>(lane_[static_cast<size_t>(view.selected_target)]) + 0.5f) * lane_h;
    dl->AddRect(ImVec2(X(tg.window.start_s) - 2.0f * s, y - 0.5f * bar_h - 2.0f * s),
                ImVec2(X(tg.window.end_s) + 2.0f * s, y + 0.5f * bar_h + 2.0f * s), rgb(palette_.cursor), 0.0f, 0,
                1.5f * s);
  }
  // Cursor.
  const float xc = X(t_s);
  dl->AddLine(ImVec2(xc, top - 2.0f * s), ImVec2(xc, bottom), rgb(palette_.cursor), 2.0f * s);
  dl->PopClipRect();
  draw_panel_frame(dl, r, palette_, s);
}

}  // namespace aeos::render
