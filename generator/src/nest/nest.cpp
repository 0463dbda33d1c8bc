// Nesting on a raster, bottom-left first (nest.h).
#include "nest/nest.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>

namespace glassgen {

namespace {

Polygon Rotated(const Polygon& p, double deg) {
  const double a = deg * M_PI / 180, c = std::cos(a), s = std::sin(a);
  Polygon out;
  out.reserve(p.size());
  for (Vec2 v : p) out.push_back({c * v.x - s * v.y, s * v.x + c * v.y});
  return out;
}

struct Bounds {
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
};
Bounds BoundsOf(const Polygon& p) {
  Bounds b;
  for (Vec2 v : p) b.x0 = std::min(b.x0, v.x), b.y0 = std::min(b.y0, v.y), b.x1 = std::max(b.x1, v.x), b.y1 = std::max(b.y1, v.y);
  return b;
}

double MajorAxisDeg(const Polygon& p) {
  // Second moments of the vertices about their mean: enough to lay a piece
  // along its length (the choice only has to be deterministic).
  double mx = 0, my = 0;
  for (Vec2 v : p) mx += v.x, my += v.y;
  mx /= static_cast<double>(p.size()), my /= static_cast<double>(p.size());
  double sxx = 0, syy = 0, sxy = 0;
  for (Vec2 v : p) sxx += (v.x - mx) * (v.x - mx), syy += (v.y - my) * (v.y - my), sxy += (v.x - mx) * (v.y - my);
  return 0.5 * std::atan2(2 * sxy, sxx - syy) * 180 / M_PI;
}

// The rotations an item may take (degrees about the origin).
std::vector<double> Rotations(const NestItem& it) {
  if (it.grain) return {-it.grain_deg, 180 - it.grain_deg};
  const double along = -MajorAxisDeg(it.outline);
  return {0, 90, 180, 270, along, along + 90, along + 180, along + 270};
}

double PointPolygonDistance(const Polygon& p, Vec2 q) {
  bool inside = false;
  double d = 1e300;
  for (size_t i = 0, j = p.size() - 1; i < p.size(); j = i++) {
    const Vec2 a = p[j], b = p[i];
    if ((b.y > q.y) != (a.y > q.y) && q.x < (a.x - b.x) * (q.y - b.y) / (a.y - b.y) + b.x) inside = !inside;
    const Vec2 e = b - a;
    const double len2 = Dot(e, e);
    const double t = len2 > 0 ? std::clamp(Dot(q - a, e) / len2, 0.0, 1.0) : 0;
    d = std::min(d, Length(q - (a + t * e)));
  }
  return inside ? 0 : d;
}

// A template's marks: rows of bits over its bounding box grown by the
// margin, cell (0, 0) at `origin` (the template's position on the sheet is
// origin + (i, j) cells).
struct Footprint {
  int w = 0, h = 0, words = 0;
  Vec2 origin;
  std::vector<uint64_t> bits;  // h rows of `words` words
  Polygon shape;               // the rotated template
  double rotation = 0;
  int64_t marked = 0;          // cells marked
};

Footprint MakeFootprint(const Polygon& shape, double rotation, double margin) {
  Footprint f;
  f.shape = shape, f.rotation = rotation;
  const Bounds b = BoundsOf(shape);
  const double r = kNestCellMm;
  const double reach = margin + r * std::sqrt(0.5);  // mark a cell whose centre is this close
  f.origin = {std::floor((b.x0 - margin) / r) * r, std::floor((b.y0 - margin) / r) * r};
  f.w = static_cast<int>(std::ceil((b.x1 + margin - f.origin.x) / r)) + 1;
  f.h = static_cast<int>(std::ceil((b.y1 + margin - f.origin.y) / r)) + 1;
  f.words = (f.w + 63) / 64;
  f.bits.assign(static_cast<size_t>(f.h) * f.words, 0);
  for (int j = 0; j < f.h; ++j)
    for (int i = 0; i < f.w; ++i)
      if (PointPolygonDistance(shape, {f.origin.x + (i + 0.5) * r, f.origin.y + (j + 0.5) * r}) <= reach)
        f.bits[static_cast<size_t>(j) * f.words + i / 64] |= uint64_t(1) << (i % 64), ++f.marked;
  return f;
}

class Sheet {
 public:
  Sheet(int w, int h) : w_(w), h_(h), words_((w + 63) / 64 + 1), bits_(static_cast<size_t>(h) * words_, 0) {}

  bool Fits(const Footprint& f, int i, int j) const {
    if (i < 0 || j < 0 || i + f.w > w_ || j + f.h > h_) return false;
    for (int y = 0; y < f.h; ++y)
      for (int k = 0; k < f.words; ++k)
        if (Get(j + y, i + 64 * k) & f.bits[static_cast<size_t>(y) * f.words + k]) return false;
    return true;
  }
  void Put(const Footprint& f, int i, int j) {
    for (int y = 0; y < f.h; ++y)
      for (int k = 0; k < f.words; ++k) Or(j + y, i + 64 * k, f.bits[static_cast<size_t>(y) * f.words + k]);
    used_ += f.marked;
  }
  // Cells still free: a footprint with more marks cannot fit.
  int64_t free_cells() const { return static_cast<int64_t>(w_) * h_ - used_; }
  int w() const { return w_; }
  int h() const { return h_; }

 private:
  // 64 bits of row `y` from bit `x` on.
  uint64_t Get(int y, int x) const {
    const size_t base = static_cast<size_t>(y) * words_ + static_cast<size_t>(x / 64);
    const int s = x % 64;
    return s == 0 ? bits_[base] : (bits_[base] >> s) | (bits_[base + 1] << (64 - s));
  }
  void Or(int y, int x, uint64_t v) {
    const size_t base = static_cast<size_t>(y) * words_ + static_cast<size_t>(x / 64);
    const int s = x % 64;
    bits_[base] |= v << s;
    if (s) bits_[base + 1] |= v >> (64 - s);
  }
  int w_, h_, words_;
  std::vector<uint64_t> bits_;
  int64_t used_ = 0;
};

struct Spot {
  int i = 0, j = 0;
  bool ok = false;
};

// The bottom-left spot of `f` on `s`: lowest top edge, then leftmost;
// none with a top edge above `top_limit` cells.
Spot BottomLeft(const Sheet& s, const Footprint& f, int top_limit) {
  for (int j = 0; j + f.h <= std::min(s.h(), top_limit); ++j)
    for (int i = 0; i + f.w <= s.w(); ++i)
      if (s.Fits(f, i, j)) return {i, j, true};
  return {};
}

// Item order: largest area first, ties by index (deterministic).
std::vector<size_t> LargestFirst(const std::vector<NestItem>& items) {
  std::vector<size_t> order(items.size());
  std::iota(order.begin(), order.end(), 0);
  std::vector<double> area(items.size());
  for (size_t k = 0; k < items.size(); ++k) area[k] = std::fabs(SignedArea(items[k].outline));
  std::stable_sort(order.begin(), order.end(), [&area](size_t a, size_t b) { return area[a] > area[b]; });
  return order;
}

void Finish(NestResult& r, const std::vector<NestItem>& items, const NestOptions& o) {
  double top = 0;
  r.used_area_mm2 = 0;
  for (size_t k = 0; k < items.size(); ++k) {
    if (r.items[k].sheet < 0) continue;
    r.used_area_mm2 += std::fabs(SignedArea(items[k].outline));
    if (r.items[k].sheet == r.sheets - 1) top = std::max(top, BoundsOf(r.items[k].placed).y1);
  }
  const double area = (r.sheets - 1) * o.sheet_w * o.sheet_h + o.sheet_w * std::min(o.sheet_h, top + o.spacing / 2);
  r.utilisation = r.sheets > 0 && area > 0 ? r.used_area_mm2 / area : 0;
}

}  // namespace

constexpr size_t kOpenSheets = 3;

NestResult Nest(const std::vector<NestItem>& items, const NestOptions& o) {
  NestResult r;
  r.items.resize(items.size());
  const int cw = static_cast<int>(std::floor(o.sheet_w / kNestCellMm)), ch = static_cast<int>(std::floor(o.sheet_h / kNestCellMm));
  std::vector<Sheet> sheets;
  for (size_t k : LargestFirst(items)) {
    std::vector<Footprint> feet;
    for (double rot : Rotations(items[k])) feet.push_back(MakeFootprint(Rotated(items[k].outline, rot), rot, o.spacing / 2));
    bool placed = false;
    // First fit over the last kOpenSheets sheets (earlier ones are full
    // enough that scanning them costs more than it saves).
    const size_t first = sheets.size() > kOpenSheets ? sheets.size() - kOpenSheets : 0;
    int64_t least = feet[0].marked;
    for (const Footprint& f : feet) least = std::min(least, f.marked);
    for (size_t si = first; si <= sheets.size() && !placed; ++si) {
      const bool fresh = si == sheets.size();
      if (fresh) sheets.emplace_back(cw, ch);
      if (!fresh && sheets[si].free_cells() < least) continue;
      int best = -1;
      Spot best_spot;
      for (size_t fi = 0; fi < feet.size(); ++fi) {
        // A spot is better only with a lower top edge, or as low and further left.
        const int limit = best < 0 ? ch : best_spot.j + feet[static_cast<size_t>(best)].h;
        const Spot sp = BottomLeft(sheets[si], feet[fi], limit);
        if (!sp.ok) continue;
        const auto key = std::make_pair(sp.j + feet[fi].h, sp.i);
        if (best < 0 || key < std::make_pair(best_spot.j + feet[static_cast<size_t>(best)].h, best_spot.i))
          best = static_cast<int>(fi), best_spot = sp;
      }
      if (best < 0) {
        if (fresh) {  // not even an empty sheet holds it: larger than a sheet, left unplaced
          sheets.pop_back();
          break;
        }
        continue;
      }
      const Footprint& f = feet[static_cast<size_t>(best)];
      sheets[si].Put(f, best_spot.i, best_spot.j);
      Placement& p = r.items[k];
      p.sheet = static_cast<int>(si), p.rotation = f.rotation;
      p.offset = Vec2{best_spot.i * kNestCellMm, best_spot.j * kNestCellMm} - f.origin;
      for (Vec2 v : f.shape) p.placed.push_back(v + p.offset);
      placed = true;
    }
  }
  r.sheets = static_cast<int>(sheets.size());
  Finish(r, items, o);
  return r;
}

NestResult ShelfPack(const std::vector<NestItem>& items, const NestOptions& o) {
  NestResult r;
  r.items.resize(items.size());
  struct Box {
    size_t item;
    double rot, w, h;
    Bounds b;
  };
  std::vector<Box> boxes;
  for (size_t k = 0; k < items.size(); ++k) {
    Box best{k, 0, 1e300, 1e300, {}};
    for (double rot : Rotations(items[k])) {
      const Bounds b = BoundsOf(Rotated(items[k].outline, rot));
      const double w = b.x1 - b.x0 + o.spacing, h = b.y1 - b.y0 + o.spacing;
      if (w > o.sheet_w || h > o.sheet_h) continue;
      if (h < best.h || (h == best.h && w < best.w)) best = {k, rot, w, h, b};
    }
    if (best.h < 1e300) boxes.push_back(best);
  }
  std::stable_sort(boxes.begin(), boxes.end(), [](const Box& a, const Box& b) { return a.h > b.h; });
  int sheet = 0;
  double x = 0, y = 0, shelf = 0;
  for (const Box& bx : boxes) {
    if (x + bx.w > o.sheet_w) x = 0, y += shelf, shelf = 0;
    if (y + bx.h > o.sheet_h) ++sheet, x = 0, y = 0, shelf = 0;
    Placement& p = r.items[bx.item];
    p.sheet = sheet, p.rotation = bx.rot;
    p.offset = Vec2{x + o.spacing / 2 - bx.b.x0, y + o.spacing / 2 - bx.b.y0};
    for (Vec2 v : Rotated(items[bx.item].outline, bx.rot)) p.placed.push_back(v + p.offset);
    x += bx.w, shelf = std::max(shelf, bx.h);
  }
  r.sheets = boxes.empty() ? 0 : sheet + 1;
  Finish(r, items, o);
  return r;
}

}  // namespace glassgen
