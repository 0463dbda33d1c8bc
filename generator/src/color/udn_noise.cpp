// Gradient noise and its distribution (udn_noise.h). Compiled into
// glassgen_color and into the build-time table generator, so the table the
// binary holds is what these functions compute.
#include "color/udn_noise.h"

#include <array>
#include <cmath>
#include <cstring>

#include "color/colors.h"
#include "util/hash.h"

namespace glassgen {
namespace detail {
namespace {

inline int64_t FloorDiv(int64_t a, int64_t b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }
inline double Fade(double t) { return t * t * t * (t * (t * 6 - 15) + 10); }

inline double Grad(int64_t ix, int64_t iy, uint64_t key, double dx, double dy) {
  // One pcg4d round: the key and the high index words are inputs, not offsets.
  const uint64_t ux = static_cast<uint64_t>(ix), uy = static_cast<uint64_t>(iy);
  auto h = Pcg4d(static_cast<uint32_t>(ux), static_cast<uint32_t>(uy), static_cast<uint32_t>(key),
                 static_cast<uint32_t>(key >> 32) ^ static_cast<uint32_t>(ux >> 32) * 0x9E3779B9u ^
                     static_cast<uint32_t>(uy >> 32) * 0x85EBCA6Bu);
  // Gradients on the unit circle from 8 bits: 256 directions.
  static const auto table = [] {
    std::array<std::array<double, 2>, 256> t{};
    for (int k = 0; k < 256; ++k) t[k] = {std::cos(k * (2 * M_PI / 256)), std::sin(k * (2 * M_PI / 256))};
    return t;
  }();
  const auto& g = table[h[0] >> 24];
  return g[0] * dx + g[1] * dy;
}

// Sorts doubles ascending (no NaNs) by an LSD radix sort of their bits
// mapped to unsigned order: the same sequence as std::sort, in a fraction of
// the time.
void RadixSort(std::vector<double>& v) {
  std::vector<uint64_t> a(v.size()), b(v.size());
  for (size_t k = 0; k < v.size(); ++k) {
    uint64_t u;
    std::memcpy(&u, &v[k], sizeof u);
    a[k] = (u >> 63) ? ~u : u | (uint64_t{1} << 63);
  }
  for (int shift = 0; shift < 64; shift += 16) {
    std::vector<size_t> count(65537, 0);
    for (uint64_t x : a) ++count[((x >> shift) & 0xffff) + 1];
    for (size_t d = 1; d < count.size(); ++d) count[d] += count[d - 1];
    for (uint64_t x : a) b[count[(x >> shift) & 0xffff]++] = x;
    a.swap(b);
  }
  for (size_t k = 0; k < v.size(); ++k) {
    const uint64_t u = (a[k] >> 63) ? a[k] & ~(uint64_t{1} << 63) : ~a[k];
    std::memcpy(&v[k], &u, sizeof u);
  }
}

}  // namespace

// Two octaves at lattice periods 3 and 1 (amplitudes 1, 0.5), integer parts split exactly.
double UdnRaw(int64_t I, int64_t J, double u, double v, uint64_t key) {
  double n = 0, amp = 1;
  for (int64_t period : {3, 1}) {
    int64_t ci = FloorDiv(I, period), cj = FloorDiv(J, period);
    double fx = (static_cast<double>(I - ci * period) + u) / period;
    double fy = (static_cast<double>(J - cj * period) + v) / period;
    n += amp * GradientNoise(ci, cj, fx, fy, key ^ (static_cast<uint64_t>(period) * 0x9E3779B97F4A7C15ull));
    amp = 0.5;
  }
  return n;
}

// Sorted samples of UdnRaw at random positions: its distribution, measured.
std::vector<double> ComputeUdnTable() {
  std::vector<double> t(kUdnTableSize);
  for (size_t s = 0; s < kUdnTableSize; ++s) {
    auto h = HashLattice(static_cast<int64_t>(s), 0x7ab1e, 0x5eedULL, 11);
    int64_t I = static_cast<int64_t>(h[0] >> 12) - (1 << 19), J = static_cast<int64_t>(h[1] >> 12) - (1 << 19);
    t[s] = UdnRaw(I, J, UnitFromBits(h[2]), UnitFromBits(h[3]), 0x5eedULL + static_cast<uint64_t>(s % 64));
  }
  RadixSort(t);
  return t;
}

}  // namespace detail

double GradientNoise(int64_t ix, int64_t iy, double fx, double fy, uint64_t key) {
  const double g00 = detail::Grad(ix, iy, key, fx, fy), g10 = detail::Grad(ix + 1, iy, key, fx - 1, fy);
  const double g01 = detail::Grad(ix, iy + 1, key, fx, fy - 1), g11 = detail::Grad(ix + 1, iy + 1, key, fx - 1, fy - 1);
  const double sx = detail::Fade(fx), sy = detail::Fade(fy);
  const double a = g00 + sx * (g10 - g00), b = g01 + sx * (g11 - g01);
  return (a + sy * (b - a)) * 1.41421356237;
}

}  // namespace glassgen
