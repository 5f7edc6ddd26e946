// The six radiance direction textures as images (units 0..5), by name with a switch: an
// image array indexed in a loop is not read reliably by every driver (llvmpipe loads the
// first element).
layout(r11f_g11f_b10f, binding = 0) restrict uniform image3D radianceXp;
layout(r11f_g11f_b10f, binding = 1) restrict uniform image3D radianceXn;
layout(r11f_g11f_b10f, binding = 2) restrict uniform image3D radianceYp;
layout(r11f_g11f_b10f, binding = 3) restrict uniform image3D radianceYn;
layout(r11f_g11f_b10f, binding = 4) restrict uniform image3D radianceZp;
layout(r11f_g11f_b10f, binding = 5) restrict uniform image3D radianceZn;

vec3 loadRadiance(int d, ivec3 t) {
  switch (d) {
    case 0: return imageLoad(radianceXp, t).rgb;
    case 1: return imageLoad(radianceXn, t).rgb;
    case 2: return imageLoad(radianceYp, t).rgb;
    case 3: return imageLoad(radianceYn, t).rgb;
    case 4: return imageLoad(radianceZp, t).rgb;
    default: return imageLoad(radianceZn, t).rgb;
  }
}

void storeRadiance(int d, ivec3 t, vec3 v) {
  switch (d) {
    case 0: imageStore(radianceXp, t, vec4(v, 0.0)); break;
    case 1: imageStore(radianceXn, t, vec4(v, 0.0)); break;
    case 2: imageStore(radianceYp, t, vec4(v, 0.0)); break;
    case 3: imageStore(radianceYn, t, vec4(v, 0.0)); break;
    case 4: imageStore(radianceZp, t, vec4(v, 0.0)); break;
    default: imageStore(radianceZn, t, vec4(v, 0.0)); break;
  }
}
