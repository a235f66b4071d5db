// cpu_trace.h - the shared shader core run on the CPU, over a CookedScene: the same functions the
// GPU runs, fed by a CPU bilinear sampler with GL's conventions.
#pragma once

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <ppom/gl_renderer.h>

#include "../shaders/core/ppom_core.h"

namespace ppom::test {

// The height map the core's callbacks read (one per thread).
inline thread_local const HeightMap* tCurrentMap = nullptr;

inline int wrapIndex(int i, int n, Wrap mode)
{
    if (mode == Wrap::Clamp) return std::clamp(i, 0, n - 1);
    if (mode == Wrap::Mirror) {
        int m = ((i % (2 * n)) + 2 * n) % (2 * n);
        return m < n ? m : 2 * n - 1 - m;
    }
    return ((i % n) + n) % n;
}

inline float texel(const HeightLevel& level, int x, int y)
{
    return float(level.texels[size_t(wrapIndex(y, int(level.height), tCurrentMap->wrapT)) * level.width +
                              size_t(wrapIndex(x, int(level.width), tCurrentMap->wrapS))]) / 65535.0f;
}

struct CpuHit {
    bool hit = false;
    float t = 0.0f;
    glm::vec3 point{0.0f};
    int steps = 0;
};

inline core::PpomPrism cpuPrism(const CookedScene& scene, const Primitive& p, size_t prism)
{
    const Material& m = scene.materials[size_t(p.material)];
    core::PpomPrism out;
    uint32_t tri = p.prismTriangles[prism];
    for (int k = 0; k < 3; ++k) {
        uint32_t v = p.indices[tri * 3 + uint32_t(k)];
        out.v[k] = glm::make_vec3(&p.positions[v * 3]);
        out.n[k] = glm::make_vec3(&p.extrusion[v * 3]);
        glm::vec2 uv = glm::make_vec2(&p.uvs[v * 2]) * glm::make_vec2(m.uvTransform.scale);
        float c = std::cos(m.uvTransform.rotation), s = std::sin(m.uvTransform.rotation);
        out.t[k] = glm::vec2(c * uv.x + s * uv.y, -s * uv.x + c * uv.y) + glm::make_vec2(m.uvTransform.offset);
    }
    float w0 = m.heightScale * float(p.bounds[prism] & 0xFFFFu) / 65535.0f + m.heightOffset;
    float w1 = m.heightScale * float(p.bounds[prism] >> 16) / 65535.0f + m.heightOffset;
    out.wlo = std::min(w0, w1);
    out.whi = std::max(w0, w1);
    return out;
}

inline core::PpomMarchParams cpuMarchParams(const Material& m, const HeightMap& map, const RenderSettings& s)
{
    core::PpomMarchParams params;
    params.heightScale = m.heightScale;
    params.heightOffset = m.heightOffset;
    params.texSize = glm::vec2(float(map.levels[0].width), float(map.levels[0].height));
    params.minSteps = float(s.minSteps);
    params.maxSteps = float(s.maxSteps);
    params.stepsPerTexel = s.stepsPerTexel;
    params.refineSteps = s.refinementSteps;
    params.maxMipSkip = s.maxMipSkipping;
    params.mipLevels = int(map.levels.size());
    params.hitTolerance = 1e-5f * std::abs(m.heightScale);
    return params;
}

// Nearest surface hit of the object-space ray over every prism of the primitive, as the GPU
// finds it (each prism traced on its own, the nearest kept).
inline CpuHit traceCpu(const CookedScene& scene, const Primitive& p, glm::vec3 o, glm::vec3 d, const RenderSettings& s)
{
    CpuHit best;
    const Material& m = scene.materials[size_t(p.material)];
    tCurrentMap = &scene.heightMaps[size_t(m.heightMap)];
    core::PpomMarchParams params = cpuMarchParams(m, *tCurrentMap, s);
    for (size_t k = 0; k < p.prismCount(); ++k) {
        core::PpomPrism prism = cpuPrism(scene, p, k);
        core::PpomPoint entry, exit;
        if (!core::ppomPrismSegment(prism, o, d, entry, exit)) continue;
        int steps = 0;
        glm::vec2 uv0 = core::ppomPrismUv(prism, entry.bary), uv1 = core::ppomPrismUv(prism, exit.bary);
        float sHit = core::ppomMarch(uv0, entry.w, uv1, exit.w, params, steps);
        best.steps += steps;
        if (sHit < 0.0f) continue;
        glm::vec3 point = core::ppomPrismPoint(prism, glm::mix(entry.bary, exit.bary, sHit), glm::mix(entry.w, exit.w, sHit));
        float t = glm::dot(point - o, d);
        if (!best.hit || t < best.t) {
            best.hit = true;
            best.t = t;
            best.point = point;
        }
    }
    return best;
}

}  // namespace ppom::test

namespace ppom::test {
// GL's bilinear filter of one level (texel centres at +1/2), with the map's wrap modes.
inline float bilinearLevel(const HeightLevel& level, glm::vec2 uv)
{
    float x = uv.x * float(level.width) - 0.5f, y = uv.y * float(level.height) - 0.5f;
    int x0 = int(std::floor(x)), y0 = int(std::floor(y));
    float ax = x - float(x0), ay = y - float(y0);
    return (1 - ay) * ((1 - ax) * texel(level, x0, y0) + ax * texel(level, x0 + 1, y0)) +
           ay * ((1 - ax) * texel(level, x0, y0 + 1) + ax * texel(level, x0 + 1, y0 + 1));
}
}  // namespace ppom::test

namespace ppom::core {
// The core's callbacks, on the CPU, reading the current map as the GPU does.
inline float ppomSampleHeight(vec2 uv) { return test::bilinearLevel(test::tCurrentMap->levels[0], uv); }
inline float ppomFilteredMaxHeight(vec2 uv, int k) { return test::bilinearLevel(test::tCurrentMap->levels[size_t(k)], uv); }
inline float ppomFetchMaxHeight(vec2 uv, int k)
{
    const HeightLevel& level = test::tCurrentMap->levels[size_t(k)];
    return test::texel(level, int(std::floor(uv.x * float(level.width))), int(std::floor(uv.y * float(level.height))));
}
}  // namespace ppom::core
