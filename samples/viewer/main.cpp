// ppom-viewer: a cooked glTF in a window (GLFW, OpenGL 4.5 core) with an orbit camera and a Dear ImGui
// panel holding every ppom::RenderSettings knob, the light direction and the last frame's counters.
// With no file it cooks the built-in sample into a temporary folder and shows its sphere and cylinder.
// --frames/--screenshot/--size make it scriptable (tests run it under xvfb-run).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <epoxy/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <CLI/CLI.hpp>
#include <OpenImageIO/imageio.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <ppom/gl_renderer.h>

#include "cook.h"
#include "ppom_cli/exit_codes.h"
#include "ppom_cli/memory_budget.h"
#include "ppom_cli/version.h"

namespace fs = std::filesystem;

namespace {

// Exit codes: the classes every ppom tool shares (ppom_cli/exit_codes.h). No OpenGL 4.5 context
// or a shader that does not build is "unsupported".
using ppom::cli::Exit;
using ppom::cli::exitStatus;
constexpr int kOk = exitStatus(Exit::Ok), kUsage = exitStatus(Exit::Usage), kLoad = exitStatus(Exit::Load),
              kGl = exitStatus(Exit::Unsupported), kWrite = exitStatus(Exit::Write);

constexpr float kPi = 3.14159265f;
constexpr float kRadians = kPi / 180.0f;
const char* const kSampleFiles[] = {"sphere.glb", "cylinder.glb"};

void printError(const std::string& message) { std::fprintf(stderr, "Error: %s\n", message.c_str()); }

struct Options {
    std::string input;  // empty: the built-in sample
    int frames = 0;     // > 0: render this many frames, then exit
    std::string screenshot;
    int width = 1280, height = 800;
    ppom::LoadOptions load;  // --memory-budget
};

// ---- scenes -------------------------------------------------------------------------------------

// The built-in sample cooked into a fresh temporary folder, removed again on destruction.
class SampleFolder {
public:
    ~SampleFolder()
    {
        std::error_code ignored;
        if (!dir_.empty()) fs::remove_all(dir_, ignored);
    }

    bool cook(std::string& error)
    {
        std::string pattern = (fs::temp_directory_path() / "ppom-viewer-XXXXXX").string();
        if (!mkdtemp(pattern.data())) {
            error = pattern + ": cannot create a temporary folder";
            return false;
        }
        dir_ = pattern;
        ppom::cook::Settings settings;
        settings.output = dir_.string();
        ppom::cook::CookResult result = ppom::cook::cookBuiltinSample(settings);
        for (const std::string& warning : result.warnings) std::fprintf(stderr, "Warning: %s\n", warning.c_str());
        if (result.status != ppom::cook::Status::Ok) {
            error = result.message;
            return false;
        }
        return true;
    }

    std::string file(int sample) const { return (dir_ / kSampleFiles[sample]).string(); }

private:
    fs::path dir_;
};

// What is on screen: the loaded scene and the renderer that holds its GPU copy.
struct View {
    ppom::LoadOptions load;  // kept when the view switches files
    std::string path;
    ppom::CookedScene scene;
    std::unique_ptr<ppom::GlRenderer> renderer;
    size_t triangles = 0, prisms = 0;
};

// Reads and checks a cooked file; needs no GL context.
bool loadView(const std::string& path, View& view, std::string& error)
{
    ppom::LoadResult loaded = ppom::loadCookedScene(path, view.load);
    if (!loaded.ok) {
        error = loaded.error;
        return false;
    }
    view.path = path;
    view.scene = std::move(loaded.scene);
    view.renderer.reset();
    view.triangles = view.prisms = 0;
    for (const ppom::Instance& instance : view.scene.instances) {  // as drawn: once per instance
        view.triangles += view.scene.primitives[instance.primitive].triangleCount();
        view.prisms += view.scene.primitives[instance.primitive].prismCount();
    }
    return true;
}

// Uploads the view's scene (needs the current GL context).
bool uploadView(View& view, std::string& error)
{
    view.renderer = ppom::GlRenderer::create(view.scene, error);
    return view.renderer != nullptr;
}

// Replaces `view` with another file; on failure `view` stays as it was.
bool switchView(const std::string& path, View& view, std::string& error)
{
    View next;
    next.load = view.load;
    if (!loadView(path, next, error) || !uploadView(next, error)) return false;
    view = std::move(next);
    return true;
}

// ---- orbit camera -------------------------------------------------------------------------------

// Yaw/pitch in degrees around the scene centre plus a pan offset; distance in scene radii (1 fits
// the scene's bounding sphere in the vertical field of view, as in ppom-render).
struct Orbit {
    float yaw = 30.0f, pitch = 20.0f, distance = 1.0f, fov = 40.0f;
    float pan[3] = {0.0f, 0.0f, 0.0f};  // world units, added to the centre
};

struct Sphere {
    float center[3] = {0, 0, 0};
    float radius = 1.0f;
};

Sphere boundingSphere(const ppom::CookedScene& scene)
{
    Sphere s;
    float r2 = 0.0f;
    for (int c = 0; c < 3; ++c) {
        s.center[c] = 0.5f * (scene.boundsMin[c] + scene.boundsMax[c]);
        float half = 0.5f * (scene.boundsMax[c] - scene.boundsMin[c]);
        r2 += half * half;
    }
    s.radius = std::max(std::sqrt(r2), 1e-3f);
    return s;
}

ppom::Camera orbitCamera(const Sphere& bounds, const Orbit& orbit)
{
    ppom::Camera camera;
    float range = orbit.distance * bounds.radius / std::sin(0.5f * orbit.fov * kRadians);
    float y = orbit.yaw * kRadians, p = orbit.pitch * kRadians;
    float dir[3] = {std::cos(p) * std::sin(y), std::sin(p), std::cos(p) * std::cos(y)};
    float centerDistance2 = 0.0f;
    for (int c = 0; c < 3; ++c) {
        camera.target[c] = bounds.center[c] + orbit.pan[c];
        camera.eye[c] = camera.target[c] + range * dir[c];
        float d = camera.eye[c] - bounds.center[c];
        centerDistance2 += d * d;
    }
    // Near and far planes around the scene's sphere as seen from the eye (panning moves the eye).
    float centerDistance = std::sqrt(centerDistance2);
    camera.fovYDegrees = orbit.fov;
    camera.nearPlane = std::max(centerDistance - 2.0f * bounds.radius, 0.01f * bounds.radius);
    camera.farPlane = centerDistance + 2.0f * bounds.radius;
    return camera;
}

// Left drag rotates, the wheel zooms, right drag pans in the view plane; input over the panel is
// ImGui's.
void updateOrbit(Orbit& orbit, const ppom::Camera& camera)
{
    const ImGuiIO& io = ImGui::GetIO();
    const float viewportHeight = io.DisplaySize.y;  // mouse deltas are in window coordinates
    if (io.WantCaptureMouse) return;
    if (ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
        orbit.yaw -= 0.3f * io.MouseDelta.x;
        orbit.pitch = std::clamp(orbit.pitch + 0.3f * io.MouseDelta.y, -89.0f, 89.0f);
    }
    if (io.MouseWheel != 0.0f) orbit.distance = std::clamp(orbit.distance * std::pow(0.9f, io.MouseWheel), 0.02f, 50.0f);
    if (ImGui::IsMouseDown(ImGuiMouseButton_Right) && viewportHeight > 0.0f) {
        float forward[3], range2 = 0.0f;
        for (int c = 0; c < 3; ++c) {
            forward[c] = camera.target[c] - camera.eye[c];
            range2 += forward[c] * forward[c];
        }
        float range = std::sqrt(range2);
        for (float& f : forward) f /= range;
        // right = forward x up (up is +y), then the view-plane up = right x forward.
        float right[3] = {-forward[2], 0.0f, forward[0]};
        float rightLength = std::max(std::hypot(right[0], right[2]), 1e-6f);
        right[0] /= rightLength;
        right[2] /= rightLength;
        float up[3] = {right[1] * forward[2] - right[2] * forward[1], right[2] * forward[0] - right[0] * forward[2],
                       right[0] * forward[1] - right[1] * forward[0]};
        float unitsPerPixel = 2.0f * range * std::tan(0.5f * camera.fovYDegrees * kRadians) / viewportHeight;
        for (int c = 0; c < 3; ++c)
            orbit.pan[c] += unitsPerPixel * (-io.MouseDelta.x * right[c] + io.MouseDelta.y * up[c]);
    }
}

// ---- panel --------------------------------------------------------------------------------------

struct Light {
    float azimuth = 0.0f, elevation = 0.0f;  // degrees; azimuth from +z toward +x

    explicit Light(const ppom::DirectionalLight& initial)
    {
        const float* v = initial.towardLight;
        azimuth = std::atan2(v[0], v[2]) / kRadians;
        elevation = std::atan2(v[1], std::hypot(v[0], v[2])) / kRadians;
    }
    ppom::DirectionalLight direction() const
    {
        ppom::DirectionalLight light;
        float a = azimuth * kRadians, e = elevation * kRadians;
        light.towardLight[0] = std::cos(e) * std::sin(a);
        light.towardLight[1] = std::sin(e);
        light.towardLight[2] = std::cos(e) * std::cos(a);
        return light;
    }
};

struct PanelState {
    ppom::RenderSettings settings;
    Orbit orbit;
    Light light{ppom::DirectionalLight{}};
    ppom::FrameStats stats;  // the last frame's
    int sample = -1;         // index into kSampleFiles; -1: a file from the command line
    std::string message;     // the last load or render error, shown in the panel
};

// Scene section; returns the sample file the user picked, or -1.
int sceneSection(PanelState& state, const View& view)
{
    int picked = -1;
    if (state.sample >= 0) {
        int sample = state.sample;
        if (ImGui::Combo("scene", &sample, kSampleFiles, int(std::size(kSampleFiles))) && sample != state.sample)
            picked = sample;
    } else {
        ImGui::TextWrapped("%s", fs::path(view.path).filename().string().c_str());
    }
    ImGui::Text("%zu triangles, %zu prisms", view.triangles, view.prisms);
    if (ImGui::Button("reset camera")) state.orbit = Orbit{};
    ImGui::TextDisabled("L drag rotates, R drag pans, wheel zooms");
    return picked;
}

void methodSection(ppom::RenderSettings& s)
{
    int method = int(s.method);
    ImGui::RadioButton("ppom", &method, int(ppom::Method::Ppom));
    ImGui::SameLine();
    ImGui::RadioButton("pom", &method, int(ppom::Method::Pom));
    ImGui::SameLine();
    ImGui::RadioButton("base", &method, int(ppom::Method::Base));
    s.method = ppom::Method(method);
    int shaders = int(s.shaders);
    ImGui::RadioButton("GLSL", &shaders, int(ppom::ShaderLanguage::Glsl));
    ImGui::SameLine();
    ImGui::RadioButton("HLSL (cross-compiled)", &shaders, int(ppom::ShaderLanguage::Hlsl));
    s.shaders = ppom::ShaderLanguage(shaders);
    ImGui::Checkbox("show prism hulls (debug)", &s.showHull);
}

void marchSection(ppom::RenderSettings& s)
{
    if (ImGui::SliderInt("min steps", &s.minSteps, 1, 256)) s.maxSteps = std::max(s.maxSteps, s.minSteps);
    if (ImGui::SliderInt("max steps", &s.maxSteps, 1, 512)) s.minSteps = std::min(s.minSteps, s.maxSteps);
    ImGui::SliderInt("refinement steps", &s.refinementSteps, 0, 16);
    ImGui::SliderFloat("steps per texel", &s.stepsPerTexel, 0.125f, 4.0f, "%.3f", ImGuiSliderFlags_Logarithmic);
    ImGui::SliderFloat("fade distance", &s.fadeDistance, 0.0f, 50.0f, s.fadeDistance > 0.0f ? "%.2f" : "off");
    ImGui::Checkbox("shell boundary only (off: every prism's hull)", &s.boundaryHull);
    ImGui::SliderInt("neighbour hops (cap)", &s.neighborTraversal, 0, 64, s.neighborTraversal > 0 ? "%d" : "off");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("prisms a ray may follow through slabs within one fragment (ppom)");
    ImGui::Checkbox("linear march (off: exact first hit)", &s.linearMarch);
}

void lightingSection(PanelState& state)
{
    ppom::RenderSettings& s = state.settings;
    ImGui::SliderFloat("light azimuth", &state.light.azimuth, -180.0f, 180.0f, "%.0f deg");
    ImGui::SliderFloat("light elevation", &state.light.elevation, -90.0f, 90.0f, "%.0f deg");
    ImGui::Checkbox("shadows", &s.shadows);
    ImGui::SliderFloat("shadow softness", &s.shadowSoftness, 0.0f, 0.5f, "%.3f rad");
    ImGui::Checkbox("ambient occlusion", &s.ambientOcclusion);
    int directions = s.aoDirections == 8 ? 1 : 0;
    const char* const choices[] = {"4", "8 (rotated per pixel)"};
    if (ImGui::Combo("AO directions", &directions, choices, 2)) s.aoDirections = directions == 1 ? 8 : 4;
    ImGui::SliderInt("horizon samples", &s.horizonSamples, 1, 12);
}

// The last frame's counters in a small overlay at the top right of the window.
void statsWindow(const ppom::FrameStats& stats, float windowWidth)
{
    const ImGuiIO& io = ImGui::GetIO();
    ImGui::SetNextWindowPos(ImVec2(windowWidth - 8.0f, 8.0f), ImGuiCond_Always, ImVec2(1.0f, 0.0f));
    // Fixed width (the numbers change every frame; an auto-resized window would lag a frame behind).
    ImGui::SetNextWindowSize(ImVec2(ImGui::GetFontSize() * 20.0f, 0.0f), ImGuiCond_Always);
    ImGui::SetNextWindowBgAlpha(0.6f);
    ImGui::Begin("last frame", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize |
                                            ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoSavedSettings);
    ImGui::Text("frame rate       %10.1f fps", io.Framerate);
    ImGui::Text("frame (wall)     %10.3f ms", stats.wallMilliseconds);
    ImGui::Text("GPU timer        %10.3f ms", stats.gpuMilliseconds);
    ImGui::Text("fragment inv.    %10llu", (unsigned long long)stats.fragmentInvocations);
    ImGui::Text("  pipeline query %10llu", (unsigned long long)stats.pipelineFragmentInvocations);
    ImGui::Text("shaded fragments %10llu", (unsigned long long)stats.shadedFragments);
    ImGui::Text("march steps      %10llu", (unsigned long long)stats.marchSteps);
    ImGui::Text("  per shaded     %10.2f",
                stats.shadedFragments ? double(stats.marchSteps) / double(stats.shadedFragments) : 0.0);
    ImGui::Text("prisms drawn     %10llu", (unsigned long long)stats.prismsDrawn);
    ImGui::Text("triangles drawn  %10llu", (unsigned long long)stats.trianglesDrawn);
    ImGui::End();
}

// The settings panel and the counters; returns the sample file the user picked, or -1.
int drawPanel(PanelState& state, const View& view)
{
    const ImVec2 display = ImGui::GetIO().DisplaySize;  // window coordinates, not framebuffer pixels
    ImGui::SetNextWindowPos(ImVec2(8, 8), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(330, std::min(display.y - 16.0f, 600.0f)), ImGuiCond_FirstUseEver);
    ImGui::Begin("ppom");
    ImGui::PushItemWidth(-ImGui::GetFontSize() * 9.0f);  // room for the longest label
    int picked = sceneSection(state, view);
    if (!state.message.empty()) ImGui::TextColored(ImVec4(1.0f, 0.4f, 0.3f, 1.0f), "%s", state.message.c_str());
    if (ImGui::CollapsingHeader("method", ImGuiTreeNodeFlags_DefaultOpen)) methodSection(state.settings);
    if (ImGui::CollapsingHeader("march", ImGuiTreeNodeFlags_DefaultOpen)) marchSection(state.settings);
    if (ImGui::CollapsingHeader("light, shadows, AO", ImGuiTreeNodeFlags_DefaultOpen)) lightingSection(state);
    ImGui::PopItemWidth();
    ImGui::End();
    statsWindow(state.stats, display.x);
    return picked;
}

// ---- screenshot ---------------------------------------------------------------------------------

// Reads the back buffer of the default framebuffer (call before swapping) and writes it as RGB.
bool writeScreenshot(const std::string& path, int width, int height, std::string& error)
{
    const size_t row = size_t(width) * 3;
    std::vector<unsigned char> pixels(row * size_t(height)), image(pixels.size());
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    glReadBuffer(GL_BACK);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width, height, GL_RGB, GL_UNSIGNED_BYTE, pixels.data());
    for (int y = 0; y < height; ++y)  // GL rows go bottom to top, image rows top to bottom
        std::copy_n(pixels.data() + size_t(height - 1 - y) * row, row, image.data() + size_t(y) * row);
    auto out = OIIO::ImageOutput::create(path);
    if (!out) {
        error = path + ": " + OIIO::geterror();
        return false;
    }
    OIIO::ImageSpec spec(width, height, 3, OIIO::TypeDesc::UINT8);
    if (!out->open(path, spec) || !out->write_image(OIIO::TypeDesc::UINT8, image.data()) || !out->close()) {
        error = path + ": " + out->geterror();
        return false;
    }
    return true;
}

// ---- window and frame loop ----------------------------------------------------------------------

std::string glfwLastError;

GLFWwindow* createWindow(const Options& options, std::string& error)
{
    glfwSetErrorCallback([](int, const char* description) { glfwLastError = description; });
    if (!glfwInit()) {
        error = "cannot initialise GLFW: " + glfwLastError;
        return nullptr;
    }
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    GLFWwindow* window = glfwCreateWindow(options.width, options.height, "ppom-viewer", nullptr, nullptr);
    if (!window) {
        error = "cannot create a window with an OpenGL 4.5 core context: " + glfwLastError;
        return nullptr;
    }
    glfwMakeContextCurrent(window);
    if (epoxy_gl_version() < 45) {
        error = "the OpenGL context is version " + std::to_string(epoxy_gl_version()) + ", 4.5 is required";
        glfwDestroyWindow(window);
        return nullptr;
    }
    glfwSwapInterval(1);
    return window;
}

void setTitle(GLFWwindow* window, const View& view)
{
    glfwSetWindowTitle(window, ("ppom-viewer - " + fs::path(view.path).filename().string()).c_str());
}

void printFrameSummary(int frames, const ppom::FrameStats& stats)
{
    std::printf("frames: %d, renderer: %s\n", frames, reinterpret_cast<const char*>(glGetString(GL_RENDERER)));
    std::printf("prisms drawn: %llu, triangles drawn: %llu\n", (unsigned long long)stats.prismsDrawn,
                (unsigned long long)stats.trianglesDrawn);
    std::printf("fragment invocations: %llu, shaded fragments: %llu, march steps: %llu\n",
                (unsigned long long)stats.fragmentInvocations, (unsigned long long)stats.shadedFragments,
                (unsigned long long)stats.marchSteps);
}

struct Viewer {
    GLFWwindow* window = nullptr;
    View* view = nullptr;
    const SampleFolder* sample = nullptr;  // null: a file from the command line
    PanelState state;
    Sphere bounds;
    std::string renderError;  // the last one reported, so a failing variant is reported once
};

// Loads the sample file picked in the panel; on failure the panel shows why and the scene stays.
void switchSample(Viewer& v, int sample)
{
    std::string error;
    if (!switchView(v.sample->file(sample), *v.view, error)) {
        v.state.message = error;
        printError(error);
        return;
    }
    v.state.sample = sample;
    v.bounds = boundingSphere(v.view->scene);
    v.state.orbit = Orbit{};
    v.state.message.clear();
    setTitle(v.window, *v.view);
}

// One frame into the default framebuffer: input, panel, scene, then the UI on top (the renderer
// clears). Returns false with `error` set when the renderer fails.
bool drawFrame(Viewer& v, int width, int height, std::string& error)
{
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    updateOrbit(v.state.orbit, orbitCamera(v.bounds, v.state.orbit));
    int picked = drawPanel(v.state, *v.view);
    if (picked >= 0 && v.sample) switchSample(v, picked);
    ImGui::Render();
    if (width <= 0 || height <= 0) return true;  // minimised

    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    ppom::Camera camera = orbitCamera(v.bounds, v.state.orbit);
    bool ok = v.view->renderer->render(camera, v.state.light.direction(), v.state.settings, width, height, &v.state.stats,
                                       error);
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    return ok;
}

// Until the window closes or --frames are done; the screenshot is taken from the last frame.
int runFrames(Viewer& v, const Options& options)
{
    for (int frame = 1;; ++frame) {
        glfwPollEvents();
        bool last = glfwWindowShouldClose(v.window) || (options.frames > 0 && frame >= options.frames);
        int width = 0, height = 0;
        glfwGetFramebufferSize(v.window, &width, &height);
        std::string error;
        if (!drawFrame(v, width, height, error)) {
            if (options.frames > 0) {  // scripted: a failure is the result
                printError(error);
                return kGl;
            }
            if (error != v.renderError) printError(error);
            v.renderError = v.state.message = error;
        } else if (!v.renderError.empty()) {
            v.renderError.clear();
            v.state.message.clear();
        }
        if (last) {
            if (!options.screenshot.empty() && !writeScreenshot(options.screenshot, width, height, error)) {
                printError(error);
                return kWrite;
            }
            if (options.frames > 0) printFrameSummary(frame, v.state.stats);
            return kOk;
        }
        glfwSwapBuffers(v.window);
    }
}

void initImGui(GLFWwindow* window)
{
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini in the working directory
    ImGui::StyleColorsDark();
    ImGui_ImplGlfw_InitForOpenGL(window, true);  // chains GLFW's input callbacks
    ImGui_ImplOpenGL3_Init("#version 450");      // after the context is current: it loads GL itself
}

void shutdownImGui()
{
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
}

// Window, ImGui and renderer around the frame loop; everything GL goes before the window does.
int runViewer(const Options& options, View& view, const SampleFolder* sample, int sampleIndex)
{
    std::string error;
    GLFWwindow* window = createWindow(options, error);
    int code = kOk;
    if (!window || !uploadView(view, error)) {
        printError(error);
        code = kGl;
    } else {
        setTitle(window, view);
        initImGui(window);
        Viewer viewer;
        viewer.window = window;
        viewer.view = &view;
        viewer.sample = sample;
        viewer.state.sample = sampleIndex;
        viewer.bounds = boundingSphere(view.scene);
        code = runFrames(viewer, options);
        shutdownImGui();
    }
    view.renderer.reset();
    if (window) glfwDestroyWindow(window);
    glfwTerminate();
    return code;
}

bool parseSize(const std::string& text, int& width, int& height)
{
    char tail = 0;
    return std::sscanf(text.c_str(), "%dx%d%c", &width, &height, &tail) == 2 && width > 0 && height > 0 && width <= 8192 &&
           height <= 8192;
}

}  // namespace

int main(int argc, char** argv)
{
    Options options;
    std::string size = "1280x800";
    CLI::App app{"ppom-viewer: a cooked glTF in a window with prism POM, classic POM or the base mesh.\n"
                 "Without a file it cooks the built-in sample (sphere, cylinder) into a temporary folder."};
    // -i FILE like every other tool; the older positional FILE still works (one or the other).
    app.add_option("-i,--input,file", options.input, "cooked .gltf or .glb (default: the built-in sample)");
    app.add_option("--frames", options.frames, "render this many frames, then exit (for scripts)")->check(CLI::PositiveNumber);
    app.add_option("--screenshot", options.screenshot, "after the last frame, write the window to this PNG");
    app.add_option("--size", size, "window WIDTHxHEIGHT (default 1280x800)");
    ppom::cli::addMemoryBudgetOption(app, options.load.memoryBudget);
    app.set_version_flag("--version", ppom::cli::versionText("ppom-viewer"), "print the tool and format versions");
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e) == 0 ? kOk : kUsage;
    }
    if (!parseSize(size, options.width, options.height)) {
        printError("--size " + size + " is not WIDTHxHEIGHT");
        return kUsage;
    }

    // The file is loaded before a window opens: a bad file fails fast, and without a display.
    std::unique_ptr<SampleFolder> sample;
    std::string path = options.input;
    if (path.empty()) {
        sample = std::make_unique<SampleFolder>();
        std::string error;
        if (!sample->cook(error)) {
            printError(error);
            return kWrite;
        }
        path = sample->file(0);
    }
    View view;
    view.load = options.load;
    std::string error;
    if (!loadView(path, view, error)) {
        printError(error);
        return kLoad;
    }
    return runViewer(options, view, sample.get(), sample ? 0 : -1);
}
