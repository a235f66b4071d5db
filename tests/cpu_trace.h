// cpu_trace.h - the shader pack's frame layer run on the CPU over a CookedScene: the tests bind a
// primitive's arrays, its height map and the renderer's frame block to the frame layer's
// resources (thread_local in C++, shaders/core/ppom_cpu.h) and call the very functions the
// fragment shader calls: the prism fetch and bound decode, the height callbacks, the trace.
#pragma once

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <ppom/render_plan.h>
#include <ppom_fragment.h>

namespace ppom::test {

// The transform of the first instance of `p` (an element of scene.primitives); identity if none.
inline glm::mat4 firstInstanceModel(const CookedScene& scene, const Primitive& p)
{
    for (const Instance& instance : scene.instances)
        if (&scene.primitives[instance.primitive] == &p) return glm::make_mat4(instance.model);
    return glm::mat4(1.0f);
}

// The draw plan's resources of the bound primitive (ppom/render_plan.h), made anew on every bind
// (no cache keyed by the scene's address: a later scene may reuse it), only for that primitive and
// its height map: the CPU tracer binds the same streams, material block, textures and max-mip
// buffer as the GPU backends. Valid until the next bind on this thread.
struct BoundResources {
    PrimitiveResources primitive;
    std::vector<MaterialTexture> textures;
    std::vector<uint32_t> maxMip;
};

inline const BoundResources& prepareForBinding(const CookedScene& scene, const Primitive& p, const HeightMap& map)
{
    static thread_local BoundResources bound;
    bound.primitive = PrimitiveResources{};
    bound.textures.clear();
    preparePrimitive(scene, p, bound.primitive, bound.textures);
    bound.maxMip = packMaxMip(map);
    return bound;
}

inline core::CpuBuffer<uint32_t> cpuWords(const BufferBytes& b) { return {static_cast<const uint32_t*>(b.data), b.size / 4}; }
inline core::CpuBuffer<float> cpuFloats(const BufferBytes& b) { return {static_cast<const float*>(b.data), b.size / 4}; }

// Binds the material of the prepared primitive as the plan's resources give it: the packed streams, the
// material block and the slots' RGBA8 images in their colour space (level 0 only: the C++ side
// samples without derivatives).
inline void bindMaterial(const CookedScene& scene, const BoundResources& bound)
{
    using namespace core;
    const PrimitiveResources& r = bound.primitive;
    bMaterialStreams = cpuFloats(r.buffers[int(PrimitiveBuffer::MaterialStreams)]);
    ppomMaterial = r.materialBlock;
    CpuTexture* maps[PPOM_MATERIAL_SLOTS] = {&uBaseColorMap, &uMetallicRoughnessMap, &uNormalMap, &uOcclusionMap, &uEmissiveMap};
    for (int k = 0; k < PPOM_MATERIAL_SLOTS; ++k) {
        *maps[k] = CpuTexture{};  // unbound: white
        if (r.maps[k] < 0) continue;
        const MaterialTexture& texture = bound.textures[size_t(r.maps[k])];
        const Image& image = scene.images[size_t(texture.image)];
        maps[k]->levels = 1;
        maps[k]->level[0] = {int(image.width), int(image.height), nullptr, image.rgba.data()};
        maps[k]->wrapS = int(texture.sampler.wrapS);
        maps[k]->wrapT = int(texture.sampler.wrapT);
        maps[k]->srgb = texture.srgb;
    }
}

// Binds primitive `p` of `scene` (at its first instance's transform, with its material's height
// map and `settings`) as the frame layer's resources on this thread (the buffers point into the
// scene and its plan resources: keep it alive). eyeObj: the camera in object space (read by the
// fragment functions, not by the trace).
inline void bindPrimitive(const CookedScene& scene, const Primitive& p, const RenderSettings& settings,
                          glm::vec3 eyeObj = glm::vec3(0.0f))
{
    using namespace core;
    const Material& m = scene.materials[size_t(p.material)];
    const HeightMap& map = scene.heightMaps[size_t(m.heightMap)];
    const BoundResources& bound = prepareForBinding(scene, p, map);
    const PrimitiveResources& r = bound.primitive;
    using B = PrimitiveBuffer;
    bPositions = cpuFloats(r.buffers[int(B::Positions)]);
    bExtrusion = cpuFloats(r.buffers[int(B::Extrusion)]);
    bUvs = cpuFloats(r.buffers[int(B::Uvs)]);
    bIndices = cpuWords(r.buffers[int(B::Indices)]);
    bPrismTriangles = cpuWords(r.buffers[int(B::Prisms)]);
    bBounds = cpuWords(r.buffers[int(B::Bounds)]);
    bDiagonals = cpuWords(r.buffers[int(B::Diagonals)]);
    bNeighbors = cpuWords(r.buffers[int(B::Neighbors)]);
    uHeightMap.levels = int(std::min<size_t>(map.levels.size(), CpuTexture::kMaxLevels));
    for (int k = 0; k < uHeightMap.levels; ++k)
        uHeightMap.level[k] = {int(map.levels[size_t(k)].width), int(map.levels[size_t(k)].height), map.levels[size_t(k)].texels.data()};
    bMaxMip = cpuBufferOf(bound.maxMip);
    uHeightMap.wrapS = int(map.wrapS);
    uHeightMap.wrapT = int(map.wrapT);
    HeightMapShape shape = shapeOf(map);
    FrameInputs in;
    in.model = firstInstanceModel(scene, p);
    in.eye = glm::vec3(in.model * glm::vec4(eyeObj, 1.0f));
    in.material = &m;
    in.map = &shape;
    in.settings = &settings;
    in.innerHullPrisms = r.openShell ? r.prismCount : 0;
    ppomFrame = makeFrameBlock(in);
    bindMaterial(scene, bound);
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
    glm::mat4 view = viewMatrix(c);
    glm::mat4 proj = projectionMatrix(c, 1.0f, ClipDepth::MinusOneToOne);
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
