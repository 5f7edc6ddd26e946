// Voxel cone tracing through the octree (shaders/lib/cone_trace.glsl, cone_gather.glsl):
// the settings every pass that traces cones shares, the diffuse cone sets with their
// weights, and a probe pass that traces at listed points (tests, measurements). The same
// tracer runs over the dense store (src/dense, docs/dense.md): its programs are compiled with
// SVO_DENSE_STORE, which swaps the sample lookup and nothing else.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "dense/DenseStore.h"
#include "gi/RadiancePool.h"
#include "gl/Handles.h"
#include "gl/ShaderLoader.h"
#include "octree/Octree.h"

namespace svo {

enum class ConeSet {
  NormalPlusSix,  // one cone along the normal and six around it at 60 degrees (default)
  Icosahedron,    // six: the icosahedron's vertices in the hemisphere (seed thesis)
  Nineteen,       // the normal, six at 35 degrees and twelve at 70 (for apertures near 37)
};

struct ConeSettings {
  ConeSet set = ConeSet::NormalPlusSix;
  float apertureDegrees = 60.0f;  // full angle of each diffuse cone
  float stepFactor = 0.5f;        // step length / cone diameter
  bool skipEmpty = true;          // empty-space skipping
  float aoFalloff = 2.0f;         // occlusion weight 1 / (1 + falloff * d), d in grid units
  float offsetVoxels = 1.75f;     // cone origin offset along the normal, in leaf voxels (> sqrt 3)
  // Least height of a cone's sample above the surface it starts at, in node sizes of the level
  // sampled: a surface's own voxels reach one node above it at every level (0: off).
  float surfaceClearance = 1.0f;
  float maxDistance = 1.0f;       // in grid units (the cube's side is 1)
  // Dense store only: the seed thesis's plain textureLod, whose trilinear filter reads
  // neighbouring texels into empty cells, instead of empty cells reading 0 as the octree's
  // empty nodes do (docs/dense.md).
  bool densePlain = false;
  bool operator==(const ConeSettings&) const = default;
};

struct Cone {
  glm::vec3 direction;  // tangent frame: z is the normal
  float weight;         // cosine-weighted share of the hemisphere; a set's weights sum to pi
};

// The set's directions and weights: each cone's weight is the integral of cos(theta) over the
// part of the hemisphere nearer its axis than any other's (so the weights sum to pi, and
// uniform radiance L gives irradiance pi L).
std::vector<Cone> diffuseCones(ConeSet set);

// The full aperture of the glossy cone for a perceptual roughness r: twice the half-angle
// atan(alpha) of the GGX lobe (alpha = r^2), kept between 1 and 90 degrees.
float glossyApertureRadians(float roughness);

ConeSet parseConeSet(const std::string& name);  // "7" or "6"; throws naming the value

struct ConeProbe {
  glm::vec3 position{0.0f};  // world
  glm::vec3 normal{0.0f, 1.0f, 0.0f};
  glm::vec3 direction{0.0f, 1.0f, 0.0f};  // the extra cone
  float apertureRadians = 0.2f;
};

struct ConeProbeResult {
  glm::vec3 irradiance{0.0f};  // from the diffuse cones
  float ao = 1.0f;
  glm::vec3 coneRadiance{0.0f};  // along the extra cone
  float coneOpacity = 0.0f;
  std::uint32_t samples = 0;  // all cones
  std::uint32_t skips = 0;
  std::uint32_t coneSamples = 0;  // the extra cone's
  std::uint32_t coneSkips = 0;
};

class ConeTracer {
 public:
  explicit ConeTracer(const gl::ShaderLibrary& shaders);

  // Sets the cone-tracing uniforms of `program` (which includes lib/cone_gather.glsl) and
  // binds the node pool, the radiance and the opacity (SVO_TEX_CONE_*, shared/bindings.h).
  static void bind(const gl::Program& program, const Octree& octree, const RadiancePool& radiance,
                   const ConeSettings& settings);
  // The same for a program compiled with SVO_DENSE_STORE: the dense store's radiance
  // textures and occupancy pyramid (SVO_TEX_CONE_*).
  static void bind(const gl::Program& program, const DenseStore& dense,
                   const ConeSettings& settings);

  std::vector<ConeProbeResult> probe(const Octree& octree, const RadiancePool& radiance,
                                     const ConeSettings& settings,
                                     const std::vector<ConeProbe>& probes) const;
  std::vector<ConeProbeResult> probe(const DenseStore& dense, const ConeSettings& settings,
                                     const std::vector<ConeProbe>& probes) const;

 private:
  // The uniforms every store shares: cone set, step, skipping, grid.
  static void bindCones(const gl::Program& program, const Grid& grid, int leafLevel,
                        const ConeSettings& settings);
  std::vector<ConeProbeResult> runProbe(const gl::Program& program,
                                        const std::vector<ConeProbe>& probes) const;
  gl::Program probe_;
  gl::Program probeDense_;
};

}  // namespace svo
