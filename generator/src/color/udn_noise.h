// The gradient noise under udn colours and its measured distribution
// (colors.h: UdnValue equalises the noise through it).
//
// The distribution is 2^17 sorted samples of the noise. Building it costs
// ~16 ms of CPU and 1000 page faults (4 MB), most of a 10-cell window's run,
// so the build computes it once (color/gen/udn_table_gen.cpp, the same
// functions as here) and compiles it in as kUdnTable; colors_test checks the
// two agree bit for bit.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

namespace glassgen {
namespace detail {

constexpr size_t kUdnTableSize = size_t{1} << 17;

// Two octaves of GradientNoise (colors.h) at lattice periods 3 and 1.
double UdnRaw(int64_t I, int64_t J, double u, double v, uint64_t key);

// UdnRaw at kUdnTableSize hashed positions, sorted ascending.
std::vector<double> ComputeUdnTable();

// ComputeUdnTable()'s values, generated at build time (udn_table_data.cpp).
extern const double kUdnTable[kUdnTableSize];

}  // namespace detail
}  // namespace glassgen
