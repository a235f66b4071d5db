// ppom/render.h - what every backend shares, with no graphics API in it: the method and its
// settings (named like engines' POM nodes), the camera, the light, the shader language, the
// clip-depth convention of the target API and the counters of one frame. The draw plan that
// turns these into passes is ppom/render_plan.h; the backends are ppom/gl_renderer.h (OpenGL 4.5)
// and ppom/vk_renderer.h (Vulkan 1.2).
#pragma once

#include <cstdint>
#include <string>

namespace ppom {

enum class Method { Ppom, Pom, Base };

// The language of the shader entry points a backend runs. Each backend compiles it its own way:
// GL compiles GLSL itself and runs HLSL as the GLSL that SPIRV-Cross makes of its SPIR-V; Vulkan
// runs SPIR-V that glslang built at build time from either language (HLSL straight to SPIR-V, as
// engines consume it).
enum class ShaderLanguage { Glsl, Hlsl };

// Where clip-space depth maps to window depth: OpenGL's z/w in -1..1, or Vulkan's and Direct3D's
// z/w in 0..1. The projection and the depth the prism fragment writes follow it (PPOM_API_* in
// shaders/core/ppom_lang.h).
enum class ClipDepth { MinusOneToOne, ZeroToOne };

struct RenderSettings {
    Method method = Method::Ppom;
    int minSteps = 8;
    int maxSteps = 64;
    int refinementSteps = 5;
    float stepsPerTexel = 1.0f;   // march samples per texel of the ray's footprint
    float fadeDistance = 0.0f;    // world units; relief fades out approaching it; 0: never
    bool shadows = false;
    bool ambientOcclusion = false;
    int aoDirections = 4;         // 4 static-looking or 8, rotated per pixel
    int horizonSamples = 6;       // max-mip samples per horizon (2^k texels, level k)
    float shadowSoftness = 0.1f;  // penumbra, radians
    // Per pixel: only the shell's outer boundary is rasterized (every prism's top cap, the exposed
    // strips of shared slabs, whole slabs over boundary edges), and a fragment's ray walks from
    // prism to prism through the shared slabs, front to back, up to neighborTraversal prisms, until
    // its first hit. false: every prism rasterizes its whole hull (the first version; a pixel is then
    // shaded once per prism it crosses), walking only if neighborTraversal > 0.
    bool boundaryHull = true;
    // The first hit along a ray's segment: exact by default (max-mip traversal and ray/bilinear-
    // patch intersection in each texel cell: nothing the segment crosses is missed; the step
    // settings above do not apply), or the linear march (minSteps..maxSteps samples from the texel
    // footprint, secant refinement), which can step over features narrower than a step. Each is its
    // own shader variant (PPOM_USE_LINEAR_MARCH).
    bool linearMarch = false;
    int neighborTraversal = 64;   // hop cap of the walk (a safety cap: FrameStats::neighborHops counts hops)
    ShaderLanguage shaders = ShaderLanguage::Glsl;
    bool showHull = false;        // debug (Ppom): draw the rasterized prism hulls flat, no ray casting
    bool counters = true;         // shader statistics (FrameStats' counted fields); off for timings
    // Hidden-fragment culling, for rasterizers that test a depth-writing fragment only after it ran
    // (llvmpipe; WebGL 2, which has no conservative depth): the frame draws the prism hulls' depth
    // first, traces each pixel's nearest hull fragment, then only the hull fragments in front of
    // what that drew (Pass::phase). The same image, on OpenGL and Vulkan.
    bool cullHiddenFragments = false;
    // Relief only where the screen can show it: each frame the plan projects every displaced
    // instance's relief (PrimitiveResources::reliefExtent, scaled by its transform) to pixels at
    // the instance's nearest point and draws it with `method` from reliefLodPrismPixels up, with
    // classic POM from reliefLodPomPixels up, and as the base mesh (with the height map's shading
    // normal) below. Never raises the method: Pom drops to Base only, Base stays. Off: every
    // instance with `method`. FrameStats::instancesPrism/Pom/Base count the choice.
    // The switch does not pop: over each threshold t, in [t, t * (1 + reliefLodFadeBand)), the
    // instance is drawn by both methods, each in its share of 4x4-pixel blocks (a dither that
    // moves from all-lower at t to all-higher at the band's top); FrameStats::instancesFading
    // counts those. 0: a hard switch. The prism threshold's default is where the many-object
    // scene (bench/many_objects.cpp) keeps PSNR >= 40 dB against all prism POM: 44.1 dB at 0.25 px,
    // 40.0 at 0.3, 33.5 at 0.5 (docs/speed-vs-error.md).
    bool reliefLod = true;
    float reliefLodPrismPixels = 0.25f;
    float reliefLodPomPixels = 0.1f;
    float reliefLodFadeBand = 1.0f;
    // Measurement only (bench/cost_breakdown.cpp): one PPOM_COST_* switch compiled into every
    // program, which takes one stage out of the frame (shaders/frame/ppom_fragment.h lists them).
    // OpenGL with GLSL only; the other backends and HLSL refuse it. Empty: none.
    std::string costProbe;
};

struct Camera {
    float eye[3] = {0, 0, 3};
    float target[3] = {0, 0, 0};
    float up[3] = {0, 1, 0};
    float fovYDegrees = 40.0f;
    float nearPlane = 0.05f;
    float farPlane = 50.0f;
};

struct DirectionalLight {
    float towardLight[3] = {0.4f, 0.8f, 0.45f};  // world space; normalised by the renderer
};

// Deterministic counters of one frame.
struct FrameStats {
    // Counted by the shaders where RenderSettings::counters is on, else 0.
    uint64_t fragmentInvocations = 0;  // fragment shader invocations
    uint64_t pipelineFragmentInvocations = 0;  // the API's pipeline statistics query (0 where the driver has none)
    uint64_t marchSteps = 0;           // height samples taken by the march, all fragments
    uint64_t shadedFragments = 0;      // fragments that hit the surface and were shaded
    uint64_t neighborHops = 0;         // prisms entered from a neighbour by the walk
    uint64_t cellTests = 0;            // the exact hit's max-mip cell tests (one bound read each)
    uint64_t patchSolves = 0;          // and its ray / bilinear patch intersections
    // Counted by the draw plan.
    uint64_t prismsDrawn = 0;
    uint64_t trianglesDrawn = 0;       // base triangles (Pom/Base) or hull triangles (Ppom)
    uint64_t insidePasses = 0;         // primitives also drawn by their back faces (camera in the shell box)
    uint64_t instancesPrism = 0, instancesPom = 0, instancesBase = 0;  // instances per method after the relief LOD (the higher one in a fade)
    uint64_t instancesFading = 0;      // of those, instances in a fade band: drawn by two methods
    double gpuMilliseconds = 0.0;      // the API's timer query (llvmpipe: does not cover its deferred rasterization)
    double wallMilliseconds = 0.0;     // CPU wall time of the draws up to the finish: the figure for software drivers
    double cpuMilliseconds = 0.0;      // CPU time of this process (all threads) over the same span: a software
                                       // driver's work, steadier than wall time on a machine shared with other jobs
};

}  // namespace ppom
