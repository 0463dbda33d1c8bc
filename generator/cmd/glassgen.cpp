// glassgen: the command. All logic is in the library (pipeline.h).
#include "app/pipeline.h"

int main(int argc, char** argv) { return glassgen::Main(argc, argv); }
