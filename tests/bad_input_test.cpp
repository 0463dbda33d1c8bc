// Bad input gets a clear error and loses nothing. Each row runs
// the command in a fresh temp directory whose output folder already holds
// files; it must exit with the row's code, print exactly ONE line on stderr
// ("glassgen: ...") naming the flag or file with the row's words, create no
// file or directory anywhere in the temp directory, and leave the files that
// were there byte-identical.
//
// The table runs in-process (RunCommand, app/cli.h: the entry point is
// re-entrant and answers as a fresh process would); a handful of rows, one
// per kind of failure, also run the real binary (kProcessRows) to check the
// exit status and files a process leaves.
//
// Rows for options of other stages (colours, layers, came, patterns) say
// which option they need; a row whose option the binary lacks fails, naming
// it, so renaming an option cannot silently retire its rows.
#include <gtest/gtest.h>

#include <unistd.h>

#include <functional>
#include <iterator>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "app/cli.h"
#include "support/in_process.h"
#include "support/support.h"

namespace {

using glassgen_test::Slurp;
using glassgen_test::WriteFile;

constexpr int kBadInput = 2, kOutputFailed = 3;

// A PNG of just a signature and an IHDR claiming 100000 x 100000 RGB pixels:
// it must be refused from its header, before anything is allocated.
std::string HugePngHeader() {
  auto be32 = [](uint32_t v) {
    return std::string{char(v >> 24), char(v >> 16 & 255), char(v >> 8 & 255), char(v & 255)};
  };
  // A chunk: length, type + data, CRC-32 of type + data (PNG's polynomial).
  auto chunk = [&](const std::string& type_and_data) {
    uint32_t crc = 0xFFFFFFFFu;
    for (unsigned char c : type_and_data) {
      crc ^= c;
      for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
    }
    return be32(static_cast<uint32_t>(type_and_data.size() - 4)) + type_and_data + be32(crc ^ 0xFFFFFFFFu);
  };
  const std::string zlib_empty("\x78\x9c\x03\x00\x00\x00\x00\x01", 8);
  return std::string("\x89PNG\r\n\x1a\n", 8) +
         chunk("IHDR" + be32(100000) + be32(100000) + std::string{8, 2, 0, 0, 0}) + chunk("IDAT" + zlib_empty) +
         chunk("IEND");
}

// Files every row's temp directory starts with. $D is the temp directory,
// $OUT the output folder in it.
void Populate(const std::string& d) {
  mkdir((d + "/out").c_str(), 0755);
  WriteFile(d + "/out/Window.json", "{\"precious\": \"an earlier layout\"}\n");
  WriteFile(d + "/out/Window.inc", "// an earlier include\n");
  WriteFile(d + "/out/Window_color.png", "not really a png, but the user's\n");
  WriteFile(d + "/out/notes.txt", "keep me\n");
  WriteFile(d + "/afile", "a plain file\n");
  mkdir((d + "/adir").c_str(), 0755);
  WriteFile(d + "/notimage.png", "this is text, not a PNG\n");
  WriteFile(d + "/empty.png", "");
  WriteFile(d + "/huge.png", HugePngHeader());
  WriteFile(d + "/tiny.ppm", "P3\n2 2\n255\n255 0 0  0 255 0\n0 0 255  255 255 255\n");
  WriteFile(d + "/notjson.json", "this is not json\n");
  WriteFile(d + "/truncated.json", "{\"format\": \"glassgen-layout\", \"version\": 1, \"window\": {\"outl");
  WriteFile(d + "/wrongformat.json", "{\"format\": \"something-else\", \"version\": 1}\n");
  WriteFile(d + "/version2.json", "{\"format\": \"glassgen-layout\", \"version\": 2}\n");
  const std::string win =
      "\"window\": {\"outline\": \"rect\", \"width\": 100, \"height\": 100, \"area\": 10000, "
      "\"polygon\": [[0, 0], [100, 0], [100, 100], [0, 100]]}";
  WriteFile(d + "/negcell.json", "{\"format\": \"glassgen-layout\", \"version\": 1, \"units\": \"mm\", " + win +
                                    ", \"lattice\": {\"cell\": [-5, 50], \"jitter\": 1, \"seed\": 1, "
                                    "\"origin\": [0, 0]}, \"cells\": []}\n");
  WriteFile(d + "/concave.json",
           "{\"format\": \"glassgen-layout\", \"version\": 1, \"units\": \"mm\", \"window\": {\"outline\": \"rect\", "
           "\"width\": 100, \"height\": 100, \"area\": 10000, \"polygon\": [[0, 0], [100, 0], [50, 20], [100, 100], "
           "[0, 100]]}, \"lattice\": {\"cell\": [50, 50], \"jitter\": 1, \"seed\": 1, \"origin\": [0, 0]}, "
           "\"cells\": []}\n");
  WriteFile(d + "/hugewindow.json", "{\"format\": \"glassgen-layout\", \"version\": 1, \"units\": \"mm\", "
                                   "\"window\": {\"outline\": \"rect\", \"width\": 1000000, \"height\": 1000000, "
                                   "\"polygon\": [[0, 0], [1000000, 0], [1000000, 1000000], [0, 1000000]]}, "
                                   "\"lattice\": {\"cell\": [0.01, 0.01], \"jitter\": 1, \"seed\": 1, "
                                   "\"origin\": [0, 0]}, \"cells\": []}\n");
  WriteFile(d + "/nancell.json", "{\"format\": \"glassgen-layout\", \"version\": 1, \"units\": \"mm\", " + win +
                                    ", \"lattice\": {\"cell\": [50, 50], \"jitter\": 1, \"seed\": 1, "
                                    "\"origin\": [0, 0]}, \"cells\": [{\"lattice\": [0, 0], \"site\": [1e999, 1], "
                                    "\"polygon\": [], \"area\": 0, \"neighbors\": []}]}\n");
  WriteFile(d + "/badpalette.pal", "glassgen-palette 1\nR1 #9b111e 1.0 ruby\nB2 blue\n");
  WriteFile(d + "/emptypalette.pal", "");
  WriteFile(d + "/noheader.pal", "R1 #9b111e\n");
  WriteFile(d + "/baddensity.pal", "glassgen-palette 1\nR1 #9b111e 7 ruby\n");
}

struct Row {
  const char* what;                // the case, for the failure message
  std::vector<std::string> args;   // after the binary; "$D" is the temp dir
  int exit_code;
  std::vector<std::string> words;  // all must appear in the stderr line
  const char* needs = nullptr;     // an option of another stage the row needs
  bool default_out = true;         // append --out $D/out to `window` rows
};
// gtest prints a parameter with PrintTo in failure messages (not its bytes).
void PrintTo(const Row& r, std::ostream* os) { *os << r.what; }

std::vector<std::string> W(std::initializer_list<std::string> a) {
  std::vector<std::string> v = {"window"};
  v.insert(v.end(), a);
  return v;
}

const std::vector<Row>& Rows() {
  static const std::vector<Row> rows = {
      // Sizes.
      {"negative size", W({"--size", "-5x10"}), kBadInput, {"--size", "positive"}},
      {"zero size", W({"--size", "0x10"}), kBadInput, {"--size", "positive"}},
      {"zero height", W({"--size", "600x0"}), kBadInput, {"--size", "positive"}},
      {"NaN size", W({"--size", "nanx10"}), kBadInput, {"--size", "finite"}},
      {"infinite size", W({"--size", "600xinf"}), kBadInput, {"--size", "finite"}},
      {"absurd size", W({"--size", "1e300x5"}), kBadInput, {"--size", "too large"}},
      {"overflowing size", W({"--size", "1e999x5"}), kBadInput, {"--size", "finite"}},
      {"size without x", W({"--size", "600"}), kBadInput, {"--size", "AxB"}},
      {"size missing height", W({"--size", "600x"}), kBadInput, {"--size", "empty"}},
      {"size missing width", W({"--size", "x900"}), kBadInput, {"--size", "empty"}},
      {"size with three parts", W({"--size", "1x2x3"}), kBadInput, {"--size", "more than two"}},
      {"size with a space", W({"--size", " 600x900"}), kBadInput, {"--size", "not a number"}},
      {"size with units", W({"--size", "600mmx900"}), kBadInput, {"--size", "not a number"}},
      {"hex size", W({"--size", "0x1p4x5"}), kBadInput, {"--size"}},
      {"size with a newline", W({"--size", "60\n0x900"}), kBadInput, {"--size", "\\n"}},
      {"size without value", W({"--out", "$D/out", "--size"}), kBadInput, {"--size"}, nullptr, false},
      {"rose given two sizes", W({"--outline", "rose", "--size", "600x900"}), kBadInput, {"--size", "round"}},
      {"arch lower than its semicircle", W({"--outline", "arch", "--size", "600x100"}), kBadInput,
       {"--size", "arch"}},
      {"lancet lower than its arcs", W({"--outline", "lancet", "--size", "600x100"}), kBadInput,
       {"--size", "lancet"}},
      // Cells.
      {"zero cell", W({"--cell", "0"}), kBadInput, {"--cell", "positive"}},
      {"negative cell", W({"--cell", "-3"}), kBadInput, {"--cell", "positive"}},
      {"NaN cell", W({"--cell", "50xnan"}), kBadInput, {"--cell", "finite"}},
      {"infinite cell", W({"--cell", "inf"}), kBadInput, {"--cell", "finite"}},
      {"cell with three parts", W({"--cell", "5x5x5"}), kBadInput, {"--cell", "more than two"}},
      {"absurd cell", W({"--cell", "1e12"}), kBadInput, {"--cell", "too large"}},
      {"tiny cell (cell budget)", W({"--cell", "1e-9"}), kBadInput, {"cells", "budget", "--max-cells"}},
      {"huge window (cell budget)", W({"--size", "100000x100000", "--cell", "5", "--came", "2"}), kBadInput,
       {"cells", "budget", "--max-cells"}},
      {"memory budget", W({"--size", "150000x150000", "--cell", "20", "--max-cells", "100000000"}), kBadInput,
       {"MB", "budget", "--max-memory"}},
      {"memory budget lowered", W({"--size", "6000x6000", "--cell", "20", "--max-memory", "1"}), kBadInput, {"MB", "--max-memory"}},
      {"zero memory budget", W({"--max-memory", "0"}), kBadInput, {"--max-memory", "positive"}},
      {"zero cell budget", W({"--max-cells", "0"}), kBadInput, {"--max-cells", "positive"}},
      {"non-integer cell budget", W({"--max-cells", "1e6"}), kBadInput, {"--max-cells", "integer"}},
      // Jitter, seed, origin.
      {"jitter above 1", W({"--jitter", "1.5"}), kBadInput, {"--jitter", "[0, 1]"}},
      {"negative jitter", W({"--jitter", "-0.1"}), kBadInput, {"--jitter", "[0, 1]"}},
      {"NaN jitter", W({"--jitter", "nan"}), kBadInput, {"--jitter", "finite"}},
      {"infinite jitter", W({"--jitter", "-inf"}), kBadInput, {"--jitter", "finite"}},
      {"jitter not a number", W({"--jitter", "half"}), kBadInput, {"--jitter"}},
      // Curved lead lines.
      {"unknown lines", W({"--lines", "wavy"}), kBadInput, {"--lines", "straight, curved"}},
      {"curve above 1", W({"--lines", "curved", "--curve", "1.5"}), kBadInput, {"--curve", "[0, 1]"}},
      {"negative curve", W({"--lines", "curved", "--curve", "-0.2"}), kBadInput, {"--curve", "[0, 1]"}},
      {"NaN curve", W({"--lines", "curved", "--curve", "nan"}), kBadInput, {"--curve", "finite"}},
      {"curved with merge", W({"--lines", "curved", "--fix-small", "merge"}), kBadInput, {"--fix-small", "--lines curved"}},
      {"negative inside radius", W({"--lines", "curved", "--min-inside-radius", "-1"}), kBadInput,
       {"--min-inside-radius"}},
      {"negative seed", W({"--seed", "-1"}), kBadInput, {"--seed", "non-negative"}},
      {"fractional seed", W({"--seed", "1.5"}), kBadInput, {"--seed", "integer"}},
      {"seed out of range", W({"--seed", "99999999999999999999999"}), kBadInput, {"--seed", "range"}},
      {"origin with one part", W({"--origin", "7"}), kBadInput, {"--origin", "I,J"}},
      {"origin with three parts", W({"--origin", "1,2,3"}), kBadInput, {"--origin", "I,J"}},
      {"origin not integers", W({"--origin", "a,b"}), kBadInput, {"--origin", "integer"}},
      {"fractional origin", W({"--origin", "1.5,2"}), kBadInput, {"--origin", "integer"}},
      {"origin out of range", W({"--origin", "99999999999999999999,0"}), kBadInput, {"--origin", "range"}},
      {"origin beyond 2^60", W({"--origin", "0,-2000000000000000000"}), kBadInput, {"--origin", "2^60"}},
      // Outline and tolerance.
      {"unknown outline", W({"--outline", "hexagon"}), kBadInput, {"--outline", "unknown", "hexagon"}},
      {"zero tolerance", W({"--tolerance", "0"}), kBadInput, {"--tolerance", "positive"}},
      {"too fine tolerance", W({"--outline", "rose", "--size", "100000", "--cell", "5000", "--tolerance", "1e-9"}),
       kBadInput, {"--tolerance"}},
      {"too coarse tolerance", W({"--outline", "rose", "--size", "1000", "--tolerance", "60"}), kBadInput,
       {"--tolerance", "coarse"}},
      // Formats.
      {"unknown format", W({"--formats", "json,bmp"}), kBadInput, {"--formats", "unknown format", "bmp"}},
      {"empty format list", W({"--formats", ""}), kBadInput, {"--formats", "empty"}},
      {"empty format in list", W({"--formats", "json,,json"}), kBadInput, {"--formats", "unknown format"}},
      // Names: a POV-Ray identifier prefix, never SDL.
      {"name with a quote", W({"--name", "Nave\""}), kBadInput, {"--name", "letters, digits"}},
      {"name with a semicolon", W({"--name", "Nave;"}), kBadInput, {"--name", "letters, digits"}},
      {"name smuggling a directive", W({"--name", "X#declare"}), kBadInput, {"--name", "letters, digits"}},
      {"name with a space", W({"--name", "Nave 2"}), kBadInput, {"--name", "letters, digits"}},
      {"name with a path", W({"--name", "Nave/../x"}), kBadInput, {"--name"}},
      {"name that is a reserved word", W({"--name", "union"}), kBadInput, {"--name", "upper-case"}},
      {"name starting with a digit", W({"--name", "1Nave"}), kBadInput, {"--name", "upper-case"}},
      {"name starting with an underscore", W({"--name", "_Nave"}), kBadInput, {"--name", "upper-case"}},
      {"empty name", W({"--name", ""}), kBadInput, {"--name", "1 to 32"}},
      {"overlong name", W({"--name", std::string(33, 'N')}), kBadInput, {"--name", "1 to 32"}},
      {"non-ASCII name", W({"--name", "Kirch\xc3\xa9"}), kBadInput, {"--name", "letters, digits"}},
      // Threads.
      {"negative threads", W({"--threads", "-1"}), kBadInput, {"--threads"}},
      {"too many threads", W({"--threads", "100000"}), kBadInput, {"--threads"}},
      {"threads not a number", W({"--threads", "two"}), kBadInput, {"--threads"}},
      // Lead came.
      {"negative came", W({"--came", "-1"}), kBadInput, {"--came", "[0, 1000]"}},
      {"NaN came", W({"--came", "nan"}), kBadInput, {"--came", "finite"}},
      {"came as wide as the cells", W({"--came", "50"}), kBadInput, {"--came", "vanish", "--cell"}},
      {"came covering many pieces", W({"--came", "40"}), kBadInput, {"--came", "covers", "pieces"}},
      {"heart wider than the came", W({"--heart", "8"}), kBadInput, {"--heart", "wider"}},
      {"negative heart", W({"--heart", "-1"}), kBadInput, {"--heart"}},
      {"negative came depth", W({"--came-depth", "-1"}), kBadInput, {"--came-depth"}},
      {"infinite border came", W({"--border-came", "inf"}), kBadInput, {"--border-came", "finite"}},
      {"unknown came style", W({"--came-style", "stained"}), kBadInput, {"--came-style", "unknown", "stained"}},
      {"unknown joining", W({"--joining", "tape"}), kBadInput, {"--joining", "unknown", "tape"}},
      {"joining in upper case", W({"--joining", "FOIL"}), kBadInput, {"--joining", "lead, foil"}},
      // Command line shape.
      {"unknown option", W({"--frobnicate", "1"}), kBadInput, {"--frobnicate"}},
      {"no subcommand", {}, kBadInput, {"subcommand"}, nullptr, false},
      {"unknown subcommand", {"paint"}, kBadInput, {"paint"}, nullptr, false},
      // Output directory.
      {"output directory is a file", W({"--out", "$D/afile"}), kOutputFailed, {"--out", "not a directory"}, nullptr,
       false},
      {"output directory below a file", W({"--out", "$D/afile/sub/dir"}), kOutputFailed,
       {"--out", "not a directory"}, nullptr, false},
      {"output directory not writable", W({"--out", "$RO"}), kOutputFailed, {"--out", "not writable"}, nullptr,
       false},
      {"output directory cannot be created", W({"--out", "$RO/new/dir"}), kOutputFailed, {"--out", "cannot create"},
       nullptr, false},
      // verify: layout files.
      {"verify: missing layout", {"verify", "$D/missing.json"}, kBadInput, {"missing.json", "cannot open"}},
      {"verify: layout is a directory", {"verify", "$D/adir"}, kBadInput, {"adir"}},
      {"verify: not JSON", {"verify", "$D/notjson.json"}, kBadInput, {"notjson.json", "malformed"}},
      {"verify: truncated JSON", {"verify", "$D/truncated.json"}, kBadInput, {"truncated.json", "malformed"}},
      {"verify: not a layout", {"verify", "$D/wrongformat.json"}, kBadInput, {"wrongformat.json", "glassgen-layout"}},
      {"verify: unknown version", {"verify", "$D/version2.json"}, kBadInput, {"version2.json", "version"}},
      {"verify: negative lattice cell", {"verify", "$D/negcell.json"}, kBadInput, {"negcell.json", "positive"}},
      {"verify: concave window", {"verify", "$D/concave.json"}, kBadInput, {"concave.json", "convex"}},
      {"verify: window over the cell budget", {"verify", "$D/hugewindow.json"}, kBadInput,
       {"hugewindow.json", "cells", "budget"}},
      {"verify: number out of range", {"verify", "$D/nancell.json"}, kBadInput, {"nancell.json"}},
      {"verify: negative tolerance", {"verify", "$D/notjson.json", "--tol", "-1"}, kBadInput, {"--tol"}},
      {"verify: NaN tolerance", {"verify", "$D/notjson.json", "--tol", "nan"}, kBadInput, {"--tol", "finite"}},
      // Colours and palettes (colour stage).
      {"unknown colour mode", W({"--colors", "rainbow"}), kBadInput, {"--colors", "unknown", "rainbow"}, "--colors"},
      {"missing image", W({"--colors", "image:$D/missing.png"}), kBadInput, {"--colors", "missing.png"}, "--colors"},
      {"image that is text", W({"--colors", "image:$D/notimage.png"}), kBadInput, {"--colors", "notimage.png"},
       "--colors"},
      {"empty image file", W({"--colors", "image:$D/empty.png"}), kBadInput, {"--colors", "empty.png"}, "--colors"},
      {"image whose header claims 100000x100000", W({"--colors", "image:$D/huge.png"}), kBadInput,
       {"--colors", "huge.png", "megapixels"}, "--colors"},
      {"image that is a directory", W({"--colors", "image:$D/adir"}), kBadInput, {"--colors", "adir"}, "--colors"},
      // Photo (--sites photo, --colors photo).
      {"missing photo", W({"--sites", "photo", "--photo", "$D/missing.png"}), kBadInput, {"--photo", "missing.png"},
       "--photo"},
      {"photo that is text", W({"--sites", "photo", "--photo", "$D/notimage.png"}), kBadInput,
       {"--photo", "notimage.png"}, "--photo"},
      {"empty photo file", W({"--sites", "photo", "--photo", "$D/empty.png"}), kBadInput, {"--photo", "empty.png"},
       "--photo"},
      {"photo whose header claims 100000x100000", W({"--sites", "photo", "--photo", "$D/huge.png"}), kBadInput,
       {"--photo", "huge.png", "megapixels"}, "--photo"},
      {"photo that is a directory", W({"--colors", "photo", "--photo", "$D/adir"}), kBadInput, {"--photo", "adir"},
       "--photo"},
      {"photo sites without a photo", W({"--sites", "photo"}), kBadInput, {"--sites", "--photo"}, "--photo"},
      {"photo colours without a photo", W({"--colors", "photo"}), kBadInput, {"--colors", "--photo"}, "--photo"},
      {"unknown sites mode", W({"--sites", "mesh", "--photo", "$D/tiny.ppm"}), kBadInput, {"--sites", "mesh"},
       "--photo"},
      {"zero pieces", W({"--sites", "photo", "--photo", "$D/tiny.ppm", "--pieces", "0"}), kBadInput,
       {"--pieces", "at least 1"}, "--photo"},
      {"pieces over --max-cells", W({"--sites", "photo", "--photo", "$D/tiny.ppm", "--pieces", "500", "--max-cells", "100"}),
       kBadInput, {"--pieces", "500", "budget"}, "--photo"},
      {"pieces too small to cut", W({"--sites", "photo", "--photo", "$D/tiny.ppm", "--pieces", "5000"}), kBadInput,
       {"--pieces", "mm2", "--min-piece"}, "--photo"},
      {"pieces without photo sites", W({"--pieces", "10"}), kBadInput, {"--pieces", "--sites photo"}, "--photo"},
      {"unknown fit", W({"--sites", "photo", "--photo", "$D/tiny.ppm", "--fit", "fill"}), kBadInput,
       {"--fit", "fill"}, "--photo"},
      {"focus outside [0,1]", W({"--sites", "photo", "--photo", "$D/tiny.ppm", "--focus", "2,0.5"}), kBadInput,
       {"--focus"}, "--photo"},
      {"glasses without photo colours", W({"--glasses", "5"}), kBadInput, {"--glasses", "--colors photo"}, "--photo"},
      {"glasses and a palette", W({"--colors", "photo", "--photo", "$D/tiny.ppm", "--glasses", "5", "--palette", "grey"}),
       kBadInput, {"--glasses", "--palette"}, "--photo"},
      {"unknown palette", W({"--palette", "$D/nosuchpalette"}), kBadInput, {"--palette", "nosuchpalette"},
       "--palette"},
      {"malformed palette file", W({"--palette", "$D/badpalette.pal"}), kBadInput, {"badpalette.pal", "line 3"},
       "--palette"},
      {"empty palette file", W({"--palette", "$D/emptypalette.pal"}), kBadInput, {"emptypalette.pal", "empty"},
       "--palette"},
      {"palette without header", W({"--palette", "$D/noheader.pal"}), kBadInput, {"noheader.pal", "line 1"},
       "--palette"},
      {"palette density out of range", W({"--palette", "$D/baddensity.pal"}), kBadInput,
       {"baddensity.pal", "density"}, "--palette"},
      {"palette that is a directory", W({"--palette", "$D/adir"}), kBadInput, {"adir"}, "--palette"},
      {"negative colour seed", W({"--color-seed", "-2"}), kBadInput, {"--color-seed"}, "--color-seed"},
      // Image layers.
      {"zero screen size", W({"--formats", "png", "--max-screen-px", "0"}), kBadInput, {"--max-screen-px"},
       "--max-screen-px"},
      {"absurd screen size", W({"--formats", "png", "--max-screen-px", "1e12"}), kBadInput, {"--max-screen-px"},
       "--max-screen-px"},
      {"negative resolution", W({"--formats", "png", "--px-per-mm", "-1"}), kBadInput, {"--px-per-mm"},
       "--px-per-mm"},
      {"NaN resolution", W({"--formats", "png", "--px-per-mm", "nan"}), kBadInput, {"--px-per-mm"}, "--px-per-mm"},
      {"image over its memory budget", W({"--formats", "png", "--px-per-mm", "1000"}), kBadInput,
       {"--px-per-mm", "MB", "--max-image-mb"}, "--px-per-mm"},
      {"zero image memory budget", W({"--formats", "png", "--max-image-mb", "0"}), kBadInput, {"--max-image-mb", "positive"},
       "--max-image-mb"},
      {"negative lead falloff", W({"--border-falloff", "-1"}), kBadInput, {"--border-falloff"}, "--border-falloff"},
      {"NaN blend", W({"--came", "0", "--blend", "nan"}), kBadInput, {"--blend", "finite"}, "--blend"},
      {"glass amount above 1", W({"--glass-amount", "2"}), kBadInput, {"--glass-amount"}, "--glass-amount"},
      {"zero glass scale", W({"--glass-scale", "0"}), kBadInput, {"--glass-scale", "positive"}, "--glass-scale"},
      {"negative glass clouding", W({"--glass-clouding", "-1"}), kBadInput, {"--glass-clouding"}, "--glass-clouding"},
      {"negative glass seed", W({"--glass-seed", "-1"}), kBadInput, {"--glass-seed"}, "--glass-seed"},
      {"distinct neighbours with an image", W({"--colors", "image:$D/notimage.png", "--distinct-neighbors"}), kBadInput,
       {"--distinct-neighbors"}, "--distinct-neighbors"},
      {"glass octaves out of range", W({"--formats", "png", "--glass-octaves", "99"}), kBadInput,
       {"--glass-octaves"}, "--glass-octaves"},
      // Came geometry.
      {"unknown came representation", W({"--came-repr", "nurbs"}), kBadInput, {"--came-repr", "nurbs"},
       "--came-repr"},
      // Cutting patterns.
      {"unknown paper", W({"--formats", "svg", "--print", "a0x"}), kBadInput, {"--print", "a0x"}, "--print"},
      {"unknown small-piece mode", W({"--fix-small", "glue"}), kBadInput, {"--fix-small", "glue"}, "--fix-small"},
      {"negative minimum piece", W({"--min-piece", "-5"}), kBadInput, {"--min-piece"}, "--min-piece"},
      {"negative minimum width", W({"--min-width", "-1"}), kBadInput, {"--min-width"}, "--min-width"},
      {"minimum angle above 180", W({"--min-angle", "200"}), kBadInput, {"--min-angle", "180"}, "--min-angle"},
      {"minimum edge not a number", W({"--min-edge", "x"}), kBadInput, {"--min-edge", "not a number"}, "--min-edge"},
      {"negative glass waste", W({"--glass-waste", "-1"}), kBadInput, {"--glass-waste"}, "--glass-waste"},
      {"NaN glass waste", W({"--glass-waste", "nan"}), kBadInput, {"--glass-waste"}, "--glass-waste"},
  };
  return rows;
}

std::string Substitute(std::string s, const std::string& d, const std::string& ro) {
  for (auto [key, value] : {std::pair<std::string, std::string>{"$D", d}, {"$RO", ro}}) {
    for (size_t pos; (pos = s.find(key)) != std::string::npos;) s.replace(pos, key.size(), value);
  }
  return s;
}

// Whether `glassgen window` has an option (hidden ones included): CLI11
// answers an unknown one with "... not expected".
bool HasOption(const std::string& option) {
  static std::map<std::string, bool> cache;
  auto it = cache.find(option);
  if (it != cache.end()) return it->second;
  auto r = glassgen_test::RunInProcess({"window", option}, "/");
  return cache[option] = r.err.find("not expected") == std::string::npos;
}

// One row, in-process or as a process; every assertion either way.
void CheckRow(const Row& row, bool process) {
  if (row.needs) {
    ASSERT_TRUE(HasOption(row.needs)) << "glassgen has no " << row.needs << " option: rename the row's";
  }
  const std::string d = glassgen_test::ScratchDir("bad");
  ASSERT_FALSE(d.empty());
  Populate(d);
  // A folder nobody may write to: root ignores permission bits, so root
  // gets a pseudo-file-system folder instead.
  std::string ro = d + "/readonly";
  mkdir(ro.c_str(), 0555);
  chmod(ro.c_str(), 0555);
  if (geteuid() == 0) ro = "/proc/self/fdinfo";

  std::vector<std::string> args;
  for (const auto& a : row.args) args.push_back(Substitute(a, d, ro));
  if (row.default_out && !args.empty() && args[0] == "window") {
    args.push_back("--out");
    args.push_back(d + "/out");
  }
  const auto before = glassgen_test::TakeSnapshot(d);
  auto r = process ? glassgen_test::Glassgen(args, {d, 120}) : glassgen_test::RunInProcess(args, d);
  const auto after = glassgen_test::TakeSnapshot(d);
  const std::string cmd = glassgen_test::Join(args);

  EXPECT_FALSE(r.timed_out) << row.what << ": " << cmd;
  EXPECT_EQ(r.signal, 0) << row.what << ": " << cmd << " died of signal " << r.signal << "\n" << r.err;
  EXPECT_EQ(r.code, row.exit_code) << row.what << ": " << cmd << "\nstderr: " << r.err;
  // Exactly one line, "glassgen: ...".
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << row.what << ": " << cmd << "\nstderr: " << r.err;
  EXPECT_TRUE(!r.err.empty() && r.err.back() == '\n') << row.what << ": " << r.err;
  EXPECT_EQ(r.err.rfind("glassgen: ", 0), 0u) << row.what << ": " << r.err;
  for (const auto& w : row.words) {
    std::string word = Substitute(w, d, ro);
    EXPECT_NE(r.err.find(word), std::string::npos)
        << row.what << ": " << cmd << "\nstderr lacks '" << word << "': " << r.err;
  }
  EXPECT_TRUE(r.out.empty()) << row.what << ": nothing on stdout expected, got: " << r.out;
  // Nothing created, nothing changed, nothing removed.
  EXPECT_EQ(glassgen_test::DiffSnapshots(before, after), "") << row.what << ": " << cmd;
  glassgen_test::RemoveTree(d);
}

class BadInput : public ::testing::TestWithParam<Row> {};
TEST_P(BadInput, OneLineNoFilesTouched) { CheckRow(GetParam(), false); }

// One row per kind of failure, as a real process: exit status, stderr, files.
const char* const kProcessRows[] = {
    "negative size",                 // an option's value (2)
    "unknown option",                // CLI11's own refusal (2)
    "image that is text",            // an input file (2)
    "output directory not writable", // the output (3)
    "verify: not JSON",              // the other subcommand (2)
    "huge window (cell budget)",     // a budget, refused before any work (2)
};
const std::vector<Row>& ProcessRows() {
  static const std::vector<Row> rows = [] {
    std::vector<Row> v;
    for (const Row& r : Rows())
      for (const char* w : kProcessRows)
        if (r.what == std::string(w)) v.push_back(r);
    return v;
  }();
  return rows;
}
class BadInputProcess : public ::testing::TestWithParam<Row> {};
TEST_P(BadInputProcess, ExitCodeOneLineNoFilesTouched) { CheckRow(GetParam(), true); }

// The test name is the row's description, so it stays the same when rows are
// added or moved (ctest --rerun-failed, -R); a repeated description gets _2, _3.
std::string RowName(const std::vector<Row>& rows, const ::testing::TestParamInfo<Row>& info) {
  std::string n;
  for (char c : std::string(info.param.what)) n += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  int seen = 0;
  for (size_t k = 0; k < info.index; ++k) seen += rows[k].what == std::string(info.param.what);
  return seen ? n + "_" + std::to_string(seen + 1) : n;
}

INSTANTIATE_TEST_SUITE_P(Table, BadInput, ::testing::ValuesIn(Rows()),
                         [](const auto& info) { return RowName(Rows(), info); });
INSTANTIATE_TEST_SUITE_P(Process, BadInputProcess, ::testing::ValuesIn(ProcessRows()),
                         [](const auto& info) { return RowName(ProcessRows(), info); });

TEST(BadInputTable, ProcessRowsAreInTheTable) { EXPECT_EQ(ProcessRows().size(), std::size(kProcessRows)); }

// The table covers the core options well: at least 40 cases of them alone.
TEST(BadInputTable, HasAtLeastFortyCoreCases) {
  int core = 0;
  for (const Row& r : Rows()) core += r.needs == nullptr;
  EXPECT_GE(core, 40);
}

// The good invocation the rows are variations of does succeed, so a row
// fails for its own reason only.
TEST(BadInputTable, BaselineSucceeds) {
  for (bool process : {false, true}) {
    const std::string d = glassgen_test::ScratchDir("good");
    const std::vector<std::string> args = {"window", "--out", d + "/out", "-q"};
    auto r = process ? glassgen_test::Glassgen(args, {d}) : glassgen_test::RunInProcess(args, d);
    EXPECT_EQ(r.code, 0) << (process ? "process: " : "in-process: ") << r.err;
    EXPECT_EQ(r.err, "");
    EXPECT_FALSE(Slurp(d + "/out/Window.json").empty());
    glassgen_test::RemoveTree(d);
  }
}

}  // namespace
