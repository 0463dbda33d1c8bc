// The parts of stitch both programs share (stitch_common.h).
#include "stitch_common.h"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>

namespace stitch {

namespace {

const char kUsage[] =
    "usage: stitch --manifest FILE [-o OUT] [--diff REF] [--border N] [-q]\n"
    "  --manifest FILE  tiles manifest written by scripts/render_tiles.sh (required)\n"
    "  -o, --out OUT    stitched image (format from the extension; default: none)\n"
    "  --diff REF       compare the stitched image with REF and print the differences\n"
    "  --border N       width in pixels of the band each side of inner tile edges (default 2)\n"
    "  -q               no summary line\n"
    "exit codes: 0 ok, 1 --diff size or channels differ, 2 bad arguments or manifest,\n"
    "  3 output not written, 4 tile missing or bad\n";

std::string DirName(const std::string& path) {
  auto slash = path.rfind('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}

std::string Join(const std::string& dir, const std::string& file) {
  if (!file.empty() && file[0] == '/') return file;
  return dir + "/" + file;
}

// Checks that the tiles cover [0,W)x[0,H) exactly once: each row of the
// frame, split at every tile x edge, must be covered by exactly one tile.
void CheckCoverage(const Manifest& m, const std::string& where) {
  std::vector<int> ys, xs;
  for (const Tile& t : m.tiles) {
    ys.push_back(t.y0), ys.push_back(t.y1);
    xs.push_back(t.x0), xs.push_back(t.x1);
  }
  ys.push_back(0), ys.push_back(m.height), xs.push_back(0), xs.push_back(m.width);
  std::sort(ys.begin(), ys.end()), ys.erase(std::unique(ys.begin(), ys.end()), ys.end());
  std::sort(xs.begin(), xs.end()), xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
  for (size_t a = 0; a + 1 < ys.size(); ++a)
    for (size_t b = 0; b + 1 < xs.size(); ++b) {
      int y = ys[a], x = xs[b], n = 0;
      for (const Tile& t : m.tiles) n += (x >= t.x0 && x < t.x1 && y >= t.y0 && y < t.y1);
      if (n != 1)
        throw Failure(kBadInput, where + ": pixel (" + std::to_string(x) + "," + std::to_string(y) +
                                     ") is covered by " + std::to_string(n) +
                                     " tiles (tiles must cover the frame exactly once)");
    }
}

// The options; false when --help was asked for (the usage is printed).
bool ParseArgs(int argc, char** argv, Options& o) {
  for (int k = 1; k < argc; ++k) {
    std::string a = argv[k];
    auto value = [&]() -> std::string {
      if (k + 1 >= argc) throw Failure(kBadInput, a + ": needs a value");
      return argv[++k];
    };
    if (a == "--manifest") o.manifest = value();
    else if (a == "-o" || a == "--out") o.out = value();
    else if (a == "--diff") o.ref = value();
    else if (a == "--border") {
      std::string v = value();
      char* end = nullptr;
      long n = std::strtol(v.c_str(), &end, 10);
      if (*end || n < 1 || n > 1000) throw Failure(kBadInput, "--border: '" + v + "' must be 1..1000");
      o.border = int(n);
    } else if (a == "-q") o.quiet = true;
    else if (a == "-h" || a == "--help") { std::fputs(kUsage, stdout); return false; }
    else throw Failure(kBadInput, a + ": unknown option (see --help)");
  }
  if (o.manifest.empty()) throw Failure(kBadInput, "--manifest: required (see --help)");
  return true;
}

const char kPngSignature[8] = {'\x89', 'P', 'N', 'G', '\r', '\n', '\x1a', '\n'};

// PNG chunks (length, type, data, crc) of a file in memory.
struct Chunk { std::string type; std::string bytes; };  // bytes: the whole chunk
bool ReadPngChunks(const std::string& path, std::vector<Chunk>& chunks) {
  std::ifstream in(path, std::ios::binary);
  std::string d((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (d.size() < 8 || d.compare(0, 8, kPngSignature, 8) != 0) return false;
  for (size_t i = 8; i + 12 <= d.size();) {
    const unsigned char* b = reinterpret_cast<const unsigned char*>(d.data() + i);
    size_t n = (size_t(b[0]) << 24) | (size_t(b[1]) << 16) | (size_t(b[2]) << 8) | b[3];
    if (i + 12 + n > d.size()) return false;
    chunks.push_back({d.substr(i + 4, 4), d.substr(i, 12 + n)});
    i += 12 + n;
  }
  return !chunks.empty() && chunks.front().type == "IHDR" && chunks.back().type == "IEND";
}

}  // namespace

int Main(int argc, char** argv, const std::function<Summary(const Options&, const Manifest&)>& body) {
  try {
    Options o;
    if (!ParseArgs(argc, argv, o)) return kOk;
    Manifest m = ReadManifest(o.manifest);
    CheckTilesExist(m);
    Summary s = body(o, m);
    if (!o.quiet && !o.out.empty())
      std::fprintf(stderr, "stitch: %zu tiles -> %s (%dx%d, %d channels, %s)\n", m.tiles.size(), o.out.c_str(),
                   m.width, m.height, s.channels, s.format.c_str());
    return kOk;
  } catch (const Failure& f) {
    std::fprintf(stderr, "glassgen: stitch: %s\n", f.what());
    return f.code;
  }
}

Manifest ReadManifest(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Failure(kBadInput, path + ": cannot read the manifest: " + std::strerror(errno));
  Manifest m;
  const std::string dir = DirName(path);
  std::string line;
  int lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    const std::string where = path + ":" + std::to_string(lineno);
    std::istringstream ss(line);
    std::string key;
    if (!(ss >> key) || key[0] == '#') continue;
    if (key == "size") {
      if (!(ss >> m.width >> m.height) || m.width <= 0 || m.height <= 0)
        throw Failure(kBadInput, where + ": expected 'size W H' with W, H > 0");
    } else if (key == "tile") {
      Tile t;
      if (!(ss >> t.name >> t.file >> t.x0 >> t.y0 >> t.x1 >> t.y1))
        throw Failure(kBadInput, where + ": expected 'tile NAME FILE X0 Y0 X1 Y1'");
      if (m.width == 0) throw Failure(kBadInput, where + ": 'size' must come before the tiles");
      if (t.x0 < 0 || t.y0 < 0 || t.x1 > m.width || t.y1 > m.height || t.x0 >= t.x1 || t.y0 >= t.y1)
        throw Failure(kBadInput, where + ": tile " + t.name + " window is empty or outside the frame");
      t.file = Join(dir, t.file);
      m.tiles.push_back(t);
    } else {
      throw Failure(kBadInput, where + ": unknown record '" + key + "'");
    }
  }
  if (m.tiles.empty()) throw Failure(kBadInput, path + ": no tiles");
  CheckCoverage(m, path);
  return m;
}

void CheckTilesExist(const Manifest& m) {
  std::string missing;
  for (const Tile& t : m.tiles)
    if (access(t.file.c_str(), F_OK) != 0) missing += (missing.empty() ? "" : ", ") + t.name + " (" + t.file + ")";
  if (!missing.empty()) throw Failure(kTileFailed, "missing tile(s): " + missing);
}

bool IsFullFrame(const Tile& t, const Manifest& m, int w, int h) {
  const int tw = t.x1 - t.x0, th = t.y1 - t.y0;
  const bool full = w == m.width && h == m.height;
  if (!full && !(w == tw && h == th))
    throw Failure(kTileFailed, TileWhere(t) + std::to_string(w) + "x" + std::to_string(h) + " is neither the frame " +
                                   std::to_string(m.width) + "x" + std::to_string(m.height) + " nor the tile window " +
                                   std::to_string(tw) + "x" + std::to_string(th));
  return full;
}

std::string TileWhere(const Tile& t) { return "tile " + t.name + " (" + t.file + "): "; }

std::string TempPath(const std::string& path) {
  return DirName(path) + "/." + path.substr(path.rfind('/') + 1) + ".tmp" + std::to_string(getpid());
}

bool IsPngFile(const std::string& path) {
  char sig[8] = {};
  std::ifstream(path, std::ios::binary).read(sig, sizeof sig);
  return std::memcmp(sig, kPngSignature, sizeof sig) == 0;
}

std::string Extension(const std::string& path) {
  const size_t dot = path.rfind('.');
  return dot == std::string::npos ? "" : path.substr(dot + 1);
}

// The result carries a POV-Ray render's own header chunks byte for byte
// (gAMA, sRGB intent, sBIT, tIME, tEXt): the writers (OpenImageIO, libpng)
// would write their own set. Only when both IHDR chunks agree (same size,
// depth, colour type, interlace).
bool TransplantPngHeader(const std::string& model, const std::string& written) {
  std::vector<Chunk> m, w;
  if (!ReadPngChunks(model, m) || !ReadPngChunks(written, w)) return false;
  if (m.front().bytes != w.front().bytes) return false;
  std::string out(kPngSignature, 8);
  bool idat_done = false;
  for (const Chunk& c : m) {
    if (c.type != "IDAT") { out += c.bytes; continue; }
    if (idat_done) continue;
    for (const Chunk& x : w)
      if (x.type == "IDAT") out += x.bytes;
    idat_done = true;
  }
  if (!idat_done) return false;
  std::ofstream o(written, std::ios::binary | std::ios::trunc);
  o.write(out.data(), std::streamsize(out.size()));
  return bool(o.flush());
}

DiffStats::DiffStats(const Manifest& m, int channels, int border)
    : m_(m), nc_(channels), border_(border), near_edge_(size_t(m.width)) {}

// A pixel is near an inner tile edge (one tile ends and the next begins)
// when it is within `border` of its own tile's side that is not the frame's.
void DiffStats::AddRow(int y, const float* a, const float* b) {
  const int w = m_.width, h = m_.height, n = border_;
  for (const Tile& t : m_.tiles) {
    if (y < t.y0 || y >= t.y1) continue;
    const bool row_edge = (t.y0 > 0 && y - t.y0 < n) || (t.y1 < h && t.y1 - y <= n);
    for (int x = t.x0; x < t.x1; ++x)
      near_edge_[x] = row_edge || (t.x0 > 0 && x - t.x0 < n) || (t.x1 < w && t.x1 - x <= n);
  }
  for (int x = 0; x < w; ++x) {
    double pmax = 0;
    for (int c = 0; c < nc_; ++c)
      pmax = std::max(pmax, double(std::fabs(a[size_t(x) * nc_ + c] - b[size_t(x) * nc_ + c])));
    max_ = std::max(max_, pmax), sum_ += pmax, differing_ += pmax > 0;
    if (near_edge_[x]) border_max_ = std::max(border_max_, pmax);
  }
}

std::string DiffStats::Line() const {
  char line[200];
  std::snprintf(line, sizeof line, "diff max=%.6f mean=%.6f border_max=%.6f differing=%ld", max_,
                sum_ / (double(m_.width) * m_.height), border_max_, differing_);
  return line;
}

void CheckDiffShape(const std::string& ref, int rw, int rh, int rc, int w, int h, int nc) {
  if (rw != w || rh != h || rc != nc)
    throw Failure(kDiffMismatch, "--diff: " + ref + ": " + std::to_string(rw) + "x" + std::to_string(rh) + "x" +
                                     std::to_string(rc) + " differs from the stitched " + std::to_string(w) + "x" +
                                     std::to_string(h) + "x" + std::to_string(nc));
}

}  // namespace stitch
