// What both stitch programs share (the contract is in stitch.cpp): options,
// the manifest and its checks, the PNG header transplant and the --diff
// statistics. bin/stitch reads and writes PNGs with libpng; bin/stitch_oiio
// (stitch_oiio.cpp) does every other format with OpenImageIO. Sharing this
// code keeps the two paths' messages, exit codes and numbers the same.
#pragma once
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace stitch {

enum ExitCode : int { kOk = 0, kDiffMismatch = 1, kBadInput = 2, kOutputFailed = 3, kTileFailed = 4 };

struct Failure : std::runtime_error {
  int code;
  Failure(int c, const std::string& what) : std::runtime_error(what), code(c) {}
};

struct Tile {
  std::string name, file;  // file: resolved path
  int x0, y0, x1, y1;
};

struct Manifest {
  int width = 0, height = 0;
  std::vector<Tile> tiles;
};

struct Options {
  std::string manifest, out, ref;  // out, ref: empty when not given
  int border = 2;
  bool quiet = false;
};

// What a stitched image is, for the summary line.
struct Summary {
  int channels = 0;
  std::string format;  // OpenImageIO's name of the sample type: "uint8", "uint16", ...
};

// Parses the arguments, runs `body` and turns a Failure into its message and
// exit code; --help prints the usage. `body` writes OUT and prints the diff.
int Main(int argc, char** argv, const std::function<Summary(const Options&, const Manifest&)>& body);

Manifest ReadManifest(const std::string& path);

// Names every missing tile (exit 4) before any is read.
void CheckTilesExist(const Manifest& m);

// Whether a tile image of w x h is the whole frame (else it must be exactly
// the tile's window: exit 4 naming the tile otherwise).
bool IsFullFrame(const Tile& t, const Manifest& m, int w, int h);

// "tile NAME (FILE): " for messages about a tile.
std::string TileWhere(const Tile& t);

// The temporary file OUT is written to before the rename (same folder).
std::string TempPath(const std::string& path);

// Whether `path` starts with the PNG signature.
bool IsPngFile(const std::string& path);

// OUT's extension as given ("" when none), which picks its format.
std::string Extension(const std::string& path);

// Rewrites the PNG `written` with every chunk of the tile PNG `model` but
// its image data (see stitch_common.cpp); false, and `written` unchanged,
// when the IHDR chunks differ or either is not a PNG.
bool TransplantPngHeader(const std::string& model, const std::string& written);

// The --diff statistics, fed one row of both images at a time, in order, as
// floats in full-scale units.
class DiffStats {
 public:
  DiffStats(const Manifest& m, int channels, int border);
  void AddRow(int y, const float* a, const float* b);
  std::string Line() const;  // "diff max=A mean=B border_max=C differing=D"

 private:
  const Manifest& m_;
  int nc_, border_;
  std::vector<char> near_edge_;  // of the current row
  double max_ = 0, sum_ = 0, border_max_ = 0;
  long differing_ = 0;
};

// The --diff size check: exit 1 naming REF when it differs from the stitched image.
void CheckDiffShape(const std::string& ref, int rw, int rh, int rc, int w, int h, int nc);

}  // namespace stitch
