#include "gi/ConeTracer.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "gl/Dispatch.h"
#include "gl/GlError.h"
#include "shared/bindings.h"

namespace svo {
namespace {

constexpr float kPi = 3.14159265358979f;

glm::vec3 polar(float theta, float phi) {
  return {std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)};
}

struct ProbeGpu {
  glm::vec4 position, normal, direction;
};
struct ProbeResultGpu {
  glm::vec4 diffuse, cone;
  glm::uvec4 counts;
};

}  // namespace

namespace {

std::vector<Cone> computeDiffuseCones(ConeSet set) {
  std::vector<Cone> cones;
  if (set == ConeSet::NormalPlusSix) {
    cones.push_back({{0, 0, 1}, 0});
    for (int k = 0; k < 6; ++k) cones.push_back({polar(kPi / 3, float(k) * kPi / 3), 0});
  } else if (set == ConeSet::Icosahedron) {
    cones.push_back({{0, 0, 1}, 0});
    const float theta = std::atan(2.0f);  // the icosahedron's vertices next to a pole
    for (int k = 0; k < 5; ++k) cones.push_back({polar(theta, float(k) * 2 * kPi / 5), 0});
  } else {
    // Nineteen cones of about equal solid angle (2 pi / 19 sr each, a cap of half-angle 18.6
    // degrees): the normal, a ring of six centred at 35 degrees and one of twelve at 70, the
    // outer ring turned by half its spacing.
    cones.push_back({{0, 0, 1}, 0});
    for (int k = 0; k < 6; ++k) cones.push_back({polar(35.0f * kPi / 180, float(k) * kPi / 3), 0});
    for (int k = 0; k < 12; ++k) {
      cones.push_back({polar(70.0f * kPi / 180, (float(k) + 0.5f) * kPi / 6), 0});
    }
    // Each cone's weight: the cosine-weighted solid angle of the directions nearer its axis
    // than any other's, integrated on a grid over the hemisphere (polar angle by cos^2, so
    // that each cell has the same cosine-weighted measure: d(cos^2 theta) = 2 cos sin dtheta).
    constexpr int rings = 1000, sectors = 2400;  // 2400: a whole number of cells per 15 degrees
    std::vector<double> w(cones.size(), 0.0);
    for (int i = 0; i < rings; ++i) {
      const double c2 = 1.0 - (double(i) + 0.5) / rings;  // cos^2 theta, uniform
      const double cosT = std::sqrt(c2), sinT = std::sqrt(1.0 - c2);
      for (int j = 0; j < sectors; ++j) {
        const double phi = (double(j) + 0.5) / sectors * 2.0 * double(kPi);
        const glm::dvec3 d(sinT * std::cos(phi), sinT * std::sin(phi), cosT);
        std::size_t best = 0;
        double bestDot = -2.0;
        for (std::size_t c = 0; c < cones.size(); ++c) {
          const double dot = glm::dot(d, glm::dvec3(cones[c].direction));
          if (dot > bestDot) {
            bestDot = dot;
            best = c;
          }
        }
        w[best] += 1.0;
      }
    }
    // The hemisphere's cosine-weighted measure is pi; every cell carries pi / (rings sectors).
    for (std::size_t c = 0; c < cones.size(); ++c) {
      cones[c].weight = float(w[c] * double(kPi) / (double(rings) * double(sectors)));
    }
    return cones;
  }
  // The normal cone's share: the directions nearer the normal than any ring cone. For a ring
  // cone at polar angle c and azimuth difference p, that is tan(theta) < (1 - cos c) /
  // (sin c cos p); the cosine-weighted integral of the cap up to theta_b is sin^2(theta_b) / 2
  // per radian of azimuth. The ring cones split the rest equally (they are symmetric).
  const std::size_t ring = cones.size() - 1;
  const float c = std::acos(cones[1].direction.z);
  const double half = kPi / double(ring);  // azimuth from a ring cone to the next boundary
  constexpr int steps = 100000;
  double normal = 0.0;
  for (int i = 0; i < steps; ++i) {
    const double p = (double(i) + 0.5) / steps * half;
    const double thetaB = std::atan((1.0 - std::cos(c)) / (std::sin(c) * std::cos(p)));
    normal += 0.5 * std::sin(thetaB) * std::sin(thetaB) * (half / steps);
  }
  normal *= 2.0 * double(ring);  // both sides of every ring cone
  cones[0].weight = float(normal);
  for (std::size_t i = 1; i < cones.size(); ++i)
    cones[i].weight = float((kPi - normal) / double(ring));
  return cones;
}

}  // namespace

// The weights are a 100,000-step integral: computed once per set, not on every bind.
std::vector<Cone> diffuseCones(ConeSet set) {
  static const std::vector<Cone> normalPlusSix = computeDiffuseCones(ConeSet::NormalPlusSix);
  static const std::vector<Cone> icosahedron = computeDiffuseCones(ConeSet::Icosahedron);
  if (set == ConeSet::Nineteen) {
    static const std::vector<Cone> nineteen = computeDiffuseCones(ConeSet::Nineteen);
    return nineteen;
  }
  return set == ConeSet::NormalPlusSix ? normalPlusSix : icosahedron;
}

float glossyApertureRadians(float roughness) {
  const float alpha = roughness * roughness;
  return std::clamp(2.0f * std::atan(alpha), kPi / 180.0f, kPi / 2.0f);
}

ConeSet parseConeSet(const std::string& name) {
  if (name == "7") return ConeSet::NormalPlusSix;
  if (name == "6") return ConeSet::Icosahedron;
  if (name == "19") return ConeSet::Nineteen;
  throw std::invalid_argument("cone set \"" + name +
                              "\": expected 7 (normal plus six), 6 (icosahedron) or 19");
}

ConeTracer::ConeTracer(const gl::ShaderLibrary& shaders)
    : probe_(shaders.build("cone.probe", {"cone_probe.comp"})),
      probeDense_(
          shaders.build("cone.probe.dense", {"cone_probe.comp"}, {{"SVO_DENSE_STORE", "1"}})) {}

void ConeTracer::bind(const gl::Program& p, const Octree& octree, const RadiancePool& radiance,
                      const ConeSettings& s) {
  bindCones(p, octree.grid(), octree.depth(), s);
  const glm::vec3 texels(radiance.texels());
  glUniform3f(p.uniform("conePoolTexels"), texels.x, texels.y, texels.z);
  const glm::vec3 directions(radiance.directionTexels()), leaves(radiance.leafTexels());
  glUniform3f(p.uniform("coneDirectionTexels"), directions.x, directions.y, directions.z);
  glUniform3f(p.uniform("coneLeafTexels"), leaves.x, leaves.y, leaves.z);
  glUniform1f(p.uniform("coneLeafTexel0"), float(radiance.leafLayer0 * 3));
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, SVO_BIND_NODE_POOL, octree.nodePool().id());
  radiance.bindSamplers(SVO_TEX_CONE_XP);
  glBindTextureUnit(SVO_TEX_CONE_LEAF, radiance.leafColour.id());
  glBindTextureUnit(SVO_TEX_CONE_OPACITY, octree.bricks().textures.opacity.id());
}

void ConeTracer::bind(const gl::Program& p, const DenseStore& dense, const ConeSettings& s) {
  bindCones(p, dense.grid, dense.grid.depth, s);
  glUniform1i(p.uniform("conePlainDense"), s.densePlain ? 1 : 0);
  for (GLuint d = 0; d < 6; ++d) glBindTextureUnit(SVO_TEX_CONE_XP + d, dense.radiance[d].id());
  glBindTextureUnit(SVO_TEX_CONE_OCCUPANCY, dense.occupancy.id());
}

void ConeTracer::bindCones(const gl::Program& p, const Grid& grid, int leafLevel,
                           const ConeSettings& s) {
  p.use();
  const std::vector<Cone> cones = diffuseCones(s.set);
  std::vector<glm::vec4> packed;
  for (const Cone& c : cones) packed.emplace_back(c.direction, c.weight);
  glUniform1ui(p.uniform("coneDepth"), GLuint(grid.depth));
  glUniform1ui(p.uniform("coneLeafLevel"), GLuint(leafLevel));
  glUniform1f(p.uniform("coneStepFactor"), s.stepFactor);
  glUniform1i(p.uniform("coneSkipEmpty"), s.skipEmpty ? 1 : 0);
  glUniform1f(p.uniform("coneAoFalloff"), s.aoFalloff);
  glUniform3f(p.uniform("coneGridOrigin"), grid.origin.x, grid.origin.y, grid.origin.z);
  glUniform1f(p.uniform("coneGridScale"), 1.0f / grid.extent);
  glUniform1i(p.uniform("coneCount"), GLint(packed.size()));
  glUniform4fv(p.uniform("coneSet"), GLsizei(packed.size()), &packed[0].x);
  glUniform1f(p.uniform("coneAperture"), s.apertureDegrees * kPi / 180.0f);
  glUniform1f(p.uniform("coneOffset"), s.offsetVoxels);
  glUniform1f(p.uniform("coneClearance"), s.surfaceClearance);
  glUniform1f(p.uniform("coneMaxDistance"), s.maxDistance);
}

std::vector<ConeProbeResult> ConeTracer::probe(const Octree& octree, const RadiancePool& radiance,
                                               const ConeSettings& settings,
                                               const std::vector<ConeProbe>& probes) const {
  bind(probe_, octree, radiance, settings);
  return runProbe(probe_, probes);
}

std::vector<ConeProbeResult> ConeTracer::probe(const DenseStore& dense,
                                               const ConeSettings& settings,
                                               const std::vector<ConeProbe>& probes) const {
  bind(probeDense_, dense, settings);
  return runProbe(probeDense_, probes);
}

std::vector<ConeProbeResult> ConeTracer::runProbe(const gl::Program& program,
                                                  const std::vector<ConeProbe>& probes) const {
  std::vector<ConeProbeResult> out(probes.size());
  if (probes.empty()) return out;
  std::vector<ProbeGpu> in;
  for (const ConeProbe& p : probes) {
    in.push_back({glm::vec4(p.position, 1), glm::vec4(p.normal, 0),
                  glm::vec4(p.direction, p.apertureRadians)});
  }
  gl::Buffer probeBuffer("cone.probes", in.size() * sizeof(ProbeGpu), in.data());
  gl::Buffer resultBuffer("cone.probe.results", in.size() * sizeof(ProbeResultGpu));
  glUniform1ui(program.uniform("probeCount"), GLuint(in.size()));
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, SVO_BIND_PROBES, probeBuffer.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, SVO_BIND_PROBE_RESULTS, resultBuffer.id());
  gl::dispatchThreads(in.size());
  glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
  gl::checkErrors("cone.probe");
  const std::vector<ProbeResultGpu> r = resultBuffer.read<ProbeResultGpu>(in.size());
  for (std::size_t i = 0; i < r.size(); ++i) {
    out[i] = {glm::vec3(r[i].diffuse), r[i].diffuse.w, glm::vec3(r[i].cone), r[i].cone.w,
              r[i].counts.x,           r[i].counts.y,  r[i].counts.z,        r[i].counts.w};
  }
  return out;
}

}  // namespace svo
