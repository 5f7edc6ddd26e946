// Getting a scene ready for the demo, without GL: one dynamic object (a mesh the scene marks
// dynamic, else the default scene's short_block, else a cube added beside the scene's
// centre), a light when the scene has none, and the object's animation about its rest
// transform.
#pragma once

#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "scene/Scene.h"

namespace svo::demo {

struct DemoScene {
  Scene scene;
  std::vector<std::size_t> dynamicMeshes;  // indices into scene.meshes
  std::vector<glm::mat4> rest;             // their transforms at rest
  glm::vec3 restCentre{0.0f};              // the dynamic objects' centre at rest
  float amplitude = 0.0f;                  // of the animation path, world units
  glm::vec3 towards{1.0f, 0.0f, 0.0f};     // from the object towards the scene's centre
  std::vector<std::string> notes;          // what was added or chosen, for the log

  // Moves the dynamic meshes to rest + offset.
  void place(const glm::vec3& offset);
};

DemoScene prepareDemoScene(Scene scene);

}  // namespace svo::demo
