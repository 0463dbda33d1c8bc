// PNG reading on libpng alone (support/image.h: ReadImage reads PNGs with
// it, so a test that only looks at rendered PNGs never maps OpenImageIO).
// The same values OpenImageIO gives for PNGs without alpha: palette and
// low-bit grey expanded, 8- and 16-bit samples / 255 or / 65535. (With
// alpha, OpenImageIO premultiplies; ReadImage then reads with it.)
#pragma once
#include <string>

#include "support/image.h"

namespace glassgen_test {

// Whether the file starts with the PNG signature.
bool IsPngFile(const std::string& path);
// Fills img (w == 0 and img->error on failure); metadata is not read.
void ReadPngFile(const std::string& path, Image* img);

}  // namespace glassgen_test
