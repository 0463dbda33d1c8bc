// libpng reading for bin/stitch (stitch_png.h); OUT is written by glassgen's
// own PNG writer. No libpng transformation is asked for: rows are copied as
// stored (16-bit samples big-endian), which is what OpenImageIO's path gives
// for these PNGs.
//
// libpng reports errors by longjmp: every call that may fail runs in a small
// function that does the setjmp and holds no C++ object, so nothing with a
// destructor is jumped over; the message is kept in the reader or writer.
#include "stitch_png.h"

#include "image/png_file.h"

#include <png.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <vector>

namespace stitch {
namespace {

void KeepMessage(png_structp png, png_const_charp message) {
  std::snprintf(static_cast<char*>(png_get_error_ptr(png)), 256, "%s", message);
  png_longjmp(png, 1);
}
void IgnoreWarning(png_structp, png_const_charp) {}

// "uint8" / "uint16": OpenImageIO's names, as stitch_oiio says them.
std::string FormatName(int bits) { return bits == 16 ? "uint16" : "uint8"; }

class PngReader {
 public:
  explicit PngReader(const std::string& path) {
    file_ = std::fopen(path.c_str(), "rb");
    if (!file_) {
      std::snprintf(message_, sizeof message_, "%s", std::strerror(errno));
      return;
    }
    png_ = png_create_read_struct(PNG_LIBPNG_VER_STRING, message_, KeepMessage, IgnoreWarning);
    info_ = png_ ? png_create_info_struct(png_) : nullptr;
    ok_ = info_ && ReadHeader();
  }
  ~PngReader() {
    if (png_) png_destroy_read_struct(&png_, info_ ? &info_ : nullptr, nullptr);
    if (file_) std::fclose(file_);
  }
  PngReader(const PngReader&) = delete;
  PngReader& operator=(const PngReader&) = delete;

  bool ok() const { return ok_; }  // the header was read; else error()
  bool simple() const { return simple_; }  // the kind PngHeader describes
  const PngHeader& header() const { return header_; }
  std::string error() const { return message_[0] ? message_ : "cannot read the PNG"; }
  size_t RowBytes() const { return size_t(header_.width) * header_.channels * header_.bits / 8; }

  // The next row, as stored; false and error() when the file is bad.
  bool ReadRow(unsigned char* row) {
    if (setjmp(png_jmpbuf(png_))) return false;
    png_read_row(png_, row, nullptr);
    return true;
  }

 private:
  bool ReadHeader() {
    if (setjmp(png_jmpbuf(png_))) return false;
    png_init_io(png_, file_);
    png_read_info(png_, info_);
    const int type = png_get_color_type(png_, info_), bits = png_get_bit_depth(png_, info_);
    header_.width = int(png_get_image_width(png_, info_));
    header_.height = int(png_get_image_height(png_, info_));
    header_.channels = int(png_get_channels(png_, info_));
    header_.bits = bits;
    simple_ = (type == PNG_COLOR_TYPE_GRAY || type == PNG_COLOR_TYPE_GRAY_ALPHA || type == PNG_COLOR_TYPE_RGB ||
               type == PNG_COLOR_TYPE_RGB_ALPHA) &&
              (bits == 8 || bits == 16) && png_get_interlace_type(png_, info_) == PNG_INTERLACE_NONE &&
              !png_get_valid(png_, info_, PNG_INFO_tRNS);
    return true;
  }

  FILE* file_ = nullptr;
  png_structp png_ = nullptr;
  png_infop info_ = nullptr;
  char message_[256] = "";
  PngHeader header_;
  bool ok_ = false, simple_ = false;
};

// The stitched frame: rows as the tiles store them.
struct Frame {
  PngHeader header;
  std::vector<unsigned char> pixels;
  size_t RowBytes() const { return size_t(header.width) * header.channels * header.bits / 8; }
};

// Copies tile `t`'s window from its file into `out` (set up by the first tile).
void ReadTile(const Tile& t, const Manifest& m, bool first, Frame& out) {
  PngReader in(t.file);
  if (!in.ok()) throw Failure(kTileFailed, TileWhere(t) + in.error());
  const PngHeader& s = in.header();
  if (!in.simple()) throw Failure(kTileFailed, TileWhere(t) + "not an 8 or 16 bit grey or RGB(A) PNG any more");
  const bool full = IsFullFrame(t, m, s.width, s.height);
  if (first) {
    out.header = {m.width, m.height, s.channels, s.bits};
    out.pixels.assign(out.RowBytes() * m.height, 0);
  } else if (s.channels != out.header.channels || s.bits != out.header.bits) {
    throw Failure(kTileFailed, TileWhere(t) + std::to_string(s.channels) + " channels of " + FormatName(s.bits) +
                                   ", the first tile has " + std::to_string(out.header.channels) + " of " +
                                   FormatName(out.header.bits));
  }
  const size_t px = size_t(s.channels) * s.bits / 8;
  const int row0 = full ? t.y0 : 0, col0 = full ? t.x0 : 0;  // where the window is in the file
  std::vector<unsigned char> row(in.RowBytes());
  for (int r = 0; r < row0 + (t.y1 - t.y0); ++r) {
    if (!in.ReadRow(row.data())) throw Failure(kTileFailed, TileWhere(t) + in.error());
    if (r >= row0)
      std::memcpy(&out.pixels[size_t(t.y0 + r - row0) * out.RowBytes() + t.x0 * px], &row[col0 * px],
                  (t.x1 - t.x0) * px);
  }
}

// Written by glassgen's own PNG writer (image/png_file.h), then given the
// first tile's header chunks (stitch_common.h).
void WritePng(const Frame& f, const std::string& path, const std::string& model) {
  const std::string tmp = TempPath(path);
  const glassgen::PngImage img{f.header.width, f.header.height, f.header.channels, f.header.bits,
                               [&](int y, uint8_t* row) {
                                 std::memcpy(row, &f.pixels[size_t(y) * f.RowBytes()], f.RowBytes());
                               }};
  std::string why;
  if (glassgen::WritePngFile(tmp, img, glassgen::PngEncoding{}, &why)) {
    why.clear();
    TransplantPngHeader(model, tmp);
    if (std::rename(tmp.c_str(), path.c_str()) != 0) why = std::strerror(errno);
  }
  if (!why.empty()) {
    std::remove(tmp.c_str());
    throw Failure(kOutputFailed, path + ": cannot write: " + why);
  }
}

// Samples of a stored row as floats in full-scale units, the way
// OpenImageIO converts them (v * (1.0f / max), in float), so that both
// paths print the same numbers.
void ToFloat(const unsigned char* row, int bits, std::vector<float>& out) {
  if (bits == 8) {
    const float scale = 1.0f / 255;
    for (size_t k = 0; k < out.size(); ++k) out[k] = float(row[k]) * scale;
  } else {
    const float scale = 1.0f / 65535;
    for (size_t k = 0; k < out.size(); ++k) out[k] = float((row[2 * k] << 8) | row[2 * k + 1]) * scale;
  }
}

std::string Diff(const Frame& f, const Manifest& m, const std::string& ref, int border) {
  PngReader in(ref);
  if (!in.ok()) throw Failure(kBadInput, "--diff: " + ref + ": " + in.error());
  const PngHeader& s = in.header();
  const int w = f.header.width, nc = f.header.channels;
  CheckDiffShape(ref, s.width, s.height, s.channels, w, f.header.height, nc);
  std::vector<unsigned char> row(in.RowBytes());
  std::vector<float> a(size_t(w) * nc), b(a.size());
  DiffStats stats(m, nc, border);
  for (int y = 0; y < f.header.height; ++y) {
    if (!in.ReadRow(row.data())) throw Failure(kBadInput, "--diff: " + ref + ": " + in.error());
    ToFloat(&f.pixels[y * f.RowBytes()], f.header.bits, a);
    ToFloat(row.data(), s.bits, b);
    stats.AddRow(y, a.data(), b.data());
  }
  return stats.Line();
}

}  // namespace

std::optional<PngHeader> ProbePng(const std::string& path) {
  PngReader in(path);
  if (!in.ok() || !in.simple()) return std::nullopt;
  return in.header();
}

Summary RunPng(const Options& o, const Manifest& m) {
  Frame f;
  for (size_t k = 0; k < m.tiles.size(); ++k) ReadTile(m.tiles[k], m, k == 0, f);
  if (!o.out.empty()) WritePng(f, o.out, m.tiles.front().file);
  if (!o.ref.empty()) std::printf("%s\n", Diff(f, m, o.ref, o.border).c_str());
  return {f.header.channels, FormatName(f.header.bits)};
}

}  // namespace stitch
