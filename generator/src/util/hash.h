// Integer hashing for per-lattice-cell randomness. The seed is a hash INPUT
// (never an offset), so every seed gives an unrelated pattern.
#pragma once
#include <array>
#include <cstdint>

namespace glassgen {

// pcg4d (Jarzynski & Olano 2020, "Hash Functions for GPU Rendering"):
// four 32-bit words in, four well-mixed 32-bit words out.
inline std::array<uint32_t, 4> Pcg4d(uint32_t x, uint32_t y, uint32_t z, uint32_t w) {
  x = x * 1664525u + 1013904223u;
  y = y * 1664525u + 1013904223u;
  z = z * 1664525u + 1013904223u;
  w = w * 1664525u + 1013904223u;
  x += y * w; y += z * x; z += x * y; w += y * z;
  x ^= x >> 16; y ^= y >> 16; z ^= z >> 16; w ^= w >> 16;
  x += y * w; y += z * x; z += x * y; w += y * z;
  return {x, y, z, w};
}

// Hash of a 64-bit lattice index (i, j), a 64-bit seed and a stream number
// (sites, colours, ... draw from different streams).
inline std::array<uint32_t, 4> HashLattice(int64_t i, int64_t j, uint64_t seed, uint32_t stream) {
  const uint64_t ui = static_cast<uint64_t>(i), uj = static_cast<uint64_t>(j);
  const uint32_t hi = static_cast<uint32_t>(ui >> 32) * 0x9E3779B9u ^
                      static_cast<uint32_t>(uj >> 32) * 0x85EBCA6Bu ^
                      static_cast<uint32_t>(seed >> 32) * 0xC2B2AE35u ^ stream * 0x27D4EB2Fu;
  auto first = Pcg4d(static_cast<uint32_t>(ui), static_cast<uint32_t>(uj),
                     static_cast<uint32_t>(seed), hi);
  // A second round folds the high words in fully.
  return Pcg4d(first[0], first[1] ^ hi, first[2], first[3] ^ stream);
}

// 32 random bits to a double in [0, 1) with 24 bits (never 1.0).
inline double UnitFromBits(uint32_t h) { return static_cast<double>(h >> 8) * (1.0 / 16777216.0); }

}  // namespace glassgen
