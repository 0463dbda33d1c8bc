// stitch: assembles the tiles of a partial-render job (scripts/render_tiles.sh)
// into one image, and optionally compares the result with a reference render.
// PNG tiles (what POV-Ray writes) are read and written with libpng, so the
// process loads no OpenImageIO (~0.45 s of CPU before main for its 262
// shared libraries); any other format runs bin/stitch_oiio (see RunOiio below).
//
// Contract
//   stitch --manifest M [-o OUT] [--diff REF] [--border N] [-q]
//   M (written by render_tiles.sh), one record a line, '#' comments:
//     size W H
//     tile NAME FILE X0 Y0 X1 Y1     pixels, top-left origin, half-open
//   FILE is relative to M's folder. A tile image is either the whole frame
//   (POV-Ray's +SC/+EC/+SR/+ER partial render writes a full-size image, black
//   outside its window) or exactly its window. The tiles must cover the frame
//   once (no gap, no overlap) and share channels and pixel format.
//   OUT gets the pixels in the tiles' own format and the first tile's
//   metadata (a tile is a POV-Ray render of the same frame, so OUT matches a
//   single render in size, channels, bit depth and tags); a PNG OUT of PNG
//   tiles gets the first tile's header chunks byte for byte, and the samples
//   as the tiles store them (alpha not premultiplied; a job with any other
//   format premultiplies, OpenImageIO's and OpenEXR's convention). OUT is
//   written to a temporary file in its folder and renamed: no partial output.
//   --diff REF prints one line "diff max=A mean=B border_max=C differing=D"
//   in units of the format's full scale (1/255 for 8 bit), border_max over
//   pixels within N (default 2) of an inner tile edge.
//
// Exit codes (README's table, shared by every glassgen tool): 0 ok, 1 --diff:
// REF differs in size or channels, 2 bad arguments or manifest, 3 OUT cannot
// be written, 4 a tile is missing or unreadable (the message names every such tile).
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <optional>
#include <string>

#include "stitch_common.h"
#include "stitch_png.h"
#include "util/plugin.h"

namespace stitch {
namespace {

// Why libpng alone cannot do this job (what needs OpenImageIO), with the
// exit code should stitch_oiio not start; nullopt when it can.
struct NeedsOiio {
  int code;
  std::string why;
};
std::optional<NeedsOiio> WhyOiio(const Options& o, const Manifest& m) {
  for (const Tile& t : m.tiles)
    if (!ProbePng(t.file)) return NeedsOiio{kTileFailed, TileWhere(t) + "not an 8 or 16 bit grey or RGB(A) PNG"};
  if (!o.ref.empty() && !ProbePng(o.ref))
    return NeedsOiio{kBadInput, "--diff: " + o.ref + ": not an 8 or 16 bit grey or RGB(A) PNG"};
  const std::string ext = Extension(o.out);
  if (!o.out.empty() && ext != "png" && ext != "PNG") return NeedsOiio{kOutputFailed, o.out + ": not a .png"};
  return std::nullopt;
}

// The OpenImageIO path is a program of its own (stitch_oiio.cpp) rather than
// a module stitch opens: it takes the same arguments, so exec hands it the
// whole job with no interface to keep in step, and it runs alone (the tests
// compare both paths on the same tiles).
[[noreturn]] void RunOiio(const NeedsOiio& need, char** argv) {
  const std::string helper = glassgen::ExeDir() + "/stitch_oiio";
  std::fflush(nullptr);
  execv(helper.c_str(), argv);
  throw Failure(need.code, need.why + ", and " + helper + " (OpenImageIO) cannot run: " + std::strerror(errno));
}

}  // namespace
}  // namespace stitch

int main(int argc, char** argv) {
  return stitch::Main(argc, argv, [argv](const stitch::Options& o, const stitch::Manifest& m) {
    if (auto need = stitch::WhyOiio(o, m)) stitch::RunOiio(*need, argv);
    return stitch::RunPng(o, m);
  });
}
