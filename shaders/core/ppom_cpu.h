// ppom_cpu.h - the shader resources on the CPU (C++ only, included by ppom_lang.h): read-only
// arrays, atomic counters and a mipmapped R16 texture with OpenGL's sampling rules, so the frame
// layer (../frame/) runs unchanged in C++ over the caller's data.
#ifndef PPOM_CPU_H
#define PPOM_CPU_H

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace ppom::core {

// A storage buffer: reads past the end throw, where a GPU would read zeros or garbage, so a test
// that indexes out of range fails instead of passing on a silent wrong value.
template <typename T>
struct CpuBuffer {
    const T* data = nullptr;
    size_t size = 0;

    T operator[](uint i) const
    {
        if (size_t(i) >= size) throw std::out_of_range("shader buffer read at " + std::to_string(i) + " of " + std::to_string(size));
        return data[i];
    }
};

template <typename Vector>
CpuBuffer<typename Vector::value_type> cpuBufferOf(const Vector& v)
{
    return {v.data(), v.size()};
}

struct CpuCounters {
    static constexpr int kSlots = 4;
    std::atomic<uint64_t> value[kSlots] = {};

    void add(int slot, uint n) { value[slot] += n; }
    void reset()
    {
        for (auto& v : value) v = 0;
    }
};

// One level of an R16_UNORM texture (texels) or an RGBA8 one (rgba), row-major, first row = t 0.
struct CpuTextureLevel {
    int width = 0, height = 0;
    const uint16_t* texels = nullptr;
    const uint8_t* rgba = nullptr;
};

// Wrap modes as the frame block encodes them: 0 repeat, 1 clamp to edge, 2 mirrored repeat.
// A texture with no levels is unbound: the material maps then read white, as the GL backend's
// 1x1 white default for an absent slot. srgb: RGBA8 colour decoded from sRGB, as GL_SRGB8_ALPHA8.
struct CpuTexture {
    static constexpr int kMaxLevels = 16;
    CpuTextureLevel level[kMaxLevels];
    int levels = 0;
    int wrapS = 0, wrapT = 0;
    bool srgb = false;
};

inline int cpuWrapTexel(int i, int n, int mode)
{
    if (mode == 1) return std::clamp(i, 0, n - 1);
    if (mode == 2) {
        int m = ((i % (2 * n)) + 2 * n) % (2 * n);
        return m < n ? m : 2 * n - 1 - m;
    }
    return ((i % n) + n) % n;
}

inline const CpuTextureLevel& cpuLevel(const CpuTexture& t, int level)
{
    if (level < 0 || level >= t.levels) throw std::out_of_range("texture level " + std::to_string(level));
    return t.level[level];
}

inline float cpuSrgbToLinear(float c) { return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f); }

// One RGBA8 texel, wrapped, as GL returns it (sRGB decoded for colour textures).
inline vec4 cpuWrappedRgba(const CpuTexture& t, const CpuTextureLevel& l, int x, int y)
{
    x = cpuWrapTexel(x, l.width, t.wrapS);
    y = cpuWrapTexel(y, l.height, t.wrapT);
    const uint8_t* c = l.rgba + (size_t(y) * size_t(l.width) + size_t(x)) * 4;
    vec4 v(c[0] / 255.0f, c[1] / 255.0f, c[2] / 255.0f, c[3] / 255.0f);
    if (t.srgb) v = vec4(cpuSrgbToLinear(v.x), cpuSrgbToLinear(v.y), cpuSrgbToLinear(v.z), v.w);
    return v;
}

// textureGrad on a material map: bilinear at level 0 whatever the derivatives (C++ callers shade
// one point, whose derivatives PPOM_DDX gives as 0: level 0 is what GL would pick for them).
inline vec4 cpuSampleGrad(const CpuTexture& t, vec2 uv, vec2, vec2)
{
    if (t.levels == 0 || !t.level[0].rgba) return vec4(1.0f);
    const CpuTextureLevel& l = t.level[0];
    float x = uv.x * float(l.width) - 0.5f, y = uv.y * float(l.height) - 0.5f;
    int x0 = int(std::floor(x)), y0 = int(std::floor(y));
    float ax = x - float(x0), ay = y - float(y0);
    return (1 - ay) * ((1 - ax) * cpuWrappedRgba(t, l, x0, y0) + ax * cpuWrappedRgba(t, l, x0 + 1, y0)) +
           ay * ((1 - ax) * cpuWrappedRgba(t, l, x0, y0 + 1) + ax * cpuWrappedRgba(t, l, x0 + 1, y0 + 1));
}

inline float cpuWrappedTexel(const CpuTexture& t, const CpuTextureLevel& l, int x, int y)
{
    x = cpuWrapTexel(x, l.width, t.wrapS);
    y = cpuWrapTexel(y, l.height, t.wrapT);
    return float(l.texels[size_t(y) * size_t(l.width) + size_t(x)]) / 65535.0f;
}

// textureLod with GL_LINEAR magnification and GL_LINEAR_MIPMAP_NEAREST minification: bilinear
// within the nearest level, texel centres at +1/2, the texture's wrap modes.
inline vec4 cpuSampleLod(const CpuTexture& t, vec2 uv, float lod)
{
    const CpuTextureLevel& l = cpuLevel(t, std::clamp(int(std::floor(lod + 0.5f)), 0, t.levels - 1));
    float x = uv.x * float(l.width) - 0.5f, y = uv.y * float(l.height) - 0.5f;
    int x0 = int(std::floor(x)), y0 = int(std::floor(y));
    float ax = x - float(x0), ay = y - float(y0);
    float h = (1 - ay) * ((1 - ax) * cpuWrappedTexel(t, l, x0, y0) + ax * cpuWrappedTexel(t, l, x0 + 1, y0)) +
              ay * ((1 - ax) * cpuWrappedTexel(t, l, x0, y0 + 1) + ax * cpuWrappedTexel(t, l, x0 + 1, y0 + 1));
    return vec4(h, 0.0f, 0.0f, 1.0f);
}

// textureGather of the red channel on level 0: the 2x2 texels a bilinear sample at uv reads, in
// GL's order (i0, j1) (i1, j1) (i1, j0) (i0, j0), wrapped.
inline vec4 cpuGatherRed(const CpuTexture& t, vec2 uv)
{
    const CpuTextureLevel& l = cpuLevel(t, 0);
    int x0 = int(std::floor(uv.x * float(l.width) - 0.5f)), y0 = int(std::floor(uv.y * float(l.height) - 0.5f));
    return vec4(cpuWrappedTexel(t, l, x0, y0 + 1), cpuWrappedTexel(t, l, x0 + 1, y0 + 1), cpuWrappedTexel(t, l, x0 + 1, y0),
                cpuWrappedTexel(t, l, x0, y0));
}

}  // namespace ppom::core

#endif
