// Numbers in generated text: the shortest decimal form that reads back to
// the same double (std::to_chars), e.g. 2.56 rather than %.17g's
// 2.5600000000000001. POV-Ray and JSON readers both accept it.
#pragma once
#include <charconv>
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

}  // namespace glassgen
