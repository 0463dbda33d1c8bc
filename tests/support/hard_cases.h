// The hard cases of the cells, one table for every test that needs them
// (cells_test in-process against CGAL, verify_cli_test and
// shared_vertices_test through the command): zero jitter (every vertex
// four-way cocircular), lattice lines on the outline, far origins, tiny and
// huge cells, extreme aspect ratios, windows smaller than one cell, and
// every outline.
#pragma once
#include <algorithm>
#include <charconv>
#include <cstdint>
#include <ostream>
#include <string>

namespace glassgen_test {

struct HardCase {
  const char* name;
  const char* outline;  // rect, arch, lancet, rose (--outline)
  double w, h;          // mm (rose: w)
  double s, t;          // cell, mm
  double jitter;
  uint64_t seed;
  int64_t oi, oj;       // lattice origin

  // Chord error of the curved outlines, mm: a thousandth of the window.
  double Tolerance() const { return std::min(w, h) * 1e-3; }
  // `glassgen window`'s options for this case.
  std::string Args() const {
    auto num = [](double v) {
      char buf[32];
      return std::string(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
    };
    std::string a = std::string("--outline ") + outline + " --size " + num(w) + "x" + num(h) + " --cell " + num(s) +
                    "x" + num(t) + " --jitter " + num(jitter) + " --seed " + std::to_string(seed) + " --tolerance " +
                    num(Tolerance());
    if (oi || oj) a += " --origin " + std::to_string(oi) + "," + std::to_string(oj);
    return a;
  }
};

// gtest prints a parameter with PrintTo in failure messages (not its bytes).
inline void PrintTo(const HardCase& c, std::ostream* os) { *os << c.name << ": " << c.Args(); }

inline constexpr HardCase kHardCases[] = {
    {"rect", "rect", 600, 900, 50, 50, 1, 1, 0, 0},
    {"arch", "arch", 500, 1200, 40, 40, 1, 2, 0, 0},
    {"lancet", "lancet", 400, 1300, 35, 35, 0.8, 3, 0, 0},
    {"rose", "rose", 900, 900, 45, 45, 1, 4, 0, 0},
    {"jitter0", "rect", 500, 400, 50, 50, 0, 5, 0, 0},
    {"jitter0_offgrid", "rect", 510, 415, 50, 50, 0, 5, 0, 0},
    {"arch_jitter0", "arch", 400, 600, 50, 50, 0, 17, 0, 0},
    {"lancet_jitter0", "lancet", 400, 900, 50, 50, 0, 18, 0, 0},
    {"rose_jitter0", "rose", 600, 600, 40, 40, 0, 19, 0, 0},
    {"on_lattice_lines", "rect", 200, 300, 50, 50, 0, 16, 0, 0},
    {"jitter1_small", "rect", 300, 300, 10, 10, 1, 6, 0, 0},
    {"jitter1", "rect", 500, 400, 20, 20, 1, 1, 0, 0},
    {"seed7_25mm", "rect", 500, 700, 25, 25, 1, 7, 0, 0},
    {"origin_1e6", "rect", 300, 300, 10, 10, 1, 7, 1000000, 1000000},
    {"origin_1e6_arch", "arch", 300, 500, 10, 10, 1, 1, 1000000, 1000000},
    {"origin_1e9", "arch", 300, 400, 10, 10, 1, 8, 1000000000, -1000000000},
    {"origin_1e9_lancet", "lancet", 300, 700, 10, 10, 1, 1, 1000000000, -1000000000},
    {"origin_1e12", "lancet", 300, 600, 10, 10, 1, 9, 1000000000000, 1000000000000},
    {"origin_1e12_rose", "rose", 300, 300, 10, 10, 1, 1, 1000000000000, 1000000000000},
    {"cell_1e-3", "rect", 0.05, 0.04, 1e-3, 1e-3, 1, 10, 0, 0},
    {"cell_1e4", "rect", 4e5, 3e5, 1e4, 1e4, 1, 11, 0, 0},
    {"cell_1e4_arch", "arch", 4e5, 6e5, 1e4, 1e4, 1, 1, 0, 0},
    {"aspect_100", "rect", 3000, 30, 100, 1, 1, 12, 0, 0},
    {"aspect_0.01", "rect", 30, 3000, 1, 100, 1, 13, 0, 0},
    {"smaller_than_cell", "rect", 20, 15, 50, 50, 1, 14, 0, 0},
    {"lancet_smaller_than_cell", "lancet", 20, 40, 50, 50, 1, 1, 0, 0},
    {"rose_smaller_than_cell", "rose", 20, 20, 50, 50, 0.5, 15, 0, 0},
};

// A gtest parameter name from a case's name ('.' and '-' are not allowed).
inline std::string HardCaseTestName(const HardCase& c) {
  std::string n = c.name;
  for (char& ch : n)
    if (ch == '.' || ch == '-') ch = '_';
  return n;
}

}  // namespace glassgen_test
