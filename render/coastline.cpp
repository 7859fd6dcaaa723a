// TopoJSON decoding (quantised, delta-encoded arcs plus a transform; rings reference arcs by index,
// ~i meaning arc i reversed) and the land raster.
#include "render/coastline.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "core/io/errors.hpp"
#include "render/assets.hpp"

namespace aeos::render {

namespace {

Coastlines decode() {
  using nlohmann::json;
  const std::string_view text = land_topojson();
  json j;
  try {
    j = json::parse(text.begin(), text.end());
  } catch (const json::exception& e) {
    throw OutputError(std::string("embedded coastline asset is malformed: ") + e.what());
  }
  const auto& tf = j.at("transform");
  const double sx = tf.at("scale")[0], sy = tf.at("scale")[1], tx = tf.at("translate")[0], ty = tf.at("translate")[1];
  Coastlines c;
  for (const auto& arc : j.at("arcs")) {
    std::vector<LatLon> pts;
    pts.reserve(arc.size());
    long long x = 0, y = 0;
    for (const auto& p : arc) {
      x += p[0].get<long long>();
      y += p[1].get<long long>();
      pts.push_back({static_cast<double>(y) * sy + ty, static_cast<double>(x) * sx + tx});
    }
    c.arcs.push_back(std::move(pts));
  }
  auto add_ring = [&](const json& ring) {
    std::vector<LatLon> pts;
    for (const auto& a : ring) {
      const long long idx = a.get<long long>();
      const bool rev = idx < 0;
      const auto& arc = c.arcs.at(static_cast<size_t>(rev ? ~idx : idx));
      const size_t n = arc.size();
      for (size_t k = pts.empty() ? 0 : 1; k < n; ++k) pts.push_back(arc[rev ? n - 1 - k : k]);
    }
    if (pts.size() > 1) pts.pop_back();  // closing point
    if (pts.size() >= 3) c.rings.push_back(std::move(pts));
  };
  for (const auto& g : j.at("objects").at("land").at("geometries")) {
    const std::string type = g.at("type");
    if (type == "Polygon") {
      for (const auto& ring : g.at("arcs")) add_ring(ring);
    } else if (type == "MultiPolygon") {
      for (const auto& poly : g.at("arcs"))
        for (const auto& ring : poly) add_ring(ring);
    }
  }
  return c;
}

}  // namespace

const Coastlines& coastlines() {
  static const Coastlines c = decode();
  return c;
}

std::vector<uint8_t> fill_rings(const std::vector<std::vector<std::array<double, 2>>>& rings, int w, int h, double x0,
                                double dx, double y0, double dy, bool wrap_x) {
  std::vector<uint8_t> out(static_cast<size_t>(w) * static_cast<size_t>(h), 0);
  std::vector<std::vector<float>> crossings(static_cast<size_t>(h));
  std::vector<int> touched;
  // Each ring is filled on its own and XOR-ed in: the union then follows the even-odd rule
  // (holes cancel), and a ring may extend past the grid's x range when wrap_x is set.
  for (const auto& ring : rings) {
    const size_t n = ring.size();
    for (size_t k = 0; k < n; ++k) {
      const auto& a = ring[k];
      const auto& b = ring[(k + 1) % n];
      // Rows whose centre lies in [min(ra, rb), max(ra, rb)): half-open so a vertex counts once.
      const double ra = (a[1] - y0) / dy - 0.5, rb = (b[1] - y0) / dy - 0.5;
      const double lo = std::min(ra, rb), hi = std::max(ra, rb);
      const int r0 = std::max(0, static_cast<int>(std::ceil(lo)));
      const int r1 = std::min(h - 1, static_cast<int>(std::ceil(hi)) - 1);
      for (int r = r0; r <= r1; ++r) {
        const double f = (r - ra) / (rb - ra);
        const double x = a[0] + f * (b[0] - a[0]);
        auto& row = crossings[static_cast<size_t>(r)];
        if (row.empty()) touched.push_back(r);
        row.push_back(static_cast<float>((x - x0) / dx - 0.5));
      }
    }
    for (int r : touched) {
      auto& xs = crossings[static_cast<size_t>(r)];
      std::sort(xs.begin(), xs.end());
      for (size_t k = 0; k + 1 < xs.size(); k += 2) {
        int c0 = static_cast<int>(std::ceil(xs[k])), c1 = static_cast<int>(std::ceil(xs[k + 1])) - 1;
        if (!wrap_x) c0 = std::max(0, c0), c1 = std::min(w - 1, c1);
        for (int col = c0; col <= c1; ++col) {
          const int cc = wrap_x ? ((col % w) + w) % w : col;
          out[static_cast<size_t>(r) * static_cast<size_t>(w) + static_cast<size_t>(cc)] ^= 1;
        }
      }
      xs.clear();
    }
    touched.clear();
  }
  return out;
}

bool LandMask::at(const LatLon& p) const {
  int col = static_cast<int>(std::floor((p.lon_deg + 180.0) / res_deg));
  int row = static_cast<int>(std::floor((90.0 - p.lat_deg) / res_deg));
  col = ((col % width) + width) % width;
  row = std::clamp(row, 0, height - 1);
  return land[static_cast<size_t>(row) * static_cast<size_t>(width) + static_cast<size_t>(col)] != 0;
}

const LandMask& land_mask() {
  static const LandMask m = [] {
    LandMask lm;
    lm.res_deg = 0.05;
    lm.width = 7200;
    lm.height = 3600;
    std::vector<std::vector<std::array<double, 2>>> rings;
    for (const auto& r : coastlines().rings) {
      // Unwrap longitudes so a ring crossing the antimeridian stays continuous; a ring that winds
      // once around the globe (Antarctica) encloses a pole and is closed along it.
      std::vector<std::array<double, 2>> pts;
      pts.reserve(r.size() + 2);
      double lon = r.front().lon_deg;
      for (size_t k = 0; k < r.size(); ++k) {
        if (k > 0) lon += wrap_deg_180(r[k].lon_deg - r[k - 1].lon_deg);
        pts.push_back({lon, r[k].lat_deg});
      }
      const double wind = lon + wrap_deg_180(r.front().lon_deg - r.back().lon_deg) - r.front().lon_deg;
      if (std::abs(wind) > 180.0) {
        double mean_lat = 0.0;
        for (const LatLon& p : r) mean_lat += p.lat_deg;
        const double pole = mean_lat < 0 ? -90.0 : 90.0;
        pts.push_back({pts.back()[0], pole});
        pts.push_back({pts.front()[0], pole});
      }
      rings.push_back(std::move(pts));
    }
    lm.land = fill_rings(rings, lm.width, lm.height, -180.0, lm.res_deg, 90.0, -lm.res_deg, true);
    return lm;
  }();
  return m;
}

}  // namespace aeos::render
