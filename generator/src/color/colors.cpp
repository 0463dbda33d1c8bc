// The colour stage: UDN / hash / image colours through a palette (colors.h).
#include "color/colors.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "color/udn_noise.h"
#include "image/image_io.h"
#include "util/error.h"
#include "util/hash.h"

namespace glassgen {
namespace detail {

double Luminance(uint32_t srgb) {
  double c[3];
  UnpackLinear(srgb, c);
  return 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2];
}

// Mean linear colour of `path` over each cell's pixel centres.
std::vector<uint32_t> ImageColors(const Layout& layout, const std::string& path) {
  ImageInfo spec;
  std::vector<float> px;
  std::string error;
  if (!ReadImagePixels(path, &spec, &px, &error)) throw InputError("--colors: image:" + path + ": cannot read (" + error + ")");
  const int w = spec.width, h = spec.height, nch = spec.channels;
  if (w <= 0 || h <= 0 || nch < 1) throw InputError("--colors: image:" + path + ": empty image");
  // 8-bit formats are sRGB-encoded unless tagged linear.
  const std::string cs = spec.color_space.empty() ? "sRGB" : spec.color_space;
  const bool linear = cs == "Linear" || cs == "linear";
  auto lin = [&](float c) { return linear ? static_cast<double>(c) : SrgbToLinear(std::clamp<double>(c, 0, 1)); };
  // The stored colour under any alpha, whichever reader (PNGs: unassociated; OIIO: premultiplied).
  const int alpha = spec.alpha_channel;
  const bool premultiplied = alpha >= 0 && !spec.unassociated_alpha;
  auto sample = [&](int x, int y, double out[3]) {
    const float* p = &px[(static_cast<size_t>(y) * w + x) * nch];
    const float a = premultiplied ? p[alpha] : 1.0f;
    for (int k = 0; k < 3; ++k) out[k] = lin(a > 0 ? p[nch >= 3 ? k : 0] / a : 0.0f);
  };
  const double W = layout.outline.width, H = layout.outline.height;
  const Subdivision& sub = layout.subdivision;
  std::vector<uint32_t> colors(static_cast<size_t>(sub.cell_count()));
  for (size_t id = 0; id < colors.size(); ++id) {
    const Polygon poly = sub.cell(static_cast<int>(id)).polygon();
    double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300, cx = 0, cy = 0;
    for (Vec2 v : poly) {
      x0 = std::min(x0, v.x), x1 = std::max(x1, v.x), y0 = std::min(y0, v.y), y1 = std::max(y1, v.y);
      cx += v.x / poly.size(), cy += v.y / poly.size();
    }
    // Pixel (px, py) centre is at x = (px + 0.5) W / w, y = H - (py + 0.5) H / h.
    int px0 = std::max(0, static_cast<int>(std::floor(x0 / W * w - 0.5))), px1 = std::min(w - 1, static_cast<int>(std::ceil(x1 / W * w)));
    int py0 = std::max(0, static_cast<int>(std::floor((H - y1) / H * h - 0.5))), py1 = std::min(h - 1, static_cast<int>(std::ceil((H - y0) / H * h)));
    double sum[3] = {0, 0, 0}, s[3];
    long n = 0;
    for (int py = py0; py <= py1; ++py)
      for (int qx = px0; qx <= px1; ++qx) {
        Vec2 p{(qx + 0.5) * W / w, H - (py + 0.5) * H / h};
        if (!ContainsConvex(poly, p)) continue;
        sample(qx, py, s);
        for (int k = 0; k < 3; ++k) sum[k] += s[k];
        ++n;
      }
    if (n == 0) {
      int qx = std::clamp(static_cast<int>(cx / W * w), 0, w - 1), py = std::clamp(static_cast<int>((H - cy) / H * h), 0, h - 1);
      sample(qx, py, sum);
      n = 1;
    }
    colors[id] = PackSrgb(sum[0] / n, sum[1] / n, sum[2] / n);
  }
  return colors;
}

// Smallest-last order: planar graphs have degeneracy <= 5, so greedy colouring
// in the reverse of this order needs at most 6 bands.
std::vector<int> SmallestLastOrder(const Layout& layout) {
  const Subdivision& sub = layout.subdivision;
  const size_t n = static_cast<size_t>(sub.cell_count());
  std::vector<int> deg(n);
  std::set<std::pair<int, int>> queue;
  for (size_t k = 0; k < n; ++k) {
    deg[k] = static_cast<int>(sub.cell(static_cast<int>(k)).Neighbors().size());
    queue.insert({deg[k], static_cast<int>(k)});
  }
  std::vector<char> removed(n, 0);
  std::vector<int> order;
  order.reserve(n);
  while (!queue.empty()) {
    auto [d, v] = *queue.begin();
    queue.erase(queue.begin());
    removed[static_cast<size_t>(v)] = 1;
    order.push_back(v);
    for (int u : sub.cell(v).Neighbors()) {
      if (removed[static_cast<size_t>(u)]) continue;
      queue.erase({deg[static_cast<size_t>(u)], u});
      queue.insert({--deg[static_cast<size_t>(u)], u});
    }
  }
  std::reverse(order.begin(), order.end());
  return order;
}

}  // namespace detail

uint64_t ColorKey(uint64_t seed, uint64_t color_seed, uint32_t stream) {
  auto h = HashLattice(static_cast<int64_t>(seed), static_cast<int64_t>(color_seed), 0xC0105EEDull, stream);
  return (static_cast<uint64_t>(h[0]) << 32) | h[1];
}

double UdnValue(int64_t I, int64_t J, double u, double v, uint64_t key) {
  const double* t = detail::kUdnTable;
  const double* end = t + detail::kUdnTableSize;
  const double x = detail::UdnRaw(I, J, u, v, key);
  const double* it = std::lower_bound(t, end, x);
  const double k = static_cast<double>(detail::kUdnTableSize);
  double r;
  if (it == t) r = 0;
  else if (it == end) r = k;
  else {
    const double hi = *it, lo = *(it - 1);
    r = static_cast<double>(it - t) - 1 + (hi > lo ? (x - lo) / (hi - lo) : 0.5) + 0.5;
  }
  return std::clamp(r / k, 0.0, 1.0 - 1.0 / 16777216.0);
}

CellColors ComputeColors(const Layout& layout, const ColorOptions& o) {
  const Subdivision& sub = layout.subdivision;
  const size_t n = static_cast<size_t>(sub.cell_count());
  CellColors out;
  out.values.resize(n);
  out.colors.resize(n);
  out.densities.resize(n);
  out.codes.resize(n);
  const Palette pal = ResolvePalette(o);
  const Lattice& l = layout.lattice;
  const uint64_t key = ColorKey(o.seed, o.color_seed, 1);
  if (o.source == ColorSource::Image) {
    auto colors = detail::ImageColors(layout, o.image_path);
    for (size_t id = 0; id < n; ++id) {
      out.colors[id] = colors[id];
      out.values[id] = std::min(detail::Luminance(colors[id]), 1.0 - 1.0 / 16777216.0);
      const PaletteEntry& e = pal.entries[static_cast<size_t>(NearestEntry(pal, colors[id]))];
      out.codes[id] = e.code;
      out.densities[id] = e.density;
    }
    return out;
  }
  for (size_t id = 0; id < n; ++id) {
    const CellIndex c = sub.index[id];
    const int64_t I = l.origin_i + c.i, J = l.origin_j + c.j;
    if (o.source == ColorSource::Udn) {
      Vec2 off = l.SiteOffset(c.i, c.j);
      out.values[id] = UdnValue(I, J, off.x, off.y, key);
    } else {
      out.values[id] = UnitFromBits(HashLattice(I, J, key, 2)[0]);
    }
  }
  const int bands = static_cast<int>(pal.entries.size());
  if (o.distinct_neighbors) {
    // Shift a cell's value by whole bands until no coloured neighbour shares its band.
    std::vector<int> band(n, -1);
    for (int v : detail::SmallestLastOrder(layout)) {
      const size_t id = static_cast<size_t>(v);
      const int b0 = std::min(bands - 1, static_cast<int>(out.values[id] * bands));
      int chosen = -1;
      for (int k = 0; k < bands && chosen < 0; ++k) {
        int b = (b0 + k) % bands;
        bool used = false;
        for (int u : sub.cell(static_cast<int>(id)).Neighbors()) used = used || band[static_cast<size_t>(u)] == b;
        if (!used) chosen = k;
      }
      if (chosen < 0)
        throw InputError("--distinct-neighbors: cell " + std::to_string(id) + " has neighbours in all " +
                         std::to_string(bands) + " entries of palette '" + o.palette + "' (6 entries always suffice)");
      double nv = out.values[id] + static_cast<double>(chosen) / bands;
      if (nv >= 1) nv -= 1;
      out.values[id] = std::clamp(nv, 0.0, 1.0 - 1.0 / 16777216.0);
      band[id] = std::min(bands - 1, static_cast<int>(out.values[id] * bands));
      // Rounding can move a shifted value across a band edge: fix the band explicitly.
      if (band[id] != (b0 + chosen) % bands) {
        int want = (b0 + chosen) % bands;
        out.values[id] = (want + 0.5) / bands;
        band[id] = want;
      }
    }
  }
  for (size_t id = 0; id < n; ++id) {
    PaletteColor pc = PaletteLookup(pal, out.values[id]);
    out.colors[id] = pc.srgb;
    out.densities[id] = pc.density;
    out.codes[id] = pal.entries[static_cast<size_t>(pc.entry)].code;
  }
  return out;
}

// ---- Checks made before computing.
Palette ResolvePalette(const ColorOptions& o) {
  return o.palette_data ? *o.palette_data : LoadPalette("--palette", o.palette);
}

void CheckColorInputs(const ColorOptions& o) {
  (void)ResolvePalette(o);
  if (o.source != ColorSource::Image) return;
  ImageInfo spec;
  std::string error;
  if (!ReadImageInfo(o.image_path, &spec, &error))
    throw InputError("--colors: image:" + o.image_path + ": cannot open (" + error + ")");
  // The header's size, before anything is allocated: colours are means over
  // cells, so a picture beyond 256 megapixels adds nothing but memory.
  const double megapixels = static_cast<double>(spec.width) * spec.height / 1e6;
  if (megapixels > 256)
    throw InputError("--colors: image:" + o.image_path + ": " + std::to_string(spec.width) + "x" +
                     std::to_string(spec.height) + " is over 256 megapixels; scale it down first");
}

}  // namespace glassgen
