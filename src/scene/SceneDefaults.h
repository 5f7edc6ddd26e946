// What a scene that names no camera or no light gets, the same in every command (render,
// bench-cones, voxelize pictures, the demo). A scene whose content is inside an enclosure
// (a room, a cathedral) is seen and lit from inside; any other from outside and above.
#pragma once

#include <optional>
#include <string>

#include "scene/Scene.h"

namespace svo {

// Where a default camera and light go. `inside` is set when some point of the scene's
// bounds is enclosed: rays from it in 154 directions (the axes, face and corner diagonals,
// and 128 spread evenly) all hit geometry and 3/4 of what they hit faces the point. A point
// inside a closed solid (the bunny) sees back faces and does not count; a box open on one
// side (the OBJ Cornell box) is seen from outside, through its opening.
struct SceneFit {
  Bounds bounds;
  bool inside = false;
  glm::vec3 point{0.0f};  // inside: the enclosed point with the most free space around it
  float floor = 0.0f;     // inside: free distance from the point down (-y) and up (+y)
  float ceiling = 0.0f;
  glm::vec3 look{0.0f, 0.0f, -1.0f};  // inside: the horizontal axis with the longest free run
  float ahead = 0.0f;                 // inside: free distance along `look` and against it
  float behind = 0.0f;
};
SceneFit fitScene(const Scene& scene);

// The scene's camera if it has one. Otherwise, outside: the whole bounds in view from +z and
// a little above; inside: standing back along the longest free horizontal run at a third of
// the room's height, looking down the run, with a 60 degree field of view.
Camera defaultCamera(const Scene& scene, const SceneFit& fit);
Camera defaultCamera(const Scene& scene);

// The light a scene without lights gets: a warm point light giving 4 W/m^2 at the scene's
// centre (outside: above the bounds; inside: two thirds of the way up to the ceiling above
// the enclosed point, giving 4 W/m^2 on the floor below it). `note` says where, for output.
struct DefaultLight {
  Light light;
  std::string note;
};
DefaultLight defaultLight(const Scene& scene, const SceneFit& fit);

// Adds defaultLight() to a scene with no lights and returns its note; returns nothing and
// leaves the scene alone when it has lights.
std::optional<std::string> addDefaultLight(Scene& scene);

// A camera whose up is (nearly) parallel to its view direction has no defined roll and
// renders nothing useful (glm::lookAt divides by zero). Picks the axis least parallel to the
// view as up instead and returns a note saying so; nullopt when the up was fine.
std::optional<std::string> fixCameraUp(Camera& camera);

}  // namespace svo
