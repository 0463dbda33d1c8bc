// FinishRings and LinkTwins (subdivision.h): the passes every builder of a
// Subdivision ends with. The common case (no short edge, no cell to drop)
// costs a scan per pass, in parallel; merging and dropping, which real
// windows need for a handful of cells if any, run serially on the flat arrays.
#include <algorithm>
#include <numeric>
#ifdef __SSE2__
#include <emmintrin.h>
#endif

#include "geom/subdivision.h"
#include "util/parallel.h"

namespace glassgen {
namespace {

// Cells in chunks of this many per ParallelFor item (a scan of a chunk is
// microseconds; fewer items keep the hand-out cheap).
constexpr int64_t kChunk = 4096;

template <typename Fn>
void ForCellChunks(const Subdivision& s, int threads, Fn&& fn) {
  const int64_t n = s.cell_count(), chunks = (n + kChunk - 1) / kChunk;
  ParallelFor(chunks, threads, [&](int64_t k) {
    const int64_t c1 = std::min(n, (k + 1) * kChunk);
    for (int64_t c = k * kChunk; c < c1; ++c) fn(static_cast<int>(c), k);
  });
}

int FindRoot(std::vector<int>& parent, int v) {
  while (parent[static_cast<size_t>(v)] != v) {
    parent[static_cast<size_t>(v)] = parent[static_cast<size_t>(parent[static_cast<size_t>(v)])];
    v = parent[static_cast<size_t>(v)];
  }
  return v;
}

double RingArea(const Subdivision& s, int32_t b, int32_t e) {
  double a = 0;  // SignedArea (geom/geometry.h) without a copy
  for (int32_t q = b; q < e; ++q)
    a += Cross(s.vertices[static_cast<size_t>(s.ring[static_cast<size_t>(q)])],
               s.vertices[static_cast<size_t>(s.ring[static_cast<size_t>(q + 1 < e ? q + 1 : b)])]);
  return 0.5 * a;
}

// One pass over the rings for what the common case needs checked: whether
// any edge is shorter than min_edge (eps2 = its square; 0: not checked), and
// whether any cell is not clean: a run of one id, fewer than 3 vertices, or
// no more area than min_area (RingArea's sum, term for term).
struct RingFlags {
  bool short_edge = false, dirty = false;
};
RingFlags ScanRings(const Subdivision& s, double eps2, double min_area, int threads) {
  const size_t chunks = static_cast<size_t>((s.cell_count() + kChunk - 1) / kChunk);
  std::vector<char> short_edge(chunks, 0), dirty(chunks, 0);
  ForCellChunks(s, threads, [&](int c, int64_t chunk) {
    const int32_t b = s.ring_begin[static_cast<size_t>(c)], e = s.ring_begin[static_cast<size_t>(c) + 1];
    bool any_short = false, clean = e - b >= 3;
    double area = 0;
    for (int32_t q = b; q < e; ++q) {
      const int32_t v0 = s.ring[static_cast<size_t>(q)], v1 = s.ring[static_cast<size_t>(q + 1 < e ? q + 1 : b)];
      const Vec2 p0 = s.vertices[static_cast<size_t>(v0)], p1 = s.vertices[static_cast<size_t>(v1)];
      const Vec2 d = p0 - p1;
      any_short |= Dot(d, d) < eps2;
      clean &= v0 != v1;
      area += Cross(p0, p1);
    }
    if (any_short) short_edge[static_cast<size_t>(chunk)] = 1;
    if (!clean || !(0.5 * area > min_area)) dirty[static_cast<size_t>(chunk)] = 1;
  });
  auto any = [](const std::vector<char>& v) { return std::find(v.begin(), v.end(), 1) != v.end(); };
  return {any(short_edge), any(dirty)};
}

// Edges shorter than min_edge: one union over all cells, so a vertex merged
// in one cell is merged in every cell that uses it, into the vertex used
// first (in ring order), whatever the provisional numbering.
void MergeShortEdges(Subdivision& s, double min_edge) {
  std::vector<int> rank(s.vertices.size(), -1), by_rank;
  for (int32_t v : s.ring)
    if (rank[static_cast<size_t>(v)] < 0) rank[static_cast<size_t>(v)] = static_cast<int>(by_rank.size()), by_rank.push_back(v);
  std::vector<int> parent(by_rank.size());
  std::iota(parent.begin(), parent.end(), 0);
  const double eps2 = min_edge * min_edge;
  for (int c = 0; c < s.cell_count(); ++c) {
    const int32_t b = s.ring_begin[static_cast<size_t>(c)], e = s.ring_begin[static_cast<size_t>(c) + 1];
    for (int32_t q = b; q < e; ++q) {
      const int32_t v0 = s.ring[static_cast<size_t>(q)], v1 = s.ring[static_cast<size_t>(q + 1 < e ? q + 1 : b)];
      const Vec2 d = s.vertices[static_cast<size_t>(v0)] - s.vertices[static_cast<size_t>(v1)];
      if (!(Dot(d, d) < eps2)) continue;
      const int a = FindRoot(parent, rank[static_cast<size_t>(v0)]), r = FindRoot(parent, rank[static_cast<size_t>(v1)]);
      parent[static_cast<size_t>(std::max(a, r))] = std::min(a, r);
    }
  }
  for (int32_t& v : s.ring) v = by_rank[static_cast<size_t>(FindRoot(parent, rank[static_cast<size_t>(v)]))];
}

// Collapses runs of one id (the run's vertex keeps the last outgoing edge)
// and drops cells left with fewer than 3 vertices or no more than min_area;
// in place, then across labels follow the new cell ids.
void CollapseAndDrop(Subdivision& s, double min_area) {
  const int n = s.cell_count();
  std::vector<int32_t> new_id(static_cast<size_t>(n), kBorder);
  size_t w = 0;
  int kept = 0;
  int32_t b = 0;  // cell c's old begin (ring_begin is overwritten behind the reads)
  for (int c = 0; c < n; ++c) {
    const int32_t e = s.ring_begin[static_cast<size_t>(c) + 1];
    const size_t start = w;
    for (int32_t q = b; q < e; ++q) {
      const int32_t v = s.ring[static_cast<size_t>(q)], across = s.across[static_cast<size_t>(q)];
      if (w > start && s.ring[w - 1] == v) {
        s.across[w - 1] = across;
        continue;
      }
      s.ring[w] = v, s.across[w] = across, ++w;
    }
    while (w > start + 1 && s.ring[w - 1] == s.ring[start]) --w;
    b = e;
    if (w - start < 3 || RingArea(s, static_cast<int32_t>(start), static_cast<int32_t>(w)) <= min_area) {
      w = start;
      continue;
    }
    new_id[static_cast<size_t>(c)] = kept;
    s.sites[static_cast<size_t>(kept)] = s.sites[static_cast<size_t>(c)];
    s.index[static_cast<size_t>(kept)] = s.index[static_cast<size_t>(c)];
    s.ring_begin[static_cast<size_t>(++kept)] = static_cast<int32_t>(w);
  }
  s.ring.resize(w), s.across.resize(w);
  s.sites.resize(static_cast<size_t>(kept)), s.index.resize(static_cast<size_t>(kept));
  s.ring_begin.resize(static_cast<size_t>(kept) + 1);
  for (int32_t& a : s.across)
    if (a != kBorder) a = new_id[static_cast<size_t>(a)];
}

// Vertex ids in first-use order over the rings; unused vertices go. The
// positions move in place (following each chain of moves until it reaches a
// free slot), not into a second array: that copy was the build's peak memory.
// Builders number vertices close to first use, so the chains are short and
// local.
void RenumberFirstUse(Subdivision& s, Vec2 to_mm) {
  std::vector<int32_t> final_id(s.vertices.size(), -1);
  int32_t next = 0;
  for (int32_t& v : s.ring) {
    int32_t& f = final_id[static_cast<size_t>(v)];
    if (f < 0) f = next++;
    v = f;
  }
  auto mm = [&](Vec2 p) { return Vec2{p.x * to_mm.x, p.y * to_mm.y}; };
  Vec2* pos = s.vertices.data();
  for (size_t i = 0; i < final_id.size(); ++i) {
    if (final_id[i] < 0) continue;  // unused, or moved already
    Vec2 carry = pos[i];
    size_t d = static_cast<size_t>(final_id[i]);
    final_id[i] = -1;
    while (final_id[d] >= 0) {  // slot d still holds its own vertex: take it along
      const Vec2 held = pos[d];
      const size_t nd = static_cast<size_t>(final_id[d]);
      final_id[d] = -1;
      pos[d] = mm(carry);
      carry = held, d = nd;
    }
    pos[d] = mm(carry);
  }
  s.vertices.resize(static_cast<size_t>(next));
}

}  // namespace

void FinishRings(Subdivision& s, const SubdivisionOptions& opt) {
  const int threads = std::max(1, opt.threads);
  const double eps2 = opt.min_edge > 0 ? opt.min_edge * opt.min_edge : 0;
  RingFlags flags = ScanRings(s, eps2, opt.min_area, threads);
  if (flags.short_edge) {
    MergeShortEdges(s, opt.min_edge);
    flags = ScanRings(s, 0, opt.min_area, threads);  // merging makes runs of one id
  }
  if (flags.dirty) CollapseAndDrop(s, opt.min_area);
  RenumberFirstUse(s, opt.to_mm);
  s.areas.assign(s.sites.size(), 0);
  ForCellChunks(s, threads, [&](int c, int64_t) {
    s.areas[static_cast<size_t>(c)] = RingArea(s, s.ring_begin[static_cast<size_t>(c)], s.ring_begin[static_cast<size_t>(c) + 1]);
  });
  LinkTwins(s, threads);
}

namespace {

// The first half-edge of cell d whose across is c, or -1. Eight entries
// at a time without a branch per entry (two SSE2 compares): the hit's
// position is random, so a scan's early exit mispredicts. Entries past the ring are read when the array holds them and
// masked off.
inline int FirstBack(const int32_t* a, int64_t size, const int32_t* ring_begin, int d, int c) {
  int64_t t = ring_begin[d];
  const int64_t e = ring_begin[d + 1];
  for (; t < e && t + 8 <= size; t += 8) {
    unsigned m = 0;
#ifdef __SSE2__  // every x86-64
    const __m128i key = _mm_set1_epi32(c);
    const __m128i lo = _mm_loadu_si128(reinterpret_cast<const __m128i*>(a + t));
    const __m128i hi = _mm_loadu_si128(reinterpret_cast<const __m128i*>(a + t + 4));
    m = static_cast<unsigned>(_mm_movemask_ps(_mm_castsi128_ps(_mm_cmpeq_epi32(lo, key)))) |
        static_cast<unsigned>(_mm_movemask_ps(_mm_castsi128_ps(_mm_cmpeq_epi32(hi, key)))) << 4;
#else
    for (int q = 0; q < 8; ++q) m |= static_cast<unsigned>(a[t + q] == c) << q;
#endif
    if (e - t < 8) m &= (1u << (e - t)) - 1;
    if (m) return static_cast<int>(t + __builtin_ctz(m));
  }
  for (; t < e; ++t)
    if (a[t] == c) return static_cast<int>(t);
  return -1;
}

}  // namespace

// Twin of every interior half-edge: the first half-edge of the cell across
// that points back (two convex cells share one edge). Each pair is found
// once, from its lower cell, which sets both directions (no two cells write
// one entry); half-edges left without a twin (a pair of cells meeting twice
// or more) are searched for alone afterwards, when the counts say there are
// any.
void LinkTwins(Subdivision& s, int threads) {
  s.twin.assign(s.ring.size(), -1);
  const int32_t* across = s.across.data();
  const int32_t* begin = s.ring_begin.data();
  int32_t* twin = s.twin.data();
  const int64_t size = static_cast<int64_t>(s.across.size()), n = s.cell_count();
  const int64_t chunks = (n + kChunk - 1) / kChunk;
  std::vector<int64_t> unlinked(static_cast<size_t>(chunks), 0);  // per chunk: interior half-edges - twins set
  ParallelFor(chunks, std::max(1, threads), [&](int64_t k) {
    int64_t left = 0;
    for (int64_t c = k * kChunk; c < std::min(n, (k + 1) * kChunk); ++c)
      for (int32_t h = begin[c]; h < begin[c + 1]; ++h) {
        const int d = across[h];
        left += d != kBorder;
        if (d <= c) continue;  // kBorder, or the pair of a lower cell
        const int t = FirstBack(across, size, begin, d, static_cast<int>(c));
        twin[h] = t;
        if (t < 0) continue;
        --left;
        if (twin[t] < 0) twin[t] = h, --left;
      }
    unlinked[static_cast<size_t>(k)] = left;
  });
  if (std::accumulate(unlinked.begin(), unlinked.end(), int64_t{0}) == 0) return;
  for (int c = 0; c < s.cell_count(); ++c)
    for (int h = begin[c]; h < begin[c + 1]; ++h) {
      const int d = across[h];
      if (d != kBorder && d < c && twin[h] < 0) twin[h] = FirstBack(across, size, begin, d, c);
    }
}

}  // namespace glassgen
