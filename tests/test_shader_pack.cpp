// The shader pack's C++ side: the variant list the renderer builds from, include resolution with
// #line directives that make compiler errors name the source file, and the counters switch.
#include <epoxy/gl.h>

#include <random>
#include <regex>
#include <sstream>

#include <ppom/format.h>
#include <ppom_frame.h>

#include "cpu_trace.h"
#include "render_util.h"
#include "shader_sources.h"

using namespace ppom;

namespace {

TEST(ShaderPack, EveryListedVariantResolvesForBothLanguages)
{
    std::vector<ShaderVariant> variants = listedShaderVariants();
    ASSERT_GE(variants.size(), 5u) << "shaders/ppom_variants.txt not embedded or not parsed";
    for (ShaderVariant v : variants)
        for (bool counters : {false, true})
            for (bool hlsl : {false, true}) {
                v.counters = counters;
                ResolvedShader vs, fs;
                std::string error;
                EXPECT_TRUE(shaderProgramSources(v, hlsl, vs, fs, error)) << v.program << " " << v.feature << ": " << error;
            }
    ResolvedShader vs, fs;
    std::string error;
    EXPECT_FALSE(shaderProgramSources({"prism", "PPOM_USE_NOTHING", true}, false, vs, fs, error));
    EXPECT_NE(error.find("ppom_variants.txt"), std::string::npos) << error;
}

// Where each line of a resolved source comes from, by GLSL's #line rule (the next line gets the
// given number in the given source string): (source string, line) per line of the text.
std::vector<std::pair<size_t, int>> origins(const std::string& text)
{
    std::vector<std::pair<size_t, int>> out;
    std::stringstream in(text);
    std::string line;
    size_t file = 0;
    int number = 1;
    static const std::regex directive(R"(#line (\d+) (\d+))");
    std::smatch m;
    while (std::getline(in, line)) {
        out.push_back({file, number});
        if (std::regex_match(line, m, directive)) {
            number = std::stoi(m[1]);
            file = std::stoul(m[2]);
        } else {
            ++number;
        }
    }
    return out;
}

// Line (1-based) of the first line of `file` that contains `needle`.
int lineIn(const std::string& file, const std::string& needle)
{
    std::stringstream in(embeddedShaderFiles().at(file));
    std::string line;
    for (int n = 1; std::getline(in, line); ++n)
        if (line.find(needle) != std::string::npos) return n;
    return -1;
}

TEST(ShaderPack, LineDirectivesPointIntoTheIncludedFiles)
{
    ResolvedShader fs;
    std::string error;
    ASSERT_TRUE(resolveShader("glsl/prism.frag", {"PPOM_USE_COUNTERS"}, fs, error)) << error;
    std::vector<std::pair<size_t, int>> where = origins(fs.text);
    // Every line of these files keeps its own number in its own source string.
    for (const char* file : {"glsl/prism.frag", "frame/ppom_fragment.h", "frame/ppom_frame.h", "core/ppom_core.h"}) {
        auto it = std::find(fs.files.begin(), fs.files.end(), file);
        ASSERT_NE(it, fs.files.end()) << file << " not included";
        size_t number = size_t(it - fs.files.begin());
        std::stringstream source(embeddedShaderFiles().at(file));
        std::string line;
        std::stringstream text(fs.text);
        std::vector<std::string> lines;
        for (std::string l; std::getline(text, l);) lines.push_back(l);
        for (int n = 1; std::getline(source, line); ++n) {
            if (line.find("#include") != std::string::npos || line.find("#extension GL_GOOGLE") != std::string::npos) continue;
            bool found = false;
            for (size_t k = 0; k < lines.size() && !found; ++k) found = where[k] == std::make_pair(number, n) && lines[k] == line;
            EXPECT_TRUE(found) << file << ":" << n << " is not at its own line number: " << line;
            if (!found) break;
        }
    }
}

TEST(ShaderPack, CompileErrorsNameTheSourceFileAndLine)
{
    test::context();
    // Defining a function's name away breaks its definition, in ppom_frame.h (an included file).
    ResolvedShader fs;
    std::string error;
    ASSERT_TRUE(resolveShader("glsl/prism.frag", {"ppomHeightOfTexel 1"}, fs, error)) << error;
    GLuint shader = glCreateShader(GL_FRAGMENT_SHADER);
    const char* text = fs.text.c_str();
    glShaderSource(shader, 1, &text, nullptr);
    glCompileShader(shader);
    GLint ok = 1;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    char log[8192] = {};
    glGetShaderInfoLog(shader, sizeof log, nullptr, log);
    glDeleteShader(shader);
    ASSERT_FALSE(ok) << "the broken source compiled";
    std::string described = describeShaderLog(log, fs);
    int expected = lineIn("frame/ppom_frame.h", "PPOM_INLINE float ppomHeightOfTexel(");
    ASSERT_GT(expected, 0);
    EXPECT_NE(described.find("frame/ppom_frame.h:" + std::to_string(expected) + "("), std::string::npos)
        << "log: " << log << "\ndescribed: " << described;
}

TEST(ShaderPack, CountersCompiledOutCountNothingAndChangeNoPixel)
{
    CookedScene scene = test::loadSample("sphere.glb");
    Camera camera = test::sampleCamera(scene, 30, 20);
    for (Method method : {Method::Ppom, Method::Pom}) {
        RenderSettings on, off;
        on.method = off.method = method;
        off.counters = false;
        test::Image a = test::render(scene, camera, on), b = test::render(scene, camera, off);
        EXPECT_GT(a.stats.fragmentInvocations, 0u);
        EXPECT_GT(a.stats.marchSteps, 0u);
        EXPECT_EQ(b.stats.fragmentInvocations, 0u);
        EXPECT_EQ(b.stats.marchSteps, 0u);
        EXPECT_EQ(b.stats.shadedFragments, 0u);
        EXPECT_EQ(a.rgba, b.rgba);
        EXPECT_EQ(a.depth, b.depth);
    }
}

// The shaders decode stored bounds with their own copy of the format's texel -> height rule (GLSL
// and HLSL cannot include format.h): both must give the same float for every texel.
TEST(ShaderPack, ShaderHeightDecodeIsTheFormats)
{
    for (float scale : {0.08f, -0.05f, 1.0f, 3.7e-3f})
        for (float offset : {0.0f, -0.04f, 0.5f})
            for (uint32_t texel = 0; texel <= format::kHeightTexelMax; ++texel)
                ASSERT_EQ(core::ppomHeightOfTexel(scale, offset, texel), format::heightOfTexel(scale, offset, texel))
                    << scale << " " << offset << " " << texel;
}

}  // namespace

namespace {

// The exact first hit against a dense march (16 samples per texel, refined) on random segments
// through the sample's height maps: the exact hit must find every crossing the dense march finds,
// at the same place, and may find thin crossings the march steps over.
TEST(ExactHit, FindsWhatADenseMarchFinds)
{
    for (const char* name : {"sphere.glb", "cylinder.glb"}) {
        CookedScene scene = test::loadSample(name);
        RenderSettings s;
        test::bindPrimitive(scene, scene.primitives[0], s);
        core::PpomMarchParams m = core::ppomMarchParams(1.0f);
        core::PpomMarchParams dense = m;
        dense.linearMarch = 1;
        dense.stepsPerTexel = 16.0f;
        dense.maxSteps = 4096.0f;
        dense.refineSteps = 8;
        std::mt19937 rng(7);
        std::uniform_real_distribution<float> u(0.0f, 1.0f);
        float lo = m.heightOffset, hi = m.heightScale + m.heightOffset;
        int both = 0, denseOnly = 0, exactOnly = 0, far = 0;
        for (int i = 0; i < 4000; ++i) {
            glm::vec2 a(u(rng), u(rng)), b = a + glm::vec2(u(rng) - 0.5f, u(rng) - 0.5f) * (i % 2 ? 0.05f : 1.5f);
            float wa = lo + (hi - lo) * (0.5f + 0.5f * u(rng)), wb = lo + (hi - lo) * 0.5f * u(rng);
            int steps = 0;
            float e = core::ppomExactHit(a, wa, b, wb, m, steps);
            float d = core::ppomMarch(a, wa, b, wb, dense, steps);
            if (e >= 0 && d >= 0) {
                ++both;
                far += std::abs(e - d) * glm::length((b - a) * m.texSize) > 0.1f;
            }
            denseOnly += e < 0 && d >= 0;
            exactOnly += e >= 0 && d < 0;
        }
        std::printf("%s: both %d, dense only %d, exact only %d, hits more than 0.1 texel apart %d\n", name, both, denseOnly, exactOnly, far);
        EXPECT_EQ(denseOnly, 0) << name;
        EXPECT_LE(far, both / 100) << name;
        EXPECT_GT(both, 1000) << name;
    }
}

}  // namespace

