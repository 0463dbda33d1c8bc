// libglassgen_image.so: the only code of glassgen that links OpenImageIO (see
// image/image_io.h for why). Exports glassgen_image_api.
#include <OpenImageIO/imageio.h>

#include "image/image_io.h"

namespace glassgen {
namespace {

void Fill(const OIIO::ImageSpec& spec, ImageInfo* info) {
  info->width = spec.width;
  info->height = spec.height;
  info->channels = spec.nchannels;
  info->alpha_channel = spec.alpha_channel;
  info->color_space = spec.get_string_attribute("oiio:ColorSpace", "");
  info->unassociated_alpha = spec.get_int_attribute("oiio:UnassociatedAlpha", 0) != 0;
}

std::string Why(const std::string& e) { return e.empty() ? "not an image OpenImageIO can read" : e; }

bool ReadInfo(const std::string& path, ImageInfo* info, std::string* error) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) {
    *error = Why(OIIO::geterror());
    return false;
  }
  Fill(in->spec(), info);
  return true;
}

bool ReadPixels(const std::string& path, ImageInfo* info, std::vector<float>* px, std::string* error) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) {
    *error = Why(OIIO::geterror());
    return false;
  }
  const OIIO::ImageSpec spec = in->spec();
  Fill(spec, info);
  px->resize(static_cast<size_t>(spec.width) * static_cast<size_t>(spec.height) * static_cast<size_t>(spec.nchannels));
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, px->data())) {
    *error = Why(in->geterror());
    return false;
  }
  in->close();
  return true;
}

const detail::ImageApi kApi{detail::kImageApiVersion, ReadInfo, ReadPixels};

}  // namespace
}  // namespace glassgen

extern "C" __attribute__((visibility("default"))) const glassgen::detail::ImageApi* glassgen_image_api() {
  return &glassgen::kApi;
}
