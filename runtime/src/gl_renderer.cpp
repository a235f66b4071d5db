// gl_renderer.cpp - the OpenGL 4.5 backend: storage buffers for vertex pulling, the height map as
// one R16 texture whose mip levels are the max-mip chain, one program per method and shader source.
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
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <ppom/format.h>
#include <ppom_bindings.h>
#include <ppom_resources.h>

#include "frame_block.h"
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

struct GpuPrimitive {
    GLuint positions = 0, extrusion = 0, uvs = 0, indices = 0, prisms = 0, bounds = 0, diagonals = 0, neighbors = 0;
    GLuint materialStreams = 0, materialBlock = 0;
    GLuint maps[PPOM_MATERIAL_SLOTS] = {};  // the slots' textures (the 1x1 white where a slot has none)
    AlphaMode alphaMode = AlphaMode::Opaque;
    bool doubleSided = false;
    GLuint allTriangles = 0, flatTriangles = 0;
    GLsizei prismCount = 0, triangleCount = 0, flatCount = 0;
    int material = -1;
    // Object-space box of the shell (every prism at its full heights, and the base): a camera in
    // it may be inside a prism, whose front faces then lie behind it.
    glm::vec3 shellMin{0.0f}, shellMax{-1.0f};
    glm::vec3 boxMin{0.0f}, boxMax{0.0f};  // the base vertices' box: BLEND's sort key
};

struct GpuInstance {
    uint32_t primitive = 0;  // index into the uploaded primitives
    glm::mat4 model{1.0f};
};

struct GpuHeightMap {
    GLuint texture = 0;
    GLuint maxMip = 0;  // the levels >= 1 again, as the exact hit reads them (packMaxMip)
    HeightMapShape shape;
};

GLenum glWrap(Wrap w)
{
    return w == Wrap::Clamp ? GL_CLAMP_TO_EDGE : w == Wrap::Mirror ? GL_MIRRORED_REPEAT : GL_REPEAT;
}

GpuHeightMap uploadHeightMap(const HeightMap& map)
{
    GpuHeightMap gpu;
    gpu.shape = shapeOf(map);
    glCreateTextures(GL_TEXTURE_2D, 1, &gpu.texture);
    glTextureStorage2D(gpu.texture, gpu.shape.levels, GL_R16, gpu.shape.width, gpu.shape.height);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 2);
    for (int k = 0; k < gpu.shape.levels; ++k)
        glTextureSubImage2D(gpu.texture, k, 0, 0, GLsizei(map.levels[size_t(k)].width), GLsizei(map.levels[size_t(k)].height),
                            GL_RED, GL_UNSIGNED_SHORT, map.levels[size_t(k)].texels.data());
    // Level 0 is sampled bilinearly (textureLod 0 takes the magnification filter); levels >= 1
    // are read with texelFetch, which ignores filtering.
    glTextureParameteri(gpu.texture, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_NEAREST);
    glTextureParameteri(gpu.texture, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTextureParameteri(gpu.texture, GL_TEXTURE_WRAP_S, GLint(glWrap(map.wrapS)));
    glTextureParameteri(gpu.texture, GL_TEXTURE_WRAP_T, GLint(glWrap(map.wrapT)));
    glTextureParameteri(gpu.texture, GL_TEXTURE_MAX_LEVEL, gpu.shape.levels - 1);
    gpu.maxMip = makeBuffer(packMaxMip(map));
    return gpu;
}

// A material image as a mipmapped RGBA8 texture with its glTF sampler: colour slots (base
// colour, emissive) as sRGB, so filtering and the shader see linear values; the others linear.
GLuint uploadMaterialTexture(const Image& image, const Texture& sampler, bool srgb)
{
    GLuint texture = 0;
    glCreateTextures(GL_TEXTURE_2D, 1, &texture);
    GLsizei levels = 1;
    for (uint32_t size = std::max(image.width, image.height); size > 1; size /= 2) ++levels;
    glTextureStorage2D(texture, levels, srgb ? GL_SRGB8_ALPHA8 : GL_RGBA8, GLsizei(image.width), GLsizei(image.height));
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glTextureSubImage2D(texture, 0, 0, 0, GLsizei(image.width), GLsizei(image.height), GL_RGBA, GL_UNSIGNED_BYTE, image.rgba.data());
    glGenerateTextureMipmap(texture);
    glTextureParameteri(texture, GL_TEXTURE_MIN_FILTER, sampler.minFilter ? sampler.minFilter : GL_LINEAR_MIPMAP_LINEAR);
    glTextureParameteri(texture, GL_TEXTURE_MAG_FILTER, sampler.magFilter ? sampler.magFilter : GL_LINEAR);
    glTextureParameteri(texture, GL_TEXTURE_WRAP_S, GLint(glWrap(sampler.wrapS)));
    glTextureParameteri(texture, GL_TEXTURE_WRAP_T, GLint(glWrap(sampler.wrapT)));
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

class GlRendererImpl final : public GlRenderer {
public:
    bool init(const CookedScene& scene, std::string& error)
    {
        // Direct state access, storage buffers and the rest are called unconditionally: 4.5 itself,
        // not a 4.3 context with the storage-buffer extension.
        if (epoxy_gl_version() < 45) {
            error = "OpenGL 4.5 is required (this context: " + std::to_string(epoxy_gl_version() / 10) + "." +
                    std::to_string(epoxy_gl_version() % 10) + ")";
            return false;
        }
        materials_ = scene.materials;
        for (const HeightMap& map : scene.heightMaps) maps_.push_back(uploadHeightMap(map));
        static const uint16_t zero = 0;
        glCreateTextures(GL_TEXTURE_2D, 1, &flatTexture_);
        glTextureStorage2D(flatTexture_, 1, GL_R16, 1, 1);
        glTextureSubImage2D(flatTexture_, 0, 0, 0, 1, 1, GL_RED, GL_UNSIGNED_SHORT, &zero);
        HeightMap flat;
        flat.levels.push_back({1, 1, {0}});
        flatMaxMip_ = makeBuffer(packMaxMip(flat));
        static const uint8_t white[4] = {255, 255, 255, 255};
        glCreateTextures(GL_TEXTURE_2D, 1, &whiteTexture_);
        glTextureStorage2D(whiteTexture_, 1, GL_RGBA8, 1, 1);
        glTextureSubImage2D(whiteTexture_, 0, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, white);
        for (const Primitive& p : scene.primitives) primitives_.push_back(upload(scene, p));  // once, whatever the instances
        for (const Instance& i : scene.instances) instances_.push_back({i.primitive, glm::make_mat4(i.model)});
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
            GLuint buffers[] = {p.positions, p.extrusion, p.uvs, p.indices, p.prisms, p.bounds, p.diagonals, p.neighbors, p.allTriangles,
                                p.flatTriangles, p.materialStreams, p.materialBlock};
            glDeleteBuffers(GLsizei(std::size(buffers)), buffers);
        }
        for (GpuHeightMap& m : maps_) {
            glDeleteTextures(1, &m.texture);
            glDeleteBuffers(1, &m.maxMip);
        }
        glDeleteBuffers(1, &flatMaxMip_);
        glDeleteTextures(1, &flatTexture_);
        glDeleteTextures(1, &whiteTexture_);
        for (auto& [key, texture] : materialTextures_) glDeleteTextures(1, &texture);
        glDeleteBuffers(1, &frame_);
        glDeleteBuffers(1, &counters_);
        glDeleteVertexArrays(1, &vao_);
        glDeleteQueries(1, &fragmentQuery_);
        glDeleteQueries(1, &timeQuery_);
    }

    bool render(const Camera& camera, const DirectionalLight& light, const RenderSettings& settings, int width, int height,
                FrameStats* stats, std::string& error) override
    {
        Programs programs;
        if (!buildPrograms(settings, programs, error)) return false;
        beginFrame(width, height);
        glm::mat4 view = glm::lookAt(glm::make_vec3(camera.eye), glm::make_vec3(camera.target), glm::make_vec3(camera.up));
        glm::mat4 proj = glm::perspective(glm::radians(camera.fovYDegrees), float(width) / float(height), camera.nearPlane,
                                          camera.farPlane);
        FrameStats frame;
        glFinish();
        auto start = std::chrono::steady_clock::now();
        double cpuStart = processCpuMilliseconds();
        glBeginQuery(GL_FRAGMENT_SHADER_INVOCATIONS_ARB, fragmentQuery_);
        glBeginQuery(GL_TIME_ELAPSED, timeQuery_);
        for (uint32_t i : drawOrder(proj * view)) {
            const GpuInstance& instance = instances_[i];
            const GpuPrimitive& p = primitives_[instance.primitive];
            setFrame(p, instance.model, proj * view, camera, light, settings);
            bindPrimitive(p);
            setBlending(p.alphaMode == AlphaMode::Blend);
            if (!drawPrimitive(p, instance.model, camera, settings, programs, frame, error)) return false;
        }
        setBlending(false);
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
    // Opaque and masked instances first, in scene order; then the BLEND ones back to front by the
    // view depth of their shell box centre (glTF 2.0 section 3.9.4 leaves the order to the
    // renderer). Per instance only: the triangles of one blended primitive are not sorted, and
    // its prism hulls blend each visible hit once (the depth test keeps the nearest).
    std::vector<uint32_t> drawOrder(const glm::mat4& viewProj) const
    {
        std::vector<uint32_t> order, blended;
        std::vector<float> depth(instances_.size(), 0.0f);
        for (uint32_t i = 0; i < instances_.size(); ++i) {
            const GpuPrimitive& p = primitives_[instances_[i].primitive];
            if (p.alphaMode != AlphaMode::Blend) {
                order.push_back(i);
                continue;
            }
            glm::vec4 clip = viewProj * instances_[i].model * glm::vec4(0.5f * (p.boxMin + p.boxMax), 1.0f);
            depth[i] = clip.w;
            blended.push_back(i);
        }
        std::stable_sort(blended.begin(), blended.end(), [&](uint32_t a, uint32_t b) { return depth[a] > depth[b]; });
        order.insert(order.end(), blended.begin(), blended.end());
        return order;
    }

    // BLEND: "over" in colour; alpha accumulates coverage. Depth writes stay on: prism POM may
    // shade one pixel from two hull fragments that find the same hit (about 6 % of pixels), and
    // only the depth test keeps the second from blending it twice. The cost: within one blended
    // primitive, a nearer layer drawn first hides the layers behind it.
    static void setBlending(bool on)
    {
        if (on) {
            glEnable(GL_BLEND);
            glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
        } else {
            glDisable(GL_BLEND);
        }
    }

    // The programs of one frame; the inside pass is built only when a camera is in a shell.
    struct Programs {
        GLuint prism = 0, inside = 0, base = 0;
    };

    bool buildPrograms(const RenderSettings& s, Programs& out, std::string& error)
    {
        std::string prism = s.showHull ? "PPOM_USE_HULL_VIEW" : s.linearMarch ? "PPOM_USE_LINEAR_MARCH" : "";
        if (s.method == Method::Ppom && !(out.prism = program({"prism", prism, s.counters}, s.shaders, error))) return false;
        out.base = program({"base", s.method == Method::Pom ? "PPOM_USE_CLASSIC_POM" : "", s.counters}, s.shaders, error);
        return out.base != 0;
    }

    void beginFrame(int width, int height)
    {
        glViewport(0, 0, width, height);
        glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
        glClearDepth(1.0);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(GL_LESS);
        glEnable(GL_CULL_FACE);
        glCullFace(GL_BACK);
        glFrontFace(GL_CCW);
        glBindVertexArray(vao_);
        const uint32_t zeros[PPOM_COUNTER_SLOTS] = {};
        glNamedBufferSubData(counters_, 0, sizeof zeros, zeros);
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, PPOM_BINDING_COUNTERS, counters_);
        glBindBufferBase(GL_UNIFORM_BUFFER, PPOM_BINDING_FRAME, frame_);
    }

    // The prism hulls (and, for a camera in the shell, their back faces), then the base
    // triangles: every triangle for the baselines, those without a prism for prism POM.
    bool drawPrimitive(const GpuPrimitive& p, const glm::mat4& model, const Camera& camera, const RenderSettings& s,
                       Programs& programs, FrameStats& frame, std::string& error)
    {
        bool prismPass = s.method == Method::Ppom && p.prismCount > 0;
        if (prismPass) {
            glUseProgram(programs.prism);
            glDrawArrays(GL_TRIANGLES, 0, p.prismCount * 24);
            frame.prismsDrawn += uint64_t(p.prismCount);
            frame.trianglesDrawn += uint64_t(p.prismCount) * 8;
        }
        if (prismPass && !s.showHull && cameraInShellBox(p, model, camera)) {
            std::string inside = s.linearMarch ? "PPOM_USE_INSIDE_PASS+PPOM_USE_LINEAR_MARCH" : "PPOM_USE_INSIDE_PASS";
            if (!programs.inside && !(programs.inside = program({"prism", inside, s.counters}, s.shaders, error))) return false;
            glUseProgram(programs.inside);
            glCullFace(GL_FRONT);
            glDrawArrays(GL_TRIANGLES, 0, p.prismCount * 24);
            glCullFace(GL_BACK);
            frame.insidePasses += 1;
        }
        GLuint list = prismPass ? p.flatTriangles : p.allTriangles;
        GLsizei count = prismPass ? p.flatCount : p.triangleCount;
        if (count > 0) {
            glBindBufferBase(GL_SHADER_STORAGE_BUFFER, PPOM_BINDING_TRIANGLE_LIST, list);
            glUseProgram(programs.base);
            // doubleSided: base triangles from both sides (the shader flips the normal behind).
            if (p.doubleSided) glDisable(GL_CULL_FACE);
            glDrawArrays(GL_TRIANGLES, 0, count * 3);
            if (p.doubleSided) glEnable(GL_CULL_FACE);
            frame.trianglesDrawn += uint64_t(count);
        }
        return true;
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
        frame.fragmentInvocations = counters[PPOM_COUNTER_FRAGMENT_INVOCATIONS];
        frame.marchSteps = counters[PPOM_COUNTER_MARCH_STEPS];
        frame.shadedFragments = counters[PPOM_COUNTER_SHADED_FRAGMENTS];
        frame.neighborHops = counters[PPOM_COUNTER_HOPS];
    }

    GpuPrimitive upload(const CookedScene& scene, const Primitive& p)
    {
        GpuPrimitive g;
        g.positions = makeBuffer(p.positions);
        // Primitives without a shell extrude along their normals (used by classic POM's frame).
        g.extrusion = makeBuffer(p.extrusion.empty() ? p.normals : p.extrusion);
        g.uvs = makeBuffer(p.uvs);
        g.indices = makeBuffer(p.indices);
        g.prisms = makeBuffer(p.prismTriangles);
        g.bounds = makeBuffer(p.bounds);
        g.diagonals = makeBuffer(p.diagonals);
        g.neighbors = makeBuffer(p.neighbors);
        DrawLists lists = drawLists(scene, p);
        g.allTriangles = makeBuffer(lists.allTriangles);
        g.flatTriangles = makeBuffer(lists.flatTriangles);
        g.prismCount = GLsizei(p.prismCount());
        g.triangleCount = GLsizei(lists.allTriangles.size());
        g.flatCount = GLsizei(lists.flatTriangles.size());
        g.material = p.material;
        g.shellMin = glm::make_vec3(lists.shellMin);
        g.shellMax = glm::make_vec3(lists.shellMax);
        uploadMaterial(scene, p, g);
        return g;
    }

    // The material's streams, block and maps for one primitive (filled once, not per frame).
    void uploadMaterial(const CookedScene& scene, const Primitive& p, GpuPrimitive& g)
    {
        const Material* m = p.material >= 0 ? &scene.materials[size_t(p.material)] : nullptr;
        MaterialStreams streams = packMaterialStreams(p, m);
        g.materialStreams = makeBuffer(streams.values);
        core::PpomMaterial block = makeMaterialBlock(m, streams);
        g.materialBlock = makeBuffer(&block, sizeof block);
        g.alphaMode = m ? m->alphaMode : AlphaMode::Opaque;
        g.doubleSided = m && m->doubleSided;
        glm::vec3 lo(INFINITY), hi(-INFINITY);
        for (size_t v = 0; v < p.vertexCount(); ++v) {
            lo = glm::min(lo, glm::make_vec3(&p.positions[v * 3]));
            hi = glm::max(hi, glm::make_vec3(&p.positions[v * 3]));
        }
        g.boxMin = lo;
        g.boxMax = hi;
        for (int k = 0; k < PPOM_MATERIAL_SLOTS; ++k) {
            g.maps[k] = whiteTexture_;
            int t = m ? materialSlot(*m, k)->texture : -1;
            if (t < 0 || scene.textures[size_t(t)].image < 0) continue;
            const Image& image = scene.images[size_t(scene.textures[size_t(t)].image)];
            if (image.width == 0) continue;
            bool srgb = k == 0 || k == 4;  // base colour and emissive are sRGB-encoded (glTF 2.0 section 3.9.2)
            GLuint& texture = materialTextures_[{t, srgb}];
            if (!texture) texture = uploadMaterialTexture(image, scene.textures[size_t(t)], srgb);
            g.maps[k] = texture;
        }
    }

    static bool cameraInShellBox(const GpuPrimitive& p, const glm::mat4& model, const Camera& camera)
    {
        glm::vec3 eye = glm::vec3(glm::inverse(model) * glm::vec4(glm::make_vec3(camera.eye), 1.0f));
        glm::vec3 pad = 1e-3f * (p.shellMax - p.shellMin);
        return glm::all(glm::greaterThanEqual(eye, p.shellMin - pad)) && glm::all(glm::lessThanEqual(eye, p.shellMax + pad));
    }

    void bindPrimitive(const GpuPrimitive& p)
    {
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, PPOM_BINDING_POSITIONS, p.positions);
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, PPOM_BINDING_EXTRUSION, p.extrusion);
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, PPOM_BINDING_UVS, p.uvs);
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, PPOM_BINDING_INDICES, p.indices);
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, PPOM_BINDING_PRISMS, p.prisms);
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, PPOM_BINDING_BOUNDS, p.bounds);
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, PPOM_BINDING_DIAGONALS, p.diagonals);
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, PPOM_BINDING_NEIGHBORS, p.neighbors);
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, PPOM_BINDING_MATERIAL_STREAMS, p.materialStreams);
        glBindBufferBase(GL_UNIFORM_BUFFER, PPOM_BINDING_MATERIAL, p.materialBlock);
        const GLuint units[PPOM_MATERIAL_SLOTS] = {PPOM_BINDING_BASE_COLOR_MAP, PPOM_BINDING_METALLIC_ROUGHNESS_MAP,
                                                   PPOM_BINDING_NORMAL_MAP, PPOM_BINDING_OCCLUSION_MAP, PPOM_BINDING_EMISSIVE_MAP};
        for (int k = 0; k < PPOM_MATERIAL_SLOTS; ++k) glBindTextureUnit(units[k], p.maps[k]);
    }

    void setFrame(const GpuPrimitive& p, const glm::mat4& model, const glm::mat4& viewProj, const Camera& camera,
                  const DirectionalLight& light, const RenderSettings& s)
    {
        FrameInputs in;
        in.model = model;
        in.viewProj = viewProj;
        in.eye = glm::make_vec3(camera.eye);
        in.towardLight = glm::make_vec3(light.towardLight);
        in.material = p.material >= 0 ? &materials_[size_t(p.material)] : nullptr;
        int mapIndex = in.material ? in.material->heightMap : -1;
        in.map = mapIndex >= 0 ? &maps_[size_t(mapIndex)].shape : nullptr;
        in.settings = &s;
        FrameBlock f = makeFrameBlock(in);
        glBindTextureUnit(PPOM_BINDING_HEIGHT_MAP, mapIndex >= 0 ? maps_[size_t(mapIndex)].texture : flatTexture_);
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, PPOM_BINDING_MAX_MIP, mapIndex >= 0 ? maps_[size_t(mapIndex)].maxMip : flatMaxMip_);
        glNamedBufferSubData(frame_, 0, sizeof f, &f);
    }

    GLuint program(const ShaderVariant& variant, ShaderSource source, std::string& error)
    {
        bool hlsl = source == ShaderSource::Hlsl;
        std::string key = variant.program + "|" + variant.feature + "|" + (variant.counters ? "counters" : "") + "|" +
                          (hlsl ? "hlsl" : "glsl");
        auto it = programs_.find(key);
        if (it != programs_.end()) return it->second;
        ResolvedShader vs, fs;
        if (!shaderProgramSources(variant, hlsl, vs, fs, error)) return 0;
        GLuint program = linkProgram(vs, fs, error);
        if (!program) {
            error = variant.program + (variant.feature.empty() ? "" : " (" + variant.feature + ")") + ": " + error;
            return 0;
        }
        programs_[key] = program;
        return program;
    }

    std::vector<Material> materials_;
    std::vector<GpuHeightMap> maps_;
    std::vector<GpuPrimitive> primitives_;
    std::vector<GpuInstance> instances_;
    std::map<std::string, GLuint> programs_;
    std::map<std::pair<int, bool>, GLuint> materialTextures_;  // (texture index, sRGB) -> GL texture
    GLuint whiteTexture_ = 0;
    GLuint flatTexture_ = 0, flatMaxMip_ = 0, frame_ = 0, counters_ = 0, vao_ = 0, fragmentQuery_ = 0, timeQuery_ = 0;
};

}  // namespace

std::unique_ptr<GlRenderer> GlRenderer::create(const CookedScene& scene, std::string& error)
{
    auto renderer = std::make_unique<GlRendererImpl>();
    if (!renderer->init(scene, error)) return nullptr;
    return renderer;
}

}  // namespace ppom
