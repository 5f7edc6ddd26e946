#include "voxelize/VoxelSet.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace svo {

SetDiff diffSorted(const std::vector<std::uint32_t>& a, const std::vector<std::uint32_t>& b) {
  SetDiff d;
  std::size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    if (a[i] < b[j]) {
      d.onlyA.push_back(a[i++]);
    } else if (b[j] < a[i]) {
      d.onlyB.push_back(b[j++]);
    } else {
      ++d.both;
      ++i;
      ++j;
    }
  }
  d.onlyA.insert(d.onlyA.end(), a.begin() + std::ptrdiff_t(i), a.end());
  d.onlyB.insert(d.onlyB.end(), b.begin() + std::ptrdiff_t(j), b.end());
  return d;
}

std::vector<std::uint32_t> distinctSorted(std::vector<std::uint32_t> positions) {
  std::sort(positions.begin(), positions.end());
  positions.erase(std::unique(positions.begin(), positions.end()), positions.end());
  return positions;
}

DenseOccupancy::DenseOccupancy(int resolution, const std::vector<std::uint32_t>& positions)
    : resolution_(resolution) {
  if (resolution < 1 || resolution > 1024) {
    throw std::invalid_argument("DenseOccupancy: resolution " + std::to_string(resolution) +
                                " is outside [1, 1024]");
  }
  const std::size_t cells =
      std::size_t(resolution) * std::size_t(resolution) * std::size_t(resolution);
  bits_.assign((cells + 63) / 64, 0);
  for (std::uint32_t p : positions) {
    const int x = int(p & 1023u), y = int((p >> 10) & 1023u), z = int((p >> 20) & 1023u);
    if (x >= resolution || y >= resolution || z >= resolution || (p >> 30) != 0) {
      throw std::invalid_argument("DenseOccupancy: position (" + std::to_string(x) + ", " +
                                  std::to_string(y) + ", " + std::to_string(z) +
                                  ") is outside the " + std::to_string(resolution) + "^3 grid");
    }
    const std::size_t i = index(x, y, z);
    const std::uint64_t bit = std::uint64_t(1) << (i & 63);
    if ((bits_[i >> 6] & bit) == 0) {
      bits_[i >> 6] |= bit;
      ++count_;
    }
  }
}

bool DenseOccupancy::at(int x, int y, int z) const {
  if (x < 0 || y < 0 || z < 0 || x >= resolution_ || y >= resolution_ || z >= resolution_) {
    return false;
  }
  const std::size_t i = index(x, y, z);
  return ((bits_[i >> 6] >> (i & 63)) & 1u) != 0;
}

std::size_t floodFillOutside6(const DenseOccupancy& occupancy, std::vector<std::uint8_t>* reached) {
  const int r = occupancy.resolution();
  const std::size_t cells = std::size_t(r) * std::size_t(r) * std::size_t(r);
  std::vector<std::uint64_t> seen((cells + 63) / 64, 0);
  auto visited = [&](std::size_t i) { return ((seen[i >> 6] >> (i & 63)) & 1u) != 0; };
  auto mark = [&](std::size_t i) { seen[i >> 6] |= std::uint64_t(1) << (i & 63); };

  // Explicit stack of cells marked when pushed, so each empty cell is pushed at most once.
  std::vector<std::uint32_t> stack;
  std::size_t count = 0;
  auto push = [&](int x, int y, int z) {
    if (x < 0 || y < 0 || z < 0 || x >= r || y >= r || z >= r) return;
    const std::size_t i = occupancy.index(x, y, z);
    if (visited(i) || occupancy.at(x, y, z)) return;
    mark(i);
    ++count;
    stack.push_back(static_cast<std::uint32_t>(i));
  };
  for (int a = 0; a < r; ++a) {
    for (int b = 0; b < r; ++b) {
      push(0, a, b);
      push(r - 1, a, b);
      push(a, 0, b);
      push(a, r - 1, b);
      push(a, b, 0);
      push(a, b, r - 1);
    }
  }
  const std::size_t ur = std::size_t(r);
  while (!stack.empty()) {
    const std::size_t i = stack.back();
    stack.pop_back();
    const int x = int(i % ur), y = int((i / ur) % ur), z = int(i / (ur * ur));
    push(x - 1, y, z);
    push(x + 1, y, z);
    push(x, y - 1, z);
    push(x, y + 1, z);
    push(x, y, z - 1);
    push(x, y, z + 1);
  }
  if (reached != nullptr) {
    reached->assign(cells, 0);
    for (std::size_t i = 0; i < cells; ++i) (*reached)[i] = visited(i) ? 1 : 0;
  }
  return count;
}

std::size_t countEnclosedEmpty6(const DenseOccupancy& occupancy) {
  const std::size_t r = std::size_t(occupancy.resolution());
  const std::size_t empty = r * r * r - occupancy.count();
  return empty - floodFillOutside6(occupancy);
}

}  // namespace svo
