// The PNG path of bin/stitch (stitch.cpp): tiles and the --diff reference
// read with libpng, OUT written by glassgen's PNG writer (image/png_file.h),
// samples copied as the files store them.
#pragma once
#include <optional>
#include <string>

#include "stitch_common.h"

namespace stitch {

// A PNG as POV-Ray writes them (+FN, +FN16, +UA): grey, grey+alpha, RGB or
// RGBA samples of 8 or 16 bits, not interlaced, no palette and no tRNS. Any
// other PNG goes to stitch_oiio, which expands it as OpenImageIO does.
struct PngHeader {
  int width = 0, height = 0, channels = 0, bits = 0;
};

// The header of `path` when it is such a PNG; nullopt when it is not, or
// cannot be read (stitch_oiio then names the problem as it always did).
std::optional<PngHeader> ProbePng(const std::string& path);

// Stitches the tiles (all ProbePng'd), writes OUT (a .png) and prints the
// diff against REF (a ProbePng'd PNG) when asked.
Summary RunPng(const Options& o, const Manifest& m);

}  // namespace stitch
