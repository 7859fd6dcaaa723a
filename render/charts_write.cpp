// render_chart / write_chart_png: a chart drawn in its own offscreen context (aeos_render_offscreen).
#include <imgui.h>

#include "core/io/errors.hpp"
#include "render/canvas.hpp"
#include "render/charts.hpp"
#include "render/frame_writer.hpp"

namespace aeos::render {

namespace {
template <class C>
Image render_any(const C& c, int width, int height, GlProvider gl) {
  if (auto e = find_error_in_chart(c)) throw InputError("chart '" + c.title + "': " + *e);
  auto off = make_offscreen(gl, width, height);
  Canvas cv(width, height);
  ImDrawList* dl = cv.begin_frame();
  draw_chart(dl, cv, Rect{0, 0, static_cast<float>(width), static_cast<float>(height)}, c);
  cv.end_frame(0xFFFFFF);
  // Layout settles on the second frame (NOTES.md); charts draw no widgets, one frame is enough.
  return off->read_rgba();
}

}  // namespace

Image render_chart(const LineChart& c, int w, int h, GlProvider gl) { return render_any(c, w, h, gl); }
Image render_chart(const GroupedBarChart& c, int w, int h, GlProvider gl) { return render_any(c, w, h, gl); }
Image render_chart(const Histogram& c, int w, int h, GlProvider gl) { return render_any(c, w, h, gl); }

void write_chart_png(const std::string& path, const LineChart& c, int w, int h, GlProvider gl) {
  write_png(path, render_chart(c, w, h, gl));
}
void write_chart_png(const std::string& path, const GroupedBarChart& c, int w, int h, GlProvider gl) {
  write_png(path, render_chart(c, w, h, gl));
}
void write_chart_png(const std::string& path, const Histogram& c, int w, int h, GlProvider gl) {
  write_png(path, render_chart(c, w, h, gl));
}

}  // namespace aeos::render
