// POV-Ray for tests: one command line for every render, with glassgen's
// pov/ library and POV-Ray's own include folder on the library path.
#pragma once
#include <string>
#include <vector>

namespace glassgen_test {

struct PovrayJob {
  std::string dir;                   // working directory: the scene's includes and maps are there
  std::string scene;                 // the .pov file, relative to dir or absolute
  std::string output;                // the image to write, or "" for none (-F)
  std::string options;               // the rest, as POV-Ray takes them: size, quality, INI files, Declare=...
  std::vector<std::string> library;  // further library folders
};

// `cd DIR && povray +ISCENE +OOUTPUT -D OPTIONS +L...` (quoted for a shell).
std::string PovrayCommand(const PovrayJob& job);

// Whether a `povray` is on PATH.
bool HavePovray();

}  // namespace glassgen_test
