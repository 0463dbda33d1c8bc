// libglassgen_test_image.so: the only test code that links OpenImageIO
// (support/image.h says why). Exports glassgen_test_image_api.
#include <OpenImageIO/imageio.h>

#include "support/image.h"

namespace glassgen_test {
namespace {

Image Read(const std::string& path) {
  Image img;
  auto in = OIIO::ImageInput::open(path);
  if (!in) {
    img.error = OIIO::geterror();
    return img;
  }
  const OIIO::ImageSpec& s = in->spec();
  std::vector<float> px(static_cast<size_t>(s.width) * s.height * s.nchannels);
  if (!in->read_image(0, 0, 0, s.nchannels, OIIO::TypeDesc::FLOAT, px.data())) {
    img.error = in->geterror();
    return img;
  }
  img.w = s.width, img.h = s.height, img.nc = s.nchannels;
  img.format = s.format.c_str();
  for (const OIIO::ParamValue& p : s.extra_attribs) img.meta[p.name().string()] = p.get_string();
  img.px = std::move(px);
  in->close();
  return img;
}

bool Write(const std::string& path, int w, int h, int nc, Stored type, const std::vector<float>& px) {
  auto out = OIIO::ImageOutput::create(path);
  if (!out) return false;
  OIIO::ImageSpec spec(w, h, nc, type == Stored::kUint16 ? OIIO::TypeDesc::UINT16 : OIIO::TypeDesc::UINT8);
  if (nc == 4) spec.alpha_channel = 3;
  if (!out->open(path, spec) || !out->write_image(OIIO::TypeDesc::FLOAT, px.data())) return false;
  return out->close();
}

const detail::ImageApi kApi{detail::kImageApiVersion, Read, Write};

}  // namespace
}  // namespace glassgen_test

extern "C" __attribute__((visibility("default"))) const glassgen_test::detail::ImageApi* glassgen_test_image_api() {
  return &glassgen_test::kApi;
}
