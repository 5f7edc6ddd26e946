// Must not compile: octree lies below gi (docs/architecture.md, "Modules"), so the build gives
// svo_octree's users no path to gi's headers. Built only by the layering test.
#include "gi/GlobalIllumination.h"
