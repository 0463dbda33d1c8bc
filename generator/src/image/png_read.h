// PNG reading on libpng alone: a photo or `--colors image:` PNG is read
// without mapping OpenImageIO (~0.3 s of CPU for its ~250 libraries, more
// than a whole 80-piece photo window). image/image_io.cpp sends PNGs here
// and everything else to the OpenImageIO plugin.
//
// The same header OpenImageIO 2.4 reports for a PNG: palette, tRNS and grey
// under 8 bits expanded (channels 1-4, alpha last); colour space "sRGB" for
// an sRGB chunk or no tag, "linear" for gAMA 1.0, "GammaG" otherwise, and a
// tEXt oiio:ColorSpace (ours: image/png_file.h) over all of them. Samples as
// OpenImageIO converts them (/ 255, / 65535). Unlike OpenImageIO, alpha is
// handed over as stored (unassociated_alpha = true), not premultiplied.
#pragma once
#include <string>
#include <vector>

#include "image/image_io.h"

namespace glassgen {

// Whether the file starts with the PNG signature (false when unreadable).
bool IsPngFile(const std::string& path);

bool ReadPngInfo(const std::string& path, ImageInfo* info, std::string* error);
bool ReadPngPixels(const std::string& path, ImageInfo* info, std::vector<float>* pixels, std::string* error);

}  // namespace glassgen
