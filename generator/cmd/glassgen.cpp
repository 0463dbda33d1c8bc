// glassgen: the command. All logic is in the library (app/cli.h).
#include "app/cli.h"

int main(int argc, char** argv) { return glassgen::Main(argc, argv); }
