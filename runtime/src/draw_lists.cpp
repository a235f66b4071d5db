// draw_lists.cpp - the arrays a GPU backend derives from a primitive at upload (runtime.h): GL-free,
// so that the loader's fuzz target checks them along with what it loads.
#include <algorithm>
#include <cmath>
#include <limits>

#include <ppom/format.h>
#include <ppom/runtime.h>

namespace ppom {
namespace {

// The boundary hull's faces as ppomHullFaceCorner draws them, by the slots of ppomHullSlotVertex.
// Heights in double: distinct texels are distinct heights, and the shader's float heights are a
// monotone function of the texel, so a strip empty here is empty (or a zero-area sliver) there.
class HullIndexer {
public:
    HullIndexer(const Primitive& p, float scale, float offset) : p_(p), scale_(scale), offset_(offset) {}

    void addOuterSide(uint32_t prism, std::vector<uint32_t>& out) const
    {
        for (int c = 0; c < 3; ++c) out.push_back(slot(prism, kTop, c));
        for (int k = 0; k < 3; ++k) {
            Height foot = {kBottom, low(prism)};
            if (uint32_t link = neighbor(prism, k); shared(link)) {
                double top = high(link >> 2);
                if (top > foot.w) foot = {kStripFoot + k, top};
            }
            addSlab(prism, k, foot, {kTop, high(prism)}, out);
        }
    }

    void addInnerSide(uint32_t prism, std::vector<uint32_t>& out) const
    {
        for (int c : {0, 2, 1}) out.push_back(slot(prism, kBottom, c));  // wound outward, as the bottom face
        for (int k = 0; k < 3; ++k) {
            uint32_t link = neighbor(prism, k);
            if (!shared(link)) continue;  // a slab without a neighbour is the outer side's, drawn whole
            Height head = {kTop, high(prism)};
            if (double bottom = low(link >> 2); bottom < head.w) head = {kInnerHead + k, bottom};
            addSlab(prism, k, {kBottom, low(prism)}, head, out);
        }
    }

private:
    // ppomHullSlotVertex's heights: slot = 3 * height + corner.
    enum : int { kTop = 0, kBottom = 1, kStripFoot = 2, kInnerHead = 5 };
    struct Height {
        int code;
        double w;
    };

    static uint32_t slot(uint32_t prism, int height, int corner) { return prism * 24u + uint32_t(3 * height + corner); }
    static bool shared(uint32_t link) { return link < 0xFFFFFFFCu; }  // below every sentinel (PPOM_NEIGHBOR_SENTINELS)
    uint32_t neighbor(uint32_t prism, int k) const { return p_.neighbors[size_t(prism) * 3 + size_t(k)]; }
    double heightOf(uint32_t texel) const { return double(scale_) * double(texel) / 65535.0 + double(offset_); }
    double low(uint32_t prism) const { return std::min(heightOf(p_.bounds[prism] & 0xFFFFu), heightOf(p_.bounds[prism] >> 16)); }
    double high(uint32_t prism) const { return std::max(heightOf(p_.bounds[prism] & 0xFFFFu), heightOf(p_.bounds[prism] >> 16)); }

    // Slab k's quad a0 b0 b1 a1 from `bottom` to `top`, split on the cooker's diagonal; nothing
    // where it is empty.
    void addSlab(uint32_t prism, int k, Height bottom, Height top, std::vector<uint32_t>& out) const
    {
        if (!(bottom.w < top.w)) return;
        const int k1 = k == 2 ? 0 : k + 1;
        const bool startToEnd = ((p_.diagonals[prism] >> uint32_t(k)) & 1u) != 0u;
        auto quadCorner = [&](int c) { return slot(prism, c < 2 ? bottom.code : top.code, (c == 0 || c == 3) ? k : k1); };
        for (int c : {0, 1, startToEnd ? 2 : 3}) out.push_back(quadCorner(c));
        for (int c : {startToEnd ? 0 : 1, 2, 3}) out.push_back(quadCorner(c));
    }

    const Primitive& p_;
    float scale_, offset_;
};

}  // namespace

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
    out.openShell = std::any_of(p.neighbors.begin(), p.neighbors.end(), [](uint32_t link) {
        return link == format::kNeighborBoundary || link == format::kNeighborNonManifold;
    });
    if (p.prismCount() > 0 && p.prismCount() < size_t(UINT32_MAX / 24u)) {
        HullIndexer hull(p, scale, offset);
        for (uint32_t k = 0; k < p.prismCount(); ++k) hull.addOuterSide(k, out.hullIndices);
        for (uint32_t k = 0; out.openShell && k < p.prismCount(); ++k) hull.addInnerSide(k, out.hullIndices);
    }
    return out;
}

}  // namespace ppom
