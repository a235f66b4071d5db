// shell.cpp - welded extrusion directions (bit-equal positions and a tolerance), adjacency, and
// the prism shell of one primitive.
#include "cook.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <unordered_map>

#include <ppom/format.h>

#include <ppom_core.h>

namespace ppom::cook {
namespace {

struct PositionKey {
    uint32_t bits[3];
    bool operator==(const PositionKey& o) const { return std::memcmp(bits, o.bits, sizeof bits) == 0; }
};
struct PositionKeyHash {
    size_t operator()(const PositionKey& k) const
    {
        uint64_t h = 1469598103934665603ull;
        for (uint32_t b : k.bits) h = (h ^ b) * 1099511628211ull;
        return size_t(h);
    }
};

PositionKey keyOf(glm::vec3 p)
{
    PositionKey key;
    for (int c = 0; c < 3; ++c) {
        float v = p[c] == 0.0f ? 0.0f : p[c];  // -0 and +0 are one position
        std::memcpy(&key.bits[c], &v, 4);
    }
    return key;
}

glm::vec3 normalizedOrZero(glm::vec3 v)
{
    float length = glm::length(v);
    return length > 1e-20f ? v / length : glm::vec3(0.0f);
}

// Angle-weighted face normals summed per welded position: the fallback where input normals are
// missing or cancel out.
std::vector<glm::vec3> faceNormalSums(const Geometry& g, const std::vector<uint32_t>& vertexToPosition, uint32_t count)
{
    std::vector<glm::vec3> sums(count, glm::vec3(0.0f));
    for (size_t t = 0; t + 2 < g.indices.size(); t += 3) {
        glm::vec3 p[3] = {g.positions[g.indices[t]], g.positions[g.indices[t + 1]], g.positions[g.indices[t + 2]]};
        glm::vec3 n = normalizedOrZero(glm::cross(p[1] - p[0], p[2] - p[0]));
        for (int k = 0; k < 3; ++k) {
            glm::vec3 e1 = normalizedOrZero(p[(k + 1) % 3] - p[k]), e2 = normalizedOrZero(p[(k + 2) % 3] - p[k]);
            float angle = std::acos(std::clamp(glm::dot(e1, e2), -1.0f, 1.0f));
            sums[vertexToPosition[g.indices[t + k]]] += angle * n;
        }
    }
    return sums;
}

// The cell of the tolerance grid a position falls in.
struct CellKey {
    int64_t c[3];
    bool operator==(const CellKey& o) const { return c[0] == o.c[0] && c[1] == o.c[1] && c[2] == o.c[2]; }
};
struct CellKeyHash {
    size_t operator()(const CellKey& k) const
    {
        uint64_t h = 1469598103934665603ull;
        for (int64_t c : k.c) h = (h ^ uint64_t(c)) * 1099511628211ull;
        return size_t(h);
    }
};

bool finite(glm::vec3 p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

// Clusters the distinct positions `points` (in order of first use) by representatives: point i
// joins the nearest representative within `tolerance` (ties: the earliest) or becomes one. The
// grid's cells are wider than the tolerance, so every representative in reach lies in the cells
// next to a point; each cell lists its representatives, and the nearest one is chosen by
// distance and index, so nothing depends on the hash table's order. Returns the cluster of each
// point, clusters numbered in order of their representatives.
std::vector<uint32_t> clusterByRepresentatives(const std::vector<glm::vec3>& points, double relativeTolerance,
                                               std::vector<uint32_t>& representatives)
{
    const size_t n = points.size();
    std::vector<uint32_t> cluster(n);
    representatives.clear();
    glm::dvec3 lo(INFINITY), hi(-INFINITY);
    for (glm::vec3 p : points)
        if (finite(p)) {
            lo = glm::min(lo, glm::dvec3(p));
            hi = glm::max(hi, glm::dvec3(p));
        }
    const double diagonal = lo.x <= hi.x ? glm::length(hi - lo) : 0.0;
    const double tolerance = relativeTolerance * diagonal;
    if (!(tolerance > 0.0) || !std::isfinite(tolerance)) {  // exact positions only
        for (size_t i = 0; i < n; ++i) {
            cluster[i] = uint32_t(i);
            representatives.push_back(uint32_t(i));
        }
        return cluster;
    }
    // Cells four tolerances wide (and no finer than 1e-12 of the diagonal, which keeps the cell
    // coordinates exact enough in double and int64): a point's tolerance ball reaches into the
    // neighbouring cell on an axis only where the point lies within a quarter cell of that side, so
    // most points look into one to eight cells, not 27.
    const double cell = 4.0 * std::max(tolerance, diagonal * 1e-12);
    const double reach = tolerance / cell + 1e-3;  // in cells, with a margin for the division's rounding
    auto cellOf = [&](glm::vec3 p) {
        glm::dvec3 q = glm::floor((glm::dvec3(p) - lo) / cell);
        return CellKey{{int64_t(q.x), int64_t(q.y), int64_t(q.z)}};
    };
    std::unordered_map<CellKey, uint32_t, CellKeyHash> head;  // cell -> its latest representative (cluster id)
    head.reserve(n);
    std::vector<uint32_t> next;                               // per cluster: the previous one in its cell
    const double tolerance2 = tolerance * tolerance;
    for (size_t i = 0; i < n; ++i) {
        const glm::vec3 p = points[i];
        uint32_t best = UINT32_MAX;
        double bestDistance2 = INFINITY;
        if (finite(p)) {
            const glm::dvec3 f = (glm::dvec3(p) - lo) / cell, q = glm::floor(f);
            const CellKey home{{int64_t(q.x), int64_t(q.y), int64_t(q.z)}};
            int64_t from[3], to[3];
            for (int a = 0; a < 3; ++a) {
                from[a] = f[a] - q[a] < reach ? -1 : 0;
                to[a] = f[a] - q[a] > 1.0 - reach ? 1 : 0;
            }
            for (int64_t dx = from[0]; dx <= to[0]; ++dx)
                for (int64_t dy = from[1]; dy <= to[1]; ++dy)
                    for (int64_t dz = from[2]; dz <= to[2]; ++dz) {
                        auto it = head.find(CellKey{{home.c[0] + dx, home.c[1] + dy, home.c[2] + dz}});
                        for (uint32_t c = it == head.end() ? UINT32_MAX : it->second; c != UINT32_MAX; c = next[c]) {
                            glm::dvec3 d = glm::dvec3(points[representatives[c]]) - glm::dvec3(p);
                            double d2 = glm::dot(d, d);
                            if (d2 <= tolerance2 && (d2 < bestDistance2 || (d2 == bestDistance2 && c < best))) {
                                best = c;
                                bestDistance2 = d2;
                            }
                        }
                    }
        }
        if (best == UINT32_MAX) {  // a new representative (non-finite positions stay alone)
            best = uint32_t(representatives.size());
            representatives.push_back(uint32_t(i));
            next.push_back(UINT32_MAX);
            if (finite(p)) {
                auto [it, inserted] = head.try_emplace(cellOf(p), best);
                if (!inserted) {
                    next[best] = it->second;
                    it->second = best;
                }
            }
        }
        cluster[i] = best;
    }
    return cluster;
}

}  // namespace

Weld weldDirections(const Geometry& g, double relativeTolerance)
{
    Weld weld;
    const size_t vertexCount = g.positions.size();
    weld.vertexToPosition.resize(vertexCount);
    // Bit-equal positions first, numbered in order of first use; then the tolerance's clusters.
    std::unordered_map<PositionKey, uint32_t, PositionKeyHash> ids;
    ids.reserve(vertexCount);
    std::vector<glm::vec3> unique;
    for (size_t v = 0; v < vertexCount; ++v) {
        auto [it, inserted] = ids.try_emplace(keyOf(g.positions[v]), uint32_t(ids.size()));
        if (inserted) unique.push_back(g.positions[v]);
        weld.vertexToPosition[v] = it->second;
    }
    std::vector<uint32_t> representatives;
    std::vector<uint32_t> cluster = clusterByRepresentatives(unique, relativeTolerance, representatives);
    for (uint32_t& id : weld.vertexToPosition) id = cluster[id];
    weld.positionCount = uint32_t(representatives.size());
    weld.toleranceMerges = uint32_t(unique.size() - representatives.size());
    weld.positions.reserve(weld.positionCount);
    for (uint32_t r : representatives) weld.positions.push_back(unique[r]);

    // Sum the distinct input normals at each position: a cube corner's three copies of +x, +y, +z
    // give the diagonal, a UV seam's two equal copies give that normal.
    std::vector<glm::vec3> sums(weld.positionCount, glm::vec3(0.0f));
    if (!g.normals.empty()) {
        std::vector<std::vector<glm::vec3>> distinct(weld.positionCount);
        for (size_t v = 0; v < vertexCount; ++v) {
            auto& list = distinct[weld.vertexToPosition[v]];
            glm::vec3 n = normalizedOrZero(g.normals[v]);
            if (std::find(list.begin(), list.end(), n) == list.end()) list.push_back(n);
        }
        for (uint32_t p = 0; p < weld.positionCount; ++p)
            for (const glm::vec3& n : distinct[p]) sums[p] += n;
    }
    std::vector<glm::vec3> faceSums;
    std::vector<glm::vec3> directions(weld.positionCount);
    for (uint32_t p = 0; p < weld.positionCount; ++p) {
        glm::vec3 d = normalizedOrZero(sums[p]);
        if (d == glm::vec3(0.0f)) {
            if (faceSums.empty()) faceSums = faceNormalSums(g, weld.vertexToPosition, weld.positionCount);
            d = normalizedOrZero(faceSums[p]);
            if (!g.normals.empty() || d == glm::vec3(0.0f)) ++weld.zeroDirections;
        }
        directions[p] = d;
    }
    weld.directions.resize(vertexCount);
    for (size_t v = 0; v < vertexCount; ++v) weld.directions[v] = directions[weld.vertexToPosition[v]];
    return weld;
}

std::vector<uint32_t> triangleAdjacency(const Geometry& g, const Weld& weld, const std::vector<uint8_t>& excluded)
{
    struct HalfEdge {
        uint64_t key;   // (min position id, max position id)
        uint32_t slot;  // triangle * 3 + edge
    };
    const size_t triangleCount = g.indices.size() / 3;
    std::vector<HalfEdge> edges;
    edges.reserve(triangleCount * 3);
    for (uint32_t t = 0; t < triangleCount; ++t) {
        if (!excluded.empty() && excluded[t]) continue;
        for (uint32_t k = 0; k < 3; ++k) {
            uint32_t a = weld.vertexToPosition[g.indices[t * 3 + k]];
            uint32_t b = weld.vertexToPosition[g.indices[t * 3 + (k + 1) % 3]];
            if (a == b) continue;  // collapsed edge of a degenerate triangle: no neighbour
            edges.push_back({(uint64_t(std::min(a, b)) << 32) | std::max(a, b), t * 3 + k});
        }
    }
    std::sort(edges.begin(), edges.end(),
              [](const HalfEdge& x, const HalfEdge& y) { return x.key != y.key ? x.key < y.key : x.slot < y.slot; });

    std::vector<uint32_t> adjacency(triangleCount * 3, format::kNeighborBoundary);
    for (size_t i = 0; i < edges.size();) {
        size_t j = i;
        while (j < edges.size() && edges[j].key == edges[i].key) ++j;
        if (j - i == 2) {
            uint32_t s0 = edges[i].slot, s1 = edges[i + 1].slot;
            adjacency[s0] = format::packNeighbor(s1 / 3, s1 % 3);
            adjacency[s1] = format::packNeighbor(s0 / 3, s0 % 3);
        } else if (j - i > 2) {
            for (size_t e = i; e < j; ++e) adjacency[edges[e].slot] = format::kNeighborNonManifold;
        }
        i = j;
    }
    return adjacency;
}

namespace {

// Degenerate: two corners welded into one position (bit-equal, or within the weld tolerance: a
// pole fan stored in float around a circle of radius 1e-16), or zero area in float.
bool isDegenerate(const Geometry& g, const Weld& weld, size_t t)
{
    uint32_t p0 = weld.vertexToPosition[g.indices[t * 3]], p1 = weld.vertexToPosition[g.indices[t * 3 + 1]],
             p2 = weld.vertexToPosition[g.indices[t * 3 + 2]];
    if (p0 == p1 || p1 == p2 || p0 == p2) return true;
    glm::vec3 a = g.positions[g.indices[t * 3]], b = g.positions[g.indices[t * 3 + 1]], c = g.positions[g.indices[t * 3 + 2]];
    return glm::cross(b - a, c - a) == glm::vec3(0.0f);
}

uint8_t slabDiagonals(const Geometry& g, const Weld& weld, size_t t)
{
    // From the welded positions' representatives: both sides of an edge whose corners the
    // tolerance welded decide from the same numbers (bit-equal positions: the same as their own).
    uint8_t bits = 0;
    for (int k = 0; k < 3; ++k) {
        uint32_t ia = g.indices[t * 3 + size_t(k)], ib = g.indices[t * 3 + size_t((k + 1) % 3)];
        glm::vec3 a = weld.positions[weld.vertexToPosition[ia]], b = weld.positions[weld.vertexToPosition[ib]];
        if (core::slabSplitsBottomStartToTopEnd(a, b, weld.directions[ia], weld.directions[ib]))
            bits |= uint8_t(1u << k);
    }
    return bits;
}

// The stored texel value nearest to height w (glTF units) whose height is on w's side toward
// the base: the clamp never rounds outward into the fold.
uint16_t texelAtOrInside(double w, double scale, double offset, bool above)
{
    double t = (w - offset) / scale * double(format::kHeightTexelMax);
    // Heights grow with t when scale > 0: an upper limit rounds t down, a lower limit up.
    bool down = above == (scale > 0.0);
    t = down ? std::floor(t) : std::ceil(t);
    return uint16_t(std::clamp(t, 0.0, double(format::kHeightTexelMax)));
}

}  // namespace

bool foldFreeRange(const glm::dvec3 v[3], const glm::dvec3 n[3], double& wBelow, double& wAbove)
{
    wBelow = -INFINITY;
    wAbove = INFINITY;
    // cross(e1 + w f1, e2 + w f2) = c0 + w c1 + w^2 c2
    glm::dvec3 e1 = v[1] - v[0], e2 = v[2] - v[0], f1 = n[1] - n[0], f2 = n[2] - n[0];
    glm::dvec3 c0 = glm::cross(e1, e2), c1 = glm::cross(e1, f2) + glm::cross(f1, e2), c2 = glm::cross(f1, f2);
    bool regular = true;
    for (int k = 0; k < 3; ++k) {
        if (n[k] == glm::dvec3(0.0)) continue;  // a zero direction: that corner never moves
        double a = glm::dot(c0, n[k]), b = glm::dot(c1, n[k]), c = glm::dot(c2, n[k]);
        double scale = glm::length(c0) * glm::length(n[k]);
        if (!(a > 1e-12 * scale)) {
            regular = false;
            continue;
        }
        // Roots of a + b w + c w^2 (a > 0), cancellation-free.
        double roots[2];
        int count = 0;
        if (c == 0.0) {
            if (b != 0.0) roots[count++] = -a / b;
        } else {
            double disc = b * b - 4.0 * a * c;
            if (disc >= 0.0) {
                double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));
                if (q != 0.0) roots[count++] = a / q;
                roots[count++] = q / c;
            }
        }
        for (int i = 0; i < count; ++i) {
            if (roots[i] > 0.0) wAbove = std::min(wAbove, roots[i]);
            if (roots[i] < 0.0) wBelow = std::max(wBelow, roots[i]);
        }
    }
    return regular;
}

namespace {

// Stored texel value -> glTF units of height.
double texelToUnits(const ShellParams& params, uint16_t t)
{
    return format::heightOfTexel(params.valueScale, params.valueOffset, t);
}

// Per triangle, before any is made a prism.
struct TriangleBounds {
    std::vector<HeightBounds> bounds;
    std::vector<uint8_t> degenerate;
};

// The height bounds of every non-degenerate triangle: the expensive part, so parallel, written
// by index and therefore deterministic.
TriangleBounds boundTriangles(const Geometry& g, const Weld& weld, const ShellParams& params, size_t triangleCount)
{
    TriangleBounds out;
    out.bounds.resize(triangleCount);
    out.degenerate.resize(triangleCount);
    parallelFor(triangleCount, params.threads, [&](size_t begin, size_t end) {
        for (size_t t = begin; t < end; ++t) {
            out.degenerate[t] = isDegenerate(g, weld, t);
            if (out.degenerate[t]) continue;
            glm::vec2 uv[3];
            for (int k = 0; k < 3; ++k) uv[k] = params.uvTransform.apply(g.uvs[g.indices[t * 3 + size_t(k)]]);
            out.bounds[t] = triangleHeightBounds(*params.level0, params.wrapS, params.wrapT, uv[0], uv[1], uv[2]);
        }
    });
    return out;
}

// Prisms: every triangle whose displacement is not zero. A collapsed range away from zero is
// still a prism (a flat surface lifted off the base), of zero thickness. Returns the prism of
// each triangle, UINT32_MAX for none.
std::vector<uint32_t> selectPrisms(const TriangleBounds& triangles, const ShellParams& params, Shell& shell)
{
    const size_t triangleCount = triangles.bounds.size();
    std::vector<uint32_t> prismOfTriangle(triangleCount, UINT32_MAX);
    for (size_t t = 0; t < triangleCount; ++t) {
        if (triangles.degenerate[t]) {
            ++shell.degenerateTriangles;
            continue;
        }
        const HeightBounds& b = triangles.bounds[t];
        bool flat = b.lo == b.hi && std::abs(texelToUnits(params, b.lo)) <= params.flatTolerance;
        if (flat) {
            ++shell.flatTriangles;
            continue;
        }
        prismOfTriangle[t] = uint32_t(shell.prismTriangles.size());
        shell.prismTriangles.push_back(uint32_t(t));
        shell.bounds.push_back(b);
    }
    return prismOfTriangle;
}

// Clamps prism p's height range into the range where its prism does not fold, counting slivers,
// inverted and folded prisms in `shell`.
void clampToFoldFreeRange(const Geometry& g, const Weld& weld, const ShellParams& params, size_t p, Shell& shell)
{
    size_t t = shell.prismTriangles[p];
    glm::dvec3 v[3], n[3];
    for (int k = 0; k < 3; ++k) {
        uint32_t i = g.indices[t * 3 + size_t(k)];
        v[k] = glm::dvec3(g.positions[i]);
        n[k] = glm::dvec3(weld.directions[i]);
    }
    double area2 = glm::length(glm::cross(v[1] - v[0], v[2] - v[0]));
    double longest = std::max({glm::length(v[1] - v[0]), glm::length(v[2] - v[1]), glm::length(v[0] - v[2])});
    if (area2 < kSliverRatio * longest * longest) ++shell.sliverTriangles;
    double wBelow, wAbove;
    if (!foldFreeRange(v, n, wBelow, wAbove)) {
        ++shell.invertedPrisms;
        return;
    }
    HeightBounds& b = shell.bounds[p];
    double w0 = texelToUnits(params, b.lo), w1 = texelToUnits(params, b.hi);
    double lo = std::min(w0, w1), hi = std::max(w0, w1);
    double limitAbove = kFoldClampFraction * wAbove, limitBelow = kFoldClampFraction * wBelow;
    if (lo >= limitBelow && hi <= limitAbove) return;
    if (params.valueScale == 0.0) {  // every texel value is the same height: nothing to clamp to
        ++shell.invertedPrisms;
        return;
    }
    HeightBounds clamped = b;
    for (uint16_t* texel : {&clamped.lo, &clamped.hi}) {
        double w = texelToUnits(params, *texel);
        if (w > limitAbove) *texel = texelAtOrInside(limitAbove, params.valueScale, params.valueOffset, true);
        if (w < limitBelow) *texel = texelAtOrInside(limitBelow, params.valueScale, params.valueOffset, false);
    }
    if (clamped.lo > clamped.hi) std::swap(clamped.lo, clamped.hi);
    double c0 = texelToUnits(params, clamped.lo), c1 = texelToUnits(params, clamped.hi);
    if (std::max(c0, c1) > limitAbove || std::min(c0, c1) < limitBelow) {
        // No stored texel value lies inside the fold-free range (the height map's scale and
        // offset start past the fold): nothing to clamp to.
        ++shell.invertedPrisms;
        return;
    }
    ++shell.foldedPrisms;
    b = clamped;
    shell.largestFoldCut = std::max(shell.largestFoldCut, (hi - lo) - std::abs(c1 - c0));
}

// One warning per kind of bad prism; degenerate triangles too (valid glTF: the validator only
// reports them), or an error where params.skipDegenerate is off.
void reportBadPrisms(const Shell& shell, const ShellParams& params, const std::string& where, std::vector<std::string>& warnings)
{
    if (shell.foldedPrisms > 0) {
        char cut[32];
        std::snprintf(cut, sizeof cut, "%.6g", shell.largestFoldCut);
        warnings.push_back(where + ": " + std::to_string(shell.foldedPrisms) +
                           " prisms fold over inside their height range (extrusion directions converge, as in concave "
                           "regions, and top corners cross); their ranges were clamped to 90 % of the fold height, "
                           "which flattens the relief there (largest cut: " + cut + " units)");
    }
    if (shell.invertedPrisms > 0)
        warnings.push_back(where + ": " + std::to_string(shell.invertedPrisms) +
                           " prisms are inverted (an extrusion direction lies on or behind its triangle, e.g. normals "
                           "opposite to the winding, or the whole height range lies past a fold that no stored height "
                           "reaches below); kept as they are, expect missing or doubled relief there");
    if (shell.sliverTriangles > 0)
        warnings.push_back(where + ": " + std::to_string(shell.sliverTriangles) +
                           " sliver triangles (height below 1e-3 of the longest edge); their prisms are kept, but ray "
                           "tests and UV gradients in float lose precision on them");

    if (shell.degenerateTriangles > 0) {
        std::string message = where + ": " + std::to_string(shell.degenerateTriangles) +
                              " degenerate triangles (repeated or coincident corners, corners within the weld tolerance, or "
                              "zero area)";
        if (!params.skipDegenerate) fail(Status::Load, message);
        warnings.push_back(message + " get no prism");
    }
}

// Neighbour links between prisms (a neighbour triangle without a prism is "flat") and each
// prism's slab diagonals.
void linkPrisms(const Geometry& g, const Weld& weld, const std::vector<uint8_t>& degenerate,
                const std::vector<uint32_t>& prismOfTriangle, Shell& shell)
{
    std::vector<uint32_t> adjacency = triangleAdjacency(g, weld, degenerate);
    shell.neighbors.reserve(shell.prismTriangles.size() * 3);
    shell.diagonals.reserve(shell.prismTriangles.size());
    for (uint32_t t : shell.prismTriangles) {
        for (int k = 0; k < 3; ++k) {
            uint32_t link = adjacency[t * 3 + size_t(k)];
            if (format::isNeighborLink(link)) {
                uint32_t other = prismOfTriangle[format::neighborPrism(link)];
                link = other == UINT32_MAX ? format::kNeighborFlat : format::packNeighbor(other, format::neighborEdge(link));
            }
            shell.boundaryEdges += link == format::kNeighborBoundary;
            shell.nonManifoldEdges += link == format::kNeighborNonManifold;
            shell.neighbors.push_back(link);
        }
        shell.diagonals.push_back(slabDiagonals(g, weld, t));
    }
}

}  // namespace

// Stages: check -> weld -> bound every triangle -> select prisms -> clamp folds -> warn -> link.
Shell buildShell(const Geometry& g, const ShellParams& params, const std::string& where, std::vector<std::string>& warnings)
{
    Shell shell;
    const size_t triangleCount = g.indices.size() / 3;
    shell.triangleCount = uint32_t(triangleCount);
    // cook.cpp passes a primitive without its UV set through; a caller that does not is wrong.
    if (g.uvs.empty()) fail(Status::Load, where + ": has a height map but no texture coordinates for it");
    // Neighbour links pack a triangle or prism index with a 2-bit edge into 32 bits.
    if (triangleCount > format::kMaxPrismCount) fail(Status::Unsupported, where + ": more than 2^30 - 1 triangles");
    Weld weld = weldDirections(g, params.weldTolerance);
    shell.zeroDirections = weld.zeroDirections;
    shell.toleranceMerges = weld.toleranceMerges;
    if (weld.zeroDirections > 0)
        warnings.push_back(where + ": " + std::to_string(weld.zeroDirections) +
                           " positions have normals that cancel out; extruded along face normals or not at all");

    TriangleBounds triangles = boundTriangles(g, weld, params, triangleCount);
    std::vector<uint32_t> prismOfTriangle = selectPrisms(triangles, params, shell);
    for (size_t p = 0; p < shell.prismTriangles.size(); ++p) clampToFoldFreeRange(g, weld, params, p, shell);
    reportBadPrisms(shell, params, where, warnings);
    linkPrisms(g, weld, triangles.degenerate, prismOfTriangle, shell);
    shell.extrusion = std::move(weld.directions);
    return shell;
}

}  // namespace ppom::cook
