// Must compile: octree depends on voxelize. The control for octree_includes_gi.cpp, so that
// the layering test fails when the probe setup itself is broken. Built only by that test.
#include "octree/OctreeBuilder.h"
#include "voxelize/Grid.h"

int svoLayeringProbe() { return svo::kMinDepth; }
