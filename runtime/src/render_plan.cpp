// render_plan.cpp - see ppom/render_plan.h. The policy that used to sit inside the OpenGL backend:
// which textures a primitive binds and in which colour space, the draw order, the camera-in-shell
// test, the variant of each pass, the passes and their state, the counts.
#include <ppom/render_plan.h>

#include <ppom/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

namespace ppom {

bool operator==(const ShaderVariant& a, const ShaderVariant& b)
{
    return a.program == b.program && a.feature == b.feature && a.counters == b.counters && a.probe == b.probe;
}

std::string variantFileName(const ShaderVariant& v, const char* stage)
{
    return v.program + "." + stage + (v.feature.empty() ? "" : "." + v.feature) + (v.counters ? ".PPOM_USE_COUNTERS" : "");
}

// ---- resources ---------------------------------------------------------------------------------

namespace {

// glTF sampler codes (the OpenGL enums, which glTF 2.0 section 5.26 reuses).
constexpr int kNearest = 9728, kLinear = 9729, kNearestMipmapNearest = 9984, kLinearMipmapNearest = 9985,
              kNearestMipmapLinear = 9986;

template <typename T>
BufferBytes bytesOf(const std::vector<T>& v)
{
    return {v.data(), v.size() * sizeof(T)};
}

void boxOfVertices(const Primitive& p, glm::vec3& lo, glm::vec3& hi)
{
    lo = glm::vec3(INFINITY);
    hi = glm::vec3(-INFINITY);
    for (size_t v = 0; v < p.vertexCount(); ++v) {
        lo = glm::min(lo, glm::make_vec3(&p.positions[v * 3]));
        hi = glm::max(hi, glm::make_vec3(&p.positions[v * 3]));
    }
}

// The material's slots as textures, each (glTF texture, colour space) pair made once.
void addMaterialMaps(const CookedScene& scene, const Material* m, PrimitiveResources& r, std::vector<MaterialTexture>& textures,
                     std::map<std::pair<int, bool>, int>& made)
{
    for (int k = 0; k < PPOM_MATERIAL_SLOTS; ++k) {
        int t = m ? materialSlot(*m, k)->texture : -1;
        if (t < 0 || scene.textures[size_t(t)].image < 0) continue;
        const Texture& texture = scene.textures[size_t(t)];
        if (scene.images[size_t(texture.image)].width == 0) continue;  // not decoded: white
        bool srgb = k == 0 || k == 4;  // base colour and emissive are sRGB-encoded (glTF 2.0 section 3.9.2)
        auto [at, added] = made.emplace(std::make_pair(t, srgb), int(textures.size()));
        if (added) textures.push_back({texture.image, samplerOf(texture), srgb});
        r.maps[k] = at->second;
    }
}

void preparePrimitiveInto(const CookedScene& scene, const Primitive& p, PrimitiveResources& r, std::vector<MaterialTexture>& textures,
                          std::map<std::pair<int, bool>, int>& made)
{
    const Material* m = p.material >= 0 ? &scene.materials[size_t(p.material)] : nullptr;
    r.lists = drawLists(scene, p);
    r.streams = packMaterialStreams(p, m);
    r.materialBlock = makeMaterialBlock(m, r.streams);
    using B = PrimitiveBuffer;
    r.buffers[int(B::Positions)] = bytesOf(p.positions);
    // Primitives without a shell extrude along their normals (classic POM's frame).
    r.buffers[int(B::Extrusion)] = bytesOf(p.extrusion.empty() ? p.normals : p.extrusion);
    r.buffers[int(B::Uvs)] = bytesOf(p.uvs);
    r.buffers[int(B::Indices)] = bytesOf(p.indices);
    r.buffers[int(B::Prisms)] = bytesOf(p.prismTriangles);
    r.buffers[int(B::Bounds)] = bytesOf(p.bounds);
    r.buffers[int(B::Diagonals)] = bytesOf(p.diagonals);
    r.buffers[int(B::Neighbors)] = bytesOf(p.neighbors);
    r.buffers[int(B::MaterialStreams)] = bytesOf(r.streams.values);
    r.buffers[int(B::AllTriangles)] = bytesOf(r.lists.allTriangles);
    r.buffers[int(B::FlatTriangles)] = bytesOf(r.lists.flatTriangles);
    r.heightMap = m ? m->heightMap : -1;
    r.alphaMode = m ? m->alphaMode : AlphaMode::Opaque;
    r.doubleSided = m && m->doubleSided;
    r.prismCount = uint32_t(p.prismCount());
    r.triangleCount = uint32_t(r.lists.allTriangles.size());
    r.flatCount = uint32_t(r.lists.flatTriangles.size());
    r.shellMin = glm::make_vec3(r.lists.shellMin);
    r.shellMax = glm::make_vec3(r.lists.shellMax);
    r.reliefExtent = r.lists.reliefExtent;
    r.openShell = r.lists.openShell;
    boxOfVertices(p, r.boxMin, r.boxMax);
    addMaterialMaps(scene, m, r, textures, made);
}

}  // namespace

void preparePrimitive(const CookedScene& scene, const Primitive& p, PrimitiveResources& out, std::vector<MaterialTexture>& textures)
{
    std::map<std::pair<int, bool>, int> made;
    preparePrimitiveInto(scene, p, out, textures, made);
}

SamplerState samplerOf(const Texture& texture)
{
    SamplerState s;
    s.magFilter = texture.magFilter == kNearest ? Filter::Nearest : Filter::Linear;
    int min = texture.minFilter;
    s.minFilter = (min == kNearest || min == kNearestMipmapNearest || min == kNearestMipmapLinear) ? Filter::Nearest : Filter::Linear;
    s.mipFilter = (min == kNearest || min == kLinear)                            ? MipFilter::None
                  : (min == kNearestMipmapNearest || min == kLinearMipmapNearest) ? MipFilter::Nearest
                                                                                  : MipFilter::Linear;
    s.wrapS = texture.wrapS;
    s.wrapT = texture.wrapT;
    return s;
}

SamplerState heightMapSampler(const HeightMap& map)
{
    return {Filter::Linear, Filter::Linear, MipFilter::Nearest, map.wrapS, map.wrapT};
}

SceneResources prepareScene(const CookedScene& scene)
{
    SceneResources out;
    out.primitives = std::vector<PrimitiveResources>(scene.primitives.size());
    std::map<std::pair<int, bool>, int> made;
    for (size_t i = 0; i < scene.primitives.size(); ++i)
        preparePrimitiveInto(scene, scene.primitives[i], out.primitives[i], out.textures, made);
    for (const HeightMap& map : scene.heightMaps) {
        out.maxMip.push_back(packMaxMip(map));
        out.heightMapSamplers.push_back(heightMapSampler(map));
    }
    HeightMap flat;
    flat.levels.push_back({1, 1, {0}});
    out.flatMaxMip = packMaxMip(flat);
    return out;
}

// ---- the plan ----------------------------------------------------------------------------------

glm::mat4 viewMatrix(const Camera& c)
{
    return glm::lookAt(glm::make_vec3(c.eye), glm::make_vec3(c.target), glm::make_vec3(c.up));
}

glm::mat4 projectionMatrix(const Camera& c, float aspect, ClipDepth depth)
{
    float fov = glm::radians(c.fovYDegrees);
    return depth == ClipDepth::ZeroToOne ? glm::perspectiveRH_ZO(fov, aspect, c.nearPlane, c.farPlane)
                                         : glm::perspectiveRH_NO(fov, aspect, c.nearPlane, c.farPlane);
}

void readShaderCounters(const uint32_t counters[PPOM_COUNTER_SLOTS], FrameStats& stats)
{
    stats.fragmentInvocations = counters[PPOM_COUNTER_FRAGMENT_INVOCATIONS];
    stats.marchSteps = counters[PPOM_COUNTER_MARCH_STEPS];
    stats.shadedFragments = counters[PPOM_COUNTER_SHADED_FRAGMENTS];
    stats.neighborHops = counters[PPOM_COUNTER_HOPS];
    stats.cellTests = counters[PPOM_COUNTER_CELL_TESTS];
    stats.patchSolves = counters[PPOM_COUNTER_PATCH_SOLVES];
}

namespace {

// Opaque and masked instances first, front to back by the view depth of their base box centre, so
// a depth test before the fragment stage rejects what they hide (classic POM and the base mesh
// everywhere; prism POM where the API honours its conservative depth: llvmpipe tests a fragment that
// writes depth after the shader, so only the baselines gain there); then the BLEND ones back to
// front (glTF 2.0 section 3.9.4 leaves the order to the renderer). Per instance only: the
// triangles of one primitive are not sorted, and a blended primitive's prism hulls blend each
// visible hit once (the depth test keeps the nearest).
std::vector<uint32_t> drawOrder(const CookedScene& scene, const SceneResources& resources, const glm::mat4& viewProj)
{
    std::vector<uint32_t> order, blended;
    std::vector<float> depth(scene.instances.size(), 0.0f);
    for (uint32_t i = 0; i < scene.instances.size(); ++i) {
        const PrimitiveResources& p = resources.primitives[scene.instances[i].primitive];
        glm::vec4 clip = viewProj * glm::make_mat4(scene.instances[i].model) * glm::vec4(0.5f * (p.boxMin + p.boxMax), 1.0f);
        depth[i] = clip.w;
        (p.alphaMode == AlphaMode::Blend ? blended : order).push_back(i);
    }
    std::stable_sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) { return depth[a] < depth[b]; });
    std::stable_sort(blended.begin(), blended.end(), [&](uint32_t a, uint32_t b) { return depth[a] > depth[b]; });
    order.insert(order.end(), blended.begin(), blended.end());
    return order;
}

// A camera in the shell's box may be inside a prism, whose front faces then lie behind it: the
// prism hulls are drawn a second time by their back faces (the inside pass).
bool cameraInShellBox(const PrimitiveResources& p, const glm::mat4& model, const Camera& camera)
{
    glm::vec3 eye = glm::vec3(glm::inverse(model) * glm::vec4(glm::make_vec3(camera.eye), 1.0f));
    glm::vec3 pad = 1e-3f * (p.shellMax - p.shellMin);
    return glm::all(glm::greaterThanEqual(eye, p.shellMin - pad)) && glm::all(glm::lessThanEqual(eye, p.shellMax + pad));
}

// Whether an instance's prism pass is split for hidden-fragment culling: opaque and masked ones,
// with the variants that have culling counterparts (not the linear march, the hull view or a cost
// probe), drawn as the boundary hull's index list (the caller checks).
bool culled(const RenderSettings& s, BlendMode blend)
{
    return s.cullHiddenFragments && blend == BlendMode::Opaque && !s.showHull && !s.linearMarch && s.costProbe.empty();
}

// The prism variant's switches: `inside` the inside pass, `unindexed` a hull drawn 24 vertices a
// prism (not the boundary hull's index list; the inside pass always is).
std::string prismFeature(const RenderSettings& s, bool inside, bool unindexed)
{
    std::string feature = s.showHull ? "PPOM_USE_HULL_VIEW" : inside ? "PPOM_USE_INSIDE_PASS" : "";
    auto add = [&](const char* f) { feature += std::string(feature.empty() ? "" : "+") + f; };
    if (s.linearMarch && !s.showHull) add("PPOM_USE_LINEAR_MARCH");
    if (unindexed && !inside) add("PPOM_USE_HULL_UNINDEXED");
    return feature;
}

// The prism hulls (24 vertices a prism: 8 triangles, some collapsed) and, for a camera in the
// shell, their back faces; then the base triangles: every triangle for the baselines, those
// without a prism for prism POM. BLEND: "over", depth writes kept (prism POM may shade one pixel
// from two hull fragments that find the same hit, about 6 % of pixels, and only the depth test
// keeps the second from blending it twice; the cost: within one blended primitive, a nearer layer
// drawn first hides the layers behind it). doubleSided: base triangles from both sides (the shader
// flips the normal behind).
void planPasses(const PrimitiveResources& p, const glm::mat4& model, const Camera& camera, const RenderSettings& s,
                Draw& draw, FrameStats& counts)
{
    BlendMode blend = p.alphaMode == AlphaMode::Blend ? BlendMode::Over : BlendMode::Opaque;
    const Phase phase = blend == BlendMode::Over ? Phase::Blend : Phase::Main;
    bool prismPass = s.method == Method::Ppom && p.prismCount > 0;
    if (prismPass) {
        // The boundary hull: its faces that are not empty, indexed (DrawLists::hullIndices, the
        // inner side's too on an open shell). Every prism's hull: 24 vertices a prism.
        bool indexed = s.boundaryHull && !p.lists.hullIndices.empty();
        Pass pass{{"prism", prismFeature(s, false, !indexed), s.counters, s.costProbe}, CullMode::Back, blend, p.prismCount * 24, TriangleList::None};
        pass.phase = phase;
        if (indexed) {
            pass.vertexCount = uint32_t(p.lists.hullIndices.size());
            pass.hullIndexed = true;
        }
        if (culled(s, blend) && indexed) {
            // The same hull four times (RenderSettings::cullHiddenFragments, Phase).
            Pass depthOnly = pass, nearest = pass, behind = pass, behindShade = pass;
            depthOnly.variant.feature = "PPOM_USE_CULL_HULL_DEPTH", depthOnly.phase = Phase::HullDepth, depthOnly.colorWrites = false;
            // Hull faces that meet at an edge or lie on one another tie: the nearest-fragment test
            // takes both (the tolerance of 16 units: 2^-20 of depth in a 24-bit or float buffer near 1).
            depthOnly.depthBias = 16.0f;
            nearest.variant.feature = "PPOM_USE_CULL_NEAREST", nearest.phase = Phase::Nearest;
            nearest.depthTest = DepthTest::LessEqual, nearest.depthWrites = false;
            behind.variant.feature = "PPOM_USE_CULL_BEHIND", behind.phase = Phase::Behind;
            behind.depthWrites = false, behind.colorWrites = false;
            behindShade = behind;
            behindShade.phase = Phase::BehindShade, behindShade.depthTest = DepthTest::LessEqual, behindShade.colorWrites = true;
            draw.passes.insert(draw.passes.end(), {depthOnly, nearest, behind, behindShade});
        } else {
            draw.passes.push_back(pass);
        }
        counts.prismsDrawn += p.prismCount;
        counts.trianglesDrawn += pass.vertexCount / 3;
    }
    if (prismPass && !s.showHull && cameraInShellBox(p, model, camera)) {
        draw.passes.push_back({{"prism", prismFeature(s, true, true), s.counters, s.costProbe}, CullMode::Front, blend, p.prismCount * 24, TriangleList::None});
        draw.passes.back().phase = phase;
        counts.insidePasses += 1;
    }
    uint32_t count = prismPass ? p.flatCount : p.triangleCount;
    if (count > 0) {
        std::string feature = s.method == Method::Pom ? "PPOM_USE_CLASSIC_POM" : "";
        draw.passes.push_back({{"base", feature, s.counters, s.costProbe}, p.doubleSided ? CullMode::None : CullMode::Back, blend, count * 3,
                               prismPass ? TriangleList::Flat : TriangleList::All});
        draw.passes.back().phase = phase;
        counts.trianglesDrawn += count;
    }
}

// Hidden-fragment culling's resolve passes (Phase), one draw after the others: one triangle over
// the target, which writes the depth from the hit-depth buffer and the depth copies. Its frame
// block is the last draw's (the target's size); it reads nothing of a primitive.
void addResolvePasses(FramePlan& plan, bool counters)
{
    Draw resolve = plan.draws.back();
    resolve.heightMap = -1;
    resolve.passes.clear();
    const std::pair<Phase, const char*> steps[] = {{Phase::ResolveNearest, "PPOM_USE_RESOLVE_NEAREST"},
                                                   {Phase::LimitBehind, "PPOM_USE_RESOLVE_BEHIND_LIMIT"},
                                                   {Phase::ResolveWinners, "PPOM_USE_RESOLVE_WINNERS"},
                                                   {Phase::ResolveFinal, "PPOM_USE_RESOLVE_FINAL"}};
    for (const auto& [phase, feature] : steps) {
        Pass pass{{"resolve", feature, counters, ""}, CullMode::None, BlendMode::Opaque, 3, TriangleList::None};
        pass.phase = phase;
        pass.colorWrites = false;
        pass.depthTest = DepthTest::Always;
        resolve.passes.push_back(pass);
        plan.variants.push_back(pass.variant);
    }
    plan.draws.push_back(std::move(resolve));
}

}  // namespace

float projectedReliefPixels(const PrimitiveResources& p, const glm::mat4& model, const Camera& camera, int height)
{
    float scale = std::max({glm::length(glm::vec3(model[0])), glm::length(glm::vec3(model[1])), glm::length(glm::vec3(model[2]))});
    glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
    for (int corner = 0; corner < 8; ++corner) {
        glm::vec3 c((corner & 1) ? p.shellMax.x : p.shellMin.x, (corner & 2) ? p.shellMax.y : p.shellMin.y,
                    (corner & 4) ? p.shellMax.z : p.shellMin.z);
        glm::vec3 w = glm::vec3(model * glm::vec4(c, 1.0f));
        lo = glm::min(lo, w), hi = glm::max(hi, w);
    }
    glm::vec3 eye = glm::make_vec3(camera.eye);
    float distance = glm::length(glm::max(glm::max(lo - eye, eye - hi), glm::vec3(0.0f)));
    if (distance == 0.0f) return std::numeric_limits<float>::infinity();
    float focalPixels = float(height) / (2.0f * std::tan(glm::radians(camera.fovYDegrees) * 0.5f));
    return p.reliefExtent * scale * focalPixels / std::max(distance, camera.nearPlane);
}

namespace {

// The methods an instance is drawn with under the relief LOD (RenderSettings::reliefLod): `upper`
// in a share `upperShare` of the pixel blocks, `lower` in the rest (upperShare 1: upper alone).
struct LodChoice {
    Method upper, lower;
    float upperShare = 1.0f;
};

// Where `pixels` lies against threshold t and its fade band [t, t * (1 + band)): 0 below, 1 above,
// rising linearly in between.
float shareOver(float pixels, float threshold, float band)
{
    if (pixels >= threshold * (1.0f + band)) return 1.0f;
    if (pixels < threshold) return 0.0f;
    return band > 0.0f ? (pixels / threshold - 1.0f) / band : 1.0f;
}

LodChoice lodChoice(const PrimitiveResources& p, const glm::mat4& model, const Camera& camera, const RenderSettings& s, int height)
{
    if (!s.reliefLod || s.method == Method::Base || p.heightMap < 0 || p.prismCount == 0) return {s.method, s.method};
    float pixels = projectedReliefPixels(p, model, camera, height);
    float band = std::max(s.reliefLodFadeBand, 0.0f);
    // `upper` over `lower` in a share of the blocks; one method where the share is 0 or 1.
    auto fade = [](Method upper, Method lower, float share) {
        return share >= 1.0f ? LodChoice{upper, upper} : share <= 0.0f ? LodChoice{lower, lower} : LodChoice{upper, lower, share};
    };
    // Below prism POM's threshold: classic POM over the base mesh, by the lower band.
    LodChoice belowPrism = fade(Method::Pom, Method::Base, shareOver(pixels, s.reliefLodPomPixels, band));
    float prismShare = shareOver(pixels, s.reliefLodPrismPixels, band);
    if (s.method != Method::Ppom || prismShare <= 0.0f) return belowPrism;
    // In the upper band, prism POM over what the instance would be just below it (one method:
    // where the two bands overlap, the larger share of the lower one).
    return fade(Method::Ppom, belowPrism.upperShare >= 0.5f ? belowPrism.upper : belowPrism.lower, prismShare);
}

void countMethod(Method method, FrameStats& counts)
{
    (method == Method::Ppom ? counts.instancesPrism : method == Method::Pom ? counts.instancesPom : counts.instancesBase) += 1;
}

}  // namespace

FramePlan planFrame(const CookedScene& scene, const SceneResources& resources, const Camera& camera,
                    const DirectionalLight& light, const RenderSettings& settings, int width, int height, ClipDepth depth)
{
    FramePlan plan;
    plan.view = viewMatrix(camera);
    plan.projection = projectionMatrix(camera, float(width) / float(height), depth);
    glm::mat4 viewProj = plan.projection * plan.view;
    for (uint32_t i : drawOrder(scene, resources, viewProj)) {
        const Instance& instance = scene.instances[i];
        const PrimitiveResources& p = resources.primitives[instance.primitive];
        const Primitive& primitive = scene.primitives[instance.primitive];
        Draw draw;
        draw.instance = i;
        draw.primitive = instance.primitive;
        draw.heightMap = p.heightMap;
        HeightMapShape shape = p.heightMap >= 0 ? shapeOf(scene.heightMaps[size_t(p.heightMap)]) : HeightMapShape{};
        FrameInputs in;
        in.model = glm::make_mat4(instance.model);
        in.viewProj = viewProj;
        in.eye = glm::make_vec3(camera.eye);
        in.towardLight = glm::make_vec3(light.towardLight);
        in.material = primitive.material >= 0 ? &scene.materials[size_t(primitive.material)] : nullptr;
        in.map = p.heightMap >= 0 ? &shape : nullptr;
        in.targetHeight = height;
        in.targetWidth = width;
        in.innerHullPrisms = p.openShell ? p.prismCount : 0;
        in.hullIndexed = !p.lists.hullIndices.empty();
        LodChoice lod = lodChoice(p, in.model, camera, settings, height);
        countMethod(lod.upper, plan.counts);
        bool fading = lod.upperShare < 1.0f;
        plan.counts.instancesFading += fading ? 1 : 0;
        // A fade is two draws of the instance: the upper method in the blocks whose dither
        // threshold lies below its share, the lower one in the others (ppomLodDropped).
        for (int part = 0; part < (fading ? 2 : 1); ++part) {
            RenderSettings chosen = settings;
            chosen.method = part == 0 ? lod.upper : lod.lower;
            in.settings = &chosen;
            in.lodDropBelow = fading && part == 1 ? lod.upperShare : 0.0f;
            in.lodDropAbove = fading && part == 0 ? 1.0f - lod.upperShare : 0.0f;
            Draw d = draw;
            d.frame = makeFrameBlock(in);
            planPasses(p, in.model, camera, chosen, d, plan.counts);
            for (const Pass& pass : d.passes) {
                if (std::find(plan.variants.begin(), plan.variants.end(), pass.variant) == plan.variants.end())
                    plan.variants.push_back(pass.variant);
                plan.cullHiddenFragments = plan.cullHiddenFragments || pass.phase == Phase::HullDepth;
            }
            plan.draws.push_back(std::move(d));
        }
    }
    if (plan.cullHiddenFragments) addResolvePasses(plan, settings.counters);
    return plan;
}

}  // namespace ppom
