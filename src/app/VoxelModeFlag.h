// The voxelization flag that `voxelize` (-m, --mode), `cone-check` and `stability`
// (--voxel-mode) share: conservative (26-separating, the renderer's) or thin (6-separating),
// docs/voxelization.md.
#pragma once

#include <string>

#include "voxelize/ReferenceVoxelizer.h"

namespace CLI {
class App;
class Option;
}  // namespace CLI

namespace svo::app {

// "conservative" or "thin".
const char* voxelModeName(VoxelMode mode);

// Adds the option `flags` (for example "--voxel-mode") to `cmd`, writing `mode`. Any other
// value than the two names (case ignored) is an error naming the flag and the choices.
CLI::Option* addVoxelModeOption(CLI::App& cmd, const std::string& flags, VoxelMode& mode);

}  // namespace svo::app
