// Set utilities on voxel positions packed like VoxelFragment::position (x | y << 10 | z << 20):
// differences of sorted position lists, a dense occupancy bit grid, and a 6-connected flood
// fill of the empty cells, used to check that a voxelized closed surface has no hole.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace svo {

struct SetDiff {
  std::vector<std::uint32_t> onlyA;  // in a and not in b, sorted
  std::vector<std::uint32_t> onlyB;  // in b and not in a, sorted
  std::size_t both = 0;              // in both
};

// a and b: sorted, without duplicates (as distinctSorted returns them).
SetDiff diffSorted(const std::vector<std::uint32_t>& a, const std::vector<std::uint32_t>& b);

// The distinct values of `positions`, sorted.
std::vector<std::uint32_t> distinctSorted(std::vector<std::uint32_t> positions);

// One bit per cell of a resolution^3 grid (1024^3 takes 128 MiB).
class DenseOccupancy {
 public:
  // Throws std::invalid_argument for a resolution outside [1, 1024] or a position with a
  // coordinate >= resolution.
  DenseOccupancy(int resolution, const std::vector<std::uint32_t>& positions);

  // False outside the grid.
  [[nodiscard]] bool at(int x, int y, int z) const;
  [[nodiscard]] int resolution() const { return resolution_; }
  // Occupied cells.
  [[nodiscard]] std::size_t count() const { return count_; }
  [[nodiscard]] std::size_t index(int x, int y, int z) const {
    return (std::size_t(z) * std::size_t(resolution_) + std::size_t(y)) * std::size_t(resolution_) +
           std::size_t(x);
  }

 private:
  int resolution_;
  std::size_t count_ = 0;
  std::vector<std::uint64_t> bits_;
};

// Flood fill of the empty cells, 6-connected (face neighbours), seeded with every empty cell
// on the boundary of the grid. Returns how many empty cells it reaches. When `reached` is
// given it is resized to resolution^3 and set to 1 for those cells (index() order), else 0.
std::size_t floodFillOutside6(const DenseOccupancy& occupancy,
                              std::vector<std::uint8_t>* reached = nullptr);

// Empty cells that the outside flood fill does not reach: the cells enclosed by the
// occupied ones. A voxelized closed surface that lies inside the grid leaves its interior
// enclosed iff it has no 6-connected hole.
std::size_t countEnclosedEmpty6(const DenseOccupancy& occupancy);

}  // namespace svo
