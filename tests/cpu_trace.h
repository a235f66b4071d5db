// cpu_trace.h - the shader pack's frame layer run on the CPU over a CookedScene: the tests bind a
// primitive's arrays, its height map and the renderer's frame block to the frame layer's
// resources (thread_local in C++, shaders/core/ppom_cpu.h) and call the very functions the
// fragment shader calls: the prism fetch and bound decode, the height callbacks, the trace.
#pragma once

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <ppom/gl_renderer.h>
#include <ppom_fragment.h>

#include "frame_block.h"

namespace ppom::test {

// The transform of the first instance of `p` (an element of scene.primitives); identity if none.
inline glm::mat4 firstInstanceModel(const CookedScene& scene, const Primitive& p)
{
    for (const Instance& instance : scene.instances)
        if (&scene.primitives[instance.primitive] == &p) return glm::make_mat4(instance.model);
    return glm::mat4(1.0f);
}

// Binds the material of primitive `p` as the GL backend does: the packed streams, the material
// block and the slots' RGBA8 images (base colour and emissive sRGB; level 0 only: the C++ side
// samples without derivatives). `streams` must outlive the binding.
inline void bindMaterial(const CookedScene& scene, const Primitive& p)
{
    using namespace core;
    static thread_local MaterialStreams streams;
    const Material* m = p.material >= 0 ? &scene.materials[size_t(p.material)] : nullptr;
    streams = packMaterialStreams(p, m);
    bMaterialStreams = cpuBufferOf(streams.values);
    ppomMaterial = makeMaterialBlock(m, streams);
    CpuTexture* maps[PPOM_MATERIAL_SLOTS] = {&uBaseColorMap, &uMetallicRoughnessMap, &uNormalMap, &uOcclusionMap, &uEmissiveMap};
    for (int k = 0; k < PPOM_MATERIAL_SLOTS; ++k) {
        *maps[k] = CpuTexture{};  // unbound: white
        int t = m ? materialSlot(*m, k)->texture : -1;
        if (t < 0 || scene.textures[size_t(t)].image < 0) continue;
        const Texture& texture = scene.textures[size_t(t)];
        const Image& image = scene.images[size_t(texture.image)];
        if (image.width == 0) continue;
        maps[k]->levels = 1;
        maps[k]->level[0] = {int(image.width), int(image.height), nullptr, image.rgba.data()};
        maps[k]->wrapS = int(texture.wrapS);
        maps[k]->wrapT = int(texture.wrapT);
        maps[k]->srgb = k == 0 || k == 4;
    }
}

// Binds primitive `p` of `scene` (at its first instance's transform) (with its material's height map and `settings`) as the frame
// layer's resources on this thread (the buffers point into the scene: keep it alive). eyeObj:
// the camera in object space (read by the fragment functions, not by the trace).
inline void bindPrimitive(const CookedScene& scene, const Primitive& p, const RenderSettings& settings,
                          glm::vec3 eyeObj = glm::vec3(0.0f))
{
    using namespace core;
    bPositions = cpuBufferOf(p.positions);
    bExtrusion = cpuBufferOf(p.extrusion);
    bUvs = cpuBufferOf(p.uvs);
    bIndices = cpuBufferOf(p.indices);
    bPrismTriangles = cpuBufferOf(p.prismTriangles);
    bBounds = cpuBufferOf(p.bounds);
    bDiagonals = cpuBufferOf(p.diagonals);
    bNeighbors = cpuBufferOf(p.neighbors);
    const Material& m = scene.materials[size_t(p.material)];
    const HeightMap& map = scene.heightMaps[size_t(m.heightMap)];
    uHeightMap.levels = int(std::min<size_t>(map.levels.size(), CpuTexture::kMaxLevels));
    for (int k = 0; k < uHeightMap.levels; ++k)
        uHeightMap.level[k] = {int(map.levels[size_t(k)].width), int(map.levels[size_t(k)].height), map.levels[size_t(k)].texels.data()};
    static thread_local std::vector<uint32_t> maxMip;  // the bound buffer of the last bound primitive
    maxMip = packMaxMip(map);
    bMaxMip = cpuBufferOf(maxMip);
    uHeightMap.wrapS = int(map.wrapS);
    uHeightMap.wrapT = int(map.wrapT);
    HeightMapShape shape = shapeOf(map);
    FrameInputs in;
    in.model = firstInstanceModel(scene, p);
    in.eye = glm::vec3(in.model * glm::vec4(eyeObj, 1.0f));
    in.material = &m;
    in.map = &shape;
    in.settings = &settings;
    ppomFrame = makeFrameBlock(in);
    bindMaterial(scene, p);
}

struct CpuHit {
    bool hit = false;
    float t = 0.0f;
    glm::vec3 point{0.0f};
    int steps = 0;
};

// Nearest surface hit of the object-space ray over every prism of the bound primitive, each prism
// traced as the fragment shader traces it (the ray's segment, the march, the boundary rule).
inline CpuHit traceBound(glm::vec3 o, glm::vec3 d, size_t prismCount)
{
    CpuHit best;
    core::PpomMarchParams params = core::ppomMarchParams(1.0f);
    for (size_t k = 0; k < prismCount; ++k) {
        int steps = 0;
        core::PpomTrace r = core::ppomTraceOne(uint32_t(k), o, d, params, steps);
        best.steps += steps;
        if (!r.inside || r.s < 0.0f) continue;
        glm::vec3 point =
            core::ppomPrismPoint(r.prism, glm::mix(r.entry.bary, r.exit.bary, r.s), glm::mix(r.entry.w, r.exit.w, r.s));
        float t = glm::dot(point - o, d);
        if (!best.hit || t < best.t) {
            best.hit = true;
            best.t = t;
            best.point = point;
        }
    }
    return best;
}

// World-space ray direction through the centre of pixel (x, y) of a size x size view (row 0 at
// the top); the ray starts at camera.eye.
inline glm::vec3 pixelRay(const Camera& c, int size, int x, int y)
{
    glm::mat4 view = glm::lookAt(glm::make_vec3(c.eye), glm::make_vec3(c.target), glm::make_vec3(c.up));
    glm::mat4 proj = glm::perspective(glm::radians(c.fovYDegrees), 1.0f, c.nearPlane, c.farPlane);
    glm::vec2 ndc((float(x) + 0.5f) / float(size) * 2.0f - 1.0f, 1.0f - (float(y) + 0.5f) / float(size) * 2.0f);
    glm::vec4 farPoint = glm::inverse(proj * view) * glm::vec4(ndc, 1.0f, 1.0f);
    return glm::normalize(glm::vec3(farPoint) / farPoint.w - glm::make_vec3(c.eye));
}

inline CpuHit traceCpu(const CookedScene& scene, const Primitive& p, glm::vec3 o, glm::vec3 d, const RenderSettings& s)
{
    bindPrimitive(scene, p, s, o);
    return traceBound(o, d, p.prismCount());
}

}  // namespace ppom::test
