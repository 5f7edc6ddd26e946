// The surface BRDF of the direct pass (docs/rendering.md, "BRDF"): Lambert diffuse scaled by
// (1 - F0), plus a GGX / Trowbridge-Reitz microfacet lobe with the height-correlated Smith
// visibility term and Schlick's Fresnel. The C++ reference is src/render/ReferenceShading.cpp.
#ifndef SVO_RENDER_BRDF_GLSL
#define SVO_RENDER_BRDF_GLSL

const float kPi = 3.14159265358979;

// GGX normal distribution; alpha = perceptual roughness squared.
float ggxDistribution(float NoH, float alpha) {
  float a2 = alpha * alpha;
  float d = NoH * NoH * (a2 - 1.0) + 1.0;
  return a2 / (kPi * d * d);
}

// Height-correlated Smith masking-shadowing, folded with 1 / (4 NoL NoV).
float smithGgxVisibility(float NoV, float NoL, float alpha) {
  float a2 = alpha * alpha;
  float v = NoL * sqrt(NoV * NoV * (1.0 - a2) + a2);
  float l = NoV * sqrt(NoL * NoL * (1.0 - a2) + a2);
  return 0.5 / max(v + l, 1e-7);
}

// Schlick's Fresnel; f90 = clamp(50 F0, 0, 1) so that F0 = 0 means no specular lobe at all.
float fresnelSchlick(float f0, float VoH) {
  float f90 = clamp(50.0 * f0, 0.0, 1.0);
  return f0 + (f90 - f0) * pow(1.0 - VoH, 5.0);
}

// f(l, v) in 1/sr for unit vectors n (surface normal), v (towards the viewer), l (towards
// the light); 0 below the horizon.
vec3 evaluateBrdf(vec3 n, vec3 v, vec3 l, vec3 albedo, float f0, float roughness) {
  float NoL = dot(n, l);
  if (NoL <= 0.0) return vec3(0.0);
  vec3 diffuse = (1.0 - f0) * albedo / kPi;
  float NoV = max(dot(n, v), 1e-4);
  vec3 h = normalize(l + v);
  float NoH = max(dot(n, h), 0.0);
  float VoH = max(dot(v, h), 0.0);
  float r = clamp(roughness, 0.045, 1.0);
  float alpha = r * r;
  float specular = ggxDistribution(NoH, alpha) * smithGgxVisibility(NoV, NoL, alpha) *
                   fresnelSchlick(f0, VoH);
  return diffuse + vec3(specular);
}

// Spot cone: smoothstep in cos(angle) from the outer half-angle (0) to the inner one (1).
float spotFalloff(float cosAngle, float cosInner, float cosOuter) {
  return smoothstep(cosOuter, max(cosInner, cosOuter + 1e-4), cosAngle);
}

#endif
