// ppom_lang.h - the few spellings that differ between C++, GLSL and HLSL, so the math in
// ppom_core.h is written once (the bgfx idea, reduced to what the core uses).
//
// The core uses GLSL names (vec3, mix, fract, inversesqrt); HLSL maps them here. Out parameters
// are written PPOM_OUT(type) name; vector constructors from one scalar are PPOM_VEC3(x), PPOM_VEC4(x).
#ifndef PPOM_LANG_H
#define PPOM_LANG_H

#if defined(__cplusplus)
#include <algorithm>
#include <cmath>
#include <glm/glm.hpp>
namespace ppom::core {
using glm::clamp;
using glm::cross;
using glm::dot;
using glm::fract;
using glm::inversesqrt;
using glm::ivec2;
using glm::length;
using glm::max;
using glm::min;
using glm::mix;
using glm::normalize;
using glm::vec2;
using glm::vec3;
using glm::vec4;
using std::abs;
using std::atan;
using std::ceil;
using std::cos;
using std::exp2;
using std::log2;
using std::floor;
using std::sin;
using std::sqrt;
using uint = unsigned int;
}  // namespace ppom::core
#define PPOM_CORE_BEGIN namespace ppom::core {
#define PPOM_CORE_END }
#define PPOM_INLINE inline
#define PPOM_OUT(T) T&
#define PPOM_INOUT(T) T&
#define PPOM_VEC2(x) vec2(x)
#define PPOM_VEC3(x) vec3(x)
#define PPOM_VEC4(x) vec4(x)
#elif defined(PPOM_HLSL)
#define vec2 float2
#define vec3 float3
#define vec4 float4
#define ivec2 int2
#define mix lerp
#define fract frac
#define inversesqrt rsqrt
#define PPOM_CORE_BEGIN
#define PPOM_CORE_END
#define PPOM_INLINE
#define PPOM_OUT(T) out T
#define PPOM_INOUT(T) inout T
#define PPOM_VEC2(x) float2((x), (x))
#define PPOM_VEC3(x) float3((x), (x), (x))
#define PPOM_VEC4(x) float4((x), (x), (x), (x))
#else  // GLSL
#define PPOM_CORE_BEGIN
#define PPOM_CORE_END
#define PPOM_INLINE
#define PPOM_OUT(T) out T
#define PPOM_INOUT(T) inout T
#define PPOM_VEC2(x) vec2(x)
#define PPOM_VEC3(x) vec3(x)
#define PPOM_VEC4(x) vec4(x)
#endif

#endif
