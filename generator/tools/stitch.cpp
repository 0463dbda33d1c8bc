// stitch: assembles the tiles of a partial-render job (scripts/render_tiles.sh)
// into one image with OpenImageIO, and optionally compares the result with a
// reference render.
//
// Contract
//   stitch --manifest M [-o OUT] [--diff REF] [--border N] [-q]
//   M (written by render_tiles.sh), one record a line, '#' comments:
//     size W H
//     tile NAME FILE X0 Y0 X1 Y1     pixels, top-left origin, half-open
//   FILE is relative to M's folder. A tile image is either the whole frame
//   (POV-Ray's +SC/+EC/+SR/+ER partial render writes a full-size image, black
//   outside its window) or exactly its window. The tiles must cover the frame
//   once (no gap, no overlap) and share channels and pixel format.
//   OUT gets the pixels in the tiles' own format and the first tile's
//   metadata (a tile is a POV-Ray render of the same frame, so OUT matches a
//   single render in size, channels, bit depth and tags); a PNG OUT of PNG
//   tiles gets the first tile's header chunks byte for byte. OUT is written to
//   a temporary file in its folder and renamed: no partial output.
//   --diff REF prints one line "diff max=A mean=B border_max=C differing=D"
//   in units of the format's full scale (1/255 for 8 bit), border_max over
//   pixels within N (default 2) of an inner tile edge.
//
// Exit codes (README's table, shared by every glassgen tool): 0 ok, 1 --diff:
// REF differs in size or channels, 2 bad arguments or manifest, 3 OUT cannot
// be written, 4 a tile is missing or unreadable (the message names every such tile).
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <unistd.h>

#include <OpenImageIO/imageio.h>

namespace stitch {

enum ExitCode : int { kOk = 0, kDiffMismatch = 1, kBadInput = 2, kOutputFailed = 3, kTileFailed = 4 };

struct Failure : std::runtime_error {
  int code;
  Failure(int c, const std::string& what) : std::runtime_error(what), code(c) {}
};

struct Tile {
  std::string name, file;  // file: resolved path
  int x0, y0, x1, y1;
};

struct Manifest {
  int width = 0, height = 0;
  std::vector<Tile> tiles;
};

namespace detail {

std::string DirName(const std::string& path) {
  auto slash = path.rfind('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}

std::string Join(const std::string& dir, const std::string& file) {
  if (!file.empty() && file[0] == '/') return file;
  return dir + "/" + file;
}

bool Exists(const std::string& path) { return access(path.c_str(), F_OK) == 0; }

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

}  // namespace detail

Manifest ReadManifest(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Failure(kBadInput, path + ": cannot read the manifest: " + std::strerror(errno));
  Manifest m;
  const std::string dir = detail::DirName(path);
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
      t.file = detail::Join(dir, t.file);
      m.tiles.push_back(t);
    } else {
      throw Failure(kBadInput, where + ": unknown record '" + key + "'");
    }
  }
  if (m.tiles.empty()) throw Failure(kBadInput, path + ": no tiles");
  detail::CheckCoverage(m, path);
  return m;
}

// An image in memory: the frame's pixels in their native format.
struct Image {
  OIIO::ImageSpec spec;
  std::vector<unsigned char> pixels;
  size_t RowBytes() const { return size_t(spec.width) * spec.pixel_bytes(true); }
};

Image Stitch(const Manifest& m) {
  // Every missing tile is named before any is read.
  std::string missing;
  for (const Tile& t : m.tiles)
    if (!detail::Exists(t.file)) missing += (missing.empty() ? "" : ", ") + t.name + " (" + t.file + ")";
  if (!missing.empty()) throw Failure(kTileFailed, "missing tile(s): " + missing);

  Image out;
  for (size_t k = 0; k < m.tiles.size(); ++k) {
    const Tile& t = m.tiles[k];
    auto in = OIIO::ImageInput::open(t.file);
    if (!in) throw Failure(kTileFailed, "tile " + t.name + " (" + t.file + "): " + OIIO::geterror());
    const OIIO::ImageSpec& s = in->spec();
    const int tw = t.x1 - t.x0, th = t.y1 - t.y0;
    const bool full = s.width == m.width && s.height == m.height;
    if (!full && !(s.width == tw && s.height == th))
      throw Failure(kTileFailed, "tile " + t.name + " (" + t.file + "): " + std::to_string(s.width) + "x" +
                                     std::to_string(s.height) + " is neither the frame " +
                                     std::to_string(m.width) + "x" + std::to_string(m.height) +
                                     " nor the tile window " + std::to_string(tw) + "x" + std::to_string(th));
    if (k == 0) {
      out.spec = s;  // format, channels and metadata of a render of this frame
      out.spec.width = out.spec.full_width = m.width;
      out.spec.height = out.spec.full_height = m.height;
      out.spec.x = out.spec.y = out.spec.full_x = out.spec.full_y = 0;
      out.spec.tile_width = out.spec.tile_height = 0;
      out.pixels.assign(out.RowBytes() * m.height, 0);
    } else if (s.nchannels != out.spec.nchannels || s.format != out.spec.format) {
      throw Failure(kTileFailed, "tile " + t.name + " (" + t.file + "): " + std::to_string(s.nchannels) +
                                     " channels of " + s.format.c_str() + ", the first tile has " +
                                     std::to_string(out.spec.nchannels) + " of " + out.spec.format.c_str());
    }
    const int row0 = full ? t.y0 : 0;  // rows of the tile file holding the window
    const int col0 = full ? t.x0 : 0;
    const size_t px = out.spec.pixel_bytes(true);
    std::vector<unsigned char> rows(size_t(s.width) * px * th);
    if (!in->read_scanlines(0, 0, s.y + row0, s.y + row0 + th, 0, 0, s.nchannels, s.format, rows.data()))
      throw Failure(kTileFailed, "tile " + t.name + " (" + t.file + "): " + in->geterror());
    for (int r = 0; r < th; ++r)
      std::memcpy(&out.pixels[(t.y0 + r) * out.RowBytes() + t.x0 * px],
                  &rows[(size_t(r) * s.width + col0) * px], tw * px);
  }
  return out;
}

namespace detail {

// PNG chunks (length, type, data, crc) of a file in memory.
struct Chunk { std::string type; std::string bytes; };  // bytes: the whole chunk
bool ReadPngChunks(const std::string& path, std::vector<Chunk>& chunks) {
  std::ifstream in(path, std::ios::binary);
  std::string d((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (d.size() < 8 || d.compare(0, 8, "\x89PNG\r\n\x1a\n") != 0) return false;
  for (size_t i = 8; i + 12 <= d.size();) {
    const unsigned char* b = reinterpret_cast<const unsigned char*>(d.data() + i);
    size_t n = (size_t(b[0]) << 24) | (size_t(b[1]) << 16) | (size_t(b[2]) << 8) | b[3];
    if (i + 12 + n > d.size()) return false;
    chunks.push_back({d.substr(i + 4, 4), d.substr(i, 12 + n)});
    i += 12 + n;
  }
  return !chunks.empty() && chunks.front().type == "IHDR" && chunks.back().type == "IEND";
}

// Rewrites the PNG `written` (made by OpenImageIO from the stitched pixels)
// with every chunk of the tile PNG `model` except its image data, so the
// result carries a POV-Ray render's own header chunks byte for byte (gAMA,
// sRGB intent, sBIT, tIME, tEXt): OpenImageIO would write its own set.
// Only when both IHDR chunks agree (same size, depth, colour type).
bool TransplantPngHeader(const std::string& model, const std::string& written) {
  std::vector<Chunk> m, w;
  if (!ReadPngChunks(model, m) || !ReadPngChunks(written, w)) return false;
  if (m.front().bytes != w.front().bytes) return false;
  std::string out = "\x89PNG\r\n\x1a\n";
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

}  // namespace detail

void WriteAtomically(const Image& img, const std::string& path, const std::string& model) {
  std::string ext = path.substr(path.rfind('.') == std::string::npos ? path.size() : path.rfind('.') + 1);
  auto o = OIIO::ImageOutput::create(ext.empty() ? "png" : ext);
  if (!o) throw Failure(kOutputFailed, path + ": no OpenImageIO writer for '" + ext + "'");
  const std::string tmp = detail::DirName(path) + "/." + path.substr(path.rfind('/') + 1) + ".tmp" +
                          std::to_string(getpid());
  bool ok = o->open(tmp, img.spec) && o->write_image(img.spec.format, img.pixels.data()) && o->close();
  if (ok && (ext == "png" || ext == "PNG")) detail::TransplantPngHeader(model, tmp);
  if (!ok || std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::string why = ok ? std::strerror(errno) : o->geterror();
    std::remove(tmp.c_str());
    throw Failure(kOutputFailed, path + ": cannot write: " + why);
  }
}

// Differences between `img` and the image file `ref`, in full-scale units.
std::string Diff(const Image& img, const Manifest& m, const std::string& ref, int border) {
  auto in = OIIO::ImageInput::open(ref);
  if (!in) throw Failure(kBadInput, "--diff: " + ref + ": " + OIIO::geterror());
  const OIIO::ImageSpec& s = in->spec();
  const int w = img.spec.width, h = img.spec.height, nc = img.spec.nchannels;
  if (s.width != w || s.height != h || s.nchannels != nc)
    throw Failure(kDiffMismatch, "--diff: " + ref + ": " + std::to_string(s.width) + "x" + std::to_string(s.height) +
                                     "x" + std::to_string(s.nchannels) + " differs from the stitched " +
                                     std::to_string(w) + "x" + std::to_string(h) + "x" + std::to_string(nc));
  std::vector<float> a(size_t(w) * h * nc), b(a.size());
  if (!in->read_image(0, 0, 0, nc, OIIO::TypeDesc::FLOAT, b.data()))
    throw Failure(kBadInput, "--diff: " + ref + ": " + in->geterror());
  OIIO::convert_image(nc, w, h, 1, img.pixels.data(), img.spec.format, OIIO::AutoStride, OIIO::AutoStride,
                      OIIO::AutoStride, a.data(), OIIO::TypeDesc::FLOAT, OIIO::AutoStride, OIIO::AutoStride,
                      OIIO::AutoStride);
  // Inner tile edges: pixel columns/rows where one tile ends and the next begins.
  std::vector<char> near_edge(size_t(w) * h, 0);
  for (const Tile& t : m.tiles)
    for (int y = t.y0; y < t.y1; ++y)
      for (int x = t.x0; x < t.x1; ++x) {
        bool e = (t.x0 > 0 && x - t.x0 < border) || (t.x1 < w && t.x1 - x <= border) ||
                 (t.y0 > 0 && y - t.y0 < border) || (t.y1 < h && t.y1 - y <= border);
        near_edge[size_t(y) * w + x] = e;
      }
  double max = 0, sum = 0, border_max = 0;
  long differing = 0;
  for (size_t p = 0; p < size_t(w) * h; ++p) {
    double pmax = 0;
    for (int c = 0; c < nc; ++c) pmax = std::max(pmax, double(std::fabs(a[p * nc + c] - b[p * nc + c])));
    max = std::max(max, pmax), sum += pmax, differing += pmax > 0;
    if (near_edge[p]) border_max = std::max(border_max, pmax);
  }
  char line[200];
  std::snprintf(line, sizeof line, "diff max=%.6f mean=%.6f border_max=%.6f differing=%ld", max,
                sum / (double(w) * h), border_max, differing);
  return line;
}

int Main(int argc, char** argv) {
  std::string manifest, out, ref;
  int border = 2;
  bool quiet = false;
  const char* usage =
      "usage: stitch --manifest FILE [-o OUT] [--diff REF] [--border N] [-q]\n"
      "  --manifest FILE  tiles manifest written by scripts/render_tiles.sh (required)\n"
      "  -o, --out OUT    stitched image (format from the extension; default: none)\n"
      "  --diff REF       compare the stitched image with REF and print the differences\n"
      "  --border N       width in pixels of the band each side of inner tile edges (default 2)\n"
      "  -q               no summary line\n"
      "exit codes: 0 ok, 1 --diff size or channels differ, 2 bad arguments or manifest,\n"
      "  3 output not written, 4 tile missing or bad\n";
  try {
    for (int k = 1; k < argc; ++k) {
      std::string a = argv[k];
      auto value = [&]() -> std::string {
        if (k + 1 >= argc) throw Failure(kBadInput, a + ": needs a value");
        return argv[++k];
      };
      if (a == "--manifest") manifest = value();
      else if (a == "-o" || a == "--out") out = value();
      else if (a == "--diff") ref = value();
      else if (a == "--border") {
        std::string v = value();
        char* end = nullptr;
        long n = std::strtol(v.c_str(), &end, 10);
        if (*end || n < 1 || n > 1000) throw Failure(kBadInput, "--border: '" + v + "' must be 1..1000");
        border = int(n);
      } else if (a == "-q") quiet = true;
      else if (a == "-h" || a == "--help") { std::fputs(usage, stdout); return kOk; }
      else throw Failure(kBadInput, a + ": unknown option (see --help)");
    }
    if (manifest.empty()) throw Failure(kBadInput, "--manifest: required (see --help)");
    Manifest m = ReadManifest(manifest);
    Image img = Stitch(m);
    if (!out.empty()) WriteAtomically(img, out, m.tiles.front().file);
    if (!ref.empty()) std::printf("%s\n", Diff(img, m, ref, border).c_str());
    if (!quiet && !out.empty())
      std::fprintf(stderr, "stitch: %zu tiles -> %s (%dx%d, %d channels, %s)\n", m.tiles.size(), out.c_str(),
                   m.width, m.height, img.spec.nchannels, img.spec.format.c_str());
    return kOk;
  } catch (const Failure& f) {
    std::fprintf(stderr, "glassgen: stitch: %s\n", f.what());
    return f.code;
  }
}

}  // namespace stitch

int main(int argc, char** argv) { return stitch::Main(argc, argv); }
