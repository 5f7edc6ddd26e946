// Lets the headers in shaders/shared compile both as C++ (host side) and as GLSL 4.50.
// Write shared code in the common subset: vecN/uvecN types, float literals with an `f`
// suffix, no references, no bool members in GPU structs, and SVO_INLINE before functions.
// SVO_PRECISE marks a variable whose value must be computed as written, in the order written
// and with no fused multiply-add: GLSL `precise` (the GLSL compiler may otherwise reassociate
// and contract, and Mesa does), nothing in C++, where the build does not contract either
// (-ffp-contract=off, see CMakeLists.txt).
#ifndef SVO_SHARED_COMMON_H
#define SVO_SHARED_COMMON_H

#ifdef __cplusplus
#include <cstddef>
#include <cstdint>
#include <glm/glm.hpp>
#include <glm/gtc/packing.hpp>
#define SVO_INLINE inline
#define SVO_PRECISE
#define SVO_NAMESPACE_BEGIN namespace svo::shared {
#define SVO_NAMESPACE_END }
SVO_NAMESPACE_BEGIN
using uint = std::uint32_t;
using glm::abs;
using glm::bitCount;
using glm::clamp;
using glm::cross;
using glm::dot;
using glm::exp2;
using glm::floatBitsToUint;
using glm::floor;
using glm::ivec3;
using glm::log2;
using glm::max;
using glm::min;
using glm::packHalf2x16;
using glm::packSnorm4x8;
using glm::packUnorm4x8;
using glm::sqrt;
using glm::uintBitsToFloat;
using glm::unpackHalf2x16;
using glm::unpackSnorm4x8;
using glm::unpackUnorm4x8;
using glm::uvec2;
using glm::uvec3;
using glm::uvec4;
using glm::vec2;
using glm::vec3;
using glm::vec4;
SVO_NAMESPACE_END
#else
#define SVO_INLINE
#define SVO_PRECISE precise
#define SVO_NAMESPACE_BEGIN
#define SVO_NAMESPACE_END
#endif

#endif
