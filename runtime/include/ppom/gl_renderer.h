// ppom/gl_renderer.h - the OpenGL 4.5 backend: uploads a CookedScene and draws it with prism POM,
// classic POM on the base mesh, or the plain base mesh, replaying the draw plan (render_plan.h).
//
// Needs a current OpenGL 4.5 core context on the calling thread for every call (create, render,
// destruction). Draws into the currently bound framebuffer; the caller owns the context.
#pragma once

#include <memory>
#include <string>

#include "render.h"
#include "runtime.h"

namespace ppom {

class GlRenderer {
public:
    // Uploads the scene, which must outlive the renderer. Returns null with `error` set when
    // shaders fail to build or the context lacks OpenGL 4.5.
    static std::unique_ptr<GlRenderer> create(const CookedScene& scene, std::string& error);
    virtual ~GlRenderer() = default;

    // Clears and draws the whole scene into the bound framebuffer of size width x height.
    // `stats` may be null. Returns false with `error` set if a shader variant fails to build.
    virtual bool render(const Camera& camera, const DirectionalLight& light, const RenderSettings& settings, int width,
                        int height, FrameStats* stats, std::string& error) = 0;
};

}  // namespace ppom
