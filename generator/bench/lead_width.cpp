// lead_width: the width of the lead lines of a window image, measured across
// the lines at many points, and its spread (coefficient of variation).
//
// Contract: the image is classified into lead and glass pixels; glass
// pixels are labelled by connected piece (4-connected) or, with --layout,
// by the cell they belong to. For every lead pixel p the nearest glass
// pixels of the two nearest pieces A and B are found (distances d1 <= d2
// between pixel centres). p lies on the middle line between A and B when
// d2 - d1 <= 1; there the local line width is d1 + d2 - 1 pixels (exact for
// a band of whole pixels). Points near a junction (a third piece closer than
// 2 (d1 + d2)) or near the image edge or the outside of the window are
// skipped, so only plain edges between two pieces are measured.
//
//   lead_width --image X.png --px-per-mm R [--lead-below V | --lead-above V]
//       a render (lead darker than V, encoded 0..1 luminance) or a lead
//       coverage layer (lead above V)
//   lead_width --layout X.json --px-per-mm R --came MM [--write-png F]
//       glassgen's own geometry: each cell inset by MM/2 is glass, the rest
//       of the outline is lead (what the came covers), rasterised at R
//
// Prints one CSV row: source,samples,mean_mm,sd_mm,cv,p05_mm,p50_mm,p95_mm,max_over_min
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include <OpenImageIO/imageio.h>

#include "geom/geometry.h"
#include "layout_json/layout_json.h"
#include "util/error.h"

namespace glassgen {
namespace detail {

constexpr int kLead = -1, kOutside = -2;

struct LabelImage {
  int w = 0, h = 0;
  std::vector<int> label;  // >= 0 glass piece, kLead, kOutside
  int& at(int x, int y) { return label[static_cast<size_t>(y) * w + x]; }
  int at(int x, int y) const { return label[static_cast<size_t>(y) * w + x]; }
};

LabelImage FromImage(const std::string& path, double threshold, bool lead_above) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) {
    std::fprintf(stderr, "glassgen: %s: cannot read: %s\n", path.c_str(), OIIO::geterror().c_str());
    std::exit(2);
  }
  const OIIO::ImageSpec spec = in->spec();
  const int nch = spec.nchannels;
  std::vector<float> px(static_cast<size_t>(spec.width) * spec.height * nch);
  in->read_image(0, 0, 0, nch, OIIO::TypeDesc::FLOAT, px.data());
  in->close();
  LabelImage im;
  im.w = spec.width, im.h = spec.height;
  im.label.assign(static_cast<size_t>(im.w) * im.h, 0);
  for (size_t k = 0; k < im.label.size(); ++k) {
    const float* p = &px[k * nch];
    double v = nch >= 3 ? 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2] : p[0];
    bool lead = lead_above ? v > threshold : v < threshold;
    im.label[k] = lead ? kLead : 0;
  }
  // Connected glass pieces (4-connected), labelled from 0.
  std::vector<int> stack;
  int next = 0;
  std::vector<char> seen(im.label.size(), 0);
  for (int y = 0; y < im.h; ++y)
    for (int x = 0; x < im.w; ++x) {
      size_t k = static_cast<size_t>(y) * im.w + x;
      if (im.label[k] == kLead || seen[k]) continue;
      const int id = next++;
      stack.assign(1, static_cast<int>(k));
      seen[k] = 1;
      while (!stack.empty()) {
        int q = stack.back();
        stack.pop_back();
        im.label[static_cast<size_t>(q)] = id;
        int qx = q % im.w, qy = q / im.w;
        const int nb[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
        for (auto& d : nb) {
          int nx = qx + d[0], ny = qy + d[1];
          if (nx < 0 || ny < 0 || nx >= im.w || ny >= im.h) continue;
          size_t nk = static_cast<size_t>(ny) * im.w + nx;
          if (seen[nk] || im.label[nk] == kLead) continue;
          seen[nk] = 1;
          stack.push_back(static_cast<int>(nk));
        }
      }
    }
  return im;
}

LabelImage FromLayout(const std::string& path, double ppm, double came) {
  Layout layout = ReadLayoutJson(path);
  LabelImage im;
  im.w = static_cast<int>(std::ceil(layout.outline.width * ppm));
  im.h = static_cast<int>(std::ceil(layout.outline.height * ppm));
  im.label.assign(static_cast<size_t>(im.w) * im.h, kOutside);
  auto centre = [&](int x, int y) { return Vec2{(x + 0.5) / ppm, layout.outline.height - (y + 0.5) / ppm}; };
  for (int y = 0; y < im.h; ++y)
    for (int x = 0; x < im.w; ++x)
      if (ContainsConvex(layout.outline.polygon, centre(x, y))) im.at(x, y) = kLead;
  for (size_t id = 0; id < layout.subdivision.sites.size(); ++id) {
    Polygon glass = InsetConvex(layout.subdivision.cell(static_cast<int>(id)).polygon(), came / 2);
    if (glass.size() < 3) continue;
    double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
    for (Vec2 v : glass) x0 = std::min(x0, v.x), x1 = std::max(x1, v.x), y0 = std::min(y0, v.y), y1 = std::max(y1, v.y);
    int px0 = std::max(0, static_cast<int>(std::floor(x0 * ppm)));
    int px1 = std::min(im.w - 1, static_cast<int>(std::ceil(x1 * ppm)));
    int py0 = std::max(0, static_cast<int>(std::floor((layout.outline.height - y1) * ppm)));
    int py1 = std::min(im.h - 1, static_cast<int>(std::ceil((layout.outline.height - y0) * ppm)));
    for (int y = py0; y <= py1; ++y)
      for (int x = px0; x <= px1; ++x)
        if (im.at(x, y) == kLead && ContainsConvex(glass, centre(x, y))) im.at(x, y) = static_cast<int>(id);
  }
  return im;
}

void WritePng(const LabelImage& im, const std::string& path) {
  std::vector<unsigned char> px(static_cast<size_t>(im.w) * im.h * 3);
  for (size_t k = 0; k < im.label.size(); ++k) {
    int l = im.label[k];
    unsigned char r, g, b;
    if (l == kLead) r = g = b = 20;
    else if (l == kOutside) r = g = b = 255;
    else {
      uint32_t hsh = static_cast<uint32_t>(l) * 2654435761u;
      r = static_cast<unsigned char>(110 + (hsh >> 8) % 140);
      g = static_cast<unsigned char>(110 + (hsh >> 16) % 140);
      b = static_cast<unsigned char>(110 + (hsh >> 24) % 140);
    }
    px[3 * k] = r, px[3 * k + 1] = g, px[3 * k + 2] = b;
  }
  auto out = OIIO::ImageOutput::create(path);
  OIIO::ImageSpec spec(im.w, im.h, 3, OIIO::TypeDesc::UINT8);
  if (!out || !out->open(path, spec) || !out->write_image(OIIO::TypeDesc::UINT8, px.data())) {
    std::fprintf(stderr, "glassgen: %s: cannot write\n", path.c_str());
    std::exit(3);
  }
  out->close();
}

// Widths in pixels at middle-line points between exactly two pieces.
std::vector<double> MeasureWidths(const LabelImage& im, int margin, int max_r) {
  struct Off { int dx, dy; double d; };
  std::vector<Off> offs;
  for (int dy = -max_r; dy <= max_r; ++dy)
    for (int dx = -max_r; dx <= max_r; ++dx) {
      double d = std::hypot(dx, dy);
      if (d > 0 && d <= max_r) offs.push_back({dx, dy, d});
    }
  std::stable_sort(offs.begin(), offs.end(), [](const Off& a, const Off& b) { return a.d < b.d; });
  std::vector<double> widths;
  for (int y = margin; y < im.h - margin; ++y)
    for (int x = margin; x < im.w - margin; ++x) {
      if (im.at(x, y) != kLead) continue;
      int la = kLead, lb = kLead;
      double d1 = 0, d2 = 0;
      bool ok = false, bad = false;
      for (const Off& o : offs) {
        if (lb != kLead && o.d > 2 * (d1 + d2)) { ok = true; break; }
        int qx = x + o.dx, qy = y + o.dy;
        if (qx < 0 || qy < 0 || qx >= im.w || qy >= im.h) { bad = true; break; }
        int l = im.at(qx, qy);
        if (l == kLead) continue;
        if (l == kOutside) { bad = true; break; }
        if (la == kLead) { la = l, d1 = o.d; continue; }
        if (l == la) continue;
        if (lb == kLead) {
          lb = l, d2 = o.d;
          if (d2 - d1 > 1) { bad = true; break; }  // not on the middle line
          continue;
        }
        if (l != lb) { bad = true; break; }  // a third piece: a junction
      }
      if (ok && !bad) widths.push_back(d1 + d2 - 1);
    }
  return widths;
}

int Run(int argc, char** argv) {
  std::string image, layout, write_png;
  double ppm = 0, came = 0, threshold = 0.35;
  bool lead_above = false;
  int max_r = 80;
  for (int k = 1; k < argc; ++k) {
    std::string s = argv[k];
    auto next = [&]() -> std::string {
      if (k + 1 >= argc) { std::fprintf(stderr, "glassgen: lead_width: %s: missing value\n", s.c_str()); std::exit(2); }
      return argv[++k];
    };
    if (s == "--image") image = next();
    else if (s == "--layout") layout = next();
    else if (s == "--px-per-mm") ppm = std::atof(next().c_str());
    else if (s == "--came") came = std::atof(next().c_str());
    else if (s == "--lead-below") threshold = std::atof(next().c_str()), lead_above = false;
    else if (s == "--lead-above") threshold = std::atof(next().c_str()), lead_above = true;
    else if (s == "--max-px") max_r = std::atoi(next().c_str());
    else if (s == "--write-png") write_png = next();
    else { std::fprintf(stderr, "glassgen: lead_width: %s: unknown option\n", s.c_str()); return 2; }
  }
  if (!(ppm > 0) || image.empty() == layout.empty()) {
    std::fprintf(stderr, "usage: lead_width (--image X.png | --layout X.json --came MM) --px-per-mm R\n");
    return 2;
  }
  LabelImage im;
  try {
    im = image.empty() ? FromLayout(layout, ppm, came) : FromImage(image, threshold, lead_above);
  } catch (const InputError& e) {
    std::fprintf(stderr, "glassgen: %s\n", e.what());
    return 2;
  }
  if (!write_png.empty()) WritePng(im, write_png);
  std::vector<double> w = MeasureWidths(im, 3, max_r);
  if (w.size() < 10) {
    std::fprintf(stderr, "glassgen: lead_width: %s: only %zu measurable points\n",
                 (image.empty() ? layout : image).c_str(), w.size());
    return 1;
  }
  double sum = 0, sum2 = 0;
  for (double v : w) sum += v, sum2 += v * v;
  const double n = static_cast<double>(w.size());
  const double mean = sum / n, sd = std::sqrt(std::max(0.0, sum2 / n - mean * mean));
  std::sort(w.begin(), w.end());
  auto pct = [&](double p) { return w[static_cast<size_t>(p * (n - 1))]; };
  std::printf("%s,%zu,%.4g,%.4g,%.4g,%.4g,%.4g,%.4g,%.4g\n", (image.empty() ? layout : image).c_str(), w.size(),
              mean / ppm, sd / ppm, sd / mean, pct(0.05) / ppm, pct(0.5) / ppm, pct(0.95) / ppm,
              w.back() / std::max(1.0, w.front()));
  return 0;
}

}  // namespace detail
}  // namespace glassgen

int main(int argc, char** argv) { return glassgen::detail::Run(argc, argv); }
