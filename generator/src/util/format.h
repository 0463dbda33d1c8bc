// Numbers as text, for every file and message glassgen writes.
//
// Values are written in the shortest decimal form that reads back to the
// same double (std::to_chars), e.g. 2.56 rather than %.17g's
// 2.5600000000000001: JSON, NAME.inc, SVG and DXF coordinates. POV-Ray,
// JSON readers, browsers and CAD programs all accept it.
//
// Two other forms, each for a reason: TrimmedFixed for quantities that are
// rounded on purpose to a resolution (NAME_came.inc's mesh at 1e-6 of a
// cell, SVG label positions), with trailing zeros dropped to keep files
// small; Fixed for CSV columns read by people, and Significant for numbers
// in messages.
#pragma once
#include <charconv>
#include <cstdio>
#include <string>

namespace glassgen {

inline void AppendShortest(std::string& out, double v) {
  char buf[32];
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

inline std::string Shortest(double v) {
  std::string s;
  AppendShortest(s, v);
  return s;
}

// `v` to `decimals` places, trailing zeros and a bare point dropped, "-0" as "0".
inline void AppendTrimmedFixed(std::string& out, double v, int decimals) {
  char buf[64];
  int len = std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  if (decimals > 0) {
    while (len > 1 && buf[len - 1] == '0') --len;
    if (len > 1 && buf[len - 1] == '.') --len;
  }
  if (len == 2 && buf[0] == '-' && buf[1] == '0') buf[0] = '0', len = 1;
  out.append(buf, static_cast<size_t>(len));
}

inline std::string TrimmedFixed(double v, int decimals) {
  std::string s;
  AppendTrimmedFixed(s, v, decimals);
  return s;
}

// printf's %.*f: exactly `decimals` places.
inline std::string Fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

// printf's %.*g: `digits` significant digits, for messages.
inline std::string Significant(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

// A count that may be huge, for messages: whole below 1e15, else 3 digits.
inline std::string ApproxCount(double v) { return v < 1e15 ? Fixed(v, 0) : Significant(v, 3); }

}  // namespace glassgen
