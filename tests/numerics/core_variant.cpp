// core_variant.cpp - the shared shader core compiled as one floating-point variant and exposed
// as a CoreApi. The build (numerics.cmake) compiles this file once per variant with its own
// flags (-ffp-contract=fast -mfma, or -ffp-contract=off) and defines:
//   PPOM_NUMERICS_VARIANT  1: FMA contraction, 2: none, 0: the default build (no FMA on the CPU)
//   PPOM_NUMERICS_CORE_NS  the namespace the core's `ppom` is renamed to (no shared inline code)
//   PPOM_NUMERICS_API      the function returning the CoreApi
#include <algorithm>
#include <cmath>

#include <glm/glm.hpp>

#include "numerics.h"

#ifndef PPOM_NUMERICS_CORE_NS
#define PPOM_NUMERICS_CORE_NS ppom_numerics_core
#endif
#ifndef PPOM_NUMERICS_API
#define PPOM_NUMERICS_API numericsCore
#endif
#if PPOM_NUMERICS_VARIANT == 1
#define PPOM_NUMERICS_NAME "fma"
#if defined(__FMA__)
#define PPOM_NUMERICS_FLAGS "-ffp-contract=fast -mfma"
#else
#define PPOM_NUMERICS_FLAGS "-ffp-contract=fast"
#endif
#elif PPOM_NUMERICS_VARIANT == 2
#define PPOM_NUMERICS_NAME "no-fma"
#define PPOM_NUMERICS_FLAGS "-ffp-contract=off"
#else
#define PPOM_NUMERICS_NAME "default"
#define PPOM_NUMERICS_FLAGS "(default flags)"
#endif

// The core, exactly as the shaders and the CPU tests include it, in a namespace of its own.
// PPOM_NUMERICS_CORE_HEADER (a quoted path) measures a candidate patch of the core instead.
#define ppom PPOM_NUMERICS_CORE_NS
#ifdef PPOM_NUMERICS_CORE_HEADER
#include PPOM_NUMERICS_CORE_HEADER
#else
#include <ppom_core.h>
#endif
#undef ppom

namespace core = PPOM_NUMERICS_CORE_NS::core;

namespace PPOM_NUMERICS_CORE_NS::core {
// A smooth procedural height field in 0..1 for the march (no texture needed).
float ppomSampleHeight(vec2 uv)
{
    return 0.5f + 0.25f * std::sin(6.2831853f * uv.x * 3.0f) * std::cos(6.2831853f * uv.y * 2.0f);
}
float ppomFilteredMaxHeight(vec2, int) { return 0.75f; }
vec4 ppomPatchTexels(ivec2) { return vec4(0.75f); }  // not called: the suite checks the march
float ppomBoundTexel(ivec2, int) { return 0.75f; }
ivec2 ppomLevelSize(int level) { return ivec2(64 >> level); }
}  // namespace PPOM_NUMERICS_CORE_NS::core

namespace {

core::PpomPrism toCore(const ppom_numerics::CorePrism& p)
{
    core::PpomPrism q;
    for (int k = 0; k < 3; ++k) {
        q.v[k] = p.v[k];
        q.n[k] = p.n[k];
        q.t[k] = p.t[k];
    }
    q.wlo = p.wlo;
    q.whi = p.whi;
    return q;
}

bool rayTriangle(glm::vec3 o, glm::vec3 d, glm::vec3 p0, glm::vec3 p1, glm::vec3 p2, glm::vec3* hit)
{
    return core::rayTriangle(o, d, p0, p1, p2, *hit);
}

int rayBilinearPatch(glm::vec3 o, glm::vec3 d, glm::vec3 p00, glm::vec3 p10, glm::vec3 p01, glm::vec3 p11, glm::vec3* h0,
                     glm::vec3* h1)
{
    return core::rayBilinearPatch(o, d, p00, p10, p01, p11, *h0, *h1);
}

bool prismSegment(const ppom_numerics::CorePrism& p, glm::vec3 o, glm::vec3 d, ppom_numerics::CorePoint* entry,
                  ppom_numerics::CorePoint* exit)
{
    core::PpomPoint e, x;
    bool hit = core::ppomPrismSegment(toCore(p), o, d, e, x);
    *entry = {e.t, e.bary, e.w, e.face};
    *exit = {x.t, x.bary, x.w, x.face};
    return hit;
}

void uvGradients(const ppom_numerics::CorePrism& p, glm::vec3* gu, glm::vec3* gv)
{
    core::ppomUvGradients(toCore(p), *gu, *gv);
}

float slabTwist(glm::vec3 a, glm::vec3 b, glm::vec3 na, glm::vec3 nb) { return core::slabTwist(a, b, na, nb); }

float march(glm::vec2 uv0, float w0, glm::vec2 uv1, float w1, int* steps)
{
    core::PpomMarchParams m;
    m.heightScale = 1.0f;
    m.heightOffset = 0.0f;
    m.texSize = glm::vec2(64.0f);
    m.minSteps = 8.0f;
    m.maxSteps = 64.0f;
    m.stepsPerTexel = 1.0f;
    m.refineSteps = 4;
    m.mipLevels = 7;
    m.hitTolerance = 1e-5f;
    m.linearMarch = 1;
    return core::ppomMarch(uv0, w0, uv1, w1, m, *steps);
}

}  // namespace

namespace ppom_numerics {
CoreApi PPOM_NUMERICS_API()
{
    CoreApi api;
    api.name = PPOM_NUMERICS_NAME;
    api.flags = PPOM_NUMERICS_FLAGS;
    api.rayTriangle = rayTriangle;
    api.rayBilinearPatch = rayBilinearPatch;
    api.prismSegment = prismSegment;
    api.uvGradients = uvGradients;
    api.slabTwist = slabTwist;
    api.march = march;
    return api;
}
}  // namespace ppom_numerics
