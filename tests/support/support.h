// The test support library (tests/support/): one include for all of it.
#pragma once
#include "support/files.h"
#include "support/image.h"
#include "support/povray.h"
#include "support/process.h"
