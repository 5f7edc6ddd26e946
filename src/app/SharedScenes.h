// Where the shared scenes are (the default second scene of the benchmarks and the memory
// report, the Stanford bunny): found at run time, so that the program carries no path of the
// tree it was built in.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace svo::app {

// $SVO_SCENES_DIR when set, else ../shared/scenes from the current folder (the repository
// root, where the README's commands run).
std::filesystem::path sharedScenesDir();

// The Stanford bunny under sharedScenesDir(), or an empty path when the file is not there.
std::filesystem::path sharedBunny();

// The scenes the benchmarks and the memory report take by default (memory, bench-voxelize,
// bench-octree, demo --bench): the embedded Cornell box ("") and the bunny where it is; when
// it is not, `command` says so on stderr, naming where it looked.
std::vector<std::string> defaultScenes(const char* command);

}  // namespace svo::app
