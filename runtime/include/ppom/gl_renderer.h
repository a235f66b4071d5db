// ppom/gl_renderer.h - the OpenGL 4.5 backend: uploads a CookedScene and draws it with prism POM,
// classic POM on the base mesh, or the plain base mesh.
//
// Needs a current OpenGL 4.5 core context on the calling thread for every call (create, render,
// destruction). Draws into the currently bound framebuffer; the caller owns the context.
#pragma once

#include <memory>
#include <string>

#include "runtime.h"

namespace ppom {

enum class Method { Ppom, Pom, Base };
enum class ShaderSource { Glsl, Hlsl };  // Hlsl: the HLSL entry points cross-compiled to GLSL

// The knobs, named like engines' POM nodes.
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
    ShaderSource shaders = ShaderSource::Glsl;
    bool showHull = false;        // debug (Ppom): draw the rasterized prism hulls flat, no ray casting
    bool counters = true;         // shader statistics (FrameStats' counted fields); off for timings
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
    uint64_t pipelineFragmentInvocations = 0;  // GL_FRAGMENT_SHADER_INVOCATIONS_ARB (0 on llvmpipe)
    uint64_t marchSteps = 0;           // height samples taken by the march, all fragments
    uint64_t shadedFragments = 0;      // fragments that hit the surface and were shaded
    uint64_t neighborHops = 0;         // prisms entered from a neighbour by the walk
    uint64_t prismsDrawn = 0;
    uint64_t trianglesDrawn = 0;       // base triangles (Pom/Base) or hull triangles (Ppom)
    uint64_t insidePasses = 0;         // primitives also drawn by their back faces (camera in the shell box)
    double gpuMilliseconds = 0.0;      // GL_TIME_ELAPSED (llvmpipe: does not cover its deferred rasterization)
    double wallMilliseconds = 0.0;     // CPU wall time of the draws up to glFinish: the figure for software GL
    double cpuMilliseconds = 0.0;      // CPU time of this process (all threads) over the same span: software
                                       // GL's work, steadier than wall time on a machine shared with other jobs
};

class GlRenderer {
public:
    // Uploads the scene. Returns null with `error` set when shaders fail to build or the context
    // lacks OpenGL 4.5.
    static std::unique_ptr<GlRenderer> create(const CookedScene& scene, std::string& error);
    virtual ~GlRenderer() = default;

    // Clears and draws the whole scene into the bound framebuffer of size width x height.
    // `stats` may be null. Returns false with `error` set if a shader variant fails to build.
    virtual bool render(const Camera& camera, const DirectionalLight& light, const RenderSettings& settings, int width,
                        int height, FrameStats* stats, std::string& error) = 0;
};

}  // namespace ppom
