// The rasterizer and the exact ray test round differently at shared edges: a pixel whose ray
// meets the boundary hull on an edge between two prisms' faces may be rasterized on either side.
// Whichever prism the fragment gets, the walk from it must find the same hit. Checked on the CPU
// over the hull and fragment code itself (ppom_hull.h, ppom_fragment.h). And the boundary hull is
// closed and edge-matched, and rasterized on the CPU with exact edge functions it has no cracks;
// llvmpipe's one is its own.
#include <array>
#include <cmath>
#include <map>
#include <cstdio>
#include <cstring>
#include <set>
#include <vector>

#include <ppom_hull.h>

#include <ppom/gl_renderer.h>

#include "cpu_trace.h"
#include "offscreen.h"
#include "render_util.h"

using namespace ppom;

namespace {

// Outward normal of hull triangle `face` of `prism` (ppom_hull.h's winding), unnormalized.
glm::vec3 hullFaceNormal(uint32_t prism, int face)
{
    uint32_t unused;
    glm::vec3 c[3];
    for (int k = 0; k < 3; ++k) c[k] = core::ppomHullVertex(int(prism) * 24 + face * 3 + k, unused);
    return glm::cross(c[1] - c[0], c[2] - c[0]);
}

struct Hit {
    bool hit = false;
    float t = 0.0f;
};

Hit walkFrom(uint32_t prism, glm::vec3 o, glm::vec3 d)
{
    int steps = 0;
    core::PpomTrace r = core::ppomTraceFromHull(o, d, prism, 0.0f, core::ppomMarchParams(1.0f), steps);
    if (!r.inside || r.s < 0.0f) return {};
    glm::vec3 at = core::ppomPrismPoint(r.prism, glm::mix(r.entry.bary, r.exit.bary, r.s), glm::mix(r.entry.w, r.exit.w, r.s));
    return {true, glm::dot(at - o, d)};
}

struct EdgeChoiceProbe {
    size_t contested = 0, disagree = 0;
};

// Rays from the camera through points of every edge where two prisms' drawn faces meet: the lower
// prism's top edge, which is the bottom edge of the higher one's exposed strip (or its top edge,
// where both tops lie at one height). Where both faces face the camera, the rasterizer may give a
// pixel on that edge to either prism: the walks from the two must agree.
EdgeChoiceProbe probeEdgeChoices(const CookedScene& scene, const Camera& camera)
{
    const Primitive& p = scene.primitives[0];
    glm::vec3 o = glm::make_vec3(camera.eye);
    test::bindPrimitive(scene, p, RenderSettings{}, o);
    float tolerance = 1e-3f * std::abs(scene.materials[size_t(p.material)].heightScale);
    EdgeChoiceProbe probe;
    for (uint32_t b = 0; b < p.prismCount(); ++b) {
        core::PpomPrism pb = core::ppomLoadPrism(b);
        for (int k = 0; k < 3; ++k) {
            uint32_t link = core::ppomNeighbor(b, k);
            if (link >= PPOM_NEIGHBOR_SENTINELS) continue;
            uint32_t a = link >> 2;
            float hA = core::ppomPrismRange(a).y;
            if (hA > pb.whi || (hA == pb.whi && a > b)) continue;  // the higher prism (one of a tie) draws it
            glm::vec3 nA = hullFaceNormal(a, 1), nB = hA == pb.whi ? hullFaceNormal(b, 1) : hullFaceNormal(b, 2 + 2 * k);
            int k1 = (k + 1) % 3;
            for (int step = 1; step < 8; ++step) {
                float s = float(step) / 8.0f;
                glm::vec3 point = glm::mix(pb.v[k] + hA * pb.n[k], pb.v[k1] + hA * pb.n[k1], s);
                glm::vec3 d = glm::normalize(point - o);
                if (glm::dot(nA, d) >= 0.0f || glm::dot(nB, d) >= 0.0f) continue;  // one of them is culled
                ++probe.contested;
                Hit fromA = walkFrom(a, o, d), fromB = walkFrom(b, o, d);
                bool differs = fromA.hit != fromB.hit || (fromA.hit && std::abs(fromA.t - fromB.t) > tolerance);
                probe.disagree += differs;
                if (differs && probe.disagree <= 3)
                    std::printf("  edge %d of prism %u against prism %u at %.3f: %s / %s\n", k, b, a, s, fromB.hit ? "hit" : "miss",
                                fromA.hit ? "hit" : "miss");
            }
        }
    }
    return probe;
}

TEST(Watertight, TheRasterizersChoiceAtAnEdgeDoesNotChangeTheHit)
{
    for (const char* file : {"sphere.glb", "textured.glb"}) {
        CookedScene scene = test::loadSample(file);
        EdgeChoiceProbe total;
        for (int view = 0; view < 4; ++view) {
            EdgeChoiceProbe p = probeEdgeChoices(scene, test::sampleCamera(scene, 7.0f + 90.0f * float(view), view % 2 ? 10.0f : 40.0f));
            total.contested += p.contested;
            total.disagree += p.disagree;
        }
        std::printf("%s: %zu contested pixels, %zu where the walks disagree\n", file, total.contested, total.disagree);
        EXPECT_GT(total.contested, 1000u);
        EXPECT_EQ(total.disagree, 0u);
    }
}

// ---- the boundary hull's indexed draw -------------------------------------------------------------

// A hull triangle in object space and its prism, the floats as the vertex stage computes them.
struct ObjectTriangle {
    uint32_t prism[3];
    glm::vec3 v[3];
    bool operator==(const ObjectTriangle& o) const
    {
        return std::memcmp(prism, o.prism, sizeof prism) == 0 && std::memcmp(v, o.v, sizeof v) == 0;
    }
};

// The 24-vertex draw (every prism's outer side, then an open shell's inner side) without the
// faces it collapses onto one point (the outer bottom, the inner top, empty strips).
std::vector<ObjectTriangle> nonEmptyFacesOf24VertexDraw(const PrimitiveResources& r)
{
    std::vector<ObjectTriangle> out;
    for (uint32_t t = 0; t < r.prismCount * 8u * (r.openShell ? 2u : 1u); ++t) {
        ObjectTriangle o;
        for (int k = 0; k < 3; ++k) o.v[k] = core::ppomHullVertex(int(t * 3 + uint32_t(k)), o.prism[k]);
        if (!(o.v[0] == o.v[1] && o.v[1] == o.v[2])) out.push_back(o);
    }
    return out;
}

std::vector<ObjectTriangle> indexedHull(const PrimitiveResources& r)
{
    std::vector<ObjectTriangle> out(r.lists.hullIndices.size() / 3);
    for (size_t t = 0; t < out.size(); ++t)
        for (int k = 0; k < 3; ++k) out[t].v[k] = core::ppomHullSlotVertex(int(r.lists.hullIndices[t * 3 + size_t(k)]), out[t].prism[k]);
    return out;
}

// Whether point x lies inside segment a b (all three v + w n on one vertex line, up to the floats'
// rounding of v + w n, relative to |v|).
bool onLineOf(glm::vec3 x, glm::vec3 a, glm::vec3 b)
{
    glm::dvec3 ab = glm::dvec3(b) - glm::dvec3(a), ax = glm::dvec3(x) - glm::dvec3(a);
    double along = glm::dot(ax, ab) / glm::dot(ab, ab);
    return along > 0.0 && along < 1.0 && glm::length(ax - along * ab) <= 1e-6 * (glm::length(glm::dvec3(a)) + glm::length(ab));
}

// Matches the indexed triangles from `at` against one triangle `face` of the 24-vertex draw: the
// same triangle, or (one edge along a vertex line split at points on it) a fan from the opposite
// corner over the split edge, first vertex the apex, same prism. Returns the triangles used, 0: no match.
size_t matchFan(const std::vector<ObjectTriangle>& indexed, size_t at, const ObjectTriangle& face)
{
    if (at < indexed.size() && indexed[at] == face) return 1;
    for (int apex = 0; apex < 3; ++apex) {
        glm::vec3 from = face.v[(apex + 1) % 3], to = face.v[(apex + 2) % 3], previous = from;
        for (size_t t = at; t < indexed.size(); ++t) {
            const ObjectTriangle& s = indexed[t];
            if (s.prism[0] != face.prism[0] || s.v[0] != face.v[apex] || s.v[1] != previous) break;
            if (s.v[2] == to) return t - at + 1 >= 2 ? t - at + 1 : 0;
            if (!onLineOf(s.v[2], from, to)) break;
            previous = s.v[2];
        }
    }
    return 0;
}

// The boundary hull's indexed draw (DrawLists::hullIndices, ppomHullSlotVertex) is the 24-vertex
// draw's triangles that are not empty, in the same order, every float bit for bit, but for the
// faces split along vertex lines: each of those is a fan in its own plane over its split edge. So
// the same picture, with a quarter of the vertices. On the closed sphere, the open cylinder and
// wall (inner side), and the wall with its height scale negated (bounds swapped).
TEST(Watertight, TheIndexedBoundaryHullIsThe24VertexDrawWithoutItsEmptyFaces)
{
    struct Case {
        const char* file;
        bool negate;
    };
    for (const Case& c : {Case{"sphere.glb", false}, Case{"cylinder.glb", false}, Case{"textured.glb", false}, Case{"textured.glb", true}}) {
        CookedScene scene = test::loadSample(c.file);
        const Primitive& p = scene.primitives[0];
        Material& m = scene.materials[size_t(p.material)];
        if (c.negate) {
            m.heightOffset += m.heightScale;
            m.heightScale = -m.heightScale;
        }
        test::bindPrimitive(scene, p, RenderSettings{});  // the frame block of the 24-vertex draw
        const PrimitiveResources& r = test::prepareForBinding(scene, p, scene.heightMaps[size_t(m.heightMap)]).primitive;
        test::bindPrimitive(scene, p, RenderSettings{});
        std::vector<ObjectTriangle> all = nonEmptyFacesOf24VertexDraw(r), indexed = indexedHull(r);
        std::set<uint32_t> vertices(r.lists.hullIndices.begin(), r.lists.hullIndices.end());
        std::printf("%s%s: %u prisms, 24-vertex draw %u triangles, %zu not empty; indexed %zu triangles over %zu vertices\n", c.file,
                    c.negate ? " (height scale negated)" : "", r.prismCount, r.prismCount * 8u * (r.openShell ? 2u : 1u), all.size(),
                    indexed.size(), vertices.size());
        size_t at = 0, split = 0;
        for (size_t t = 0; t < all.size(); ++t) {
            size_t used = matchFan(indexed, at, all[t]);
            ASSERT_GT(used, 0u) << c.file << ": triangle " << t << " of the 24-vertex draw, indexed triangle " << at;
            split += used > 1;
            at += used;
        }
        EXPECT_EQ(at, indexed.size()) << c.file;
        std::printf("  %zu faces split along vertex lines\n", split);
        EXPECT_EQ(r.openShell, std::string(c.file) != "sphere.glb");
    }
}

// Directed edges of `triangles` (endpoints bit for bit) that no triangle runs the other way: 0 on a
// closed, edge-matched mesh, which any rasterizer that obeys its tie rule covers without a crack.
size_t unmatchedEdges(const std::vector<ObjectTriangle>& triangles)
{
    using Point = std::array<uint32_t, 3>;
    auto bits = [](glm::vec3 v) {
        Point p;
        std::memcpy(p.data(), &v, sizeof p);
        return p;
    };
    std::map<std::pair<Point, Point>, int> balance;  // a -> b counts +1 under (a, b) for a < b, -1 as b -> a
    for (const ObjectTriangle& t : triangles) {
        if (t.v[0] == t.v[1] || t.v[1] == t.v[2] || t.v[2] == t.v[0]) continue;  // no area
        for (int k = 0; k < 3; ++k) {
            Point a = bits(t.v[k]), b = bits(t.v[(k + 1) % 3]);
            balance[a < b ? std::make_pair(a, b) : std::make_pair(b, a)] += a < b ? 1 : -1;
        }
    }
    size_t unmatched = 0;
    for (const auto& [edge, count] : balance) unmatched += size_t(std::abs(count));
    return unmatched;
}

// The boundary hull is closed and edge-matched: every directed edge meets its reverse with the same
// endpoint bits. Without the split along vertex lines the sphere's hull has 1,082 unmatched directed edges
// and the wall 864 (T-junctions where prisms of different tops meet at a vertex); with it, none on
// the closed sphere and none on the open cylinder and wall, whose inner side closes the hull at
// the open edges.
TEST(Watertight, EveryEdgeOfTheBoundaryHullMeetsItsReverse)
{
    for (const char* file : {"sphere.glb", "cylinder.glb", "textured.glb"}) {
        CookedScene scene = test::loadSample(file);
        const Primitive& p = scene.primitives[0];
        const PrimitiveResources& r =
            test::prepareForBinding(scene, p, scene.heightMaps[size_t(scene.materials[size_t(p.material)].heightMap)]).primitive;
        test::bindPrimitive(scene, p, RenderSettings{});
        size_t before = unmatchedEdges(nonEmptyFacesOf24VertexDraw(r)), after = unmatchedEdges(indexedHull(r));
        std::printf("%s: unmatched directed edges of the boundary hull: %zu unsplit, %zu drawn\n", file, before, after);
        EXPECT_EQ(after, 0u) << file;
    }
}

// ---- the boundary hull rasterized on the CPU ------------------------------------------------------

// A hull triangle as the vertex stage emits it (ppomHullVertex), in window coordinates of a size x
// size view (origin bottom left, as OpenGL's).
struct WindowTriangle {
    glm::dvec2 v[3];
};

// The bound primitive's boundary hull as the prism pass draws it (DrawLists::hullIndices, the
// inner side's too on an open shell), the triangles with w > 0.
std::vector<WindowTriangle> hullTriangles(const PrimitiveResources& r, const glm::mat4& model, const Camera& camera, int size)
{
    glm::dmat4 clipOf = glm::dmat4(projectionMatrix(camera, 1.0f, ClipDepth::MinusOneToOne) * viewMatrix(camera) * model);
    const std::vector<uint32_t>& indices = r.lists.hullIndices;
    std::vector<WindowTriangle> out;
    for (size_t t = 0; t < indices.size() / 3; ++t) {
        WindowTriangle w;
        bool visible = true;
        for (int k = 0; k < 3; ++k) {
            uint32_t prism;
            glm::vec3 obj = core::ppomHullSlotVertex(int(indices[t * 3 + size_t(k)]), prism);
            glm::dvec4 clip = clipOf * glm::dvec4(glm::dvec3(obj), 1.0);
            visible = visible && clip.w > 0.0;
            w.v[k] = (glm::dvec2(clip) / clip.w * 0.5 + 0.5) * double(size);
        }
        if (visible) out.push_back(w);
    }
    return out;
}

double signedArea(const glm::dvec2 v[3]) { return (v[1].x - v[0].x) * (v[2].y - v[0].y) - (v[1].y - v[0].y) * (v[2].x - v[0].x); }

// Which vertices decide a triangle's facing (counter-clockwise is front; the prism pass culls back
// faces): the snapped ones it is rasterized with, or the unsnapped ones, as llvmpipe decides it.
enum class FacingFrom { Snapped, Unsnapped };

// Coverage (rows bottom to top) of pixel centres by the front-facing triangles, a point on an edge
// shared by two triangles owned by exactly one of them (by the edge's direction: a consistent tie
// rule, as the APIs' top-left rule is). Vertices snapped to 1/256 of a pixel, as llvmpipe and GPUs
// snap them (8 subpixel bits), the edge functions then exact in double; subpixelBits 0: unsnapped.
std::vector<uint8_t> rasterize(const std::vector<WindowTriangle>& triangles, int size, int subpixelBits, FacingFrom facing)
{
    std::vector<uint8_t> covered(size_t(size) * size_t(size), 0);
    const double scale = subpixelBits > 0 ? double(1 << subpixelBits) : 1.0;
    for (const WindowTriangle& t : triangles) {
        glm::dvec2 v[3];
        for (int k = 0; k < 3; ++k) v[k] = subpixelBits > 0 ? glm::round(t.v[k] * scale) : t.v[k];
        if (!(signedArea(v) > 0.0) || (facing == FacingFrom::Unsnapped && !(signedArea(t.v) > 0.0))) continue;
        glm::dvec2 lo = glm::min(glm::min(v[0], v[1]), v[2]) / scale, hi = glm::max(glm::max(v[0], v[1]), v[2]) / scale;
        int x0 = std::max(0, int(std::floor(lo.x))), x1 = std::min(size - 1, int(std::ceil(hi.x)));
        int y0 = std::max(0, int(std::floor(lo.y))), y1 = std::min(size - 1, int(std::ceil(hi.y)));
        for (int y = y0; y <= y1; ++y)
            for (int x = x0; x <= x1; ++x) {
                glm::dvec2 p = glm::dvec2(x + 0.5, y + 0.5) * scale;
                bool inside = true;
                for (int k = 0; k < 3 && inside; ++k) {
                    glm::dvec2 a = v[k], b = v[(k + 1) % 3];
                    double e = (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
                    bool owns = (b.y - a.y) > 0.0 || ((b.y - a.y) == 0.0 && (b.x - a.x) < 0.0);
                    inside = e > 0.0 || (e == 0.0 && owns);
                }
                if (inside) covered[size_t(y) * size_t(size) + size_t(x)] = 1;
            }
    }
    return covered;
}

// The interior pinholes of a coverage (rows bottom to top), as "x y".
std::vector<std::string> interiorHoles(const std::vector<uint8_t>& c, int size)
{
    std::vector<std::string> holes;
    for (auto [x, y] : test::interiorPinholes(size, size, [&](int i, int j) { return c[size_t(j) * size_t(size) + size_t(i)] != 0; }))
        holes.push_back(std::to_string(x) + " " + std::to_string(y));
    return holes;
}

// The pinhole sweep's 30 views (10 yaws x 3 pitches; the wall, single-sided and open, from above).
std::vector<Camera> sweepViews(const CookedScene& scene, bool wall)
{
    std::vector<Camera> views;
    for (int pitch : {wall ? 30 : -30, 10, 50})
        for (int yaw = 0; yaw < 360; yaw += 36) views.push_back(test::sampleCamera(scene, float(yaw) + 7.0f, float(pitch)));
    return views;
}

const int kSweepSize = 512;

// The CPU probe's holes in every sweep view of the sample's `file`, one "view: x y" per hole.
std::vector<std::string> cpuHullHoles(const char* file, int subpixelBits, FacingFrom facing)
{
    CookedScene scene = test::loadSample(file);
    const Primitive& p = scene.primitives[0];
    test::bindPrimitive(scene, p, RenderSettings{});
    const test::BoundResources& bound = test::prepareForBinding(scene, p, scene.heightMaps[size_t(scene.materials[size_t(p.material)].heightMap)]);
    test::bindPrimitive(scene, p, RenderSettings{});  // (prepareForBinding made the resources anew)
    EXPECT_EQ(bound.primitive.flatCount, 0u) << file << ": flat triangles are another pass's, not probed here";
    std::vector<std::string> holes;
    std::vector<Camera> views = sweepViews(scene, std::string(file) == "textured.glb");
    for (size_t v = 0; v < views.size(); ++v)
        for (const std::string& h : interiorHoles(rasterize(hullTriangles(bound.primitive, test::firstInstanceModel(scene, p), views[v], kSweepSize),
                                                            kSweepSize, subpixelBits, facing),
                                                  kSweepSize))
            holes.push_back("view " + std::to_string(v) + ": " + h);
    return holes;
}

// The boundary hull rasterized on the CPU over the pinhole sweep's 30 views: a pixel inside the
// outline that no hull triangle covers is a crack in the boundary itself, whatever the fragment
// stage does. Snapped to 1/256 pixel (facing from the snapped vertices, as each triangle is
// rasterized), the sphere, the cylinder and the textured wall have none, and none unsnapped.
// (Before the faces were split along vertex lines, the wall had one snapped: a T-junction where
// four prisms of different tops meet at one base vertex, one exposed strip's edge running from the
// lowest top to the highest past the other two corners, which the snap moved off it.) With the
// facing decided from the unsnapped vertices, the sphere has one: a back-facing exposed strip a
// thousandth of a pixel wide, between two caps that overlap by as much, that the snap turns to
// face the camera; culled, the caps' snapped edges leave a gap. The counts are deterministic.
TEST(Watertight, TheBoundaryHullHasNoCracksOnTheCpu)
{
    struct Case {
        const char* file;
        size_t snappedBound;
    };
    for (const Case& c : {Case{"sphere.glb", 0}, Case{"cylinder.glb", 0}, Case{"textured.glb", 0}}) {
        size_t snapped = cpuHullHoles(c.file, 8, FacingFrom::Snapped).size(), exact = cpuHullHoles(c.file, 0, FacingFrom::Snapped).size();
        size_t cullFirst = cpuHullHoles(c.file, 8, FacingFrom::Unsnapped).size();
        std::printf("%s: boundary hull on the CPU, 30 views at %d^2: %zu interior holes snapped to 1/256 px, %zu unsnapped, %zu snapped "
                    "with the facing from the unsnapped vertices\n", c.file, kSweepSize, snapped, exact, cullFirst);
        EXPECT_LE(snapped, c.snappedBound) << c.file;
        EXPECT_EQ(exact, 0u) << c.file;
    }
}

// llvmpipe's holes in the rasterized boundary hull itself (the hull view) over the pinhole sweep
// are exactly the CPU probe's when that decides a triangle's facing from its unsnapped vertices and
// rasterizes the snapped ones: on the sphere the sliver strip above (one pixel in 30 views), none
// on the wall. llvmpipe keeps a triangle only where both facings agree, so no winding or cull mode
// draws that strip; a rasterizer that takes the facing from the snapped vertices has no hole.
TEST(Watertight, LlvmpipesHullViewHolesAreThoseOfFacingDecidedBeforeTheSnap)
{
    for (const char* file : {"sphere.glb", "textured.glb"}) {
        CookedScene scene = test::loadSample(file);
        test::context();
        std::string error;
        auto renderer = GlRenderer::create(scene, error);
        ASSERT_TRUE(renderer) << error;
        tools::OffscreenTarget target(kSweepSize, kSweepSize);
        target.bind();
        RenderSettings settings;
        settings.showHull = true;
        std::vector<std::string> gpu;
        std::vector<Camera> views = sweepViews(scene, std::string(file) == "textured.glb");
        for (size_t v = 0; v < views.size(); ++v) {
            FrameStats stats;
            ASSERT_TRUE(renderer->render(views[v], DirectionalLight{}, settings, kSweepSize, kSweepSize, &stats, error)) << error;
            std::vector<uint8_t> rgba = target.readColor(), covered(rgba.size() / 4);  // rows top to bottom, then bottom to top
            for (int y = 0; y < kSweepSize; ++y)
                for (int x = 0; x < kSweepSize; ++x)
                    covered[size_t(y) * kSweepSize + size_t(x)] = rgba[(size_t(kSweepSize - 1 - y) * kSweepSize + size_t(x)) * 4 + 3] > 0;
            for (const std::string& h : interiorHoles(covered, kSweepSize)) gpu.push_back("view " + std::to_string(v) + ": " + h);
        }
        std::vector<std::string> cpu = cpuHullHoles(file, 8, FacingFrom::Unsnapped);
        std::string g, c;
        for (const std::string& h : gpu) g += h + "; ";
        for (const std::string& h : cpu) c += h + "; ";
        std::printf("%s hull view holes: llvmpipe %s CPU probe %s\n", file, g.c_str(), c.c_str());
        EXPECT_EQ(gpu, cpu) << file;
    }
}

}  // namespace
