// OpenVDB export and compare of an octree (issue 4): the CPU reference or, through
// src/vdb/GpuOctreeExport.h, the GPU build, or the dense store per mip level
// (src/vdb/DenseVdbExport.h). One set of grids per
// octree level: occupancy_L{l} (bool), and with bricks albedo_L{l}, opacity_L{l}, normal_L{l},
// emission_L{l}. Index (i, j, k) of level l is voxel (i, j, k) of that level; the transform
// puts index centres at world cell centres. See docs/vdb.md. No OpenVDB type appears here, so
// only src/vdb/*.cpp pay for its headers.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

#include <glm/glm.hpp>

#include "octree/ReferenceBricks.h"
#include "octree/ReferenceOctree.h"
#include "voxelize/Grid.h"

namespace svo {

// A .vdb file that is missing, is not a VDB file, or lacks a grid it must hold.
class VdbError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The grid names of one level.
std::string vdbGridName(const std::string& channel, int level);

// The brick centre samples of one node, as the brick pool stores them (premultiplied by
// opacity; normal as (n * 0.5 + 0.5) * opacity).
struct BrickCentre {
  glm::vec4 albedo{0.0f};
  glm::vec4 normal{0.0f};
  glm::vec4 emission{0.0f};  // rgb premultiplied by albedo.w; alpha unused (1 in the octree)
  glm::vec3 radiance{0.0f};  // premultiplied, the mean of the six radiance directions
};

// What an export writes, whatever built the octree: per level, the occupied cells and (when
// `attributes`) their brick centre samples.
struct OctreeLevels {
  struct Level {
    std::vector<std::uint32_t> occupied;  // packed cell positions of the level, sorted
    std::vector<BrickCentre> centres;     // parallel to `occupied` when `attributes`
  };
  int depth = 0;
  bool attributes = false;
  bool radiance = false;      // centres carry radiance (GPU octree with light injected)
  std::string source;         // "reference" or "gpu", written as svo_source
  std::vector<Level> levels;  // [0..depth]; element 0 (the root) is not written
};

// The levels of the CPU reference octree, with the centre samples of `bricks` when it is not
// null. Throws std::invalid_argument when the bricks do not match the octree's depth.
OctreeLevels referenceLevels(const ReferenceOctree& octree, const ReferenceBricks* bricks);

// Writes `level` (1..D, or 0 for every level) of `levels`. Atomic: a temporary file in the
// same folder, then a rename; on failure the temporary file is removed and OutputError naming
// `path` is thrown (also for a level out of range or inconsistent input).
void writeVdb(const std::filesystem::path& path, const OctreeLevels& levels, const Grid& grid,
              int level, const std::string& provenance);

// writeVdb of referenceLevels(octree, bricks).
void writeVdb(const std::filesystem::path& path, const ReferenceOctree& octree,
              const ReferenceBricks* bricks, const Grid& grid, int level,
              const std::string& provenance);

struct VdbVoxel {
  glm::vec3 albedo{0.0f};
  float opacity = 0.0f;
  glm::vec3 normal{0.0f};
  glm::vec3 emission{0.0f};
  glm::vec3 radiance{0.0f};  // zero when the file has no radiance grids
};

struct VdbLevel {
  int level = 0;
  double voxelSize = 0.0;
  bool hasAttributes = false;
  bool hasRadiance = false;  // a radiance grid (the GPU octree's, with light injected)
  // Key: vdbKey(i, j, k). Values are zero when the file has no attribute grids.
  std::unordered_map<std::uint64_t, VdbVoxel> voxels;
};

struct VdbFile {
  std::filesystem::path path;
  int depth = 0;
  std::map<std::string, std::string> metadata;  // file metadata, as text
  std::vector<VdbLevel> levels;                 // by increasing level
};

// Index coordinates in [-2^20, 2^20) packed into one key.
std::uint64_t vdbKey(int i, int j, int k);

// Reads every level the file lists (level 0) or just `level`. Throws VdbError naming the
// file when it is missing, is not a VDB file, or lacks one of the grids.
VdbFile readVdb(const std::filesystem::path& path, int level = 0);

struct ChannelError {
  double mean = 0.0;  // over the voxels in both, of the largest component difference
  double max = 0.0;
};

struct VdbComparison {
  int level = 0;
  std::size_t both = 0, onlyA = 0, onlyB = 0;
  double iou = 1.0;         // both / (both + onlyA + onlyB); 1 when both are empty
  bool attributes = false;  // whether both files had attribute grids at this level
  // albedo, opacity, normal, emission: of the values as exported (un-premultiplied)
  std::array<ChannelError, 4> channels{};
  // The same, premultiplied again by each file's own opacity: albedo * a,
  // (normal * 0.5 + 0.5) * a, emission * a, a; what the brick pool stores, so that one unit of
  // its RGBA8 rounding is 1/255 here however small a is (the exported values divide it by a).
  std::array<ChannelError, 4> stored{};
  // Radiance (W/(m^2 sr)), where both files have it (the GPU octree's and the dense store's
  // exports): as exported and premultiplied, and the mean radiance of B for scale.
  bool radiance = false;
  ChannelError radianceError, radianceStored;
  double radianceMeanB = 0.0;
};

inline constexpr std::array<const char*, 4> kVdbChannels{"albedo", "opacity", "normal", "emission"};

// Level by level over the levels present in both files. Throws VdbError when they share none.
std::vector<VdbComparison> compareVdb(const VdbFile& a, const VdbFile& b);

}  // namespace svo
