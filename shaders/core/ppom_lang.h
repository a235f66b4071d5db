// ppom_lang.h - the few spellings that differ between C++, GLSL and HLSL, so the math in
// ppom_core.h is written once (the bgfx idea, reduced to what the core uses).
#ifndef PPOM_LANG_H
#define PPOM_LANG_H

#if defined(__cplusplus)
#include <glm/glm.hpp>
namespace ppom::core {
using glm::vec2;
using glm::vec3;
using glm::vec4;
using glm::dot;
using glm::cross;
}  // namespace ppom::core
#define PPOM_CORE_BEGIN namespace ppom::core {
#define PPOM_CORE_END }
#define PPOM_INLINE inline
#elif defined(PPOM_HLSL)
#define vec2 float2
#define vec3 float3
#define vec4 float4
#define PPOM_CORE_BEGIN
#define PPOM_CORE_END
#define PPOM_INLINE
#else  // GLSL
#define PPOM_CORE_BEGIN
#define PPOM_CORE_END
#define PPOM_INLINE
#endif

#endif
