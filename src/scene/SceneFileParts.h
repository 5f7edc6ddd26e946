// The parts of the JSON scene file that stand on their own: transforms, materials, the
// camera, lights and voxel settings (docs/scene-format.md). Internal to src/scene.
#pragma once

#include <filesystem>
#include <string>

#include "scene/JsonNode.h"
#include "scene/Scene.h"

namespace svo::detail {

// {"translate": [x,y,z], "rotate": {"axis": [x,y,z], "degrees": a} or [a, x, y, z],
//  "scale": s or [sx,sy,sz]}: scale, then rotate, then translate.
glm::mat4 parseTransform(const JsonNode& node);

// {"albedo", "texture", "emission", "specular", "roughness"}; the texture path is relative
// to `baseDir` and is loaded into scene.textures.
Material parseMaterial(const JsonNode& node, const std::string& name,
                       const std::filesystem::path& baseDir, Scene& scene);

Camera parseCamera(const JsonNode& node);
Light parseLight(const JsonNode& node);
VoxelSettings parseVoxels(const JsonNode& node);

}  // namespace svo::detail
