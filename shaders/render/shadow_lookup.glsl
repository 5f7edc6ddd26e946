// Shadow-map lookups of one light (direct light, and the light injection's gathering for
// leaves no light-view texel reached). The including shader declares the LightBlock uniform
// `light` (shared/light_params.h), the sampler `shadowMap` (samplerCubeShadow for
// SVO_LIGHT_TYPE 0, else sampler2DShadow) and SVO_LIGHT_TYPE.
// Window depth of the face projection (glm::perspective, 90 degrees) for a point whose
// largest coordinate relative to the light is `major`.
float cubeDepth(float major) {
  float n = light.depthRange.x, f = light.depthRange.y;
  float ndc = (f + n) / (f - n) - 2.0 * f * n / ((f - n) * major);
  return 0.5 * ndc + 0.5;
}

// Fraction of the light's shadow-map footprint around p that is lit, in [0, 1]: receiver-
// plane PCF. The receiver is moved along its normal by a few texels (normal offset), then
// (2r+1)^2 taps spread over its tangent plane, one texel apart, each with its own depth
// reference and a hardware-filtered (bilinear) comparison. Taps on the receiver's plane do
// not shadow the receiver itself at grazing angles or across cube-face seams, which fixed
// offsets in the map would.
float visibility(vec3 p, vec3 n, float distanceToLight) {
  int r = int(light.shadowParams.w);
  float taps = float((2 * r + 1) * (2 * r + 1));
  float texelWorld = light.type == SVO_LIGHT_DIRECTIONAL ? light.shadowParams.y
                                                         : light.shadowParams.y * distanceToLight;
  vec3 q = p + n * (light.shadowParams.z * texelWorld);
  vec3 b1 = normalize(cross(n, abs(n.y) < 0.9 ? vec3(0.0, 1.0, 0.0) : vec3(1.0, 0.0, 0.0)));
  vec3 b2 = cross(n, b1);
  float sum = 0.0;
  for (int j = -r; j <= r; ++j) {
    for (int i = -r; i <= r; ++i) {
      vec3 t = q + (float(i) * b1 + float(j) * b2) * texelWorld;
#if SVO_LIGHT_TYPE == 0
      vec3 d = t - light.position.xyz;
      vec3 a = abs(d);
      sum += texture(shadowMap, vec4(d, cubeDepth(max(a.x, max(a.y, a.z)))));
#else
      vec4 clip = light.viewProjection * vec4(t, 1.0);
      if (clip.w <= 0.0) {
        sum += 1.0;  // behind a spot light: outside its cone anyway
        continue;
      }
      vec3 uvz = clip.xyz / clip.w * 0.5 + 0.5;
      sum += texture(shadowMap, uvz);
#endif
    }
  }
  return sum / taps;
}

