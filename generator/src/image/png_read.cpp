#include "image/png_read.h"

#include <png.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>

namespace glassgen {
namespace {

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};
using File = std::unique_ptr<std::FILE, FileCloser>;

// libpng reports errors by longjmp: only trivially destructible locals may
// live in the frames it jumps over (Reader owns everything, outside them).
struct Reader {
  File file;
  png_structp png = nullptr;
  png_infop info = nullptr;
  std::string message;
  ~Reader() { png_destroy_read_struct(&png, info ? &info : nullptr, nullptr); }
};

void OnError(png_structp png, png_const_charp msg) {
  static_cast<Reader*>(png_get_error_ptr(png))->message = msg;
  png_longjmp(png, 1);
}
void OnWarning(png_structp, png_const_charp) {}

// OpenImageIO's colour-space name for the file's tags (see png_read.h).
std::string ColorSpace(png_structp png, png_infop info) {
  std::string cs = "sRGB";
  int intent = 0;
  double gamma = 0;
  if (!png_get_sRGB(png, info, &intent) && png_get_gAMA(png, info, &gamma) && gamma > 0) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "Gamma%.2g", 1 / gamma);
    cs = gamma == 1 ? "linear" : buf;
  }
  png_textp text = nullptr;
  const int n = png_get_text(png, info, &text, nullptr);
  for (int k = 0; k < n; ++k)
    if (std::strcmp(text[k].key, "oiio:ColorSpace") == 0 && text[k].text) cs = text[k].text;
  return cs;
}

// Opens `path` and reads up to the image data, with the expansions set;
// false (and r->message) on failure.
bool Open(const std::string& path, Reader* r, ImageInfo* out) {
  r->file.reset(std::fopen(path.c_str(), "rb"));
  if (!r->file) {
    r->message = std::strerror(errno);
    return false;
  }
  r->png = png_create_read_struct(PNG_LIBPNG_VER_STRING, r, OnError, OnWarning);
  if (!r->png || !(r->info = png_create_info_struct(r->png))) {
    r->message = "out of memory";
    return false;
  }
  if (setjmp(png_jmpbuf(r->png))) return false;
  png_init_io(r->png, r->file.get());
  png_read_info(r->png, r->info);
  png_set_expand(r->png);  // palette -> RGB, grey < 8 bits -> 8, tRNS -> alpha
  png_set_interlace_handling(r->png);
  png_read_update_info(r->png, r->info);
  out->width = static_cast<int>(png_get_image_width(r->png, r->info));
  out->height = static_cast<int>(png_get_image_height(r->png, r->info));
  out->channels = png_get_channels(r->png, r->info);
  out->alpha_channel = out->channels == 2 || out->channels == 4 ? out->channels - 1 : -1;
  out->color_space = ColorSpace(r->png, r->info);
  out->unassociated_alpha = true;
  return true;
}

// The rows as bytes (16-bit samples big-endian, as stored); false on a libpng error.
bool ReadRows(Reader* r, std::vector<png_byte>* bytes, size_t stride, int height) {
  std::vector<png_bytep> rows(static_cast<size_t>(height));
  for (int y = 0; y < height; ++y) rows[static_cast<size_t>(y)] = bytes->data() + static_cast<size_t>(y) * stride;
  if (setjmp(png_jmpbuf(r->png))) return false;
  png_read_image(r->png, rows.data());
  png_read_end(r->png, nullptr);
  return true;
}

}  // namespace

bool IsPngFile(const std::string& path) {
  File f(std::fopen(path.c_str(), "rb"));
  png_byte sig[8];
  return f && std::fread(sig, 1, sizeof sig, f.get()) == sizeof sig && png_sig_cmp(sig, 0, sizeof sig) == 0;
}

bool ReadPngInfo(const std::string& path, ImageInfo* info, std::string* error) {
  Reader r;
  if (Open(path, &r, info)) return true;
  *error = r.message;
  return false;
}

bool ReadPngPixels(const std::string& path, ImageInfo* info, std::vector<float>* pixels, std::string* error) {
  Reader r;
  if (!Open(path, &r, info)) {
    *error = r.message;
    return false;
  }
  const bool wide = png_get_bit_depth(r.png, r.info) == 16;
  const size_t stride = png_get_rowbytes(r.png, r.info);
  std::vector<png_byte> bytes(stride * static_cast<size_t>(info->height));
  if (!ReadRows(&r, &bytes, stride, info->height)) {
    *error = r.message;
    return false;
  }
  const size_t n = static_cast<size_t>(info->width) * static_cast<size_t>(info->height) * static_cast<size_t>(info->channels);
  pixels->resize(n);
  const size_t row_samples = static_cast<size_t>(info->width) * static_cast<size_t>(info->channels);
  for (size_t k = 0; k < n; ++k) {
    const png_byte* p = bytes.data() + (k / row_samples) * stride + (k % row_samples) * (wide ? 2 : 1);
    (*pixels)[k] = wide ? static_cast<float>(p[0] << 8 | p[1]) * (1.0f / 65535) : static_cast<float>(p[0]) * (1.0f / 255);
  }
  return true;
}

}  // namespace glassgen
