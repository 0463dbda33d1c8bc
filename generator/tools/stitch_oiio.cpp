// stitch_oiio: bin/stitch for images other than the PNGs POV-Ray writes
// (EXR, TIFF, palette PNGs, ...), with OpenImageIO. bin/stitch runs it with
// its own arguments when a tile, the --diff reference or OUT is not such a
// PNG: linking OpenImageIO costs a process ~0.45 s of CPU before main (262
// shared libraries), which PNG jobs do not pay. Same contract, messages
// and exit codes (stitch.cpp; shared code in stitch_common.h); it runs on its
// own too, which is how the tests compare the two paths.
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <vector>

#include <OpenImageIO/imageio.h>

#include "stitch_common.h"

namespace stitch {
namespace {

// An image in memory: the frame's pixels in their native format.
struct Image {
  OIIO::ImageSpec spec;
  std::vector<unsigned char> pixels;
  size_t RowBytes() const { return size_t(spec.width) * spec.pixel_bytes(true); }
};

// Reads `path`; with `stored_alpha`, as the file stores its samples.
std::unique_ptr<OIIO::ImageInput> OpenInput(const std::string& path, bool stored_alpha) {
  OIIO::ImageSpec config;
  if (stored_alpha) config.attribute("oiio:UnassociatedAlpha", 1);
  return OIIO::ImageInput::open(path, &config);
}

// Whether every image of the job is a PNG (tiles, REF, OUT): then samples
// are taken as stored, as the libpng path does. OpenImageIO would otherwise
// premultiply a PNG's alpha on reading and its PNG writer divide it out
// again, which changes pixels with partial alpha. With any other format in
// the job, alpha is premultiplied, OpenImageIO's convention (and OpenEXR's).
bool StoredAlpha(const Options& o, const Manifest& m) {
  for (const Tile& t : m.tiles)
    if (!IsPngFile(t.file)) return false;
  const std::string ext = Extension(o.out);
  return (o.ref.empty() || IsPngFile(o.ref)) && (o.out.empty() || ext.empty() || ext == "png" || ext == "PNG");
}

// Sets up `out` from the first tile's spec: format, channels and metadata of
// a render of this frame.
void StartImage(Image& out, const OIIO::ImageSpec& s, const Manifest& m) {
  out.spec = s;
  out.spec.width = out.spec.full_width = m.width;
  out.spec.height = out.spec.full_height = m.height;
  out.spec.x = out.spec.y = out.spec.full_x = out.spec.full_y = 0;
  out.spec.tile_width = out.spec.tile_height = 0;
  out.pixels.assign(out.RowBytes() * m.height, 0);
}

Image Stitch(const Manifest& m, bool stored_alpha) {
  Image out;
  for (size_t k = 0; k < m.tiles.size(); ++k) {
    const Tile& t = m.tiles[k];
    auto in = OpenInput(t.file, stored_alpha);
    if (!in) throw Failure(kTileFailed, TileWhere(t) + OIIO::geterror());
    const OIIO::ImageSpec& s = in->spec();
    const int tw = t.x1 - t.x0, th = t.y1 - t.y0;
    const bool full = IsFullFrame(t, m, s.width, s.height);
    if (k == 0) {
      StartImage(out, s, m);
    } else if (s.nchannels != out.spec.nchannels || s.format != out.spec.format) {
      throw Failure(kTileFailed, TileWhere(t) + std::to_string(s.nchannels) + " channels of " + s.format.c_str() +
                                     ", the first tile has " + std::to_string(out.spec.nchannels) + " of " +
                                     out.spec.format.c_str());
    }
    const int row0 = full ? t.y0 : 0;  // rows of the tile file holding the window
    const int col0 = full ? t.x0 : 0;
    const size_t px = out.spec.pixel_bytes(true);
    std::vector<unsigned char> rows(size_t(s.width) * px * th);
    if (!in->read_scanlines(0, 0, s.y + row0, s.y + row0 + th, 0, 0, s.nchannels, s.format, rows.data()))
      throw Failure(kTileFailed, TileWhere(t) + in->geterror());
    for (int r = 0; r < th; ++r)
      std::memcpy(&out.pixels[(t.y0 + r) * out.RowBytes() + t.x0 * px], &rows[(size_t(r) * s.width + col0) * px],
                  tw * px);
  }
  return out;
}

void WriteAtomically(const Image& img, const std::string& path, const std::string& model) {
  const std::string ext = Extension(path);
  auto o = OIIO::ImageOutput::create(ext.empty() ? "png" : ext);
  if (!o) throw Failure(kOutputFailed, path + ": no OpenImageIO writer for '" + ext + "'");
  const std::string tmp = TempPath(path);
  bool ok = o->open(tmp, img.spec) && o->write_image(img.spec.format, img.pixels.data()) && o->close();
  if (ok && (ext == "png" || ext == "PNG")) TransplantPngHeader(model, tmp);
  if (!ok || std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::string why = ok ? std::strerror(errno) : o->geterror();
    std::remove(tmp.c_str());
    throw Failure(kOutputFailed, path + ": cannot write: " + why);
  }
}

// Differences between `img` and the image file `ref`, in full-scale units.
std::string Diff(const Image& img, const Manifest& m, const std::string& ref, int border, bool stored_alpha) {
  auto in = OpenInput(ref, stored_alpha);
  if (!in) throw Failure(kBadInput, "--diff: " + ref + ": " + OIIO::geterror());
  const OIIO::ImageSpec& s = in->spec();
  const int w = img.spec.width, h = img.spec.height, nc = img.spec.nchannels;
  CheckDiffShape(ref, s.width, s.height, s.nchannels, w, h, nc);
  std::vector<float> a(size_t(w) * h * nc), b(a.size());
  if (!in->read_image(0, 0, 0, nc, OIIO::TypeDesc::FLOAT, b.data()))
    throw Failure(kBadInput, "--diff: " + ref + ": " + in->geterror());
  OIIO::convert_image(nc, w, h, 1, img.pixels.data(), img.spec.format, OIIO::AutoStride, OIIO::AutoStride,
                      OIIO::AutoStride, a.data(), OIIO::TypeDesc::FLOAT, OIIO::AutoStride, OIIO::AutoStride,
                      OIIO::AutoStride);
  DiffStats stats(m, nc, border);
  for (int y = 0; y < h; ++y) stats.AddRow(y, &a[size_t(y) * w * nc], &b[size_t(y) * w * nc]);
  return stats.Line();
}

Summary Run(const Options& o, const Manifest& m) {
  const bool stored_alpha = StoredAlpha(o, m);
  Image img = Stitch(m, stored_alpha);
  if (!o.out.empty()) WriteAtomically(img, o.out, m.tiles.front().file);
  if (!o.ref.empty()) std::printf("%s\n", Diff(img, m, o.ref, o.border, stored_alpha).c_str());
  return {img.spec.nchannels, img.spec.format.c_str()};
}

}  // namespace
}  // namespace stitch

int main(int argc, char** argv) { return stitch::Main(argc, argv, stitch::Run); }
