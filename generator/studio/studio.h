// `glassgen studio [--port N] [--open] [--listen ADDR] [--max-upload-mb M]`:
// a local web server with one page to design a window in the browser. It
// serves only what is embedded in the binary, answers only requests whose
// Host (and Origin) name this server, keeps each tab's design, photo and
// render apart, and runs every window through the command line's own entry
// point (RunCommand) with its files kept in memory.
#pragma once
#include <iosfwd>
#include <string>
#include <vector>

namespace glassgen::studio {

struct StudioOptions {
  int port = 8640;                 // 0: any free port
  std::string listen = "127.0.0.1";
  bool open = false;               // start the desktop's browser on the URL
  long long max_upload_mb = 25;    // a photo larger than this is refused (413)
};

// `args` after "studio". Prints the URL on `out`, serves until SIGINT or
// SIGTERM; returns the exit code (2: bad option, with one line on `err`).
int StudioMain(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

// The options, or InputError naming the flag.
StudioOptions ParseStudioOptions(const std::vector<std::string>& args);

}  // namespace glassgen::studio
