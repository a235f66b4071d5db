// ppom_brdf.h - the glTF 2.0 metallic-roughness BRDF (glTF 2.0 specification, Appendix B), as
// the Khronos glTF Sample Viewer evaluates it for punctual lights: Lambert diffuse, GGX normal
// distribution, height-correlated Smith visibility, Schlick Fresnel. Pure functions for C++, GLSL
// and HLSL (../core/ppom_lang.h).
#ifndef PPOM_BRDF_H
#define PPOM_BRDF_H

#include "ppom_lang.h"

PPOM_CORE_BEGIN

#define PPOM_PI 3.14159265f

PPOM_INLINE vec3 ppomFresnelSchlick(vec3 f0, float vdoth)
{
    float k = clamp(1.0f - vdoth, 0.0f, 1.0f);
    float k2 = k * k;
    return f0 + (PPOM_VEC3(1.0f) - f0) * (k2 * k2 * k);
}

// Smith's height-correlated visibility V = G / (4 n.l n.v) for GGX, alpha = roughness^2.
PPOM_INLINE float ppomVisibilityGgx(float ndotl, float ndotv, float alpha)
{
    float a2 = alpha * alpha;
    float gv = ndotl * sqrt(ndotv * ndotv * (1.0f - a2) + a2);
    float gl = ndotv * sqrt(ndotl * ndotl * (1.0f - a2) + a2);
    float sum = gv + gl;
    return sum > 0.0f ? 0.5f / sum : 0.0f;
}

PPOM_INLINE float ppomDistributionGgx(float ndoth, float alpha)
{
    float a2 = alpha * alpha;
    float f = ndoth * ndoth * (a2 - 1.0f) + 1.0f;
    return a2 / (PPOM_PI * f * f);
}

// Inputs of the BRDF at one point: linear base colour, metallic, perceptual roughness.
struct PpomSurface {
    vec3 baseColor;
    float metallic;
    float roughness;
};

// Reflected radiance per unit light radiance for normal n, toward-light l and toward-viewer v
// (unit vectors): (f_diffuse + f_specular) n.l; 0 where the light is below the surface.
PPOM_INLINE vec3 ppomBrdfDirect(PpomSurface s, vec3 n, vec3 l, vec3 v)
{
    float ndotl = dot(n, l);
    if (!(ndotl > 0.0f)) return PPOM_VEC3(0.0f);
    float ndotv = max(dot(n, v), 1e-4f);  // a normal (mapped) away from the viewer: still shaded
    vec3 h = normalize(l + v);
    float alpha = max(s.roughness * s.roughness, 1e-3f);
    vec3 f0 = mix(PPOM_VEC3(0.04f), s.baseColor, s.metallic);
    vec3 f = ppomFresnelSchlick(f0, clamp(dot(v, h), 0.0f, 1.0f));
    vec3 diffuse = (PPOM_VEC3(1.0f) - f) * mix(s.baseColor, PPOM_VEC3(0.0f), s.metallic) / PPOM_PI;
    vec3 specular = f * (ppomVisibilityGgx(ndotl, ndotv, alpha) * ppomDistributionGgx(clamp(dot(n, h), 0.0f, 1.0f), alpha));
    return (diffuse + specular) * ndotl;
}

// A uniform ambient light of unit radiance, without an environment map: the diffuse colour plus
// F0 (the hemisphere's mean reflectance for a rough surface, as the split-sum look-up gives
// roughly), so metals do not go black where the sun does not reach.
PPOM_INLINE vec3 ppomBrdfAmbient(PpomSurface s)
{
    vec3 f0 = mix(PPOM_VEC3(0.04f), s.baseColor, s.metallic);
    return mix(s.baseColor, PPOM_VEC3(0.0f), s.metallic) + f0;
}

PPOM_CORE_END

#endif
