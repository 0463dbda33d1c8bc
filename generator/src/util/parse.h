// Strict parsing of command-line values; errors name the flag.
#pragma once
#include <cstdint>
#include <string>
#include <utility>

namespace glassgen {

// A finite double, the whole string. Throws InputError "<flag>: ...".
double ParseDouble(const std::string& flag, const std::string& s);
int64_t ParseInt(const std::string& flag, const std::string& s);
// "WxH" (or a single number when `single_ok`, giving W x W).
std::pair<double, double> ParsePair(const std::string& flag, const std::string& s, char sep, bool single_ok);
// Range checks: lo < v <= hi (open low end) or lo <= v <= hi.
void CheckPositive(const std::string& flag, double v, double max);
void CheckRange(const std::string& flag, double v, double lo, double hi);

}  // namespace glassgen
