// POV-Ray command lines (povray.h).
#include "support/povray.h"

#include "support/process.h"

namespace glassgen_test {

std::string PovrayCommand(const PovrayJob& job) {
  std::string cmd = "cd " + Quote(job.dir) + " && povray " + Quote("+I" + job.scene) + " " +
                    (job.output.empty() ? std::string("-F") : Quote("+O" + job.output)) + " -D";
  if (!job.options.empty()) cmd += " " + job.options;
  cmd += " " + Quote("+L" GLASSGEN_SOURCE_DIR "/pov");
  for (const std::string& l : job.library) cmd += " " + Quote("+L" + l);
  return cmd + " +L/usr/share/povray-3.7/include";
}

bool HavePovray() { return Shell("command -v povray").code == 0; }

}  // namespace glassgen_test
