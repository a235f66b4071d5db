// ppom/vk_renderer.h - the Vulkan 1.2 backend: replays the draw plan (render_plan.h) with SPIR-V
// that glslang built at build time from the GLSL or the HLSL entry points, headless (an offscreen
// image and a readback; no window, no swapchain). It owns its instance and device: the worked
// example of docs/engine-integration.md, and what ppom-render --api vulkan draws with. An engine
// with its own device takes the plan, the binding table (bindings.h) and the installed SPIR-V
// modules instead.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "render.h"
#include "runtime.h"

namespace ppom {

struct VkRendererOptions {
    // VK_LAYER_KHRONOS_validation (with synchronization validation where the layer offers it) on;
    // create() fails when the layer is not installed, and render() fails on any error or warning
    // it reports.
    bool validation = false;
};

class VkRenderer {
public:
    // Creates the instance and device and uploads the scene, which must outlive the renderer.
    // Null with `error` set (naming what is missing: the loader, a device, the validation layer,
    // a format or feature) when Vulkan cannot be used.
    static std::unique_ptr<VkRenderer> create(const CookedScene& scene, const VkRendererOptions& options, std::string& error);
    virtual ~VkRenderer() = default;

    // Clears and draws the whole scene into the renderer's own width x height target. `stats` may
    // be null. False with `error` set on a Vulkan failure or a validation message.
    virtual bool render(const Camera& camera, const DirectionalLight& light, const RenderSettings& settings, int width,
                        int height, FrameStats* stats, std::string& error) = 0;

    // The last frame: RGBA8 rows top to bottom, and window depth 0..1 (1 = nothing drawn), rows
    // top to bottom (what tools/common/offscreen.h reads from OpenGL).
    virtual std::vector<uint8_t> readColor() const = 0;
    virtual std::vector<float> readDepth() const = 0;

    virtual std::string deviceName() const = 0;
    // Messages of severity warning or error the validation layer reported (all frames).
    virtual const std::vector<std::string>& validationMessages() const = 0;
};

}  // namespace ppom
