// micromesh.cpp - see micromesh.h.
#include "micromesh.h"

#include <algorithm>
#include <cmath>
#include <tuple>

#include <glm/glm.hpp>
#include <glm/gtc/type_ptr.hpp>

namespace ppom::reference {
namespace {

int wrap(int i, int n, Wrap mode)
{
    if (mode == Wrap::Clamp) return std::clamp(i, 0, n - 1);
    if (mode == Wrap::Mirror) {
        int m = ((i % (2 * n)) + 2 * n) % (2 * n);
        return m < n ? m : 2 * n - 1 - m;
    }
    return ((i % n) + n) % n;
}

// The height map as the GPU filters level 0 (bilinear, texel centres at +1/2), in double.
double bilinear(const HeightMap& map, glm::dvec2 uv)
{
    const HeightLevel& l = map.levels[0];
    double x = uv.x * l.width - 0.5, y = uv.y * l.height - 0.5;
    double fx = std::floor(x), fy = std::floor(y);
    int x0 = int(fx), y0 = int(fy);
    auto t = [&](int i, int j) {
        return double(l.texels[size_t(wrap(j, int(l.height), map.wrapT)) * l.width + size_t(wrap(i, int(l.width), map.wrapS))]) / 65535.0;
    };
    double ax = x - fx, ay = y - fy;
    return (1 - ay) * ((1 - ax) * t(x0, y0) + ax * t(x0 + 1, y0)) + ay * ((1 - ax) * t(x0, y0 + 1) + ax * t(x0 + 1, y0 + 1));
}

glm::dvec2 transformUv(const UvTransform& t, glm::dvec2 uv)
{
    glm::dvec2 s = uv * glm::dvec2(t.scale[0], t.scale[1]);
    double c = std::cos(double(t.rotation)), n = std::sin(double(t.rotation));
    return {c * s.x + n * s.y + t.offset[0], -n * s.x + c * s.y + t.offset[1]};
}

struct Corner {
    glm::dvec3 v, n;
    glm::dvec2 t;
};

// Gradients of u and v on the base triangle (as ppomUvGradients in the shader core).
void uvGradients(const Corner c[3], glm::dvec3& gu, glm::dvec3& gv)
{
    glm::dvec3 e1 = c[1].v - c[0].v, e2 = c[2].v - c[0].v;
    glm::dvec2 d1 = c[1].t - c[0].t, d2 = c[2].t - c[0].t;
    double g11 = glm::dot(e1, e1), g12 = glm::dot(e1, e2), g22 = glm::dot(e2, e2), det = g11 * g22 - g12 * g12;
    gu = gv = glm::dvec3(0.0);
    if (!(std::abs(det) > 0.0)) return;
    gu = ((g22 * d1.x - g12 * d2.x) * e1 + (g11 * d2.x - g12 * d1.x) * e2) / det;
    gv = ((g22 * d1.y - g12 * d2.y) * e1 + (g11 * d2.y - g12 * d1.y) * e2) / det;
}

// The base triangle's tangent frame for a normal map, as the shader builds it (ppomMappedNormal):
// TANGENT interpolated when the primitive has it, else the normal slot's UV gradient with the
// handedness of its UVs. Written per micro-vertex, so the reference's base pass takes the
// TANGENT path and shades in the base triangle's frame, not in the displaced micro-triangle's.
glm::dvec4 baseTangent(const Primitive& p, const Material& m, const Corner c[3], const uint32_t v[3], glm::dvec3 b,
                       glm::dvec3 normal)
{
    if (!p.tangents.empty()) {
        glm::dvec4 t(0.0);
        for (int k = 0; k < 3; ++k) t += b[k] * glm::dvec4(glm::make_vec4(&p.tangents[v[k] * 4]));
        return t;
    }
    size_t set = size_t(m.normalTexture.texCoord);
    Corner q[3] = {c[0], c[1], c[2]};
    for (int k = 0; k < 3; ++k)
        q[k].t = set < p.texCoords.size() && !p.texCoords[set].empty() ? glm::dvec2(glm::make_vec2(&p.texCoords[set][v[k] * 2]))
                                                                       : glm::dvec2(0.0);
    glm::dvec3 gu, gv;
    uvGradients(q, gu, gv);
    double handed = glm::dot(glm::cross(normal, gu), gv) <= 0.0 ? 1.0 : -1.0;
    return glm::dvec4(gu, handed);
}

// The material's streams at barycentrics b of the base triangle with vertices v, appended to out.
void appendStreams(const Primitive& p, const Material* m, const Corner c[3], const uint32_t v[3], glm::dvec3 b,
                   glm::dvec3 baseNormal, Primitive& out)
{
    for (size_t n = 0; n < p.texCoords.size(); ++n) {
        if (p.texCoords[n].empty()) continue;
        glm::dvec2 uv(0.0);
        for (int k = 0; k < 3; ++k) uv += b[k] * glm::dvec2(glm::make_vec2(&p.texCoords[n][v[k] * 2]));
        out.texCoords[n].insert(out.texCoords[n].end(), {float(uv.x), float(uv.y)});
    }
    if (!p.colors.empty()) {
        glm::dvec4 color(0.0);
        for (int k = 0; k < 3; ++k) color += b[k] * glm::dvec4(glm::make_vec4(&p.colors[v[k] * 4]));
        out.colors.insert(out.colors.end(), {float(color.r), float(color.g), float(color.b), float(color.a)});
    }
    if (m && m->normalTexture.texture >= 0) {
        glm::dvec4 t = baseTangent(p, *m, c, v, b, baseNormal);
        out.tangents.insert(out.tangents.end(), {float(t.x), float(t.y), float(t.z), float(t.w)});
    }
}

// One base triangle being micro-tessellated: its corners, height field and output primitive.
struct BaseTriangle {
    const Primitive& p;
    const Material* m;
    const HeightMap* map;
    Primitive& out;
    uint32_t corner[3];
    Corner c[3];
    glm::dvec3 gu, gv;
    double scale, offset;
    glm::dvec2 texel;  // one texel in UV; 0 without a height map

    BaseTriangle(const Primitive& prim, const Material* material, const HeightMap* heights, size_t tri, Primitive& output)
        : p(prim), m(material), map(heights), out(output)
    {
        for (int k = 0; k < 3; ++k) {
            uint32_t v = p.indices[tri * 3 + size_t(k)];
            corner[k] = v;
            c[k].v = glm::dvec3(glm::make_vec3(&p.positions[v * 3]));
            const std::vector<float>& dirs = p.extrusion.empty() ? p.normals : p.extrusion;
            c[k].n = glm::dvec3(glm::make_vec3(&dirs[v * 3]));
            glm::dvec2 uv(p.uvs[v * 2], p.uvs[v * 2 + 1]);
            c[k].t = m ? transformUv(m->uvTransform, uv) : uv;
        }
        uvGradients(c, gu, gv);
        scale = map ? double(m->heightScale) : 0.0;
        offset = map ? double(m->heightOffset) : 0.0;
        texel = map ? 1.0 / texelCounts() : glm::dvec2(0.0);
    }

    glm::dvec2 texelCounts() const { return glm::dvec2(map->levels[0].width, map->levels[0].height); }
    glm::dvec2 uvAt(glm::dvec3 b) const { return b.x * c[0].t + b.y * c[1].t + b.z * c[2].t; }
    double height(glm::dvec2 uv) const { return map ? scale * bilinear(*map, uv) + offset : 0.0; }

    // Appends the displaced surface's vertex at barycentrics b; returns its index.
    uint32_t appendVertex(glm::dvec3 b) const
    {
        // With a normal map the shader ignores the relief's normal (ppom_material.h), so the
        // micro-mesh carries the base normal and the map does the rest, as in the prism render.
        const bool normalMapped = m && m->normalTexture.texture >= 0;
        uint32_t index = uint32_t(out.positions.size() / 3);
        glm::dvec2 uv = uvAt(b);
        double h = height(uv);
        glm::dvec3 pos = b.x * (c[0].v + h * c[0].n) + b.y * (c[1].v + h * c[1].n) + b.z * (c[2].v + h * c[2].n);
        glm::dvec3 normal = glm::normalize(b.x * c[0].n + b.y * c[1].n + b.z * c[2].n);
        appendStreams(p, m, c, corner, b, normal, out);
        if (map && !normalMapped) {
            double hu = (height(uv + glm::dvec2(texel.x, 0)) - height(uv - glm::dvec2(texel.x, 0))) / (2 * texel.x);
            double hv = (height(uv + glm::dvec2(0, texel.y)) - height(uv - glm::dvec2(0, texel.y))) / (2 * texel.y);
            glm::dvec3 bent = normal - (hu * gu + hv * gv);
            if (glm::length(bent) > 0) normal = glm::normalize(bent);
        }
        for (int a = 0; a < 3; ++a) {
            out.positions.push_back(float(pos[a]));
            out.normals.push_back(float(normal[a]));
        }
        out.uvs.push_back(float(uv.x));
        out.uvs.push_back(float(uv.y));
        return index;
    }

    // The longest extent of an edge along u or v, in texels.
    double longestEdgeTexels() const
    {
        double longest = 0.0;
        for (int k = 0; k < 3; ++k) {
            glm::dvec2 e = (c[(k + 1) % 3].t - c[k].t) * texelCounts();
            longest = std::max({longest, std::abs(e.x), std::abs(e.y)});
        }
        return longest;
    }
};

void appendUniform(const BaseTriangle& t, const MicroMeshOptions& o)
{
    const int n = t.map ? std::clamp(int(std::ceil(t.longestEdgeTexels() / o.texelsPerEdge)), 1, o.maxSubdivision) : 1;
    uint32_t base = uint32_t(t.out.positions.size() / 3);
    for (int i = 0; i <= n; ++i)
        for (int j = 0; j <= n - i; ++j) t.appendVertex(glm::dvec3(double(n - i - j) / n, double(i) / n, double(j) / n));
    // Row i holds n - i + 1 vertices; index of (i, j) is offset(i) + j.
    auto at = [&](int i, int j) { return base + uint32_t(i * (n + 1) - i * (i - 1) / 2 + j); };
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n - i; ++j) {
            t.out.indices.insert(t.out.indices.end(), {at(i, j), at(i + 1, j), at(i, j + 1)});
            if (j + 1 < n - i) t.out.indices.insert(t.out.indices.end(), {at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)});
        }
}

// A vertex of a convex piece of the base triangle: barycentrics and texel-grid coordinates
// (texel centres at whole numbers), both linear in the triangle.
struct PieceVertex {
    glm::dvec3 b;
    glm::dvec2 x;
};
using Piece = std::vector<PieceVertex>;

// The base triangle's corners as pieces, and their order by position and UV: a crossing on a base
// edge is computed from the edge's two corners in that order, so the triangle on the edge's other
// side (the same corners in other slots) gets the same point, bit for bit.
struct Corners {
    PieceVertex corner[3];
    int rank[3];
};

Corners cornersOf(const BaseTriangle& t)
{
    Corners out;
    for (int k = 0; k < 3; ++k) {
        glm::dvec3 b(0.0);
        b[k] = 1.0;
        out.corner[k] = {b, t.c[k].t * t.texelCounts() - 0.5};
    }
    auto key = [&](int k) { return std::tie(t.c[k].v.x, t.c[k].v.y, t.c[k].v.z, t.c[k].t.x, t.c[k].t.y); };
    for (int k = 0; k < 3; ++k) out.rank[k] = (key((k + 1) % 3) < key(k)) + (key((k + 2) % 3) < key(k));
    return out;
}

PieceVertex lerp(const PieceVertex& a, const PieceVertex& c, int axis, double at)
{
    double s = (at - a.x[axis]) / (c.x[axis] - a.x[axis]);
    PieceVertex v{a.b + s * (c.b - a.b), a.x + s * (c.x - a.x)};
    v.x[axis] = at;
    return v;
}

// Where the edge (a, c) crosses x[axis] = at. On a base edge (a barycentric 0 at both ends), from
// the edge's corners; inside, from the endpoints in one order, so that the two pieces that share
// the edge get the same point, bit for bit.
PieceVertex crossing(const Corners& corners, PieceVertex a, PieceVertex c, int axis, double at)
{
    for (int k = 0; k < 3; ++k)
        if (a.b[k] == 0.0 && c.b[k] == 0.0) {
            int p = (k + 1) % 3, q = (k + 2) % 3;
            if (corners.rank[q] < corners.rank[p]) std::swap(p, q);
            return lerp(corners.corner[p], corners.corner[q], axis, at);
        }
    if (std::tie(c.b.x, c.b.y, c.b.z) < std::tie(a.b.x, a.b.y, a.b.z)) std::swap(a, c);
    return lerp(a, c, axis, at);
}

// Splits a convex piece by the line x[axis] = at into the parts below and above it (either may
// come back with fewer than 3 vertices: empty).
void split(const Corners& corners, const Piece& piece, int axis, double at, Piece& below, Piece& above)
{
    below.clear();
    above.clear();
    for (size_t i = 0; i < piece.size(); ++i) {
        const PieceVertex& a = piece[i];
        const PieceVertex& c = piece[(i + 1) % piece.size()];
        double da = a.x[axis] - at, dc = c.x[axis] - at;
        if (da <= 0) below.push_back(a);
        if (da >= 0) above.push_back(a);
        if ((da < 0 && dc > 0) || (da > 0 && dc < 0)) {
            PieceVertex v = crossing(corners, a, c, axis, at);
            below.push_back(v);
            above.push_back(v);
        }
    }
}

// Cuts `piece` along every line x[axis] = k * step it crosses; appends the pieces to `out`.
void sliceAlong(const Corners& corners, Piece piece, int axis, double step, std::vector<Piece>& out)
{
    double lo = piece[0].x[axis], hi = lo;
    for (const PieceVertex& v : piece) lo = std::min(lo, v.x[axis]), hi = std::max(hi, v.x[axis]);
    Piece below, above;
    for (double k = std::floor(lo / step) + 1; k * step < hi; ++k) {
        split(corners, piece, axis, k * step, below, above);
        if (below.size() >= 3) out.push_back(below);
        piece.swap(above);
        if (piece.size() < 3) return;
    }
    out.push_back(std::move(piece));
}

void appendTexelGrid(const BaseTriangle& t, const MicroMeshOptions& o)
{
    const Corners corners = cornersOf(t);
    Piece triangle(corners.corner, corners.corner + 3);
    const glm::dvec2 e1 = triangle[1].x - triangle[0].x, e2 = triangle[2].x - triangle[0].x;
    if (!(std::abs(e1.x * e2.y - e1.y * e2.x) > 1e-12)) {  // no area in UV: the height varies along a line at most
        appendUniform(t, o);
        return;
    }
    // A whole fraction of a texel, so that the grid's nodes hold every texel centre; doubled
    // (and no longer aligned) only where the cap on lines per axis demands it.
    double step = 1.0 / std::ceil(1.0 / std::min(o.texelsPerEdge, 1.0));
    while (t.longestEdgeTexels() / step > double(o.maxSubdivision)) step *= 2.0;
    std::vector<Piece> columns, cells;
    sliceAlong(corners, triangle, 0, step, columns);
    for (const Piece& column : columns) sliceAlong(corners, column, 1, step, cells);
    for (const Piece& cell : cells) {
        uint32_t first = t.appendVertex(cell[0].b);
        uint32_t previous = t.appendVertex(cell[1].b);
        for (size_t k = 2; k < cell.size(); ++k) {
            uint32_t next = t.appendVertex(cell[k].b);
            t.out.indices.insert(t.out.indices.end(), {first, previous, next});
            previous = next;
        }
    }
}

void appendTriangle(const Primitive& p, const Material* m, const HeightMap* map, size_t tri, const MicroMeshOptions& o,
                    Primitive& out)
{
    BaseTriangle t(p, m, map, tri, out);
    if (map && o.layout == MicroLayout::TexelGrid)
        appendTexelGrid(t, o);
    else
        appendUniform(t, o);
}

}  // namespace

CookedScene displacedMicroMesh(const CookedScene& cooked, const MicroMeshOptions& options, size_t* triangles)
{
    CookedScene out;
    out.materials = cooked.materials;
    out.textures = cooked.textures;
    out.images = cooked.images;
    for (Material& m : out.materials) m.heightMap = -1;
    std::copy(cooked.boundsMin, cooked.boundsMin + 3, out.boundsMin);
    std::copy(cooked.boundsMax, cooked.boundsMax + 3, out.boundsMax);
    size_t count = 0;
    for (const Primitive& p : cooked.primitives) {
        const Material* m = p.material >= 0 ? &cooked.materials[size_t(p.material)] : nullptr;
        const HeightMap* map = m && m->heightMap >= 0 && !p.prismTriangles.empty() ? &cooked.heightMaps[size_t(m->heightMap)] : nullptr;
        Primitive micro;
        micro.mesh = p.mesh;
        micro.primitive = p.primitive;
        micro.material = p.material;
        micro.texCoords.resize(p.texCoords.size());
        for (size_t t = 0; t < p.triangleCount(); ++t) appendTriangle(p, m, map, t, options, micro);
        micro.extrusion = micro.normals;  // the base shader reads its normal from here
        count += micro.triangleCount();
        out.primitives.push_back(std::move(micro));
    }
    out.instances = cooked.instances;  // micro primitive k replaces cooked primitive k
    if (triangles) *triangles = count;
    return out;
}

}  // namespace ppom::reference
