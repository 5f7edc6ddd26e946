// The two halves of readVdb (VdbExport.h): the OpenVDB reader proper, which runs in a child
// process, and the limits that child runs under. Internal to src/vdb (and its fuzz harness).
#pragma once

#include <cstdint>
#include <filesystem>

#include "vdb/VdbExport.h"

namespace svo::detail {

// OpenVDB trusts the file: a corrupt one can overflow a heap buffer, abort, allocate
// gigabytes from a Blosc header or run for minutes inside the library. readVdb therefore
// runs this in a forked child, and gives a VdbError naming the file if the child dies.
// Validates before use: svo_depth in 1..kMaxDepth, svo_levels (integers in 1..depth, no
// repeats), each grid's type and transform (linear, uniform voxel size extent / 2^level)
// from its header before its tree is read, voxel coordinates in [0, 2^level), finite values.
VdbFile readVdbInProcess(const std::filesystem::path& path, int level);

// What the child may use: address space of kVdbReaderBaseBytes plus kVdbReaderBytesPerFileByte
// per byte of the file, on top of what the process had when it forked, and
// vdbReaderSeconds(file size) of CPU and of wall time: 30 s and 1 s more per 16 MiB.
inline constexpr std::uint64_t kVdbReaderBaseBytes = std::uint64_t(1) << 30;
inline constexpr std::uint64_t kVdbReaderBytesPerFileByte = 64;
inline constexpr unsigned vdbReaderSeconds(std::uint64_t fileBytes) {
  return 30u + unsigned(fileBytes >> 24);
}

}  // namespace svo::detail
