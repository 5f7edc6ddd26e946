// Which voxel store the cone tracer samples: the sparse voxel octree (Crassin et al. 2011) or
// the dense mipmapped grid of the seed thesis (Dinse 2015, src/dense). `--store` of render,
// bench-cones, study and demo.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace svo {

enum class StoreKind { Octree, Dense };

inline const char* storeName(StoreKind s) {
  return s == StoreKind::Dense ? "dense" : "octree";
}

// "octree" or "dense"; throws std::invalid_argument naming `flag` and the value.
inline StoreKind parseStoreKind(const std::string& name, const std::string& flag = "--store") {
  if (name == "octree") return StoreKind::Octree;
  if (name == "dense") return StoreKind::Dense;
  throw std::invalid_argument(flag + ": \"" + name + "\", expected octree or dense");
}

// The family a configuration is charted in: "octree D7" or "dense 128^3" (docs/resolution.md:
// both are 2^depth leaf voxels per axis).
inline std::string storeFamily(StoreKind s, int depth) {
  return s == StoreKind::Dense ? "dense " + std::to_string(1 << depth) + "\u00b3"
                               : "octree D" + std::to_string(depth);
}

}  // namespace svo
