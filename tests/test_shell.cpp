// The prism shell: welded directions, symmetric neighbour links, closed shells on a cube with
// hard normals and a sphere with a UV seam (also checked with OpenMesh), flat triangles, the
// slab diagonal's outside property with both sides of every edge agreeing, and bad prisms (folds
// clamped, inversions, slivers and cancelling normals reported), degenerate triangles left out of
// edge matching (a UV sphere's collapsed pole quads, issue 12), and the tolerance weld (a float
// pole of radius 1e-16 collapses, chains do not merge, the same result every time; issue 21).
#include <cmath>
#include <random>
#include <set>

#include <gtest/gtest.h>

#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>

#include <ppom/format.h>

#include <ppom_core.h>
#include "sample.h"
#include "test_util.h"

using namespace ppom;
namespace fmt = ppom::format;

namespace {

// A texel as a height with scale 1 and offset 0: the unit the fold tests below measure in.
double unitHeight(uint32_t texel) { return fmt::heightOfTexel(1.0, 0.0, texel); }

cook::Geometry geometryOf(const samples::Mesh& m)
{
    return {m.positions, m.normals, m.uvs, m.indices};
}

struct Shape {
    const char* name;
    samples::Mesh mesh;
    bool closed;
};

std::vector<Shape> shapes()
{
    return {{"sphere", samples::uvSphere(25, 11, 1.0f), true},
            {"cube", samples::cube(1.0f), true},
            {"cylinder", samples::cylinder(70, 50, 0.5f, 2.0f), false},
            {"plane", samples::plane(8, 1.0f), false}};
}

cook::Shell shellOf(const cook::Geometry& g, const cook::MipLevel& level, double scale = 0.1, double offset = 0.0)
{
    cook::ShellParams params;
    params.level0 = &level;
    params.valueScale = scale;
    params.valueOffset = offset;
    params.flatTolerance = 0.0;
    params.threads = 2;
    std::vector<std::string> warnings;
    return cook::buildShell(g, params, "test", warnings);
}

TEST(Weld, SplitVerticesShareOneUnitDirection)
{
    for (const Shape& s : shapes()) {
        cook::Geometry g = geometryOf(s.mesh);
        cook::Weld weld = cook::weldDirections(g);
        for (size_t a = 0; a < g.positions.size(); ++a) {
            EXPECT_NEAR(glm::length(weld.directions[a]), 1.0f, 1e-5f) << s.name;
            for (size_t b = a + 1; b < g.positions.size(); ++b)
                if (g.positions[a] == g.positions[b]) {
                    ASSERT_EQ(weld.directions[a], weld.directions[b]) << s.name;
                }
        }
        EXPECT_EQ(weld.zeroDirections, 0u);
    }
}

TEST(Weld, CubeCornersExtrudeAlongTheDiagonal)
{
    cook::Geometry g = geometryOf(samples::cube(1.0f));
    cook::Weld weld = cook::weldDirections(g);
    for (size_t v = 0; v < g.positions.size(); ++v)
        EXPECT_LT(glm::length(weld.directions[v] - glm::normalize(g.positions[v])), 1e-6f);
}

TEST(Weld, MissingNormalsAreComputedFromFaces)
{
    cook::Geometry g = geometryOf(samples::uvSphere(25, 11, 1.0f));
    g.normals.clear();
    cook::Weld weld = cook::weldDirections(g);
    for (size_t v = 0; v < g.positions.size(); ++v) EXPECT_GT(glm::dot(weld.directions[v], g.positions[v]), 0.97f);
}

TEST(Neighbors, LinksAreSymmetricAndClosedShellsHaveNoBoundary)
{
    cook::MipLevel level = test::randomLevel(32, 32, 7);
    for (const Shape& s : shapes()) {
        cook::Shell shell = shellOf(geometryOf(s.mesh), level);
        ASSERT_EQ(shell.prismTriangles.size(), s.mesh.indices.size() / 3) << s.name;
        size_t boundary = 0;
        for (size_t p = 0; p < shell.prismTriangles.size(); ++p)
            for (uint32_t k = 0; k < 3; ++k) {
                uint32_t link = shell.neighbors[p * 3 + k];
                if (!fmt::isNeighborLink(link)) {
                    ++boundary;
                    EXPECT_NE(link, fmt::kNeighborNonManifold) << s.name;
                    continue;
                }
                uint32_t back = shell.neighbors[fmt::neighborPrism(link) * 3 + fmt::neighborEdge(link)];
                ASSERT_EQ(back, fmt::packNeighbor(uint32_t(p), k)) << s.name << " prism " << p << " edge " << k;
            }
        if (s.closed) {
            EXPECT_EQ(boundary, 0u) << s.name << " shell is not closed";
        } else {
            EXPECT_GT(boundary, 0u) << s.name;
        }
    }
}

// Independent check of closure: OpenMesh built over the welded positions has no boundary.
TEST(Neighbors, OpenMeshAgreesTheWeldedShellIsClosed)
{
    using Mesh = OpenMesh::PolyMesh_ArrayKernelT<>;
    for (const Shape& s : shapes()) {
        if (!s.closed) continue;
        cook::Geometry g = geometryOf(s.mesh);
        cook::Weld weld = cook::weldDirections(g);
        Mesh mesh;
        std::vector<Mesh::VertexHandle> handles(weld.positionCount);
        std::vector<bool> made(weld.positionCount, false);
        for (size_t v = 0; v < g.positions.size(); ++v) {
            uint32_t id = weld.vertexToPosition[v];
            if (!made[id]) handles[id] = mesh.add_vertex(Mesh::Point(g.positions[v].x, g.positions[v].y, g.positions[v].z));
            made[id] = true;
        }
        for (size_t t = 0; t < g.indices.size(); t += 3) {
            auto f = mesh.add_face(handles[weld.vertexToPosition[g.indices[t]]], handles[weld.vertexToPosition[g.indices[t + 1]]],
                                   handles[weld.vertexToPosition[g.indices[t + 2]]]);
            ASSERT_TRUE(f.is_valid()) << s.name << ": face " << t / 3 << " is non-manifold or flipped";
        }
        size_t boundaryEdges = 0;
        for (auto e : mesh.edges()) boundaryEdges += mesh.is_boundary(e);
        EXPECT_EQ(boundaryEdges, 0u) << s.name;
    }
}

TEST(Neighbors, NonManifoldEdgesAreMarked)
{
    // Three triangles on one edge (a fin).
    cook::Geometry g;
    g.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}};
    g.normals.assign(5, glm::vec3(0, 0, 1));
    g.uvs.assign(5, glm::vec2(0.5f));
    g.uvs[1] = {0.6f, 0.5f};
    g.indices = {0, 1, 2, 1, 0, 3, 0, 1, 4};
    cook::Weld weld = cook::weldDirections(g);
    auto adjacency = cook::triangleAdjacency(g, weld);
    EXPECT_EQ(adjacency[0], fmt::kNeighborNonManifold);
    EXPECT_EQ(adjacency[3], fmt::kNeighborNonManifold);
    EXPECT_EQ(adjacency[6], fmt::kNeighborNonManifold);
}

TEST(Flat, UndisplacedTrianglesGetNoPrismAndLinksToThemAreMarked)
{
    // Left half of the map at zero, right half displaced: the plane's left triangles are flat.
    cook::MipLevel level{64, 64, std::vector<uint16_t>(64 * 64, 0)};
    for (int y = 0; y < 64; ++y)
        for (int x = 40; x < 64; ++x) level.texels[size_t(y * 64 + x)] = 30000;
    samples::Mesh plane = samples::plane(8, 1.0f);
    cook::ShellParams params;
    params.level0 = &level;
    params.wrapS = params.wrapT = cook::Wrap::Clamp;
    params.valueScale = 0.1;
    params.threads = 1;
    std::vector<std::string> warnings;
    cook::Shell shell = cook::buildShell(geometryOf(plane), params, "test", warnings);
    EXPECT_GT(shell.flatTriangles, 0u);
    EXPECT_EQ(shell.flatTriangles + shell.prismTriangles.size(), plane.indices.size() / 3);
    size_t flatLinks = 0;
    for (uint32_t link : shell.neighbors) flatLinks += link == fmt::kNeighborFlat;
    EXPECT_GT(flatLinks, 0u);
    // Every prism reaches the displaced half.
    for (const auto& b : shell.bounds) EXPECT_GT(b.hi, 0);
}

TEST(Flat, AConstantNonZeroHeightIsStillAPrism)
{
    cook::MipLevel level{4, 4, std::vector<uint16_t>(16, 20000)};
    cook::Shell shell = shellOf(geometryOf(samples::plane(2, 1.0f)), level, 0.1, 0.0);
    EXPECT_EQ(shell.flatTriangles, 0u);
    EXPECT_EQ(shell.prismTriangles.size(), 8u);
}

TEST(Degenerate, SkippedWithAWarningUnlessRefused)
{
    cook::Geometry g = geometryOf(samples::plane(2, 1.0f));
    g.indices.insert(g.indices.end(), {0, 0, 1});
    cook::MipLevel level = test::randomLevel(8, 8, 1);
    cook::ShellParams params;
    params.level0 = &level;
    params.valueScale = 1.0;
    std::vector<std::string> warnings;
    cook::Shell shell = cook::buildShell(g, params, "test", warnings);
    EXPECT_EQ(shell.degenerateTriangles, 1u);
    EXPECT_EQ(shell.prismTriangles.size(), 8u);
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_NE(warnings[0].find("1 degenerate triangles"), std::string::npos) << warnings[0];
    params.skipDegenerate = false;
    EXPECT_THROW(cook::buildShell(g, params, "test", warnings), cook::CookError);
}

// A closed UV sphere of quads only (issue 12 part 3): in the two pole rows one corner pair of each
// quad is the pole, so every such quad is one real triangle and one collapsed to a segment.
// samples::uvSphere's grid (poles exact, seam column = column 0), its pole rows re-triangulated.
// Two triangles per quad of a (slices + 1) x (stacks + 1) vertex grid, every quad's first
// triangle from its upper row (a b c) or, with lowerFirst, from its lower row (b c a).
std::vector<uint32_t> quadIndices(int slices, int stacks, bool lowerFirst)
{
    std::vector<uint32_t> indices;
    const uint32_t row = uint32_t(slices + 1);
    for (int j = 0; j < stacks; ++j)
        for (int i = 0; i < slices; ++i) {
            uint32_t a = uint32_t(j) * row + uint32_t(i), b = a + row, c = b + 1, d = a + 1;
            if (lowerFirst) indices.insert(indices.end(), {b, c, a, a, c, d});
            else indices.insert(indices.end(), {a, b, c, a, c, d});
        }
    return indices;
}

samples::Mesh poleFanSphere(int slices, int stacks)
{
    samples::Mesh m = samples::uvSphere(slices, stacks, 1.0f);
    m.indices = quadIndices(slices, stacks, false);
    return m;
}

// Regression (issue 12 part 3): the collapsed triangles' edges were matched too, so every real
// edge at a pole had four users and was non-manifold, and the pole prisms lost their links.
TEST(Degenerate, PoleFansTakeNoPartInEdgeMatching)
{
    const int slices = 40, stacks = 25;  // 2,000 triangles, 80 of them collapsed
    cook::Geometry g = geometryOf(poleFanSphere(slices, stacks));
    cook::MipLevel level = test::randomLevel(32, 32, 11);
    cook::Shell shell = shellOf(g, level);
    EXPECT_EQ(shell.triangleCount, 2000u);
    EXPECT_EQ(shell.degenerateTriangles, 80u);
    ASSERT_EQ(shell.prismTriangles.size(), 1920u);
    EXPECT_EQ(shell.boundaryEdges, 0u);
    EXPECT_EQ(shell.nonManifoldEdges, 0u);
    for (size_t p = 0; p < shell.prismTriangles.size(); ++p)
        for (uint32_t k = 0; k < 3; ++k) {
            uint32_t link = shell.neighbors[p * 3 + k];
            ASSERT_TRUE(fmt::isNeighborLink(link)) << "prism " << p << " edge " << k << ": " << link;
            uint32_t back = shell.neighbors[fmt::neighborPrism(link) * 3 + fmt::neighborEdge(link)];
            ASSERT_EQ(back, fmt::packNeighbor(uint32_t(p), k)) << "prism " << p << " edge " << k;
        }
    // Without the exclusion the same mesh has the 160 non-manifold pole edges the fix removed.
    cook::Weld weld = cook::weldDirections(g);
    size_t nonManifold = 0;
    for (uint32_t link : cook::triangleAdjacency(g, weld)) nonManifold += link == fmt::kNeighborNonManifold;
    EXPECT_GT(nonManifold, 0u);
}

// ---- the tolerance weld (issue 21 item 4) --------------------------------------------------------

// A UV sphere as exporters write it: every vertex from the formula in double, stored in float,
// no pole or seam special case. sin(pi) = 1.2e-16 puts the south pole's vertices on a circle of
// radius ~1e-16 and sin(2 pi) the seam column 1e-16 off column 0. Each quad's first triangle
// starts at its lower row, so the south row's slivers keep a non-zero float area (as in issue 21:
// 44 slivers and 88 boundary edges under an exact weld). tests/cli/pole_cases.py writes the same.
samples::Mesh doublePoleSphere(int slices, int stacks)
{
    samples::Mesh m;
    for (int j = 0; j <= stacks; ++j)
        for (int i = 0; i <= slices; ++i) {
            double theta = M_PI * j / stacks, phi = 2.0 * M_PI * i / slices;
            glm::dvec3 n(std::sin(theta) * std::cos(phi), std::cos(theta), -std::sin(theta) * std::sin(phi));
            m.positions.push_back(glm::vec3(n));
            m.normals.push_back(glm::vec3(n));
            m.uvs.push_back(glm::vec2(float(double(i) / slices), float(double(j) / stacks)));
        }
    m.indices = quadIndices(slices, stacks, true);
    return m;
}

cook::Geometry pointCloud(const std::vector<glm::vec3>& points)
{
    cook::Geometry g;
    g.positions = points;
    g.normals.assign(points.size(), glm::vec3(0, 0, 1));
    g.uvs.assign(points.size(), glm::vec2(0.5f));
    return g;
}

TEST(WeldTolerance, PositionsWithinTheToleranceAreOneAndOthersAreNot)
{
    // The unit cube's corners set the diagonal (sqrt 3): the tolerance is 1.73e-6 units.
    std::vector<glm::vec3> points = {{0, 0, 0}, {1, 1, 1}, {0.5f, 0.5f, 0.5f}};
    const float tol = float(std::sqrt(3.0) * 1e-6);
    points.push_back(points[2] + glm::vec3(0.5f * tol, 0, 0));     // 3: within
    points.push_back(points[2] + glm::vec3(0, 0, -0.9f * tol));    // 4: within
    points.push_back(points[2] + glm::vec3(0, 1.5f * tol, 0));     // 5: outside
    points.push_back(points[2]);                                   // 6: bit-equal
    points.push_back(glm::vec3(0.25f, 0.0f, 0.0f));                // 7
    points.push_back(glm::vec3(0.25f, -0.0f, 0.0f));               // 8: -0 is +0, even with no tolerance
    cook::Geometry g = pointCloud(points);
    cook::Weld weld = cook::weldDirections(g);
    const auto& id = weld.vertexToPosition;
    EXPECT_EQ(id[3], id[2]);
    EXPECT_EQ(id[4], id[2]);
    EXPECT_NE(id[5], id[2]);
    EXPECT_EQ(id[6], id[2]);
    EXPECT_EQ(id[8], id[7]);
    EXPECT_EQ(weld.toleranceMerges, 2u);
    EXPECT_EQ(weld.positionCount, 5u);  // 0, 1, 2 (with 3, 4, 6), 5, 7 (with 8)
    EXPECT_EQ(weld.positions[id[2]], points[2]);  // the representative: the first used

    cook::Weld exact = cook::weldDirections(g, 0.0);
    EXPECT_NE(exact.vertexToPosition[3], exact.vertexToPosition[2]);
    EXPECT_EQ(exact.vertexToPosition[6], exact.vertexToPosition[2]);
    EXPECT_EQ(exact.vertexToPosition[8], exact.vertexToPosition[7]);
    EXPECT_EQ(exact.toleranceMerges, 0u);

    // A larger tolerance takes 5 in too.
    cook::Weld wide = cook::weldDirections(g, 1e-5);
    EXPECT_EQ(wide.vertexToPosition[5], wide.vertexToPosition[2]);
}

// A chain of points each 0.8 tolerances from the next does not merge into one: every position is
// within the tolerance of its cluster's representative, and representatives are more than the
// tolerance apart. Seeded clouds of near points hold the same two properties.
TEST(WeldTolerance, ChainsDoNotMergeBeyondTheRepresentative)
{
    std::vector<glm::vec3> chain = {{0, 0, 0}, {1, 1, 1}};
    const double tol = std::sqrt(3.0) * 1e-6;
    for (int i = 0; i < 40; ++i) chain.push_back(glm::vec3(0.5f + float(0.8 * tol * i), 0.5f, 0.5f));
    cook::Geometry g = pointCloud(chain);
    cook::Weld weld = cook::weldDirections(g);
    std::set<uint32_t> clusters(weld.vertexToPosition.begin() + 2, weld.vertexToPosition.end());
    EXPECT_GE(clusters.size(), 15u);  // 40 points over 31 tolerances: at least one cluster per 2 tolerances

    std::mt19937 rng(21);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f), jitter(-2e-6f, 2e-6f);
    for (int round = 0; round < 5; ++round) {
        std::vector<glm::vec3> points = {{0, 0, 0}, {1, 1, 1}};
        for (int i = 0; i < 300; ++i) {
            glm::vec3 centre(unit(rng), unit(rng), unit(rng));
            for (int k = 0; k < 6; ++k) points.push_back(centre + glm::vec3(jitter(rng), jitter(rng), jitter(rng)));
        }
        cook::Geometry cloud = pointCloud(points);
        cook::Weld w = cook::weldDirections(cloud);
        ASSERT_GT(w.toleranceMerges, 0u);
        for (size_t v = 0; v < points.size(); ++v) {
            glm::dvec3 d = glm::dvec3(points[v]) - glm::dvec3(w.positions[w.vertexToPosition[v]]);
            ASSERT_LE(glm::length(d), tol * (1.0 + 1e-9)) << "round " << round << " vertex " << v;
        }
        for (uint32_t a = 0; a < w.positionCount; ++a)
            for (uint32_t b = a + 1; b < w.positionCount; ++b)
                ASSERT_GT(glm::length(glm::dvec3(w.positions[a]) - glm::dvec3(w.positions[b])), tol * (1.0 - 1e-9));
        // Deterministic: the same input welds the same way again.
        cook::Weld again = cook::weldDirections(cloud);
        EXPECT_EQ(again.vertexToPosition, w.vertexToPosition);
        EXPECT_EQ(again.directions, w.directions);
    }
}

// Regression (issue 21, near-degenerate pole fans): the 1e-16 pole's slivers were prisms and the
// shell had 88 boundary edges on a mesh closed to 1e-16. Under the tolerance weld they collapse
// (degenerate, no prism), the seam closes and every link is symmetric; the same shell for any
// thread count; the base positions are not touched.
TEST(WeldTolerance, AFloatPoleOfRadius1e16CollapsesAndTheShellCloses)
{
    const int slices = 44, stacks = 22;
    cook::Geometry g = geometryOf(doublePoleSphere(slices, stacks));
    const std::vector<glm::vec3> positions = g.positions;
    cook::MipLevel level = test::randomLevel(32, 32, 5);
    cook::ShellParams params;
    params.level0 = &level;
    params.valueScale = 0.1;
    params.flatTolerance = 0.0;
    params.threads = 1;
    std::vector<std::string> warnings;
    params.weldTolerance = 0.0;  // the exact weld: issue 21's figures
    cook::Shell exact = cook::buildShell(g, params, "test", warnings);
    EXPECT_EQ(exact.degenerateTriangles, uint32_t(slices));  // the exact north pole's collapsed quads
    EXPECT_EQ(exact.sliverTriangles, uint32_t(slices));
    EXPECT_EQ(exact.boundaryEdges, uint32_t(slices + 2 * stacks));

    params.weldTolerance = cook::kDefaultWeldTolerance;
    warnings.clear();
    cook::Shell shell = cook::buildShell(g, params, "test", warnings);
    EXPECT_EQ(shell.degenerateTriangles, uint32_t(2 * slices));
    EXPECT_EQ(shell.prismTriangles.size(), size_t(2 * slices * (stacks - 1)));
    EXPECT_EQ(shell.sliverTriangles, 0u);
    EXPECT_EQ(shell.boundaryEdges, 0u);
    EXPECT_EQ(shell.nonManifoldEdges, 0u);
    EXPECT_GT(shell.toleranceMerges, 0u);
    for (size_t p = 0; p < shell.prismTriangles.size(); ++p)
        for (uint32_t k = 0; k < 3; ++k) {
            uint32_t link = shell.neighbors[p * 3 + k];
            ASSERT_TRUE(fmt::isNeighborLink(link)) << "prism " << p << " edge " << k;
            ASSERT_EQ(shell.neighbors[fmt::neighborPrism(link) * 3 + fmt::neighborEdge(link)], fmt::packNeighbor(uint32_t(p), k));
        }
    // One extrusion direction at the whole 1e-16 pole, straight down.
    const uint32_t south = uint32_t(stacks * (slices + 1));
    for (int i = 0; i <= slices; ++i) {
        ASSERT_EQ(shell.extrusion[south + uint32_t(i)], shell.extrusion[south]);
        EXPECT_NEAR(shell.extrusion[south + uint32_t(i)].y, -1.0f, 1e-6f);
    }
    EXPECT_EQ(g.positions, positions);

    params.threads = 2;
    cook::Shell two = cook::buildShell(g, params, "test", warnings);
    EXPECT_EQ(two.prismTriangles, shell.prismTriangles);
    EXPECT_EQ(two.neighbors, shell.neighbors);
    EXPECT_EQ(two.diagonals, shell.diagonals);
    EXPECT_EQ(two.extrusion, shell.extrusion);
    ASSERT_EQ(two.bounds.size(), shell.bounds.size());
    for (size_t p = 0; p < shell.bounds.size(); ++p) {
        EXPECT_EQ(two.bounds[p].lo, shell.bounds[p].lo);
        EXPECT_EQ(two.bounds[p].hi, shell.bounds[p].hi);
    }
}

// Where no two distinct positions lie within the tolerance, the weld is the exact one.
TEST(WeldTolerance, MeshesWithoutNearPositionsWeldAsBefore)
{
    for (const Shape& s : shapes()) {
        cook::Geometry g = geometryOf(s.mesh);
        cook::Weld exact = cook::weldDirections(g, 0.0), tolerant = cook::weldDirections(g);
        EXPECT_EQ(tolerant.toleranceMerges, 0u) << s.name;
        EXPECT_EQ(tolerant.vertexToPosition, exact.vertexToPosition) << s.name;
        EXPECT_EQ(tolerant.directions, exact.directions) << s.name;
    }
}

// A zero-area triangle with distinct corners along a boundary, and one with a repeated corner over
// an inner edge: neither makes the real edges beside it non-manifold or links them to "flat".
TEST(Degenerate, SliversAndRepeatedCornersLeaveTheirNeighboursAlone)
{
    cook::Geometry g = geometryOf(samples::plane(4, 1.0f));
    cook::Shell plain = shellOf(g, test::randomLevel(16, 16, 3));
    g.indices.insert(g.indices.end(), {0, 2, 1});  // the plane's first three vertices lie on its edge
    g.indices.insert(g.indices.end(), {6, 6, 7});
    cook::Shell shell = shellOf(g, test::randomLevel(16, 16, 3));
    EXPECT_EQ(shell.degenerateTriangles, 2u);
    EXPECT_EQ(shell.nonManifoldEdges, 0u);
    EXPECT_EQ(shell.boundaryEdges, plain.boundaryEdges);
    EXPECT_EQ(shell.neighbors, plain.neighbors);
}

// ---- slab diagonals ---------------------------------------------------------------------------

struct Slab {
    glm::dvec3 a0, b0, a1, b1;  // bottom/top corners over base edge a -> b
};

// Largest distance by which the bilinear patch pokes out through the two hull triangles of the
// chosen split (positive = the patch is outside the hull, i.e. the hull does not contain it).
double worstProtrusion(const Slab& s, bool splitA0B1)
{
    glm::dvec3 tri[2][3];
    if (splitA0B1) {
        tri[0][0] = s.a0, tri[0][1] = s.b0, tri[0][2] = s.b1;
        tri[1][0] = s.a0, tri[1][1] = s.b1, tri[1][2] = s.a1;
    } else {
        tri[0][0] = s.a0, tri[0][1] = s.b0, tri[0][2] = s.a1;
        tri[1][0] = s.b0, tri[1][1] = s.b1, tri[1][2] = s.a1;
    }
    // Triangles wound like the quad a0 -> b0 -> b1 -> a1, whose normal points out of a prism with
    // a counter-clockwise base: the hull's own orientation decides what "outside" is.
    double worst = -INFINITY;
    for (auto& t : tri) {
        glm::dvec3 n = glm::cross(t[1] - t[0], t[2] - t[0]);
        if (glm::length(n) < 1e-14) continue;
        n = glm::normalize(n);
        for (int i = 0; i <= 8; ++i)
            for (int j = 0; j <= 8; ++j) {
                double u = i / 8.0, v = j / 8.0;
                glm::dvec3 p = (1 - v) * ((1 - u) * s.a0 + u * s.b0) + v * ((1 - u) * s.a1 + u * s.b1);
                worst = std::max(worst, glm::dot(p - t[0], n));
            }
    }
    return worst;
}

TEST(Diagonals, HullTrianglesBoundEverySlabFromOutsideAndBothSidesAgree)
{
    // Twisted directions on a bumpy mesh: a sphere whose normals are perturbed.
    samples::Mesh m = samples::uvSphere(25, 11, 1.0f);
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> jitter(-0.4f, 0.4f);
    for (auto& n : m.normals) n = glm::normalize(n + glm::vec3(jitter(rng), jitter(rng), jitter(rng)));
    cook::Geometry g = geometryOf(m);
    cook::MipLevel level = test::randomLevel(32, 32, 9);
    cook::Shell shell = shellOf(g, level, 0.3, -0.1);
    size_t twisted = 0, wrongWouldPoke = 0;
    for (size_t p = 0; p < shell.prismTriangles.size(); ++p) {
        uint32_t t = shell.prismTriangles[p];
        double lo = fmt::heightOfTexel(0.3, -0.1, shell.bounds[p].lo), hi = fmt::heightOfTexel(0.3, -0.1, shell.bounds[p].hi);
        for (int k = 0; k < 3; ++k) {
            uint32_t ia = g.indices[t * 3 + size_t(k)], ib = g.indices[t * 3 + size_t((k + 1) % 3)];
            glm::dvec3 a(g.positions[ia]), b(g.positions[ib]);
            glm::dvec3 na(shell.extrusion[ia]), nb(shell.extrusion[ib]);
            Slab s{a + lo * na, b + lo * nb, a + hi * na, b + hi * nb};
            bool split = (shell.diagonals[p] >> k) & 1;
            double scale = glm::length(b - a);
            EXPECT_LE(worstProtrusion(s, split), 1e-6 * scale) << "prism " << p << " slab " << k;
            if (worstProtrusion(s, !split) > 1e-4 * scale) ++wrongWouldPoke;
            float twist = core::slabTwist(g.positions[ia], g.positions[ib], shell.extrusion[ia], shell.extrusion[ib]);
            twisted += twist != 0.0f;
            // The neighbour evaluates the same twist bit for bit.
            uint32_t link = shell.neighbors[p * 3 + size_t(k)];
            if (fmt::isNeighborLink(link)) {
                uint32_t q = fmt::neighborPrism(link), kq = fmt::neighborEdge(link);
                uint32_t tq = shell.prismTriangles[q];
                uint32_t qa = g.indices[tq * 3 + kq], qb = g.indices[tq * 3 + (kq + 1) % 3];
                float other = core::slabTwist(g.positions[qa], g.positions[qb], shell.extrusion[qa], shell.extrusion[qb]);
                ASSERT_EQ(std::memcmp(&twist, &other, 4), 0) << "prism " << p << " edge " << k;
                // Each side takes the split that is outward for itself: opposite diagonals.
                bool otherSplit = (shell.diagonals[q] >> kq) & 1;
                if (twist != 0.0f) {
                    EXPECT_EQ(split, otherSplit) << "same bit = opposite diagonal in space";
                }
            }
        }
    }
    EXPECT_GT(twisted, 100u);
    EXPECT_GT(wrongWouldPoke, 100u) << "the test must be able to tell the two splits apart";
}

TEST(Diagonals, PlanarSlabsOfASphereWithRadialNormals)
{
    // Radial directions make every slab planar: the twist is zero up to rounding and either split
    // lies in the plane, so nothing may poke out.
    samples::Mesh m = samples::uvSphere(25, 11, 1.0f);
    cook::Geometry g = geometryOf(m);
    cook::MipLevel level = test::randomLevel(16, 16, 2);
    cook::Shell shell = shellOf(g, level, 0.2, -0.1);
    for (size_t p = 0; p < shell.prismTriangles.size(); ++p)
        for (int k = 0; k < 3; ++k) {
            uint32_t t = shell.prismTriangles[p];
            uint32_t ia = g.indices[t * 3 + size_t(k)], ib = g.indices[t * 3 + size_t((k + 1) % 3)];
            float twist = core::slabTwist(g.positions[ia], g.positions[ib], shell.extrusion[ia], shell.extrusion[ib]);
            EXPECT_LT(std::abs(twist), 1e-5f);
            double lo = fmt::heightOfTexel(0.2, -0.1, shell.bounds[p].lo), hi = fmt::heightOfTexel(0.2, -0.1, shell.bounds[p].hi);
            glm::dvec3 a(g.positions[ia]), b(g.positions[ib]), na(shell.extrusion[ia]), nb(shell.extrusion[ib]);
            Slab s{a + lo * na, b + lo * nb, a + hi * na, b + hi * nb};
            EXPECT_LE(worstProtrusion(s, (shell.diagonals[p] >> k) & 1), 1e-6 * glm::length(b - a)) << "prism " << p;
        }
}

// ---- bad prisms (schemas/PPOM_prism_shell/README.md, "Bad prisms") -----------------------------

cook::Geometry oneTriangle(glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 na, glm::vec3 nb, glm::vec3 nc)
{
    cook::Geometry g;
    g.positions = {a, b, c};
    g.normals = {na, nb, nc};
    g.uvs = {{0.1f, 0.1f}, {0.9f, 0.1f}, {0.1f, 0.9f}};
    g.indices = {0, 1, 2};
    return g;
}

cook::Shell badShell(const cook::Geometry& g, const cook::MipLevel& level, double scale, double offset,
                     std::vector<std::string>& warnings)
{
    cook::ShellParams params;
    params.level0 = &level;
    params.valueScale = scale;
    params.valueOffset = offset;
    params.flatTolerance = 0.0;
    params.threads = 1;
    return cook::buildShell(g, params, "test", warnings);
}

bool mentions(const std::vector<std::string>& warnings, const std::string& word)
{
    for (const auto& w : warnings)
        if (w.find(word) != std::string::npos) return true;
    return false;
}

// det_k(w) = dot(cross(e1(w), e2(w)), n_k) at every corner: the prism's Jacobian there.
double worstJacobian(const cook::Geometry& g, const cook::Shell& shell, double w)
{
    glm::dvec3 v[3], n[3];
    for (int k = 0; k < 3; ++k) {
        v[k] = glm::dvec3(g.positions[g.indices[size_t(k)]]);
        n[k] = glm::dvec3(shell.extrusion[g.indices[size_t(k)]]);
    }
    glm::dvec3 N = glm::cross(v[1] + w * n[1] - v[0] - w * n[0], v[2] + w * n[2] - v[0] - w * n[0]);
    return std::min({glm::dot(N, n[0]), glm::dot(N, n[1]), glm::dot(N, n[2])});
}

// A triangle in z = 0 whose directions converge on a focus at height f (a concave region).
cook::Geometry concaveTriangle(float f)
{
    glm::vec3 a(0, 0, 0), b(1, 0, 0), c(0, 1, 0), focus(0.3f, 0.3f, f);
    return oneTriangle(a, b, c, glm::normalize(focus - a), glm::normalize(focus - b), glm::normalize(focus - c));
}

TEST(BadPrisms, AFoldInAConcaveRegionIsClampedToTheFoldFreeRangeAndReported)
{
    cook::Geometry g = concaveTriangle(0.35f);
    cook::MipLevel level = test::randomLevel(8, 8, 5);
    std::vector<std::string> warnings;
    cook::Shell shell = badShell(g, level, 1.0, 0.0, warnings);  // heights 0 .. ~1, folds near 0.45
    ASSERT_EQ(shell.prismTriangles.size(), 1u);
    EXPECT_EQ(shell.foldedPrisms, 1u);
    EXPECT_EQ(shell.invertedPrisms, 0u);
    EXPECT_TRUE(mentions(warnings, "fold")) << "the clamp must be visible in the cook's warnings";
    cook::HeightBounds unclamped = cook::triangleHeightBounds(level, cook::Wrap::Repeat, cook::Wrap::Repeat, g.uvs[0], g.uvs[1], g.uvs[2]);
    EXPECT_EQ(shell.bounds[0].lo, unclamped.lo);
    EXPECT_LT(shell.bounds[0].hi, unclamped.hi);
    glm::dvec3 v[3], n[3];
    for (int k = 0; k < 3; ++k) {
        v[k] = glm::dvec3(g.positions[size_t(k)]);
        n[k] = glm::dvec3(shell.extrusion[size_t(k)]);
    }
    double below, above;
    ASSERT_TRUE(cook::foldFreeRange(v, n, below, above));
    EXPECT_GT(above, 0.2);
    EXPECT_LT(unitHeight(unclamped.hi), 1.0 + 1e-9);
    ASSERT_GT(unitHeight(unclamped.hi), above) << "the test needs a range past the fold";
    double hi = unitHeight(shell.bounds[0].hi);
    EXPECT_LE(hi, cook::kFoldClampFraction * above);
    EXPECT_GT(hi, cook::kFoldClampFraction * above - 2.0 / fmt::kHeightTexelMax);  // the nearest texel inside
    EXPECT_GT(worstJacobian(g, shell, hi), 0.0);
    // The unclamped range crossed the fold: the Jacobian changes sign inside it (past the focus it
    // can turn positive again, the cross-section point-reflected).
    double worst = INFINITY;
    for (int i = 0; i <= 64; ++i) worst = std::min(worst, worstJacobian(g, shell, unitHeight(unclamped.hi) * i / 64.0));
    EXPECT_LT(worst, 0.0) << "the unclamped range was folded";
    EXPECT_NEAR(shell.largestFoldCut, unitHeight(unclamped.hi - shell.bounds[0].hi), 1e-9);
}

TEST(BadPrisms, FoldsBelowTheBaseAreClampedWithPositiveAndNegativeScales)
{
    // Directions diverging from a focus 0.4 below: going down the corners converge there.
    glm::vec3 a(0, 0, 0), b(1, 0, 0), c(0, 1, 0), focus(0.3f, 0.3f, -0.4f);
    cook::Geometry g = oneTriangle(a, b, c, glm::normalize(a - focus), glm::normalize(b - focus), glm::normalize(c - focus));
    cook::MipLevel level = test::randomLevel(8, 8, 6);
    for (double scale : {1.0, -1.0}) {
        std::vector<std::string> warnings;
        // scale 1, offset -1 and scale -1, offset 0 both give heights -1 .. 0.
        cook::Shell shell = badShell(g, level, scale, scale > 0 ? -1.0 : 0.0, warnings);
        EXPECT_EQ(shell.foldedPrisms, 1u) << scale;
        auto units = [&](uint16_t t) { return fmt::heightOfTexel(scale, scale > 0 ? -1.0 : 0.0, t); };
        double lo = std::min(units(shell.bounds[0].lo), units(shell.bounds[0].hi));
        glm::dvec3 v[3], n[3];
        for (int k = 0; k < 3; ++k) {
            v[k] = glm::dvec3(g.positions[size_t(k)]);
            n[k] = glm::dvec3(shell.extrusion[size_t(k)]);
        }
        double below, above;
        ASSERT_TRUE(cook::foldFreeRange(v, n, below, above));
        EXPECT_TRUE(std::isinf(above)) << "diverging upward never folds";
        EXPECT_GE(lo, cook::kFoldClampFraction * below) << scale;
        EXPECT_LT(lo, cook::kFoldClampFraction * below + 2.0 / fmt::kHeightTexelMax) << scale;
        EXPECT_GT(worstJacobian(g, shell, lo), 0.0) << scale;
        EXPECT_TRUE(mentions(warnings, "fold")) << scale;
    }
}

TEST(BadPrisms, ARangeEntirelyPastTheFoldCollapsesToTheLimit)
{
    cook::Geometry g = concaveTriangle(0.35f);
    cook::MipLevel level = test::randomLevel(8, 8, 7);
    for (auto& t : level.texels) t = uint16_t(52428 + t % 13107);  // heights 0.8 .. 1.0, all past the fold
    std::vector<std::string> warnings;
    cook::Shell shell = badShell(g, level, 1.0, 0.0, warnings);
    ASSERT_EQ(shell.prismTriangles.size(), 1u);
    EXPECT_EQ(shell.foldedPrisms, 1u);
    EXPECT_EQ(shell.bounds[0].lo, shell.bounds[0].hi) << "zero thickness at the limit";
    EXPECT_GT(worstJacobian(g, shell, unitHeight(shell.bounds[0].hi)), 0.0);
}

TEST(BadPrisms, AFoldTheBoundsCannotReachBelowIsFlaggedAsInverted)
{
    // Heights 0.8 .. 1.0 stored as 0.8 + 0.2 t: no texel value reaches below the fold near 0.45.
    cook::Geometry g = concaveTriangle(0.35f);
    cook::MipLevel level = test::randomLevel(8, 8, 7);
    std::vector<std::string> warnings;
    cook::Shell shell = badShell(g, level, 0.2, 0.8, warnings);
    EXPECT_EQ(shell.foldedPrisms, 0u);
    EXPECT_EQ(shell.invertedPrisms, 1u);
    cook::HeightBounds unclamped = cook::triangleHeightBounds(level, cook::Wrap::Repeat, cook::Wrap::Repeat, g.uvs[0], g.uvs[1], g.uvs[2]);
    EXPECT_EQ(shell.bounds[0].lo, unclamped.lo) << "kept as it is";
    EXPECT_EQ(shell.bounds[0].hi, unclamped.hi);
    EXPECT_TRUE(mentions(warnings, "inverted"));
}

TEST(BadPrisms, InvertedPrismsAreFlaggedAndKept)
{
    // Normals opposite to the counter-clockwise winding's face normal.
    glm::vec3 down(0, 0, -1);
    cook::Geometry g = oneTriangle({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, down, down, down);
    cook::MipLevel level = test::randomLevel(8, 8, 8);
    std::vector<std::string> warnings;
    cook::Shell shell = badShell(g, level, 0.1, 0.0, warnings);
    EXPECT_EQ(shell.invertedPrisms, 1u);
    EXPECT_EQ(shell.foldedPrisms, 0u);
    EXPECT_EQ(shell.prismTriangles.size(), 1u);
    cook::HeightBounds unclamped = cook::triangleHeightBounds(level, cook::Wrap::Repeat, cook::Wrap::Repeat, g.uvs[0], g.uvs[1], g.uvs[2]);
    EXPECT_EQ(shell.bounds[0].lo, unclamped.lo);
    EXPECT_EQ(shell.bounds[0].hi, unclamped.hi);
    EXPECT_TRUE(mentions(warnings, "inverted"));
}

TEST(BadPrisms, SliversAreFlagged)
{
    glm::vec3 up(0, 0, 1);
    cook::Geometry g = oneTriangle({0, 0, 0}, {1, 0, 0}, {0.5f, 1e-5f, 0}, up, up, up);
    cook::MipLevel level = test::randomLevel(8, 8, 9);
    std::vector<std::string> warnings;
    cook::Shell shell = badShell(g, level, 0.1, 0.0, warnings);
    EXPECT_EQ(shell.sliverTriangles, 1u);
    EXPECT_EQ(shell.prismTriangles.size(), 1u);
    EXPECT_TRUE(mentions(warnings, "sliver"));
}

TEST(BadPrisms, NormalsThatCancelFallBackToFaceNormalsAndAreReported)
{
    // Two copies of one position with opposite normals: their sum is zero.
    cook::Geometry g;
    g.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {1, 0, 0}};
    g.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {0, 0, -1}};
    g.uvs = {{0, 0}, {1, 0}, {0, 1}, {1, 1}, {1, 0}};
    g.indices = {0, 1, 2, 4, 3, 2};
    cook::MipLevel level = test::randomLevel(8, 8, 10);
    std::vector<std::string> warnings;
    cook::Shell shell = badShell(g, level, 0.1, 0.0, warnings);
    EXPECT_EQ(shell.zeroDirections, 1u);
    EXPECT_TRUE(mentions(warnings, "cancel"));
    EXPECT_LT(glm::length(shell.extrusion[1] - glm::vec3(0, 0, 1)), 1e-6f) << "face-normal fallback";
    EXPECT_EQ(shell.extrusion[1], shell.extrusion[4]);
    EXPECT_EQ(shell.foldedPrisms + shell.invertedPrisms, 0u);
}

TEST(BadPrisms, TheSampleShellsHaveNone)
{
    cook::MipLevel level = test::randomLevel(32, 32, 11);
    for (const Shape& s : shapes()) {
        std::vector<std::string> warnings;
        cook::Shell shell = badShell(geometryOf(s.mesh), level, 0.2, -0.1, warnings);
        EXPECT_EQ(shell.foldedPrisms, 0u) << s.name;
        EXPECT_EQ(shell.invertedPrisms, 0u) << s.name;
        EXPECT_EQ(shell.sliverTriangles, 0u) << s.name;
        EXPECT_FALSE(mentions(warnings, "fold") || mentions(warnings, "inverted") || mentions(warnings, "sliver")) << s.name;
    }
}

}  // namespace
