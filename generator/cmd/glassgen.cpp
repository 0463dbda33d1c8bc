// glassgen: the command. All logic is in the libraries: `glassgen studio`
// in the studio's (generator/studio), every other command in app/cli.h.
#include <iostream>
#include <string>
#include <vector>

#include "app/cli.h"
#include "studio.h"

int main(int argc, char** argv) {
  if (argc > 1 && std::string(argv[1]) == "studio")
    return glassgen::studio::StudioMain(std::vector<std::string>(argv + 2, argv + argc), std::cout, std::cerr);
  return glassgen::Main(argc, argv);
}
