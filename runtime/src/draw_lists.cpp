// draw_lists.cpp - the arrays a GPU backend derives from a primitive at upload (runtime.h): GL-free,
// so that the loader's fuzz target checks them along with what it loads.
#include <algorithm>
#include <cmath>
#include <limits>

#include <ppom/format.h>
#include <ppom/runtime.h>

namespace ppom {

DrawLists drawLists(const CookedScene& scene, const Primitive& p)
{
    DrawLists out;
    out.allTriangles.resize(p.triangleCount());
    std::vector<bool> hasPrism(p.triangleCount(), false);
    for (uint32_t t : p.prismTriangles) hasPrism[t] = true;
    for (uint32_t t = 0; t < out.allTriangles.size(); ++t) {
        out.allTriangles[t] = t;
        if (!hasPrism[t]) out.flatTriangles.push_back(t);
    }
    const Material* m = p.material >= 0 ? &scene.materials[size_t(p.material)] : nullptr;
    const float scale = m ? m->heightScale : 0.0f, offset = m ? m->heightOffset : 0.0f;
    if (p.prismCount() > 0) {
        std::fill(out.shellMin, out.shellMin + 3, std::numeric_limits<float>::max());
        std::fill(out.shellMax, out.shellMax + 3, -std::numeric_limits<float>::max());
    }
    for (size_t k = 0; k < p.prismCount(); ++k) {
        const uint32_t b = p.bounds[k];
        // As the shader turns texels into units; w = 0 for a faded-out height.
        const float ws[3] = {format::heightOfTexel(scale, offset, b & 0xFFFFu), format::heightOfTexel(scale, offset, b >> 16), 0.0f};
        out.reliefExtent = std::max({out.reliefExtent, std::abs(ws[0]), std::abs(ws[1])});
        for (uint32_t c = 0; c < 3; ++c) {
            const size_t v = p.indices[size_t(p.prismTriangles[k]) * 3 + c];
            for (float w : ws)
                for (int i = 0; i < 3; ++i) {
                    const float x = p.positions[v * 3 + size_t(i)] + w * p.extrusion[v * 3 + size_t(i)];
                    out.shellMin[i] = std::min(out.shellMin[i], x);
                    out.shellMax[i] = std::max(out.shellMax[i], x);
                }
        }
    }
    return out;
}

}  // namespace ppom
