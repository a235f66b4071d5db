// draw_lists.cpp - the arrays a GPU backend derives from a primitive at upload (runtime.h): GL-free,
// so that the loader's fuzz target checks them along with what it loads.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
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

    // The height of hull vertex `s` (prism * 24 + slot), as ppomHullSlotVertex computes it.
    double heightOfSlot(uint32_t s) const
    {
        const uint32_t prism = s / 24u;
        const int code = int(s % 24u) / 3;
        if (code == kTop || code == kBottom) return code == kTop ? high(prism) : low(prism);
        const uint32_t other = neighbor(prism, (code - kStripFoot) % 3) >> 2;
        return code < kInnerHead ? std::max(high(other), low(prism)) : std::min(low(other), high(prism));
    }
    // The base vertex under hull vertex `s`.
    uint32_t baseVertexOfSlot(uint32_t s) const { return p_.indices[size_t(p_.prismTriangles[s / 24u]) * 3 + (s % 24u) % 3u]; }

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

// The base vertices' vertex lines: one id per distinct (position, extrusion direction), bit for
// bit, so that a seam's split vertices share their line (the hull's points on it are the same floats).
// (Sorted, not hashed or mapped: a million-triangle mesh takes a fraction of a second.)
std::vector<uint32_t> vertexLines(const Primitive& p, uint32_t& lineCount)
{
    using Key = std::array<uint32_t, 6>;
    std::vector<std::pair<Key, uint32_t>> keys(p.vertexCount());
    for (size_t v = 0; v < keys.size(); ++v) {
        std::memcpy(keys[v].first.data(), &p.positions[v * 3], 12);
        std::memcpy(keys[v].first.data() + 3, &p.extrusion[v * 3], 12);
        keys[v].second = uint32_t(v);
    }
    std::sort(keys.begin(), keys.end());
    std::vector<uint32_t> line(keys.size());
    lineCount = 0;
    for (size_t k = 0; k < keys.size(); ++k) {
        if (k > 0 && keys[k].first != keys[k - 1].first) ++lineCount;
        line[keys[k].second] = lineCount;
    }
    lineCount += keys.empty() ? 0 : 1;
    return line;
}

// The hull vertices on each vertex line by height (ties by slot): line L's are
// byLine[start[L] .. start[L + 1]). Bucketed by line in slot order, each bucket (a vertex's ring,
// a few points) then sorted: linear in the hull's size.
struct LinePoints {
    struct Point {
        double height;
        uint32_t slot;
        bool operator<(const Point& o) const { return height != o.height ? height < o.height : slot < o.slot; }
    };
    std::vector<Point> byLine;
    std::vector<uint32_t> start;

    LinePoints(const HullIndexer& hull, const std::vector<uint32_t>& lineOfVertex, uint32_t lineCount, uint32_t slotCount,
               const std::vector<uint32_t>& triangles)
    {
        std::vector<uint8_t> used(slotCount, 0);
        for (uint32_t s : triangles) used[s] = 1;
        start.assign(size_t(lineCount) + 1, 0);
        for (uint32_t s = 0; s < slotCount; ++s)
            if (used[s]) ++start[lineOfVertex[hull.baseVertexOfSlot(s)] + 1];
        for (size_t l = 1; l < start.size(); ++l) start[l] += start[l - 1];
        byLine.resize(start.back());
        std::vector<uint32_t> fill(start.begin(), start.end() - 1);
        for (uint32_t s = 0; s < slotCount; ++s)
            if (used[s]) byLine[fill[lineOfVertex[hull.baseVertexOfSlot(s)]]++] = {hull.heightOfSlot(s), s};
        for (uint32_t l = 0; l < lineCount; ++l) std::sort(byLine.begin() + start[l], byLine.begin() + start[l + 1]);
    }

    // The hull vertices strictly between heights h0 and h1 on `line`, one per height (its lowest
    // slot: a point is one vertex whichever prism names it), in order from h0 to h1. Found by
    // bisection: a pole's line holds every point of its fan (thousands on a million-triangle UV
    // sphere), scanned whole before for each of its strips' edges.
    void between(uint32_t line, double h0, double h1, std::vector<uint32_t>& out) const
    {
        const double lo = std::min(h0, h1), hi = std::max(h0, h1);
        size_t begin = out.size();
        const auto first = byLine.begin() + start[line], last = byLine.begin() + start[size_t(line) + 1];
        auto it = std::upper_bound(first, last, lo, [](double h, const Point& p) { return h < p.height; });
        for (; it != last && it->height < hi; ++it)
            if (it == first || (it - 1)->height != it->height) out.push_back(it->slot);
        if (h0 > h1) std::reverse(out.begin() + long(begin), out.end());
    }
};

// Splits every hull edge that runs along a vertex line at the heights of the other hull vertices
// on that line, so no corner lies inside another face's edge (a T-junction: where prisms of
// different tops meet at a vertex, a strip's edge from the lowest top to the highest passes the
// other tops' corners, and the rasterizer's snap can open a crack between them). Each such triangle
// becomes a fan from its opposite corner over the split edge, in its own plane (the same area; the
// hull stays conservative), first vertex its own prism's, the one the flat prism varying takes
// (the backends set the first vertex as provoking). A point on a line is one vertex whichever
// prism names it: the same floats.
std::vector<uint32_t> splitVertexLineEdges(const HullIndexer& hull, const Primitive& p, const std::vector<uint32_t>& triangles)
{
    uint32_t lineCount = 0;
    const std::vector<uint32_t> lineOfVertex = vertexLines(p, lineCount);
    auto lineOf = [&](uint32_t s) { return lineOfVertex[hull.baseVertexOfSlot(s)]; };
    const LinePoints points(hull, lineOfVertex, lineCount, uint32_t(p.prismCount() * 24), triangles);
    std::vector<uint32_t> out, chain;
    out.reserve(triangles.size() * 2);
    for (size_t t = 0; t + 2 < triangles.size(); t += 3) {
        const uint32_t* v = &triangles[t];
        int edge = -1;  // the edge v[edge] -> v[edge + 1] along one line, if any
        for (int e = 0; e < 3 && edge < 0; ++e)
            if (lineOf(v[e]) == lineOf(v[(e + 1) % 3]) && hull.heightOfSlot(v[e]) != hull.heightOfSlot(v[(e + 1) % 3])) edge = e;
        if (edge < 0) {
            out.insert(out.end(), v, v + 3);
            continue;
        }
        const uint32_t from = v[edge], to = v[(edge + 1) % 3], apex = v[(edge + 2) % 3];
        chain.assign(1, from);
        points.between(lineOf(from), hull.heightOfSlot(from), hull.heightOfSlot(to), chain);
        chain.push_back(to);
        if (chain.size() == 2) {
            out.insert(out.end(), v, v + 3);
            continue;
        }
        for (size_t k = 0; k + 1 < chain.size(); ++k) out.insert(out.end(), {apex, chain[k], chain[k + 1]});
    }
    return out;
}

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
        std::vector<uint32_t> faces;
        for (uint32_t k = 0; k < p.prismCount(); ++k) hull.addOuterSide(k, faces);
        for (uint32_t k = 0; out.openShell && k < p.prismCount(); ++k) hull.addInnerSide(k, faces);
        out.hullIndices = splitVertexLineEdges(hull, p, faces);
    }
    return out;
}

}  // namespace ppom
