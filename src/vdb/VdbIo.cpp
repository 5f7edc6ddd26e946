// Writing and reading the .vdb files: the only file that includes OpenVDB.
#include <algorithm>
#include <cmath>
#include <limits>
#include <cstdio>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <system_error>
#include <unistd.h>

#include <openvdb/openvdb.h>

#include "octree/BrickReadback.h"
#include "report/OutputFiles.h"
#include "shared/brick.h"
#include "shared/voxel_fragment.h"
#include "vdb/VdbExport.h"
#include "vdb/VdbRead.h"

namespace svo {

namespace {

void initOpenVdb() {
  static std::once_flag once;
  std::call_once(once, [] { openvdb::initialize(); });
}

openvdb::math::Transform::Ptr levelTransform(const Grid& grid, int level) {
  const double voxelSize = double(grid.extent) / double(1 << level);
  openvdb::math::Transform::Ptr t = openvdb::math::Transform::createLinearTransform(voxelSize);
  t->postTranslate(openvdb::Vec3d(double(grid.origin.x) + 0.5 * voxelSize,
                                  double(grid.origin.y) + 0.5 * voxelSize,
                                  double(grid.origin.z) + 0.5 * voxelSize));
  return t;
}

template <typename GridT>
typename GridT::Ptr makeGrid(const std::string& name, const openvdb::math::Transform::Ptr& t,
                             int level, double voxelSize) {
  typename GridT::Ptr g = GridT::create();
  g->setName(name);
  g->setTransform(t);
  g->insertMeta("svo_level", openvdb::Int32Metadata(level));
  g->insertMeta("svo_voxel_size", openvdb::DoubleMetadata(voxelSize));
  return g;
}

openvdb::Vec3s toVdb(const glm::vec3& v) {
  return openvdb::Vec3s(v.x, v.y, v.z);
}
glm::vec3 fromVdb(const openvdb::Vec3s& v) {
  return glm::vec3(v.x(), v.y(), v.z());
}

void addLevel(openvdb::GridPtrVec& grids, const OctreeLevels::Level& cells, bool attributes,
              bool radiance,
              const Grid& grid, int level) {
  const double voxelSize = double(grid.extent) / double(1 << level);
  const auto t = levelTransform(grid, level);
  auto occ = makeGrid<openvdb::BoolGrid>(vdbGridName("occupancy", level), t, level, voxelSize);
  auto occAcc = occ->getAccessor();
  for (std::uint32_t p : cells.occupied) {
    const glm::uvec3 c = shared::svoUnpackPosition(p);
    occAcc.setValueOn(openvdb::Coord(int(c.x), int(c.y), int(c.z)), true);
  }
  grids.push_back(occ);
  if (!attributes) return;

  auto albedo = makeGrid<openvdb::Vec3SGrid>(vdbGridName("albedo", level), t, level, voxelSize);
  auto opacity = makeGrid<openvdb::FloatGrid>(vdbGridName("opacity", level), t, level, voxelSize);
  auto normal = makeGrid<openvdb::Vec3SGrid>(vdbGridName("normal", level), t, level, voxelSize);
  auto emission = makeGrid<openvdb::Vec3SGrid>(vdbGridName("emission", level), t, level, voxelSize);
  opacity->setGridClass(openvdb::GRID_FOG_VOLUME);
  normal->setVectorType(openvdb::VEC_COVARIANT_NORMALIZE);
  auto aAcc = albedo->getAccessor();
  auto oAcc = opacity->getAccessor();
  auto nAcc = normal->getAccessor();
  auto eAcc = emission->getAccessor();
  const auto unpremultiply = [](const glm::vec4& s) {
    return s.w > 0.0f ? glm::vec3(s) / s.w : glm::vec3(0.0f);
  };
  for (std::size_t i = 0; i < cells.occupied.size(); ++i) {
    const glm::uvec3 c = shared::svoUnpackPosition(cells.occupied[i]);
    const openvdb::Coord xyz(int(c.x), int(c.y), int(c.z));
    const BrickCentre& b = cells.centres[i];
    aAcc.setValueOn(xyz, toVdb(unpremultiply(b.albedo)));
    oAcc.setValueOn(xyz, b.albedo.w);
    const glm::vec3 n = b.normal.w > 0.0f ? unpremultiply(b.normal) * 2.0f - 1.0f : glm::vec3(0.0f);
    nAcc.setValueOn(xyz, toVdb(n));
    // The octree's emission texture holds rgb only; every sample's opacity is albedo's alpha.
    eAcc.setValueOn(xyz, toVdb(unpremultiply(glm::vec4(glm::vec3(b.emission), b.albedo.w))));
  }
  grids.push_back(albedo);
  grids.push_back(opacity);
  grids.push_back(normal);
  grids.push_back(emission);
  if (!radiance) return;
  // Outgoing radiance (the mean of the six directions), divided by the opacity like the rest.
  auto rad = makeGrid<openvdb::Vec3SGrid>(vdbGridName("radiance", level), t, level, voxelSize);
  auto rAcc = rad->getAccessor();
  for (std::size_t i = 0; i < cells.occupied.size(); ++i) {
    const glm::uvec3 c = shared::svoUnpackPosition(cells.occupied[i]);
    const BrickCentre& b = cells.centres[i];
    rAcc.setValueOn(openvdb::Coord(int(c.x), int(c.y), int(c.z)),
                    toVdb(unpremultiply(glm::vec4(b.radiance, b.albedo.w))));
  }
  grids.push_back(rad);
}

std::string metaText(const openvdb::Metadata& m) {
  return m.str();
}

}  // namespace

std::string vdbGridName(const std::string& channel, int level) {
  return channel + "_L" + std::to_string(level);
}

std::uint64_t vdbKey(int i, int j, int k) {
  constexpr std::int64_t kBias = 1 << 20;
  const auto u = [](int v) { return std::uint64_t(std::int64_t(v) + kBias) & 0x1fffffu; };
  return u(i) | (u(j) << 21) | (u(k) << 42);
}

OctreeLevels referenceLevels(const ReferenceOctree& octree, const ReferenceBricks* bricks) {
  const int depth = octree.depth();  // the leaf level L; level D = L + 1 holds the voxels
  if (bricks != nullptr && bricks->depth() != depth) {
    throw std::invalid_argument("the reference bricks (leaf level " + std::to_string(bricks->depth()) +
                                ") do not match the octree (leaf level " + std::to_string(depth) + ")");
  }
  const int voxelDepth = octree.voxelDepth();
  OctreeLevels out;
  out.depth = voxelDepth;
  out.attributes = bricks != nullptr;
  out.source = "reference";
  out.levels.resize(std::size_t(voxelDepth) + 1);
  {
    // The voxels with opacity (the GPU's leaf values tell no other), each with its own values
    // rounded as the leaf values hold them.
    OctreeLevels::Level& level = out.levels[std::size_t(voxelDepth)];
    for (const ReferenceOctree::VoxelValue& v : octree.voxels()) {
      const float a = std::round(std::clamp(v.opacity, 0.0f, 1.0f) * 255.0f) / 255.0f;
      if (a <= 0.0f) continue;
      level.occupied.push_back(v.position);
      if (bricks == nullptr) continue;
      const auto unorm8 = [](glm::vec4 x) {
        return glm::round(glm::clamp(x, 0.0f, 1.0f) * 255.0f) / 255.0f;
      };
      BrickCentre c;
      c.albedo = unorm8(glm::vec4(v.albedo * v.opacity, v.opacity));
      c.normal = unorm8(glm::vec4((v.normal * 0.5f + 0.5f) * v.opacity, v.opacity));
      c.emission = glm::vec4(shared::svoQuantizeR11G11B10F(v.emission * v.opacity), 1.0f);
      level.centres.push_back(c);
    }
  }
  for (int l = 1; l <= depth; ++l) {
    OctreeLevels::Level& level = out.levels[std::size_t(l)];
    level.occupied = octree.occupied(l);
    if (bricks == nullptr) continue;
    const ReferenceBrickLevel& bl = bricks->level(l);
    const auto centre = [](const std::unordered_map<std::uint32_t, ReferenceBrick>& m,
                           std::uint32_t p) {
      const auto it = m.find(p);
      return it == m.end() ? glm::vec4(0.0f) : it->second[std::size_t(kBrickCentreSample)];
    };
    level.centres.reserve(level.occupied.size());
    for (std::uint32_t p : level.occupied) {
      level.centres.push_back(
          BrickCentre{centre(bl.albedo, p), centre(bl.normal, p), centre(bl.emission, p)});
    }
  }
  return out;
}

void writeVdb(const std::filesystem::path& path, const ReferenceOctree& octree,
              const ReferenceBricks* bricks, const Grid& grid, int level,
              const std::string& provenance) {
  OctreeLevels levels;
  try {
    levels = referenceLevels(octree, bricks);
  } catch (const std::invalid_argument& e) {
    throw OutputError(path.string() + ": " + e.what());
  }
  writeVdb(path, levels, grid, level, provenance);
}

void writeVdb(const std::filesystem::path& path, const OctreeLevels& input, const Grid& grid,
              int level, const std::string& provenance) {
  const int depth = input.depth;
  if (level < 0 || level > depth) {
    throw OutputError(path.string() + ": level " + std::to_string(level) + " not in 0.." +
                      std::to_string(depth));
  }
  if (input.levels.size() != std::size_t(depth) + 1) {
    throw OutputError(path.string() + ": " + std::to_string(input.levels.size()) +
                      " levels given for depth " + std::to_string(depth));
  }
  if (grid.depth != depth) {
    throw OutputError(path.string() + ": the grid's depth " + std::to_string(grid.depth) +
                      " is not the octree's " + std::to_string(depth));
  }
  for (int l = 1; l <= depth; ++l) {
    const OctreeLevels::Level& lv = input.levels[std::size_t(l)];
    if (input.attributes && lv.centres.size() != lv.occupied.size()) {
      throw OutputError(path.string() + ": level " + std::to_string(l) + " has " +
                        std::to_string(lv.occupied.size()) + " cells but " +
                        std::to_string(lv.centres.size()) + " brick samples");
    }
  }
  initOpenVdb();
  openvdb::GridPtrVec grids;
  std::string levels;
  for (int l = (level == 0 ? 1 : level); l <= (level == 0 ? depth : level); ++l) {
    addLevel(grids, input.levels[std::size_t(l)], input.attributes,
             input.attributes && input.radiance, grid, l);
    levels += (levels.empty() ? "" : ",") + std::to_string(l);
  }
  openvdb::MetaMap meta;
  meta.insertMeta("svo_depth", openvdb::Int32Metadata(depth));
  meta.insertMeta("svo_level", openvdb::Int32Metadata(level));
  meta.insertMeta("svo_levels", openvdb::StringMetadata(levels));
  meta.insertMeta("svo_attributes", openvdb::BoolMetadata(input.attributes));
  meta.insertMeta("svo_radiance", openvdb::BoolMetadata(input.attributes && input.radiance));
  meta.insertMeta("svo_source", openvdb::StringMetadata(input.source));
  meta.insertMeta("svo_scene_origin", openvdb::Vec3DMetadata(openvdb::Vec3d(
                                          grid.origin.x, grid.origin.y, grid.origin.z)));
  meta.insertMeta("svo_scene_extent", openvdb::DoubleMetadata(double(grid.extent)));
  meta.insertMeta("svo_voxel_size",
                  openvdb::DoubleMetadata(double(grid.extent) / double(1 << depth)));
  meta.insertMeta("svo_provenance", openvdb::StringMetadata(provenance));

  std::error_code dirError;
  if (std::filesystem::is_directory(path, dirError)) {
    throw OutputError(path.string() + ": is a folder, expected a file name");
  }
  const std::filesystem::path dir = path.parent_path().empty() ? "." : path.parent_path();
  if (!std::filesystem::is_directory(dir, dirError)) {
    std::filesystem::create_directories(dir, dirError);
    if (dirError || !std::filesystem::is_directory(dir)) {
      throw OutputError(path.string() + ": cannot write, the folder " + dir.string() +
                        " does not exist and cannot be made" +
                        (dirError ? ": " + dirError.message() : ""));
    }
  }
  const std::filesystem::path tmp =
      dir / ("." + path.filename().string() + ".tmp-" + std::to_string(::getpid()));
  try {
    openvdb::io::File file(tmp.string());
    file.write(grids, meta);
    file.close();
    std::filesystem::rename(tmp, path);
  } catch (const std::exception& e) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    throw OutputError(path.string() + ": cannot write the VDB file (" + e.what() + ")");
  }
}

namespace {

// The limits of what an svo VDB file may hold, checked before the values are used.
void requireLevel(const std::filesystem::path& path, int l, int depth, const std::string& what) {
  if (l < 1 || l > depth) {
    throw VdbError(path.string() + ": " + what + " " + std::to_string(l) + " is not in 1.." +
                   std::to_string(depth) + " (svo_depth)");
  }
}

// Type and transform of a grid from its metadata alone (no tree read): svo writes linear
// transforms with a uniform voxel size of extent / 2^level.
void checkGridHeader(const std::filesystem::path& path, openvdb::io::File& file,
                     const std::string& name, const std::string& type, int l, double extent) {
  const openvdb::GridBase::Ptr header = file.readGridMetadata(name);
  if (!header || header->type() != type) {
    throw VdbError(path.string() + ": " + name + " is a " + (header ? header->type() : "?") +
                   " grid, expected " + type);
  }
  const openvdb::math::Transform& t = header->transform();
  const openvdb::Vec3d size = t.voxelSize();
  const double expected = std::isfinite(extent) && extent > 0.0 ? extent / double(1 << l) : 0.0;
  const bool uniform = t.isLinear() && std::isfinite(size.x()) && size.x() > 0.0 &&
                       std::fabs(size.y() - size.x()) <= 1e-9 * size.x() &&
                       std::fabs(size.z() - size.x()) <= 1e-9 * size.x();
  if (!uniform || (expected > 0.0 && std::fabs(size.x() - expected) > 1e-6 * expected)) {
    throw VdbError(path.string() + ": " + name + " has voxel size (" + std::to_string(size.x()) +
                   ", " + std::to_string(size.y()) + ", " + std::to_string(size.z()) +
                   "), expected a linear transform with voxel size " +
                   (expected > 0.0 ? std::to_string(expected) : std::string("> 0")) +
                   " (svo_scene_extent / 2^" + std::to_string(l) + ")");
  }
}

// Every active voxel of a level-l grid lies in [0, 2^l)^3 and there are at most 8^l of them.
void checkBounds(const std::filesystem::path& path, const openvdb::GridBase& grid, int l) {
  const openvdb::CoordBBox box = grid.evalActiveVoxelBoundingBox();
  const int n = 1 << l;
  if (!box.empty() && (box.min().x() < 0 || box.min().y() < 0 || box.min().z() < 0 ||
                       box.max().x() >= n || box.max().y() >= n || box.max().z() >= n)) {
    throw VdbError(path.string() + ": " + grid.getName() + " has voxels from (" +
                   std::to_string(box.min().x()) + ", " + std::to_string(box.min().y()) + ", " +
                   std::to_string(box.min().z()) + ") to (" + std::to_string(box.max().x()) +
                   ", " + std::to_string(box.max().y()) + ", " + std::to_string(box.max().z()) +
                   "), expected coordinates in 0.." + std::to_string(n - 1));
  }
}

bool finite(const glm::vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

}  // namespace

namespace detail {

VdbFile readVdbInProcess(const std::filesystem::path& path, int level) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw VdbError(path.string() + ": no such VDB file");
  }
  initOpenVdb();
  openvdb::io::File file(path.string());
  try {
    file.open(/*delayLoad=*/false);  // read every value now, not on first access
  } catch (const std::bad_alloc&) {
    throw;  // readVdb names the memory limit
  } catch (const std::exception& e) {
    throw VdbError(path.string() + ": not a VDB file (" + e.what() + ")");
  }
  VdbFile out;
  out.path = path;
  try {
    const openvdb::MetaMap::Ptr meta = file.getMetadata();
    for (auto it = meta->beginMeta(); it != meta->endMeta(); ++it) {
      out.metadata[it->first] = metaText(*it->second);
    }
    out.depth = meta->metaValue<openvdb::Int32>("svo_depth");
    if (out.depth < 1 || out.depth > kMaxDepth) {
      throw VdbError(path.string() + ": svo_depth " + std::to_string(out.depth) +
                     " is not in 1.." + std::to_string(kMaxDepth));
    }
    const bool attributes = meta->metaValue<bool>("svo_attributes");
    const double extent = (*meta)["svo_scene_extent"]
                              ? meta->metaValue<double>("svo_scene_extent")
                              : std::numeric_limits<double>::quiet_NaN();
    std::vector<int> wanted;
    if (level != 0) {
      requireLevel(path, level, out.depth, "level");
      wanted.push_back(level);
    } else {
      std::istringstream in(meta->metaValue<std::string>("svo_levels"));
      for (std::string item; std::getline(in, item, ',');) {
        std::size_t used = 0;
        int l = 0;
        try {
          l = std::stoi(item, &used);
        } catch (const std::exception&) {
          used = 0;
        }
        if (used == 0 || used != item.size()) {
          throw VdbError(path.string() + ": svo_levels item \"" + item +
                         "\" is not an integer, expected levels such as 1,2,3");
        }
        requireLevel(path, l, out.depth, "svo_levels lists level");
        if (std::find(wanted.begin(), wanted.end(), l) != wanted.end()) {
          throw VdbError(path.string() + ": svo_levels lists level " + std::to_string(l) +
                         " twice");
        }
        wanted.push_back(l);
      }
    }
    for (int l : wanted) {
      const auto fetch = [&](const std::string& channel, const std::string& type) {
        const std::string name = vdbGridName(channel, l);
        if (!file.hasGrid(name)) {
          throw VdbError(path.string() + ": no grid named " + name);
        }
        checkGridHeader(path, file, name, type, l, extent);
        openvdb::GridBase::Ptr grid = file.readGrid(name);
        checkBounds(path, *grid, l);
        return grid;
      };
      VdbLevel vl;
      vl.level = l;
      auto occ = openvdb::gridPtrCast<openvdb::BoolGrid>(
          fetch("occupancy", openvdb::BoolGrid::gridType()));
      if (!occ) throw VdbError(path.string() + ": " + vdbGridName("occupancy", l) + " is not bool");
      vl.voxelSize = occ->voxelSize().x();
      for (auto it = occ->cbeginValueOn(); it; ++it) {
        const openvdb::Coord c = it.getCoord();
        vl.voxels[vdbKey(c.x(), c.y(), c.z())] = VdbVoxel{};
      }
      if (attributes) {
        const std::string vec3 = openvdb::Vec3SGrid::gridType();
        auto albedo = openvdb::gridPtrCast<openvdb::Vec3SGrid>(fetch("albedo", vec3));
        auto opacity = openvdb::gridPtrCast<openvdb::FloatGrid>(
            fetch("opacity", openvdb::FloatGrid::gridType()));
        auto normal = openvdb::gridPtrCast<openvdb::Vec3SGrid>(fetch("normal", vec3));
        auto emission = openvdb::gridPtrCast<openvdb::Vec3SGrid>(fetch("emission", vec3));
        if (!albedo || !opacity || !normal || !emission) {
          throw VdbError(path.string() + ": attribute grids of level " + std::to_string(l) +
                         " have the wrong types");
        }
        vl.hasAttributes = true;
        auto aAcc = albedo->getConstAccessor();
        auto oAcc = opacity->getConstAccessor();
        auto nAcc = normal->getConstAccessor();
        auto eAcc = emission->getConstAccessor();
        for (auto it = occ->cbeginValueOn(); it; ++it) {
          const openvdb::Coord c = it.getCoord();
          VdbVoxel& v = vl.voxels[vdbKey(c.x(), c.y(), c.z())];
          v.albedo = fromVdb(aAcc.getValue(c));
          v.opacity = oAcc.getValue(c);
          v.normal = fromVdb(nAcc.getValue(c));
          v.emission = fromVdb(eAcc.getValue(c));
          if (!finite(v.albedo) || !std::isfinite(v.opacity) || !finite(v.normal) ||
              !finite(v.emission)) {
            throw VdbError(path.string() + ": level " + std::to_string(l) + " voxel (" +
                           std::to_string(c.x()) + ", " + std::to_string(c.y()) + ", " +
                           std::to_string(c.z()) + ") has a non-finite value, expected finite "
                           "albedo, opacity, normal and emission");
          }
        }
        const std::string radianceName = vdbGridName("radiance", l);
        if (file.hasGrid(radianceName)) {
          auto rad = openvdb::gridPtrCast<openvdb::Vec3SGrid>(fetch("radiance", vec3));
          if (!rad) throw VdbError(path.string() + ": " + radianceName + " is not Vec3S");
          vl.hasRadiance = true;
          auto rAcc = rad->getConstAccessor();
          for (auto it = occ->cbeginValueOn(); it; ++it) {
            const openvdb::Coord c = it.getCoord();
            glm::vec3& r = vl.voxels[vdbKey(c.x(), c.y(), c.z())].radiance;
            r = fromVdb(rAcc.getValue(c));
            if (!finite(r)) {
              throw VdbError(path.string() + ": " + radianceName + " is not finite at (" +
                             std::to_string(c.x()) + ", " + std::to_string(c.y()) + ", " +
                             std::to_string(c.z()) + ")");
            }
          }
        }
      }
      out.levels.push_back(std::move(vl));
    }
  } catch (const VdbError&) {
    throw;
  } catch (const std::bad_alloc&) {
    throw;  // readVdb names the memory limit
  } catch (const std::exception& e) {
    throw VdbError(path.string() + ": not an svo VDB file (" + e.what() + ")");
  }
  file.close();
  std::sort(out.levels.begin(), out.levels.end(),
            [](const VdbLevel& a, const VdbLevel& b) { return a.level < b.level; });
  return out;
}

}  // namespace detail

}  // namespace svo
