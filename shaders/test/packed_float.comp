// Test kernel: quantizes host values with svoQuantizeR11G11B10F (shared/brick.h), writes them
// to a buffer and stores them in an R11F_G11F_B10F image, so that a test can check the GLSL
// quantizer against the C++ one and that the store keeps a quantized value exactly.
#include "shared/bindings.h"
#include "shared/brick.h"

#include "shared/dispatch.h"
layout(local_size_x = SVO_GROUP_SIZE) in;

layout(std430, binding = SVO_BIND_TEST_FLOATS) readonly buffer Floats { vec4 values[]; };
layout(std430, binding = SVO_BIND_TEST_QUANTIZED) writeonly buffer Quantized { vec4 quantized[]; };
layout(r11f_g11f_b10f, binding = SVO_IMG_TEST_PACKED_FLOAT) writeonly uniform image2D packedFloat;

uniform uint valueCount;
uniform uint imageWidth;

void main() {
  uint i = svoThreadIndex();
  if (i >= valueCount) return;
  vec3 q = svoQuantizeR11G11B10F(values[i].xyz);
  quantized[i] = vec4(q, 0.0);
  imageStore(packedFloat, ivec2(i % imageWidth, i / imageWidth), vec4(q, 1.0));
}
