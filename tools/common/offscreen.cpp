// offscreen.cpp - see offscreen.h.
#include "offscreen.h"

#include <epoxy/egl.h>
#include <epoxy/gl.h>

#include <OpenImageIO/imageio.h>

namespace ppom::tools {

std::unique_ptr<HeadlessContext> HeadlessContext::create(std::string& error)
{
    // Mesa's surfaceless platform (no display server, no window: ../shared/PLATFORM.md); on
    // drivers without it (NVIDIA), the first EGL device, then the default display.
    auto getPlatformDisplay = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
    auto queryDevices = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
    EGLint major = 0, minor = 0;
    EGLDisplay display = EGL_NO_DISPLAY;
    auto usable = [&](EGLDisplay d) { return d != EGL_NO_DISPLAY && eglInitialize(d, &major, &minor); };
    if (getPlatformDisplay) display = getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (!usable(display) && getPlatformDisplay && queryDevices) {
        EGLDeviceEXT devices[8];
        EGLint count = 0;
        if (queryDevices(8, devices, &count) && count > 0) display = getPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, devices[0], nullptr);
    }
    if (!usable(display)) display = eglGetDisplay(EGL_DEFAULT_DISPLAY);
    if (!usable(display)) {
        error = "cannot initialise an EGL display";
        return nullptr;
    }
    if (!eglBindAPI(EGL_OPENGL_API)) {
        error = "EGL has no desktop OpenGL";
        return nullptr;
    }
    const EGLint configAttributes[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
    EGLConfig config = nullptr;
    EGLint configs = 0;
    eglChooseConfig(display, configAttributes, &config, 1, &configs);
    const EGLint contextAttributes[] = {EGL_CONTEXT_MAJOR_VERSION, 4, EGL_CONTEXT_MINOR_VERSION, 5,
                                        EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
    EGLContext context = eglCreateContext(display, configs > 0 ? config : EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, contextAttributes);
    if (context == EGL_NO_CONTEXT || !eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context)) {
        error = "cannot create an OpenGL 4.5 core context";
        return nullptr;
    }
    auto out = std::unique_ptr<HeadlessContext>(new HeadlessContext());
    out->display_ = display;
    out->context_ = context;
    return out;
}

HeadlessContext::~HeadlessContext()
{
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(display_, context_);
    eglTerminate(display_);
}

std::string HeadlessContext::renderer() const
{
    const GLubyte* name = glGetString(GL_RENDERER);
    return name ? reinterpret_cast<const char*>(name) : "";
}

OffscreenTarget::OffscreenTarget(int width, int height) : width_(width), height_(height)
{
    glCreateRenderbuffers(1, &color_);
    glNamedRenderbufferStorage(color_, GL_RGBA8, width, height);
    glCreateRenderbuffers(1, &depth_);
    glNamedRenderbufferStorage(depth_, GL_DEPTH_COMPONENT32F, width, height);
    glCreateFramebuffers(1, &framebuffer_);
    glNamedFramebufferRenderbuffer(framebuffer_, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_);
    glNamedFramebufferRenderbuffer(framebuffer_, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_);
}

OffscreenTarget::~OffscreenTarget()
{
    glDeleteFramebuffers(1, &framebuffer_);
    glDeleteRenderbuffers(1, &color_);
    glDeleteRenderbuffers(1, &depth_);
}

void OffscreenTarget::bind() const { glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_); }

namespace {
template <typename T>
void flipRows(std::vector<T>& pixels, size_t rowElements, int height)
{
    for (int y = 0; y < height / 2; ++y)
        std::swap_ranges(pixels.begin() + std::ptrdiff_t(size_t(y) * rowElements),
                         pixels.begin() + std::ptrdiff_t(size_t(y + 1) * rowElements),
                         pixels.begin() + std::ptrdiff_t(size_t(height - 1 - y) * rowElements));
}
}  // namespace

std::vector<uint8_t> OffscreenTarget::readColor() const
{
    std::vector<uint8_t> rgba(size_t(width_) * size_t(height_) * 4);
    glFinish();
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    bind();
    glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
    flipRows(rgba, size_t(width_) * 4, height_);
    return rgba;
}

std::vector<float> OffscreenTarget::readDepth() const
{
    std::vector<float> depth(size_t(width_) * size_t(height_));
    bind();
    glReadPixels(0, 0, width_, height_, GL_DEPTH_COMPONENT, GL_FLOAT, depth.data());
    flipRows(depth, size_t(width_), height_);
    return depth;
}

std::vector<float> viewDepth(const std::vector<float>& window, float n, float f, bool zeroToOne)
{
    std::vector<float> out(window.size());
    for (size_t i = 0; i < window.size(); ++i) {
        float d = window[i];
        float ndc = 2.0f * d - 1.0f;
        out[i] = d >= 1.0f ? 0.0f : zeroToOne ? n * f / (f - d * (f - n)) : 2.0f * n * f / ((f + n) - ndc * (f - n));
    }
    return out;
}

namespace {
bool writeImage(const std::string& path, const void* data, int width, int height, int channels, OIIO::TypeDesc type)
{
    auto out = OIIO::ImageOutput::create(path);
    if (!out) return false;
    OIIO::ImageSpec spec(width, height, channels, type);
    return out->open(path, spec) && out->write_image(type, data) && out->close();
}
}  // namespace

bool writeColorPng(const std::string& path, const std::vector<uint8_t>& rgba, int width, int height)
{
    return writeImage(path, rgba.data(), width, height, 4, OIIO::TypeDesc::UINT8);
}

bool writeCoveragePng(const std::string& path, const std::vector<uint8_t>& rgba, int width, int height)
{
    std::vector<uint8_t> coverage(size_t(width) * size_t(height));
    for (size_t i = 0; i < coverage.size(); ++i) coverage[i] = rgba[i * 4 + 3] > 0 ? 255 : 0;
    return writeImage(path, coverage.data(), width, height, 1, OIIO::TypeDesc::UINT8);
}

bool writeDepthExr(const std::string& path, const std::vector<float>& depth, int width, int height)
{
    return writeImage(path, depth.data(), width, height, 1, OIIO::TypeDesc::FLOAT);
}

}  // namespace ppom::tools
