#include "support/png_read.h"

#include <png.h>

#include <cstdio>
#include <memory>
#include <vector>

namespace glassgen_test {
namespace {

struct Closer {
  void operator()(std::FILE* f) const { std::fclose(f); }
};

void OnError(png_structp png, png_const_charp msg) {
  *static_cast<std::string*>(png_get_error_ptr(png)) = msg;
  png_longjmp(png, 1);
}
void OnWarning(png_structp, png_const_charp) {}

}  // namespace

bool IsPngFile(const std::string& path) {
  std::unique_ptr<std::FILE, Closer> f(std::fopen(path.c_str(), "rb"));
  unsigned char sig[8];
  return f && std::fread(sig, 1, 8, f.get()) == 8 && png_sig_cmp(sig, 0, 8) == 0;
}

namespace {

// The rows of an open PNG into *data (8 bits, or 16 bits in host order);
// false on a libpng error (it longjmps here: only PODs live in this frame).
bool Decode(png_structp png, png_infop info, std::FILE* f, std::vector<unsigned char>* data,
            std::vector<png_bytep>* rows, Image* img) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_init_io(png, f);
  png_read_info(png, info);
  png_set_expand(png);  // palette -> RGB, grey < 8 bits -> 8, tRNS -> alpha
  if (png_get_bit_depth(png, info) == 16) png_set_swap(png);  // host order (little-endian)
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  img->w = static_cast<int>(png_get_image_width(png, info));
  img->h = static_cast<int>(png_get_image_height(png, info));
  img->nc = png_get_channels(png, info);
  img->format = png_get_bit_depth(png, info) == 16 ? "uint16" : "uint8";
  const size_t stride = png_get_rowbytes(png, info);
  data->resize(stride * static_cast<size_t>(img->h));
  for (int y = 0; y < img->h; ++y) rows->push_back(data->data() + stride * static_cast<size_t>(y));
  png_read_image(png, rows->data());
  png_read_end(png, nullptr);
  return true;
}

}  // namespace

void ReadPngFile(const std::string& path, Image* img) {
  std::unique_ptr<std::FILE, Closer> f(std::fopen(path.c_str(), "rb"));
  if (!f) {
    img->error = path + ": cannot open";
    return;
  }
  std::string error;
  std::vector<unsigned char> data;
  std::vector<png_bytep> rows;
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &error, OnError, OnWarning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  const bool ok = png && info && Decode(png, info, f.get(), &data, &rows, img);
  png_destroy_read_struct(&png, &info, nullptr);
  if (!ok) {
    *img = Image();
    img->error = path + ": " + (error.empty() ? "not a PNG libpng reads" : error);
    return;
  }
  const size_t n = static_cast<size_t>(img->w) * img->h * img->nc;
  img->px.resize(n);
  if (img->format == "uint16") {
    for (size_t k = 0; k < n; ++k) img->px[k] = static_cast<float>(data[2 * k] | data[2 * k + 1] << 8) / 65535.0f;
  } else {
    for (size_t k = 0; k < n; ++k) img->px[k] = data[k] / 255.0f;
  }
}

}  // namespace glassgen_test
