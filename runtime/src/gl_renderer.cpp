// gl_renderer.cpp - the OpenGL 4.5 backend over the draw plan (ppom/render_plan.h): storage
// buffers for vertex pulling, the height map as one R16 texture whose mip levels are the max-mip
// chain, one program per variant and shader language. Every decision is the plan's; this file
// only spells it in GL.
#include <ppom/gl_renderer.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <ctime>
#include <limits>
#include <algorithm>
#include <map>
#include <vector>

#include <epoxy/gl.h>

#include <ppom/format.h>
#include <ppom_bindings.h>
#include <ppom_resources.h>

#include <ppom/render_plan.h>
#include "shader_sources.h"

namespace ppom {
namespace {

// The frame block as the shaders declare it (shaders/frame/ppom_resources.h): only mat4 and
// 16-byte vectors, so the C++ struct is the std140 image.
using FrameBlock = core::PpomFrame;
static_assert(sizeof(FrameBlock) == 2 * 64 + 11 * 16, "PpomFrame must stay std140-compatible");
static_assert(sizeof(core::PpomMaterial) == 16 * 16, "PpomMaterial must stay std140-compatible (16-byte members only)");

// CPU time of every thread of this process: a software GL's rendering threads included.
double processCpuMilliseconds()
{
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return 1e3 * double(t.tv_sec) + 1e-6 * double(t.tv_nsec);
}

GLuint makeBuffer(const void* data, size_t bytes)
{
    GLuint buffer = 0;
    glCreateBuffers(1, &buffer);
    // Zero-sized storage is not allowed; a 16-byte placeholder keeps every binding valid.
    static const uint32_t zeros[4] = {0, 0, 0, 0};
    glNamedBufferStorage(buffer, GLsizeiptr(bytes ? bytes : sizeof zeros), bytes ? data : zeros,
                         GL_DYNAMIC_STORAGE_BIT);
    return buffer;
}

template <typename T>
GLuint makeBuffer(const std::vector<T>& v)
{
    return makeBuffer(v.data(), v.size() * sizeof(T));
}

// A primitive's buffers in PrimitiveBuffer order, and its material block.
struct GpuPrimitive {
    GLuint buffers[kPrimitiveBufferCount] = {};
    GLuint materialBlock = 0;
    GLuint hullIndices = 0;  // element buffer: DrawLists::hullIndices
};

GLenum glWrap(Wrap w)
{
    return w == Wrap::Clamp ? GL_CLAMP_TO_EDGE : w == Wrap::Mirror ? GL_MIRRORED_REPEAT : GL_REPEAT;
}

GLint glMinFilter(const SamplerState& s)
{
    bool linear = s.minFilter == Filter::Linear;
    switch (s.mipFilter) {
    case MipFilter::None: return linear ? GL_LINEAR : GL_NEAREST;
    case MipFilter::Nearest: return linear ? GL_LINEAR_MIPMAP_NEAREST : GL_NEAREST_MIPMAP_NEAREST;
    case MipFilter::Linear: break;
    }
    return linear ? GL_LINEAR_MIPMAP_LINEAR : GL_NEAREST_MIPMAP_LINEAR;
}

void applySampler(GLuint texture, const SamplerState& s)
{
    glTextureParameteri(texture, GL_TEXTURE_MIN_FILTER, glMinFilter(s));
    glTextureParameteri(texture, GL_TEXTURE_MAG_FILTER, s.magFilter == Filter::Linear ? GL_LINEAR : GL_NEAREST);
    glTextureParameteri(texture, GL_TEXTURE_WRAP_S, GLint(glWrap(s.wrapS)));
    glTextureParameteri(texture, GL_TEXTURE_WRAP_T, GLint(glWrap(s.wrapT)));
}

// The height map as one R16 texture whose mip levels are the max-mip chain. Level 0 is sampled
// bilinearly (textureLod 0 takes the magnification filter); levels >= 1 are read from the MAX_MIP
// buffer by the exact hit and by textureLod with nearest mip selection by the horizon sampling.
GLuint uploadHeightMap(const HeightMap& map, const SamplerState& sampler)
{
    HeightMapShape shape = shapeOf(map);
    GLuint texture = 0;
    glCreateTextures(GL_TEXTURE_2D, 1, &texture);
    glTextureStorage2D(texture, shape.levels, GL_R16, shape.width, shape.height);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 2);
    for (int k = 0; k < shape.levels; ++k)
        glTextureSubImage2D(texture, k, 0, 0, GLsizei(map.levels[size_t(k)].width), GLsizei(map.levels[size_t(k)].height),
                            GL_RED, GL_UNSIGNED_SHORT, map.levels[size_t(k)].texels.data());
    applySampler(texture, sampler);
    glTextureParameteri(texture, GL_TEXTURE_MAX_LEVEL, shape.levels - 1);
    return texture;
}

// A material image as a mipmapped RGBA8 (or sRGB8_ALPHA8) texture with its sampler.
GLuint uploadMaterialTexture(const Image& image, const MaterialTexture& t)
{
    GLuint texture = 0;
    glCreateTextures(GL_TEXTURE_2D, 1, &texture);
    GLsizei levels = 1;
    for (uint32_t size = std::max(image.width, image.height); size > 1; size /= 2) ++levels;
    glTextureStorage2D(texture, levels, t.srgb ? GL_SRGB8_ALPHA8 : GL_RGBA8, GLsizei(image.width), GLsizei(image.height));
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glTextureSubImage2D(texture, 0, 0, 0, GLsizei(image.width), GLsizei(image.height), GL_RGBA, GL_UNSIGNED_BYTE, image.rgba.data());
    glGenerateTextureMipmap(texture);
    applySampler(texture, t.sampler);
    return texture;
}

GLuint makeSinglePixelTexture(GLenum format, GLenum channels, GLenum type, const void* pixel)
{
    GLuint texture = 0;
    glCreateTextures(GL_TEXTURE_2D, 1, &texture);
    glTextureStorage2D(texture, 1, format, 1, 1);
    glTextureSubImage2D(texture, 0, 0, 0, 1, 1, channels, type, pixel);
    return texture;
}

GLuint compileStage(GLenum stage, const ResolvedShader& source, std::string& error)
{
    GLuint shader = glCreateShader(stage);
    const char* text = source.text.c_str();
    glShaderSource(shader, 1, &text, nullptr);
    glCompileShader(shader);
    GLint ok = 0;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[4096] = {};
        glGetShaderInfoLog(shader, sizeof log, nullptr, log);
        error = "shader compile failed: " + describeShaderLog(log, source);
        glDeleteShader(shader);
        return 0;
    }
    return shader;
}

GLuint linkProgram(const ResolvedShader& vertex, const ResolvedShader& fragment, std::string& error)
{
    GLuint vs = compileStage(GL_VERTEX_SHADER, vertex, error);
    if (!vs) return 0;
    GLuint fs = compileStage(GL_FRAGMENT_SHADER, fragment, error);
    if (!fs) {
        glDeleteShader(vs);
        return 0;
    }
    GLuint program = glCreateProgram();
    glAttachShader(program, vs);
    glAttachShader(program, fs);
    glLinkProgram(program);
    glDeleteShader(vs);
    glDeleteShader(fs);
    GLint ok = 0;
    glGetProgramiv(program, GL_LINK_STATUS, &ok);
    if (!ok) {
        char log[4096] = {};
        glGetProgramInfoLog(program, sizeof log, nullptr, log);
        error = std::string("program link failed: ") + log;
        glDeleteProgram(program);
        return 0;
    }
    return program;
}

// The GL binding point of each PrimitiveBuffer (ppom_bindings.h); the triangle lists bind per pass.
constexpr GLuint kPrimitiveBufferBinding[kPrimitiveBufferCount] = {
    PPOM_GL_POSITIONS, PPOM_GL_EXTRUSION, PPOM_GL_UVS,       PPOM_GL_INDICES,          PPOM_GL_PRISMS,       PPOM_GL_BOUNDS,
    PPOM_GL_DIAGONALS, PPOM_GL_NEIGHBORS, PPOM_GL_MATERIAL_STREAMS, PPOM_GL_TRIANGLE_LIST, PPOM_GL_TRIANGLE_LIST};
constexpr GLuint kMaterialMapUnit[PPOM_MATERIAL_SLOTS] = {PPOM_GL_BASE_COLOR_MAP, PPOM_GL_METALLIC_ROUGHNESS_MAP,
                                                          PPOM_GL_NORMAL_MAP, PPOM_GL_OCCLUSION_MAP, PPOM_GL_EMISSIVE_MAP};

class GlRendererImpl final : public GlRenderer {
public:
    explicit GlRendererImpl(const CookedScene& scene) : scene_(scene), resources_(prepareScene(scene)) {}

    bool init(std::string& error)
    {
        // Direct state access, storage buffers and the rest are called unconditionally: 4.5 itself,
        // not a 4.3 context with the storage-buffer extension.
        if (epoxy_gl_version() < 45) {
            error = "OpenGL 4.5 is required (this context: " + std::to_string(epoxy_gl_version() / 10) + "." +
                    std::to_string(epoxy_gl_version() % 10) + ")";
            return false;
        }
        for (size_t k = 0; k < scene_.heightMaps.size(); ++k) {
            heightMaps_.push_back(uploadHeightMap(scene_.heightMaps[k], resources_.heightMapSamplers[k]));
            maxMips_.push_back(makeBuffer(resources_.maxMip[k]));
        }
        static const uint16_t zero = 0;
        flatTexture_ = makeSinglePixelTexture(GL_R16, GL_RED, GL_UNSIGNED_SHORT, &zero);
        flatMaxMip_ = makeBuffer(resources_.flatMaxMip);
        static const uint8_t white[4] = {255, 255, 255, 255};
        whiteTexture_ = makeSinglePixelTexture(GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE, white);
        for (const MaterialTexture& t : resources_.textures)
            materialTextures_.push_back(uploadMaterialTexture(scene_.images[size_t(t.image)], t));
        for (const PrimitiveResources& p : resources_.primitives) {
            GpuPrimitive g;
            for (int b = 0; b < kPrimitiveBufferCount; ++b) g.buffers[b] = makeBuffer(p.buffers[b].data, p.buffers[b].size);
            g.materialBlock = makeBuffer(&p.materialBlock, sizeof p.materialBlock);
            g.hullIndices = makeBuffer(p.lists.hullIndices);
            primitives_.push_back(g);
        }
        glCreateBuffers(1, &frame_);
        glNamedBufferStorage(frame_, sizeof(FrameBlock), nullptr, GL_DYNAMIC_STORAGE_BIT);
        const uint32_t zeros[PPOM_COUNTER_SLOTS] = {};
        counters_ = makeBuffer(zeros, sizeof zeros);
        glCreateVertexArrays(1, &vao_);
        glCreateQueries(GL_FRAGMENT_SHADER_INVOCATIONS_ARB, 1, &fragmentQuery_);
        glCreateQueries(GL_TIME_ELAPSED, 1, &timeQuery_);
        return true;
    }

    ~GlRendererImpl() override
    {
        for (auto& [key, program] : programs_) glDeleteProgram(program);
        for (GpuPrimitive& p : primitives_) {
            glDeleteBuffers(kPrimitiveBufferCount, p.buffers);
            glDeleteBuffers(1, &p.materialBlock);
            glDeleteBuffers(1, &p.hullIndices);
        }
        glDeleteTextures(GLsizei(heightMaps_.size()), heightMaps_.data());
        glDeleteBuffers(GLsizei(maxMips_.size()), maxMips_.data());
        glDeleteTextures(GLsizei(materialTextures_.size()), materialTextures_.data());
        glDeleteBuffers(1, &flatMaxMip_);
        glDeleteTextures(1, &flatTexture_);
        glDeleteTextures(1, &whiteTexture_);
        glDeleteTextures(1, &nearestHullDepth_);  // (0 is ignored)
        glDeleteTextures(1, &firstPassDepth_);
        glDeleteBuffers(1, &hitDepth_);
        glDeleteBuffers(1, &frame_);
        glDeleteBuffers(1, &counters_);
        glDeleteVertexArrays(1, &vao_);
        glDeleteQueries(1, &fragmentQuery_);
        glDeleteQueries(1, &timeQuery_);
    }

    bool render(const Camera& camera, const DirectionalLight& light, const RenderSettings& settings, int width, int height,
                FrameStats* stats, std::string& error) override
    {
        RenderSettings planned = settings;
        // Culling copies the depth buffer into textures: not from a multisampled framebuffer.
        GLint sampleBuffers = 0;
        glGetIntegerv(GL_SAMPLE_BUFFERS, &sampleBuffers);
        planned.cullHiddenFragments = settings.cullHiddenFragments && sampleBuffers == 0;
        FramePlan plan = planFrame(scene_, resources_, camera, light, planned, width, height, ClipDepth::MinusOneToOne);
        for (const ShaderVariant& v : plan.variants)
            if (!program(v, settings.shaders, error)) return false;
        beginFrame(width, height);
        FrameStats frame = plan.counts;
        glFinish();
        auto start = std::chrono::steady_clock::now();
        double cpuStart = processCpuMilliseconds();
        glBeginQuery(GL_FRAGMENT_SHADER_INVOCATIONS_ARB, fragmentQuery_);
        glBeginQuery(GL_TIME_ELAPSED, timeQuery_);
        if (plan.cullHiddenFragments) beginCulling(width, height);
        for (Phase phase : kPhases) {
            drawPhase(plan, phase, settings.shaders);
            if (!plan.cullHiddenFragments) continue;
            // The depth copies the culling phases read (render_plan.h Phase), and the hit-depth
            // buffer's atomics made visible to the passes after.
            if (phase == Phase::HullDepth) {
                glCopyTextureSubImage2D(nearestHullDepth_, 0, 0, 0, 0, 0, width, height);
                glBindTextureUnit(PPOM_GL_NEAREST_HULL_DEPTH, nearestHullDepth_);
            } else if (phase == Phase::Main) {
                glCopyTextureSubImage2D(firstPassDepth_, 0, 0, 0, 0, 0, width, height);
                glBindTextureUnit(PPOM_GL_FIRST_PASS_DEPTH, firstPassDepth_);
            }
            glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
        }
        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
        glDepthFunc(GL_LESS);
        glDepthMask(GL_TRUE);
        glDisable(GL_POLYGON_OFFSET_FILL);
        glDisable(GL_BLEND);
        glCullFace(GL_BACK);
        glEnable(GL_CULL_FACE);
        glEndQuery(GL_TIME_ELAPSED);
        glEndQuery(GL_FRAGMENT_SHADER_INVOCATIONS_ARB);
        glFinish();
        frame.wallMilliseconds = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
        frame.cpuMilliseconds = processCpuMilliseconds() - cpuStart;
        readCounters(frame);
        if (stats) *stats = frame;
        glUseProgram(0);
        glBindVertexArray(0);
        return true;
    }

private:
    void beginFrame(int width, int height)
    {
        glViewport(0, 0, width, height);
        glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
        glClearDepth(1.0);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(GL_LESS);
        glDepthMask(GL_TRUE);
        glFrontFace(GL_CCW);
        glBindVertexArray(vao_);
        const uint32_t zeros[PPOM_COUNTER_SLOTS] = {};
        glNamedBufferSubData(counters_, 0, sizeof zeros, zeros);
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, PPOM_GL_COUNTERS, counters_);
        glBindBufferBase(GL_UNIFORM_BUFFER, PPOM_GL_FRAME, frame_);
    }

    // Set 0 (frame block, height map, its max-mip buffer) and set 1 (the primitive's) of a draw.
    void bindDraw(const Draw& draw)
    {
        glNamedBufferSubData(frame_, 0, sizeof draw.frame, &draw.frame);
        bool relief = draw.heightMap >= 0;
        glBindTextureUnit(PPOM_GL_HEIGHT_MAP, relief ? heightMaps_[size_t(draw.heightMap)] : flatTexture_);
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, PPOM_GL_MAX_MIP, relief ? maxMips_[size_t(draw.heightMap)] : flatMaxMip_);
        const GpuPrimitive& g = primitives_[draw.primitive];
        const PrimitiveResources& p = resources_.primitives[draw.primitive];
        for (int b = 0; b < int(PrimitiveBuffer::AllTriangles); ++b)
            glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kPrimitiveBufferBinding[b], g.buffers[b]);
        glBindBufferBase(GL_UNIFORM_BUFFER, PPOM_GL_MATERIAL, g.materialBlock);
        for (int k = 0; k < PPOM_MATERIAL_SLOTS; ++k)
            glBindTextureUnit(kMaterialMapUnit[k], p.maps[k] >= 0 ? materialTextures_[size_t(p.maps[k])] : whiteTexture_);
    }

    // The passes of one phase, draw by draw (each draw's resources bound once per phase).
    void drawPhase(const FramePlan& plan, Phase phase, ShaderLanguage language)
    {
        for (const Draw& draw : plan.draws) {
            bool any = false;
            for (const Pass& pass : draw.passes) any = any || pass.phase == phase;
            if (!any) continue;
            bindDraw(draw);
            for (const Pass& pass : draw.passes)
                if (pass.phase == phase) drawPass(draw, pass, language);
        }
    }

    // Hidden-fragment culling's targets at the target's size (the two depth textures: 32-bit float
    // depth, read texel by texel; the hit-depth buffer), the buffer filled with 1.0f.
    void beginCulling(int width, int height)
    {
        cullTargets(width, height);
        const uint32_t far = 0x3F800000u, zero = 0;  // 1.0f; no hull fragments
        const GLsizeiptr half = GLsizeiptr(width) * height * 4;
        glClearNamedBufferSubData(hitDepth_, GL_R32UI, 0, half, GL_RED_INTEGER, GL_UNSIGNED_INT, &far);
        glClearNamedBufferSubData(hitDepth_, GL_R32UI, half, half, GL_RED_INTEGER, GL_UNSIGNED_INT, &zero);
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, PPOM_GL_HIT_DEPTH, hitDepth_);
    }

    void cullTargets(int width, int height)
    {
        if (width == cullWidth_ && height == cullHeight_) return;
        if (hitDepth_) glDeleteBuffers(1, &hitDepth_);
        glCreateBuffers(1, &hitDepth_);
        glNamedBufferStorage(hitDepth_, GLsizeiptr(width) * height * 8, nullptr, GL_DYNAMIC_STORAGE_BIT);
        for (GLuint* texture : {&nearestHullDepth_, &firstPassDepth_}) {
            if (*texture) glDeleteTextures(1, texture);
            glCreateTextures(GL_TEXTURE_2D, 1, texture);
            glTextureStorage2D(*texture, 1, GL_DEPTH_COMPONENT32F, width, height);
            glTextureParameteri(*texture, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
            glTextureParameteri(*texture, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
            glTextureParameteri(*texture, GL_TEXTURE_COMPARE_MODE, GL_NONE);
        }
        cullWidth_ = width, cullHeight_ = height;
    }

    void drawPass(const Draw& draw, const Pass& pass, ShaderLanguage language)
    {
        GLboolean color = pass.colorWrites ? GL_TRUE : GL_FALSE;
        glColorMask(color, color, color, color);
        glDepthFunc(pass.depthTest == DepthTest::Less ? GL_LESS : pass.depthTest == DepthTest::LessEqual ? GL_LEQUAL : GL_ALWAYS);
        glDepthMask(pass.depthWrites ? GL_TRUE : GL_FALSE);
        if (pass.depthBias != 0.0f) {
            glEnable(GL_POLYGON_OFFSET_FILL);
            glPolygonOffset(0.0f, pass.depthBias);
        } else {
            glDisable(GL_POLYGON_OFFSET_FILL);
        }
        if (pass.cull == CullMode::None) {
            glDisable(GL_CULL_FACE);
        } else {
            glEnable(GL_CULL_FACE);
            glCullFace(pass.cull == CullMode::Front ? GL_FRONT : GL_BACK);
        }
        if (pass.blend == BlendMode::Over) {
            glEnable(GL_BLEND);
            glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
        } else {
            glDisable(GL_BLEND);
        }
        if (pass.triangles != TriangleList::None) {
            PrimitiveBuffer list = pass.triangles == TriangleList::Flat ? PrimitiveBuffer::FlatTriangles : PrimitiveBuffer::AllTriangles;
            glBindBufferBase(GL_SHADER_STORAGE_BUFFER, PPOM_GL_TRIANGLE_LIST, primitives_[draw.primitive].buffers[int(list)]);
        }
        glUseProgram(programs_.at(programKey(pass.variant, language)));
        if (pass.hullIndexed) {
            // The flat prism varying from a triangle's first vertex, as Vulkan and Direct3D take
            // it: the hull's split faces name vertices of other prisms after it (DrawLists::hullIndices).
            glProvokingVertex(GL_FIRST_VERTEX_CONVENTION);
            glVertexArrayElementBuffer(vao_, primitives_[draw.primitive].hullIndices);
            glDrawElements(GL_TRIANGLES, GLsizei(pass.vertexCount), GL_UNSIGNED_INT, nullptr);
            glProvokingVertex(GL_LAST_VERTEX_CONVENTION);
        } else {
            glDrawArrays(GL_TRIANGLES, 0, GLsizei(pass.vertexCount));
        }
    }

    void readCounters(FrameStats& frame)
    {
        GLuint64 invocations = 0, nanoseconds = 0;
        glGetQueryObjectui64v(fragmentQuery_, GL_QUERY_RESULT, &invocations);
        glGetQueryObjectui64v(timeQuery_, GL_QUERY_RESULT, &nanoseconds);
        uint32_t counters[PPOM_COUNTER_SLOTS] = {};
        glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
        glGetNamedBufferSubData(counters_, 0, sizeof counters, counters);
        frame.pipelineFragmentInvocations = invocations;
        frame.gpuMilliseconds = double(nanoseconds) * 1e-6;
        readShaderCounters(counters, frame);
    }

    static std::string programKey(const ShaderVariant& v, ShaderLanguage language)
    {
        return variantFileName(v, "prog") + (language == ShaderLanguage::Hlsl ? "|hlsl" : "|glsl") + (v.probe.empty() ? "" : "|" + v.probe);
    }

    GLuint program(const ShaderVariant& variant, ShaderLanguage language, std::string& error)
    {
        std::string key = programKey(variant, language);
        auto it = programs_.find(key);
        if (it != programs_.end()) return it->second;
        ResolvedShader vs, fs;
        if (!shaderProgramSources(variant, language == ShaderLanguage::Hlsl, vs, fs, error)) return 0;
        GLuint program = linkProgram(vs, fs, error);
        if (!program) {
            error = variant.program + (variant.feature.empty() ? "" : " (" + variant.feature + ")") + ": " + error;
            return 0;
        }
        programs_[key] = program;
        return program;
    }

    const CookedScene& scene_;
    SceneResources resources_;
    std::vector<GLuint> heightMaps_, maxMips_, materialTextures_;
    std::vector<GpuPrimitive> primitives_;
    std::map<std::string, GLuint> programs_;
    GLuint whiteTexture_ = 0;
    GLuint nearestHullDepth_ = 0, firstPassDepth_ = 0, hitDepth_ = 0;  // hidden-fragment culling (cullTargets)
    int cullWidth_ = 0, cullHeight_ = 0;
    GLuint flatTexture_ = 0, flatMaxMip_ = 0, frame_ = 0, counters_ = 0, vao_ = 0, fragmentQuery_ = 0, timeQuery_ = 0;
};

}  // namespace

std::unique_ptr<GlRenderer> GlRenderer::create(const CookedScene& scene, std::string& error)
{
    auto renderer = std::make_unique<GlRendererImpl>(scene);
    if (!renderer->init(error)) return nullptr;
    return renderer;
}

}  // namespace ppom
