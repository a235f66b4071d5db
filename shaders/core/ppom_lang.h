// ppom_lang.h - the few spellings that differ between C++, GLSL and HLSL, so the math
// (ppom_core.h) and the frame layer (../frame/) are written once (the bgfx idea, reduced to what
// they use).
//
// Shared code uses GLSL names (vec3, mix, fract, inversesqrt); HLSL maps them here. Out parameters
// are written PPOM_OUT(type) name; vector constructors from one scalar are PPOM_VEC3(x), PPOM_VEC4(x).
//
// Resources (declared by ../frame/ppom_resources.h only):
//   PPOM_UNIFORM_BLOCK(Type, slot, instance)  a std140 block of struct Type, read as instance.m
//   PPOM_BUFFER(Block, slot, T, name)         a read-only array, read as name[i]
//   PPOM_COUNTER_BUFFER(Block, slot, name)    uints that shaders add to atomically
//   PPOM_TEXTURE2D(name, slot)                a filtered 2D texture with mip levels
// Operations on them:
//   PPOM_XY(v), PPOM_XYZ(v)           the leading components of a vector (glm has no swizzles)
//   PPOM_MUL(M, v)                    matrix times column vector, as GLSL's M * v
//   PPOM_ATOMIC_ADD(counters, i, n)   counters[i] += n, atomically
//   PPOM_SAMPLE_LOD(tex, uv, lod)     filtered sample of level lod, a vec4
//   PPOM_GATHER_RED(tex, uv)          the red channel of the 2x2 level-0 texels a bilinear sample at uv
//                                     reads, unfiltered: (0,1) (1,1) (1,0) (0,0), as GLSL and HLSL order them
//   PPOM_SAMPLE_GRAD(tex, uv, dx, dy) filtered, mipmapped sample with explicit UV derivatives
//   PPOM_DDX(v), PPOM_DDY(v)          screen-space derivatives of a fragment value (0 in C++: one
//                                     point has no neighbours, so C++ samples level 0)
//
// In C++ the resources are thread_local variables that the caller points at its data (see
// ppom_cpu.h): the CPU tracer then runs exactly the fetch, decode and trace code the GPU runs.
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
using glm::ivec4;
using glm::mat4;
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
#include <ppom_cpu.h>  // angle brackets: the GLSL include resolvers leave it alone
#define PPOM_CORE_BEGIN namespace ppom::core {
#define PPOM_CORE_END }
#define PPOM_INLINE inline
#define PPOM_OUT(T) T&
#define PPOM_INOUT(T) T&
#define PPOM_VEC2(x) vec2(x)
#define PPOM_VEC3(x) vec3(x)
#define PPOM_VEC4(x) vec4(x)
#define PPOM_UNIFORM_BLOCK(Type, slot, instance) inline thread_local Type instance;
#define PPOM_BUFFER(Block, slot, T, name) inline thread_local CpuBuffer<T> name;
#define PPOM_COUNTER_BUFFER(Block, slot, name) inline thread_local CpuCounters name;
#define PPOM_TEXTURE2D(name, slot) inline thread_local CpuTexture name;
#define PPOM_XY(v) vec2(v)
#define PPOM_XYZ(v) vec3(v)
#define PPOM_MUL(M, v) ((M) * (v))
#define PPOM_ATOMIC_ADD(counters, i, n) (counters).add((i), (n))
#define PPOM_SAMPLE_LOD(tex, uv, lod) cpuSampleLod((tex), (uv), (lod))
#define PPOM_GATHER_RED(tex, uv) cpuGatherRed((tex), (uv))
#define PPOM_SAMPLE_GRAD(tex, uv, dx, dy) cpuSampleGrad((tex), (uv), (dx), (dy))
#define PPOM_DDX(v) ((v) * 0.0f)
#define PPOM_DDY(v) ((v) * 0.0f)
#elif defined(PPOM_HLSL)
#define vec2 float2
#define vec3 float3
#define vec4 float4
#define ivec2 int2
#define ivec4 int4
#define mat4 float4x4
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
// The C++ side uploads column-major matrices for GLSL. Packed row-major here, an HLSL row is a
// stored GL column, so the HLSL matrix is the transpose of the GL one and mul(v, M) is the GL
// product M * v. (glslang ignores row_major on the members of a ConstantBuffer<T> struct; the
// pragma is what it honours.) glslang turns HLSL rows into SPIR-V columns, so the cross-compiled
// GLSL reads plain column-major mat4 and M * v, exactly as the native GLSL.
#pragma pack_matrix(row_major)
#define PPOM_UNIFORM_BLOCK(Type, slot, instance) [[vk::binding(slot)]] ConstantBuffer<Type> instance;
#define PPOM_BUFFER(Block, slot, T, name) [[vk::binding(slot)]] StructuredBuffer<T> name;
#define PPOM_COUNTER_BUFFER(Block, slot, name) [[vk::binding(slot)]] RWStructuredBuffer<uint> name;
// In GL the sampler state is the texture's own, so the separate SamplerState only feeds the
// sampling calls. After cross-compilation they read a sampler2D made of texture + sampler;
// --combined-samplers-inherit-bindings gives it the texture's binding, i.e. its texture unit.
#define PPOM_TEXTURE2D(name, slot) \
    [[vk::binding(slot)]] Texture2D<float4> name; \
    [[vk::binding(slot)]] SamplerState name##Sampler;
#define PPOM_XY(v) (v).xy
#define PPOM_XYZ(v) (v).xyz
#define PPOM_MUL(M, v) mul((v), (M))
#define PPOM_ATOMIC_ADD(counters, i, n) InterlockedAdd(counters[i], (n))
#define PPOM_SAMPLE_LOD(tex, uv, lod) tex.SampleLevel(tex##Sampler, (uv), (lod))
#define PPOM_GATHER_RED(tex, uv) tex.GatherRed(tex##Sampler, (uv))
#define PPOM_SAMPLE_GRAD(tex, uv, dx, dy) tex.SampleGrad(tex##Sampler, (uv), (dx), (dy))
#define PPOM_DDX(v) ddx(v)
#define PPOM_DDY(v) ddy(v)
#else  // GLSL
#define PPOM_CORE_BEGIN
#define PPOM_CORE_END
#define PPOM_INLINE
#define PPOM_OUT(T) out T
#define PPOM_INOUT(T) inout T
#define PPOM_VEC2(x) vec2(x)
#define PPOM_VEC3(x) vec3(x)
#define PPOM_VEC4(x) vec4(x)
#define PPOM_UNIFORM_BLOCK(Type, slot, instance) layout(std140, binding = slot) uniform Type##Block { Type instance; };
#define PPOM_BUFFER(Block, slot, T, name) layout(std430, binding = slot) readonly buffer Block { T name[]; };
#define PPOM_COUNTER_BUFFER(Block, slot, name) layout(std430, binding = slot) buffer Block { uint name[]; };
#define PPOM_TEXTURE2D(name, slot) layout(binding = slot) uniform sampler2D name;
#define PPOM_XY(v) (v).xy
#define PPOM_XYZ(v) (v).xyz
#define PPOM_MUL(M, v) ((M) * (v))
#define PPOM_ATOMIC_ADD(counters, i, n) atomicAdd(counters[i], (n))
#define PPOM_SAMPLE_LOD(tex, uv, lod) textureLod(tex, (uv), (lod))
#define PPOM_GATHER_RED(tex, uv) textureGather(tex, (uv), 0)
#define PPOM_SAMPLE_GRAD(tex, uv, dx, dy) textureGrad(tex, (uv), (dx), (dy))
#define PPOM_DDX(v) dFdx(v)
#define PPOM_DDY(v) dFdy(v)
#endif

#endif
