// offscreen.h - headless OpenGL 4.5 (EGL surfaceless on Mesa) and an offscreen framebuffer with
// read-back: what ppom-render and the render tests draw into.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace ppom::tools {

// A current OpenGL 4.5 core context with no window. Null with `error` set when none can be made.
class HeadlessContext {
public:
    static std::unique_ptr<HeadlessContext> create(std::string& error);
    ~HeadlessContext();
    std::string renderer() const;  // GL_RENDERER

private:
    HeadlessContext() = default;
    void* display_ = nullptr;
    void* context_ = nullptr;
};

// An RGBA8 + 32-bit float depth framebuffer, bound by bind().
class OffscreenTarget {
public:
    OffscreenTarget(int width, int height);
    ~OffscreenTarget();
    void bind() const;
    int width() const { return width_; }
    int height() const { return height_; }
    // Rows top to bottom (image order), RGBA8.
    std::vector<uint8_t> readColor() const;
    // Rows top to bottom, window-space depth 0..1 (1 = nothing drawn).
    std::vector<float> readDepth() const;

private:
    int width_, height_;
    unsigned framebuffer_ = 0, color_ = 0, depth_ = 0;
};

// Window-space depth (0..1, 1 = empty) to view-space depth along the camera axis (0 = empty).
// zeroToOne: the projection maps clip z/w to 0..1 (Vulkan, Direct3D), else -1..1 (OpenGL).
std::vector<float> viewDepth(const std::vector<float>& window, float nearPlane, float farPlane, bool zeroToOne = false);

// PNG writers (OpenImageIO): RGBA8 colour, 8-bit coverage (alpha > 0), and depth as a float EXR.
bool writeColorPng(const std::string& path, const std::vector<uint8_t>& rgba, int width, int height);
bool writeCoveragePng(const std::string& path, const std::vector<uint8_t>& rgba, int width, int height);
bool writeDepthExr(const std::string& path, const std::vector<float>& depth, int width, int height);

}  // namespace ppom::tools
