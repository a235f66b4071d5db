// sample_scenes.cpp - see sample_scenes.h.
#include "sample_scenes.h"

#include <algorithm>
#include <cmath>

namespace ppom::samples {
namespace {
constexpr float kPi = 3.14159265358979f;

void addQuad(Mesh& m, uint32_t a, uint32_t b, uint32_t c, uint32_t d)
{
    m.indices.insert(m.indices.end(), {a, b, c, a, c, d});
}
}  // namespace

Mesh uvSphere(int slices, int stacks, float radius)
{
    Mesh m;
    for (int j = 0; j <= stacks; ++j) {
        float v = float(j) / float(stacks), theta = v * kPi;
        for (int i = 0; i <= slices; ++i) {
            // The seam column repeats column 0 exactly, so the welded shell closes there.
            float u = float(i) / float(slices), phi = i == slices ? 0.0f : u * 2.0f * kPi;
            glm::vec3 n(std::sin(theta) * std::cos(phi), std::cos(theta), -std::sin(theta) * std::sin(phi));
            if (j == 0 || j == stacks) n = glm::vec3(0.0f, j == 0 ? 1.0f : -1.0f, 0.0f);
            m.positions.push_back(radius * n);
            m.normals.push_back(n);
            m.uvs.push_back({u, v});
        }
    }
    const uint32_t row = uint32_t(slices + 1);
    for (int j = 0; j < stacks; ++j)
        for (int i = 0; i < slices; ++i) {
            uint32_t a = uint32_t(j) * row + uint32_t(i), b = a + row, c = b + 1, d = a + 1;
            if (j == 0) m.indices.insert(m.indices.end(), {a, b, c});               // north cap
            else if (j == stacks - 1) m.indices.insert(m.indices.end(), {a, b, d});  // south cap
            else addQuad(m, a, b, c, d);
        }
    return m;
}

Mesh cylinder(int slices, int rings, float radius, float height)
{
    Mesh m;
    for (int j = 0; j <= rings; ++j) {
        float v = float(j) / float(rings);
        for (int i = 0; i <= slices; ++i) {
            float u = float(i) / float(slices), phi = i == slices ? 0.0f : u * 2.0f * kPi;
            glm::vec3 n(std::cos(phi), 0.0f, -std::sin(phi));
            m.positions.push_back(radius * n + glm::vec3(0.0f, height * (0.5f - v), 0.0f));
            m.normals.push_back(n);
            m.uvs.push_back({u * 4.0f, v * 2.0f});  // bricks keep their aspect on the side
        }
    }
    const uint32_t row = uint32_t(slices + 1);
    for (int j = 0; j < rings; ++j)
        for (int i = 0; i < slices; ++i) {
            uint32_t a = uint32_t(j) * row + uint32_t(i);
            addQuad(m, a, a + row, a + row + 1, a + 1);
        }
    return m;
}

Mesh cube(float h)
{
    Mesh m;
    const glm::vec3 normals[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    for (const glm::vec3& n : normals) {
        glm::vec3 t = std::abs(n.y) > 0.5f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
        glm::vec3 s = glm::cross(t, n);  // s x t = n keeps the winding counter-clockwise
        uint32_t base = uint32_t(m.positions.size());
        const glm::vec2 corners[4] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
        for (const glm::vec2& c : corners) {
            m.positions.push_back(h * (n + c.x * s + c.y * t));
            m.normals.push_back(n);
            m.uvs.push_back({0.5f + 0.5f * c.x, 0.5f - 0.5f * c.y});
        }
        addQuad(m, base, base + 1, base + 2, base + 3);
    }
    return m;
}

Mesh plane(int cells, float h)
{
    Mesh m;
    for (int j = 0; j <= cells; ++j)
        for (int i = 0; i <= cells; ++i) {
            float u = float(i) / float(cells), v = float(j) / float(cells);
            m.positions.push_back({h * (2 * u - 1), 0.0f, h * (2 * v - 1)});
            m.normals.push_back({0, 1, 0});
            m.uvs.push_back({u, v});
        }
    const uint32_t row = uint32_t(cells + 1);
    for (int j = 0; j < cells; ++j)
        for (int i = 0; i < cells; ++i) {
            uint32_t a = uint32_t(j) * row + uint32_t(i);
            addQuad(m, a, a + row, a + row + 1, a + 1);
        }
    return m;
}

Mesh torus(int rings, int sides, float R, float r)
{
    Mesh m;
    for (int j = 0; j <= rings; ++j) {
        float u = float(j) / float(rings), a = j == rings ? 0.0f : u * 2.0f * kPi;
        for (int i = 0; i <= sides; ++i) {
            float v = float(i) / float(sides), b = i == sides ? 0.0f : v * 2.0f * kPi;
            glm::vec3 center(R * std::cos(a), 0.0f, -R * std::sin(a));
            glm::vec3 n(std::cos(b) * std::cos(a), std::sin(b), -std::cos(b) * std::sin(a));
            m.positions.push_back(center + r * n);
            m.normals.push_back(n);
            m.uvs.push_back({u * 4.0f, v});
        }
    }
    const uint32_t row = uint32_t(sides + 1);
    for (int j = 0; j < rings; ++j)
        for (int i = 0; i < sides; ++i) {
            uint32_t a = uint32_t(j) * row + uint32_t(i);
            addQuad(m, a, a + row, a + row + 1, a + 1);
        }
    return m;
}

Height bricks(int width, int height, int across, int down)
{
    Height map{width, height, std::vector<uint16_t>(size_t(width) * size_t(height))};
    const float mortar = 0.06f, bevel = 0.05f;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            float bu = (float(x) + 0.5f) / float(width) * float(across);
            float bv = (float(y) + 0.5f) / float(height) * float(down);
            int rowIndex = int(std::floor(bv));
            if (rowIndex % 2) bu += 0.5f;
            float fu = bu - std::floor(bu), fv = bv - std::floor(bv);
            // Distance to the nearest mortar line, in brick-height units (bricks are 2:1).
            float d = std::min({fu * 2.0f, (1.0f - fu) * 2.0f, fv, 1.0f - fv}) * 0.5f;
            float h = std::clamp((d - mortar) / bevel, 0.0f, 1.0f);
            h = h * (0.9f + 0.1f * std::sin(7.0f * bu + 3.0f * float(rowIndex)));  // slight face variation
            map.texels[size_t(y) * size_t(width) + size_t(x)] = uint16_t(std::lround(h * 65535.0f));
        }
    return map;
}

Height thinFeatures(int width, int height)
{
    Height map{width, height, std::vector<uint16_t>(size_t(width) * size_t(height), uint16_t(6553))};
    auto set = [&](int x, int y, float h) {
        x = ((x % width) + width) % width;
        y = ((y % height) + height) % height;
        uint16_t& t = map.texels[size_t(y) * size_t(width) + size_t(x)];
        t = std::max(t, uint16_t(std::lround(h * 65535.0f)));
    };
    for (int k = 0; k < 8; ++k) {  // one-texel ridges, alternately vertical and diagonal
        int x0 = (k * width) / 8 + width / 16;
        for (int y = 0; y < height; ++y) set(k % 2 ? x0 + y / 4 : x0, y, 1.0f);
    }
    for (int k = 0; k < 16; ++k)  // single-texel spikes on a grid
        set((k % 4) * width / 4 + width / 8, (k / 4) * height / 4 + height / 8, 1.0f);
    return map;
}

Height noise(int width, int height, uint32_t seed)
{
    Height map{width, height, std::vector<uint16_t>(size_t(width) * size_t(height))};
    auto lattice = [&](int x, int y, int period) {
        x = ((x % period) + period) % period;
        y = ((y % period) + period) % period;
        uint32_t h = seed * 747796405u + uint32_t(x) * 2891336453u + uint32_t(y) * 2246822519u + uint32_t(period) * 3266489917u;
        h ^= h >> 15;
        h *= 2654435761u;
        h ^= h >> 13;
        return float(h & 0xFFFFu) / 65535.0f;
    };
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            float value = 0.0f, amplitude = 0.5f;
            for (int period = 4; period <= 32; period *= 2) {  // tileable: periods divide the map
                float fx = float(x) / float(width) * float(period), fy = float(y) / float(height) * float(period);
                int x0 = int(std::floor(fx)), y0 = int(std::floor(fy));
                float ax = fx - float(x0), ay = fy - float(y0);
                ax = ax * ax * (3 - 2 * ax);
                ay = ay * ay * (3 - 2 * ay);
                float v = (1 - ay) * ((1 - ax) * lattice(x0, y0, period) + ax * lattice(x0 + 1, y0, period)) +
                          ay * ((1 - ax) * lattice(x0, y0 + 1, period) + ax * lattice(x0 + 1, y0 + 1, period));
                value += amplitude * v;
                amplitude *= 0.5f;
            }
            map.texels[size_t(y) * size_t(width) + size_t(x)] = uint16_t(std::lround(std::clamp(value / 0.9375f, 0.0f, 1.0f) * 65535.0f));
        }
    return map;
}

Height checker(int width, int height, int cells)
{
    Height map{width, height, std::vector<uint16_t>(size_t(width) * size_t(height))};
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            bool high = ((x * cells / width) + (y * cells / height)) % 2 == 1;
            map.texels[size_t(y) * size_t(width) + size_t(x)] = high ? 65535 : 0;
        }
    return map;
}

namespace {

uint8_t unorm8(float v) { return uint8_t(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); }

// A small integer hash to [0, 1): per-brick colour variation without a random engine.
float hash01(uint32_t x)
{
    x ^= x >> 16;
    x *= 0x7feb352dU;
    x ^= x >> 15;
    x *= 0x846ca68bU;
    x ^= x >> 16;
    return float(x & 0xFFFFFFu) / float(0x1000000);
}

}  // namespace

TexturedBricks texturedBricks(int size, int across, int down, float heightScale, float unitsPerUv)
{
    TexturedBricks out;
    out.height = bricks(size, size, across, down);
    for (Rgba8* map : {&out.baseColor, &out.occlusionRoughnessMetallic, &out.normal})
        *map = Rgba8{size, size, std::vector<uint8_t>(size_t(size) * size_t(size) * 4)};
    auto h = [&](int x, int y) {  // wrapped, as the sampler repeats
        x = ((x % size) + size) % size;
        y = ((y % size) + size) % size;
        return float(out.height.texels[size_t(y) * size_t(size) + size_t(x)]) / 65535.0f;
    };
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            float bu = (float(x) + 0.5f) / float(size) * float(across), bv = (float(y) + 0.5f) / float(size) * float(down);
            int row = int(std::floor(bv));
            if (row % 2) bu += 0.5f;
            uint32_t brick = uint32_t(row) * 977u + uint32_t(int(std::floor(bu)) % across + across);
            float face = h(x, y), tint = hash01(brick), grain = hash01(uint32_t(y * size + x) * 31u + 7u);
            size_t at = (size_t(y) * size_t(size) + size_t(x)) * 4;
            // Mortar where the groove is, brick colour on the faces, blended over the bevel.
            float r = 0.68f + 0.1f * grain, g = 0.66f + 0.1f * grain, b = 0.62f + 0.1f * grain;
            float br = 0.72f + 0.22f * tint + 0.05f * grain, bg = 0.36f + 0.16f * tint, bb = 0.26f + 0.1f * tint;
            const float w = std::clamp(face * 1.5f, 0.0f, 1.0f);
            uint8_t* c = &out.baseColor.texels[at];
            c[0] = unorm8(r + (br - r) * w), c[1] = unorm8(g + (bg - g) * w), c[2] = unorm8(b + (bb - b) * w), c[3] = 255;
            uint8_t* orm = &out.occlusionRoughnessMetallic.texels[at];
            orm[0] = unorm8(0.45f + 0.55f * w), orm[1] = unorm8(0.95f - 0.4f * w + 0.05f * grain), orm[2] = 0, orm[3] = 255;
            // Tangent space: x along +u, y toward decreasing v (glTF's up), z out; the slope of
            // the relief per object unit from central differences one texel apart.
            float hu = (h(x + 1, y) - h(x - 1, y)) * float(size) * 0.5f * heightScale / unitsPerUv;
            float hv = (h(x, y + 1) - h(x, y - 1)) * float(size) * 0.5f * heightScale / unitsPerUv;
            glm::vec3 n = glm::normalize(glm::vec3(-hu, hv, 1.0f));
            uint8_t* nm = &out.normal.texels[at];
            nm[0] = unorm8(0.5f * n.x + 0.5f), nm[1] = unorm8(0.5f * n.y + 0.5f), nm[2] = unorm8(0.5f * n.z + 0.5f), nm[3] = 255;
        }
    return out;
}

}  // namespace ppom::samples
