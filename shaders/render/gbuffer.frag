// G-buffer, fragment stage: world position, normal facing the camera with roughness,
// linear albedo with specular F0, emission (layout in docs/rendering.md).
#include "shared/bindings.h"

in vec3 vPosition;
in vec3 vNormal;
in vec2 vUv;

layout(location = 1) uniform vec3 uCameraPosition;
layout(location = 2) uniform vec4 uAlbedoSpecular;     // rgb: albedo, a: specular F0
layout(location = 3) uniform vec4 uEmissionRoughness;  // rgb: emission, a: roughness
// The material's albedo: an sRGB texture, or 1x1 white.
layout(binding = SVO_TEX_MATERIAL_ALBEDO) uniform sampler2D albedoTexture;

layout(location = 0) out vec4 outPosition;
layout(location = 1) out vec4 outNormal;
layout(location = 2) out vec4 outAlbedo;
layout(location = 3) out vec4 outEmission;

void main() {
  vec3 n = normalize(vNormal);
  if (dot(n, uCameraPosition - vPosition) < 0.0) n = -n;  // two-sided surfaces
  outPosition = vec4(vPosition, 1.0);
  outNormal = vec4(n, uEmissionRoughness.a);
  outAlbedo = vec4(uAlbedoSpecular.rgb * texture(albedoTexture, vUv).rgb, uAlbedoSpecular.a);
  outEmission = vec4(uEmissionRoughness.rgb, 0.0);
}
