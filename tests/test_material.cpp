// The glTF metallic-roughness material in the shader pack (issue 12 part 1), on the built-in
// textured sample (a brick wall whose maps are authored with its height map): each texture slot
// changes the image in the direction it should, MASK cuts, doubleSided draws back faces, and the
// normal map authored with the relief shades like the relief's own normal.
#include <glm/gtc/type_ptr.hpp>

#include <glm/gtc/matrix_transform.hpp>

#include "cpu_trace.h"
#include "render_util.h"

using namespace ppom;

namespace {

struct Stats {
    double r = 0, g = 0, b = 0, luma = 0, maxLuma = 0;
    size_t covered = 0;
};

Stats statsOf(const test::Image& image)
{
    Stats s;
    for (size_t i = 0; i + 3 < image.rgba.size(); i += 4) {
        if (image.rgba[i + 3] == 0) continue;
        double r = image.rgba[i], g = image.rgba[i + 1], b = image.rgba[i + 2], y = 0.2126 * r + 0.7152 * g + 0.0722 * b;
        s.r += r, s.g += g, s.b += b, s.luma += y;
        s.maxLuma = std::max(s.maxLuma, y);
        ++s.covered;
    }
    if (s.covered) s.r /= double(s.covered), s.g /= double(s.covered), s.b /= double(s.covered), s.luma /= double(s.covered);
    return s;
}

// Mean absolute difference per channel over pixels covered in both images, in 1/255 units.
double meanDifference(const test::Image& a, const test::Image& b)
{
    double sum = 0;
    size_t n = 0;
    for (size_t i = 0; i + 3 < a.rgba.size(); i += 4) {
        if (a.rgba[i + 3] == 0 || b.rgba[i + 3] == 0) continue;
        for (int c = 0; c < 3; ++c) sum += std::abs(int(a.rgba[i + size_t(c)]) - int(b.rgba[i + size_t(c)]));
        n += 3;
    }
    return n ? sum / double(n) : 0.0;
}

CookedScene wall() { return test::loadSample("textured.glb"); }

Camera wallCamera(const CookedScene& scene) { return test::sampleCamera(scene, 30, 40, 2.4f); }

// The image a texture slot samples (its first material's), editable in place.
Image& slotImage(CookedScene& scene, const TextureSlot& slot) { return scene.images[size_t(scene.textures[size_t(slot.texture)].image)]; }

test::Image renderWith(const CookedScene& scene, Method method, const Camera& camera, bool shadows = true)
{
    RenderSettings s;
    s.method = method;
    s.shadows = s.ambientOcclusion = shadows;
    return test::render(scene, camera, s, 160);
}

TEST(Material, TexturedSampleLoadsItsMapsAndStreams)
{
    CookedScene scene = wall();
    ASSERT_EQ(scene.materials.size(), 1u);
    const Material& m = scene.materials[0];
    EXPECT_GE(m.baseColorTexture.texture, 0);
    EXPECT_GE(m.metallicRoughnessTexture.texture, 0);
    EXPECT_GE(m.normalTexture.texture, 0);
    EXPECT_GE(m.occlusionTexture.texture, 0);
    for (const Image& image : scene.images) {
        EXPECT_EQ(image.width, 512u);
        EXPECT_EQ(image.rgba.size(), size_t(512) * 512 * 4);
    }
    ASSERT_EQ(scene.primitives.size(), 1u);
    ASSERT_GE(scene.primitives[0].texCoords.size(), 1u);
    EXPECT_EQ(scene.primitives[0].texCoords[0].size(), scene.primitives[0].vertexCount() * 2);
    EXPECT_EQ(scene.primitives[0].tangents.size(), scene.primitives[0].vertexCount() * 4);
}

// Base colour: the bricks' reds against the same wall in white.
TEST(Material, BaseColorTextureGivesTheBricksTheirHue)
{
    CookedScene textured = wall(), white = textured;
    white.materials[0].baseColorTexture.texture = -1;
    Camera camera = wallCamera(textured);
    for (Method method : {Method::Ppom, Method::Pom, Method::Base}) {
        Stats t = statsOf(renderWith(textured, method, camera)), w = statsOf(renderWith(white, method, camera));
        SCOPED_TRACE(int(method));
        ASSERT_GT(t.covered, 5000u);
        EXPECT_GT(t.r / t.g, 1.5) << "bricks are red";
        EXPECT_LT(std::abs(w.r / w.g - 1.0), 0.1) << "white stays grey";
        EXPECT_GT(t.r / t.b, 1.5 * w.r / w.b);
    }
}

// Emissive: the same light plus the emission, pixel by pixel never darker, on average brighter.
TEST(Material, EmissiveBrightens)
{
    CookedScene plain = wall(), glowing = plain;
    Material& m = glowing.materials[0];
    m.emissiveTexture = m.baseColorTexture;
    m.emissive[0] = m.emissive[1] = m.emissive[2] = 0.5f;
    Camera camera = wallCamera(plain);
    test::Image a = renderWith(plain, Method::Ppom, camera), b = renderWith(glowing, Method::Ppom, camera);
    size_t darker = 0;
    for (size_t i = 0; i + 3 < a.rgba.size(); i += 4)
        if (a.rgba[i + 3] && b.rgba[i + 3]) darker += b.rgba[i] + 1 < a.rgba[i];
    EXPECT_EQ(darker, 0u);
    EXPECT_GT(statsOf(b).r, statsOf(a).r + 20.0);
}

// Occlusion: the map darkens the ambient term (in the mortar most), so the wall is darker with it
// and nowhere brighter; with the direct light off (light from below) only the ambient is left.
TEST(Material, OcclusionDarkensTheAmbient)
{
    CookedScene with = wall(), without = with;
    without.materials[0].occlusionTexture.texture = -1;
    Camera camera = wallCamera(with);
    test::Image a = renderWith(with, Method::Ppom, camera), b = renderWith(without, Method::Ppom, camera);
    size_t brighter = 0;
    for (size_t i = 0; i + 3 < a.rgba.size(); i += 4)
        if (a.rgba[i + 3] && b.rgba[i + 3]) brighter += a.rgba[i] > b.rgba[i] + 1;
    EXPECT_EQ(brighter, 0u);
    EXPECT_LT(statsOf(a).luma, statsOf(b).luma - 1.0);
}

// Metallic (the ORM map's blue channel): a metal loses its diffuse term, so the wall lit away
// from the mirror direction goes darker; roughness (green): a glossy wall seen in the mirror
// direction of the light shows a brighter highlight than a rough one.
TEST(Material, MetallicAndRoughnessChangeTheHighlight)
{
    CookedScene dielectric = wall(), metal = dielectric, glossy = dielectric;
    const TextureSlot& slot = dielectric.materials[0].metallicRoughnessTexture;
    for (size_t i = 0; i < slotImage(metal, slot).rgba.size(); i += 4) {
        slotImage(metal, slot).rgba[i + 2] = 255;
        slotImage(glossy, slot).rgba[i + 1] = 70;  // roughness 0.27
    }
    Camera camera = wallCamera(dielectric);
    Stats d = statsOf(renderWith(dielectric, Method::Ppom, camera)), m = statsOf(renderWith(metal, Method::Ppom, camera));
    EXPECT_LT(m.luma, 0.8 * d.luma);
    // The camera at the light's mirror direction over the wall's centre.
    Camera mirror = camera;
    glm::vec3 l = glm::normalize(glm::vec3(0.4f, 0.8f, 0.45f)), centre = glm::make_vec3(camera.target);
    glm::vec3 eye = centre + 2.4f * glm::vec3(-l.x, l.y, -l.z);
    std::copy(&eye.x, &eye.x + 3, mirror.eye);
    Stats rough = statsOf(renderWith(dielectric, Method::Ppom, mirror, false)), shiny = statsOf(renderWith(glossy, Method::Ppom, mirror, false));
    EXPECT_GT(shiny.maxLuma, rough.maxLuma + 20.0);
}

// The normal map authored with the height map shades like the height field's own normal (in the
// frame of TANGENT, and in the per-triangle frame from the UVs without it), while
// the same map with its slopes negated (x and y flipped: grooves turned into ridges) shades
// differently. They agree to a few levels, not exactly: the map is 8-bit and mipmapped (filtered
// where minified), the height normal is central differences at level 0. Measured at 160 px:
// 3.1/255 (prism POM) and 2.2/255 (base mesh) against 15.8 and 9.5 for the negated map.
TEST(Material, NormalMapAuthoredWithTheReliefMatchesTheHeightNormal)
{
    CookedScene mapped = wall(), fromHeight = mapped, flipped = mapped, untangented = mapped;
    untangented.primitives[0].tangents.clear();
    fromHeight.materials[0].normalTexture.texture = -1;
    Image& map = slotImage(flipped, flipped.materials[0].normalTexture);
    for (size_t i = 0; i < map.rgba.size(); i += 4) map.rgba[i] = uint8_t(255 - map.rgba[i]), map.rgba[i + 1] = uint8_t(255 - map.rgba[i + 1]);
    Camera camera = wallCamera(mapped);
    for (Method method : {Method::Ppom, Method::Base}) {
        test::Image a = renderWith(mapped, method, camera), b = renderWith(fromHeight, method, camera),
                    c = renderWith(flipped, method, camera), d = renderWith(untangented, method, camera);
        double same = meanDifference(a, b), changed = meanDifference(c, b), frames = meanDifference(a, d);
        std::printf("method %d: normal map vs height normal %.2f/255, flipped map %.2f/255, TANGENT vs UV frame %.2f/255\n",
                    int(method), same, changed, frames);
        EXPECT_LT(same, 5.0);
        EXPECT_GT(changed, 2.5 * same);
        EXPECT_LT(frames, 0.5) << "the plane's TANGENT is its UV frame";
    }
}

// MASK: the base colour's alpha 0 on the left half of the image cuts that half away, in every
// method; OPAQUE with the same image draws all of it.
TEST(Material, MaskDiscardsWhereAlphaIsBelowTheCutoff)
{
    CookedScene opaque = wall();
    Image& color = slotImage(opaque, opaque.materials[0].baseColorTexture);
    for (uint32_t y = 0; y < color.height; ++y)
        for (uint32_t x = 0; x < color.width / 2; ++x) color.rgba[(size_t(y) * color.width + x) * 4 + 3] = 0;
    CookedScene masked = opaque;
    masked.materials[0].alphaMode = AlphaMode::Mask;
    Camera camera = test::sampleCamera(opaque, 0, 60, 2.4f);
    for (Method method : {Method::Ppom, Method::Pom, Method::Base}) {
        size_t full = renderWith(opaque, method, camera).coverage(), cut = renderWith(masked, method, camera).coverage();
        SCOPED_TRACE(int(method));
        EXPECT_GT(cut, full * 3 / 10);
        EXPECT_LT(cut, full * 7 / 10);
    }
}

// doubleSided: the wall's base triangles seen from below are culled, unless double-sided.
TEST(Material, DoubleSidedDrawsBackFacesOfTheBaseMesh)
{
    CookedScene single = wall(), both = single;
    both.materials[0].doubleSided = true;
    Camera below = test::sampleCamera(single, 20, -50, 2.4f);
    EXPECT_EQ(renderWith(single, Method::Base, below).coverage(), 0u);
    test::Image b = renderWith(both, Method::Base, below);
    EXPECT_GT(b.coverage(), 5000u);
    EXPECT_GT(statsOf(b).luma, 5.0) << "lit by the ambient at least, with the flipped normal";
}

}  // namespace

namespace {

// The HLSL entry points (cross-compiled through SPIR-V) shade the textured material as the GLSL
// ones do: same tolerance as Render.HlslPathMatchesGlsl.
TEST(Material, HlslPathMatchesGlslOnTheTexturedSample)
{
    CookedScene scene = wall();
    test::expectHlslMatchesGlsl(scene, wallCamera(scene), 160);
}

// BLEND: a half-transparent wall lets the clear colour through (alpha below 1, colour about half)
// and is drawn after the opaque primitives.
TEST(Material, BlendIsDrawnTranslucent)
{
    CookedScene opaque = wall(), blended = opaque;
    blended.materials[0].alphaMode = AlphaMode::Blend;
    blended.materials[0].baseColor[3] = 0.5f;
    Camera camera = wallCamera(opaque);
    test::Image a = renderWith(opaque, Method::Ppom, camera), b = renderWith(blended, Method::Ppom, camera);
    EXPECT_EQ(a.coverage(), b.coverage());
    double alpha = 0;
    for (size_t i = 3; i < b.rgba.size(); i += 4) alpha += b.rgba[i] ? b.rgba[i] : 0;
    alpha /= double(b.coverage());
    EXPECT_NEAR(alpha, 0.5 * 255, 2.0);  // 0.5 over the clear alpha 0: each pixel blended once
    Stats sa = statsOf(a), sb = statsOf(b);
    EXPECT_NEAR(sb.luma / sa.luma, 0.5, 0.05);
}

}  // namespace

namespace {

// The C++ frame layer shades the material as the GPU does (ppom_cpu.h samples the maps bilinearly
// at level 0): the base mesh rendered at about one texel per pixel (so the GPU's mip level is
// about 0 too) against ppomBaseFragment run on the CPU at the same pixels' points.
TEST(Material, CppFrameLayerShadesLikeTheGpu)
{
    CookedScene scene = wall();
    Camera camera = test::sampleCamera(scene, 0, 70, 1.6f);
    RenderSettings s;
    s.method = Method::Base;
    const int size = 384;
    test::Image gpu = test::render(scene, camera, s, size);
    const Primitive& p = scene.primitives[0];
    test::bindPrimitive(scene, p, s, glm::make_vec3(camera.eye));
    core::ppomFrame.lightObj = glm::vec4(glm::normalize(glm::make_vec3(DirectionalLight{}.towardLight)), 0.0f);  // identity model
    glm::mat4 view = glm::lookAt(glm::make_vec3(camera.eye), glm::make_vec3(camera.target), glm::make_vec3(camera.up));
    glm::mat4 proj = glm::perspective(glm::radians(camera.fovYDegrees), 1.0f, camera.nearPlane, camera.farPlane);
    glm::mat4 inverse = glm::inverse(proj * view);
    std::vector<int> differences;
    for (int y = 8; y < size; y += 23)
        for (int x = 8; x < size; x += 23) {
            if (!gpu.covered(x, y)) continue;
            glm::vec2 ndc((float(x) + 0.5f) / float(size) * 2.0f - 1.0f, 1.0f - (float(y) + 0.5f) / float(size) * 2.0f);
            glm::vec4 a = inverse * glm::vec4(ndc, -1.0f, 1.0f), b = inverse * glm::vec4(ndc, 1.0f, 1.0f);
            glm::vec3 o = glm::vec3(a) / a.w, d = glm::vec3(b) / b.w - o;
            glm::vec3 point = o - d * (o.y / d.y);  // the wall lies in y = 0
            for (uint32_t t = 0; t < p.triangleCount(); ++t) {
                glm::vec3 v0 = glm::make_vec3(&p.positions[p.indices[t * 3] * 3]), v1 = glm::make_vec3(&p.positions[p.indices[t * 3 + 1] * 3]),
                          v2 = glm::make_vec3(&p.positions[p.indices[t * 3 + 2] * 3]);
                float area = glm::cross(v1 - v0, v2 - v0).y;
                glm::vec3 bary(glm::cross(v1 - point, v2 - point).y / area, glm::cross(v2 - point, v0 - point).y / area, 0.0f);
                bary.z = 1.0f - bary.x - bary.y;
                if (bary.x < 0 || bary.y < 0 || bary.z < 0) continue;
                core::PpomFragment f = core::ppomBaseFragment(point, t, bary, glm::vec4(float(x) + 0.5f, float(size - y) - 0.5f, 0.5f, 1.0f));
                const uint8_t* g = &gpu.rgba[(size_t(y) * size + size_t(x)) * 4];
                int worst = 0;
                for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(int(g[c]) - int(std::lround(std::clamp(f.color[c], 0.0f, 1.0f) * 255.0f))));
                differences.push_back(worst);
                break;
            }
        }
    ASSERT_GT(differences.size(), 100u);
    std::sort(differences.begin(), differences.end());
    int median = differences[differences.size() / 2], p90 = differences[differences.size() * 9 / 10];
    std::printf("CPU vs GPU at %zu pixels: median %d/255, 90th percentile %d/255, worst %d/255\n", differences.size(), median, p90,
                differences.back());
    // Measured: median 0, 90th percentile 1, worst 6 (a brick edge, where GPU and CPU round the
    // texel position differently).
    EXPECT_LE(median, 1);
    EXPECT_LE(p90, 3);
}

}  // namespace
