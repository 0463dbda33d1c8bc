// Reading images (any format OpenImageIO reads), loaded on first use; PNGs
// are read (image/png_read.h) and written (image/png_file.h) without it.
//
// Why a separate library: Debian's OpenImageIO pulls in ~250 shared
// libraries (OpenCV, ffmpeg, GDAL, ...). Linked into glassgen, every run paid
// ~0.2 s and ~100 MB to map them, even runs that touch no image. The OIIO
// code lives in libglassgen_image.so, next to the binary, opened with dlopen
// the first time an image is read.
//
// Contract: errors come back as false plus a message (OIIO's words); the
// callers turn them into InputError / OutputError naming their flag. The
// library is found as $GLASSGEN_IMAGE_LIB, else next to /proc/self/exe, else
// in ../lib/glassgen/ from it; a missing library is an error message, not a
// crash.
#pragma once
#include <string>
#include <vector>

namespace glassgen {

struct ImageInfo {
  int width = 0, height = 0, channels = 0;
  int alpha_channel = -1;
  std::string color_space;          // the file's oiio:ColorSpace, empty when untagged
  bool unassociated_alpha = false;  // OIIO hands alpha premultiplied unless this is set
};

// The header only (nothing is allocated for pixels).
bool ReadImageInfo(const std::string& path, ImageInfo* info, std::string* error);

// The whole first subimage as float, channels interleaved, row 0 at the top.
// Alpha comes premultiplied unless info->unassociated_alpha (always so for PNGs).
bool ReadImagePixels(const std::string& path, ImageInfo* info, std::vector<float>* pixels, std::string* error);

// Whether libglassgen_image.so (and so OpenImageIO) is mapped in this process.
bool ImageLibraryLoaded();

namespace detail {
// The table the plugin exports as glassgen_image_api (same compiler, same
// libstdc++: C++ types cross the boundary).
struct ImageApi {
  int version;
  bool (*read_info)(const std::string&, ImageInfo*, std::string*);
  bool (*read_pixels)(const std::string&, ImageInfo*, std::vector<float>*, std::string*);
};
constexpr int kImageApiVersion = 1;
// Any file, PNGs included, through OpenImageIO: the reference the PNG reader is tested against.
bool ReadWithOpenImageIo(const std::string& path, ImageInfo* info, std::vector<float>* pixels, std::string* error);
}  // namespace detail

}  // namespace glassgen
