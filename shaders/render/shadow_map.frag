// Shadow map and reflective-shadow-map targets of one light view: depth (fixed function),
// world position, the normal turned towards the light, and the linear albedo.
#include "shared/bindings.h"

in vec3 vPosition;
in vec3 vNormal;
in vec2 vUv;

layout(location = 1) uniform vec4 uTowardsLight;  // xyz: light position (w = 1), or the
                                                  // direction towards the light (w = 0)
layout(location = 2) uniform vec4 uAlbedo;        // rgb: material albedo
// The material's albedo: an sRGB texture, or 1x1 white.
layout(binding = SVO_TEX_MATERIAL_ALBEDO) uniform sampler2D albedoTexture;

layout(location = 0) out vec4 outPosition;
layout(location = 1) out vec4 outNormal;
layout(location = 2) out vec4 outAlbedo;

void main() {
  vec3 n = normalize(vNormal);
  vec3 toLight = uTowardsLight.w > 0.5 ? uTowardsLight.xyz - vPosition : uTowardsLight.xyz;
  if (dot(n, toLight) < 0.0) n = -n;
  outPosition = vec4(vPosition, 1.0);
  outNormal = vec4(n, 0.0);
  outAlbedo = vec4(uAlbedo.rgb * texture(albedoTexture, vUv).rgb, 1.0);
}
