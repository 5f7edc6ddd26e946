// Checks shared by every loader: error messages, file existence, finite vertices, index
// ranges, zero-area triangles and the final triangle count. Internal to src/scene.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>

#include "scene/Scene.h"
#include "scene/SceneError.h"

namespace svo::detail {

// "<file>: <where>: <what>, expected <expected>"; `where` and `expected` may be empty.
std::string errorMessage(const std::string& file, const std::string& where, const std::string& what,
                         const std::string& expected);
[[noreturn]] void throwError(const std::string& file, const std::string& where,
                             const std::string& what, const std::string& expected);

// Throws "<path>: no such file" unless `path` names a readable regular file.
void requireFile(const std::filesystem::path& path);
// The whole file as bytes; throws SceneError when it cannot be read.
std::string readFile(const std::filesystem::path& path);

// Throws SceneError for a non-finite position, normal or uv, an index out of range, a
// material index out of range or inconsistent array sizes. `where` names the mesh.
void checkMesh(const Mesh& mesh, const std::string& file, const std::string& where,
               std::size_t materialCount);

// True for a triangle whose area is <= 1e-12 * diagonal^2 (`diagonal2` is the squared
// bounding-box diagonal of its mesh), or with repeated or exactly collinear vertices.
bool isDegenerate(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c, double diagonal2);
// Removes zero-area triangles (and their material entries); returns how many it removed.
std::size_t removeDegenerateTriangles(Mesh& mesh);

// Checks and cleans scene.meshes[firstMesh..]: checkMesh, then removeDegenerateTriangles;
// meshes left without triangles are dropped. Adds the count to the stats, with one summary
// warning naming `file`.
void cleanMeshes(Scene& scene, std::size_t firstMesh, const std::string& file);

// Sets stats.trianglesLoaded; throws "<file>: the scene has no triangles" when it is zero.
void finishScene(Scene& scene, const std::string& file);

}  // namespace svo::detail
