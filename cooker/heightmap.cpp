// heightmap.cpp - decoding height maps with OpenImageIO into 16-bit texels, and the max-mip chain.
#include "cook.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <OpenImageIO/imageio.h>

namespace ppom::cook {

namespace {

// The height-map formats the cooker reads (README: PNG, OpenEXR, TIFF, JPEG), told apart by their
// first bytes, never by the file's name. OpenImageIO's ImageInput::open tries every reader it has
// (28 in Debian 12's OpenImageIO 2.4: LibRaw, FFmpeg, DICOM and OpenJPEG among them) on a file its
// extension's reader refuses: that made fuzz_heightmap run at 20 to 150 inputs a second, and put
// each of those decoders, and the sizes they allocate, between a build farm and a malformed file.
struct HeightFormat {
    enum Kind { Png, OpenExr, Jpeg, Tiff } kind;
    const char* reader;  // OpenImageIO's format name
    const char* magic;
    size_t magicSize;
};
constexpr HeightFormat kHeightFormats[] = {
    {HeightFormat::Png, "png", "\x89PNG\r\n\x1a\n", 8},
    {HeightFormat::OpenExr, "openexr", "\x76\x2f\x31\x01", 4},
    {HeightFormat::Jpeg, "jpeg", "\xff\xd8\xff", 3},
    {HeightFormat::Tiff, "tiff", "II*\0", 4}, {HeightFormat::Tiff, "tiff", "MM\0*", 4},  // little, big endian
    {HeightFormat::Tiff, "tiff", "II+\0", 4}, {HeightFormat::Tiff, "tiff", "MM\0+", 4},  // BigTIFF
};

// The format `path` holds, by its first bytes; refuses anything else before a decoder sees it.
const HeightFormat& sniffHeightFormat(const std::string& path)
{
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec))
        fail(Status::Load, path + ": cannot read height map: " + (std::filesystem::exists(path, ec) ? "not a file" : "no such file"));
    std::ifstream in(path, std::ios::binary);
    char start[8] = {};
    in.read(start, sizeof start);
    const size_t got = size_t(in.gcount());
    for (const HeightFormat& format : kHeightFormats)
        if (got >= format.magicSize && std::memcmp(start, format.magic, format.magicSize) == 0) return format;
    fail(Status::Load, path + ": cannot read height map: not a PNG, OpenEXR, TIFF or JPEG file (by its first bytes)");
}

// Opens `path` positioned after its first 8 bytes, with the file's size (its format is known).
void openHeader(const std::string& path, std::ifstream& in, char (&start)[8], uint64_t& fileSize)
{
    in.open(path, std::ios::binary);
    std::error_code ec;
    fileSize = std::filesystem::file_size(path, ec);
    if (!in.read(start, 8) || ec) fail(Status::Load, path + ": cannot read height map: cut off");
}

// OpenEXR 3.1 allocates every header attribute at the size the file declares before reading it:
// a 2 KB file claiming a 2 GB string attribute cost 2 GB whatever --memory-budget said. So the
// attribute sizes of anything OpenImageIO would read as OpenEXR (the magic decides, not the
// extension) are checked against the file size first. Layout (OpenEXR file format, section
// "Header"): magic, version, then name\0 type\0 int32 size, value, ...; an empty name ends a
// header, and in a multi-part file an empty header ends the list.
void checkExrHeader(const std::string& path)
{
    std::ifstream in;
    char start[8];
    uint64_t fileSize = 0;
    openHeader(path, in, start, fileSize);
    uint32_t version;
    std::memcpy(&version, start + 4, 4);
    const bool multipart = (version & 0x1000u) != 0;
    auto readName = [&](std::string& out) {
        out.clear();
        for (char c; in.get(c);) {
            if (c == 0) return true;
            if (out.size() >= 255) return false;
            out += c;
        }
        return false;
    };
    const std::string malformed = path + ": malformed OpenEXR header";
    for (std::string name, type;;) {
        if (!readName(name)) fail(Status::Load, malformed + " (cut off)");
        if (name.empty()) {
            if (!multipart || in.peek() == 0 || in.peek() == std::char_traits<char>::eof()) return;
            continue;  // the next part's header
        }
        int32_t size;
        if (!readName(type) || !in.read(reinterpret_cast<char*>(&size), 4)) fail(Status::Load, malformed + " (cut off)");
        std::streamoff at = in.tellg();
        if (size < 0 || at < 0 || uint64_t(size) > fileSize - std::min(fileSize, uint64_t(at)))
            fail(Status::Load, malformed + ": attribute '" + name + "' claims " + std::to_string(size) +
                                   " bytes, more than the file holds");
        in.seekg(size, std::ios::cur);
    }
}

// OpenEXR's C++ reader reads a typed attribute (chlist, box2i, preview, ...) by its type's own
// layout, not by the size the file declares, so after a malformed one it reads the next
// attribute's size from the middle of a name: a 752-byte file (a chlist short of its end) had it
// allocate 1,852,402,688 bytes ("trin" of "string") as an opaque attribute, past
// checkExrHeader's walk (fuzz_heightmap, the out-of-memory left open in round one). OpenEXR's C
// core library checks every attribute against its declared size and the file; OpenImageIO uses it
// for reading when asked (once per process: a global attribute).
void useOpenExrCore()
{
    static const bool set = OIIO::attribute("openexr:core", 1);
    (void)set;
}

// libpng (through OpenImageIO) allocates a text or other ancillary chunk at its declared length
// before reading it, with no limit in Debian's build: a 642-byte PNG whose tEXt chunk claims
// 1.7 GB allocated 1.7 GB (found by fuzz_heightmap). Every chunk's length is checked against the
// bytes left in the file first. Layout (PNG spec, section 5.3): signature, then chunks of
// length (4 bytes, big endian, < 2^31), type (4), data, CRC (4), up to IEND.
void checkPngChunks(const std::string& path)
{
    std::ifstream in;
    char signature[8];
    uint64_t fileSize = 0;
    openHeader(path, in, signature, fileSize);
    const std::string malformed = path + ": cannot read height map: malformed PNG";
    for (uint64_t at = 8;;) {
        unsigned char head[8];
        if (!in.read(reinterpret_cast<char*>(head), 8)) fail(Status::Load, malformed + ": cut off before IEND");
        uint64_t length = uint64_t(head[0]) << 24 | uint64_t(head[1]) << 16 | uint64_t(head[2]) << 8 | head[3];
        std::string type(reinterpret_cast<const char*>(head + 4), 4);
        if (length > 0x7FFFFFFFu || length + 12 > fileSize - at)
            fail(Status::Load, malformed + ": chunk '" + type + "' claims " + std::to_string(length) +
                                   " bytes, more than the file holds");
        if (type == "IEND") return;
        at += length + 12;
        in.seekg(std::streamoff(at));
    }
}

// Bytes a decoder may hold per texel besides ours: libjpeg keeps a progressive JPEG's whole
// coefficient array (2 bytes per component) and OpenImageIO reads every channel (at most 8 bytes)
// before handing one over. Ours: the decoded channel as float and the 16-bit copy.
constexpr uint64_t kOurBytesPerTexel = 6;

void checkBudget(const std::string& path, uint64_t width, uint64_t height, uint64_t decoderBytesPerTexel,
                 const Settings& settings)
{
    const uint64_t texels = width * height;
    if (texels > (1ull << 31) || texels * (kOurBytesPerTexel + decoderBytesPerTexel) > settings.memoryBudget)
        fail(Status::Load, path + ": " + std::to_string(width) + "x" + std::to_string(height) +
                               " height map exceeds the memory budget");
}

// libjpeg allocates at the frame size the SOF marker declares when decoding starts, which
// OpenImageIO does inside open(): a 200-byte progressive JPEG claiming 65,500 x 65,500 texels
// would take 25 GB. The frame header is found and checked first. Layout (ITU T.81, B.2): SOI, then
// segments FF xx, big-endian length (itself included); SOFn (C0-CF except C4, C8, CC) holds
// precision, height, width, component count.
void checkJpegFrame(const std::string& path, const Settings& settings)
{
    std::ifstream in;
    char start[8];
    uint64_t fileSize = 0;
    openHeader(path, in, start, fileSize);
    in.seekg(2);
    const std::string malformed = path + ": cannot read height map: malformed JPEG";
    for (unsigned char head[4]; in.read(reinterpret_cast<char*>(head), 4);) {
        if (head[0] != 0xFF) fail(Status::Load, malformed + ": no marker where one belongs");
        const unsigned marker = head[1], length = unsigned(head[2]) << 8 | head[3];
        if (marker == 0xD9 || marker == 0xDA) break;  // end of image, or scan data before any frame
        if (length < 2) fail(Status::Load, malformed + ": segment shorter than its length field");
        const bool frame = marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC;
        if (frame) {
            unsigned char sof[6];
            if (length < 8 || !in.read(reinterpret_cast<char*>(sof), 6)) fail(Status::Load, malformed + ": frame header cut off");
            const uint64_t height = unsigned(sof[1]) << 8 | sof[2], width = unsigned(sof[3]) << 8 | sof[4];
            checkBudget(path, width, height, 2ull * sof[5] + 8, settings);
            return;
        }
        in.seekg(std::streamoff(length - 2), std::ios::cur);
    }
    fail(Status::Load, malformed + ": no frame header");
}

}  // namespace

HeightImage loadHeightImage(const std::string& path, int channel, const Settings& settings)
{
    const HeightFormat& format = sniffHeightFormat(path);
    switch (format.kind) {  // what each reader would allocate from the header, checked first
    case HeightFormat::Png: checkPngChunks(path); break;
    case HeightFormat::OpenExr: checkExrHeader(path); useOpenExrCore(); break;
    case HeightFormat::Jpeg: checkJpegFrame(path, settings); break;
    case HeightFormat::Tiff: break;  // libtiff bounds a directory's allocations by the file's size
    }
    // Only the reader of the format the bytes hold, with no fallback to the others.
    std::unique_ptr<OIIO::ImageInput> input = OIIO::ImageInput::create(format.reader);
    OIIO::ImageSpec opened;
    if (!input || !input->open(path, opened)) {
        std::string why = input ? input->geterror() : OIIO::geterror();
        fail(Status::Load, path + ": cannot read height map" + (why.empty() ? "" : ": " + why));
    }
    const OIIO::ImageSpec& spec = input->spec();
    if (spec.width <= 0 || spec.height <= 0) fail(Status::Load, path + ": height map has zero size");
    if (spec.depth > 1) fail(Status::Unsupported, path + ": volume images are not height maps");
    if (channel < 0 || channel >= spec.nchannels)
        fail(Status::Usage, path + ": height channel " + std::to_string(channel) + " does not exist (the image has " +
                                std::to_string(spec.nchannels) + ")");
    // Refuse before decoding: the reader's copy of every channel, then ours.
    checkBudget(path, uint64_t(spec.width), uint64_t(spec.height), uint64_t(spec.nchannels) * spec.format.size(), settings);
    const uint64_t texels = uint64_t(spec.width) * uint64_t(spec.height);

    HeightImage image;
    image.path = path;
    image.width = spec.width;
    image.height = spec.height;
    image.texels.resize(size_t(texels));
    const OIIO::TypeDesc::BASETYPE base = OIIO::TypeDesc::BASETYPE(spec.format.basetype);
    bool ok = true;
    if (base == OIIO::TypeDesc::UINT8) {
        // 8-bit v maps to v * 257 exactly: v / 255 == v * 257 / 65535.
        std::vector<uint8_t> bytes(static_cast<size_t>(texels));
        ok = input->read_image(0, 0, channel, channel + 1, OIIO::TypeDesc::UINT8, bytes.data());
        for (size_t i = 0; i < bytes.size(); ++i) image.texels[i] = uint16_t(bytes[i] * 257u);
        image.sourceBits = 8;
    } else if (base == OIIO::TypeDesc::UINT16) {
        ok = input->read_image(0, 0, channel, channel + 1, OIIO::TypeDesc::UINT16, image.texels.data());
        image.sourceBits = 16;
    } else {
        // Float (and any other) maps: normalise the value range onto 16 bits and keep the range in
        // valueScale/valueOffset, so no precision is spent outside the heights that occur.
        std::vector<float> values(static_cast<size_t>(texels));
        ok = input->read_image(0, 0, channel, channel + 1, OIIO::TypeDesc::FLOAT, values.data());
        float lo = INFINITY, hi = -INFINITY;
        for (float v : values) {
            if (!std::isfinite(v)) fail(Status::Load, path + ": height map holds NaN or infinity");
            lo = std::min(lo, v);
            hi = std::max(hi, v);
        }
        if (!ok) lo = hi = 0.0f;
        image.valueOffset = lo;
        image.valueScale = double(hi) - double(lo);
        for (size_t i = 0; i < values.size(); ++i)
            image.texels[i] = image.valueScale > 0.0
                                  ? uint16_t(std::lround((double(values[i]) - lo) / image.valueScale * 65535.0))
                                  : uint16_t(0);
        image.sourceBits = 32;
    }
    if (!ok) fail(Status::Load, path + ": cannot decode height map: " + input->geterror());
    return image;
}

void saveHeightImagePng(const HeightImage& image, const std::string& path)
{
    auto output = OIIO::ImageOutput::create(path);
    OIIO::ImageSpec spec(image.width, image.height, 1, OIIO::TypeDesc::UINT16);
    if (!output || !output->open(path, spec) || !output->write_image(OIIO::TypeDesc::UINT16, image.texels.data()) ||
        !output->close())
        fail(Status::Write, path + ": cannot write height map");
}

namespace {

int wrapIndex(int i, int n, Wrap wrap)
{
    switch (wrap) {
    case Wrap::Repeat: return ((i % n) + n) % n;
    case Wrap::Clamp: return std::clamp(i, 0, n - 1);
    case Wrap::Mirror: {
        int period = 2 * n;
        int m = ((i % period) + period) % period;
        return m < n ? m : period - 1 - m;
    }
    }
    return 0;
}

int64_t floorDiv(int64_t a, int64_t b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }

// Finer-level texel range [first, last] that coarse texel i of `coarse` texels covers.
// `dilate`: widen to every texel a bilinear sample inside the footprint reads (level 0 -> 1).
struct Span {
    int first, last;
};
Span coveredSpan(int i, int fine, int coarse, bool dilate)
{
    if (dilate) {
        // Footprint [i, i+1) * fine/coarse in texel units; a sample at p reads texels
        // floor(p - 1/2) and floor(p - 1/2) + 1.
        int first = int(floorDiv(int64_t(2) * i * fine - coarse, int64_t(2) * coarse));
        int last = int(floorDiv(int64_t(2) * (i + 1) * fine - coarse, int64_t(2) * coarse)) + 1;
        return {first, last};
    }
    int first = int(floorDiv(int64_t(i) * fine, coarse));
    int last = int(floorDiv(int64_t(i + 1) * fine + coarse - 1, coarse)) - 1;
    return {first, last};
}

// One max-reduction step from `fine` to the next level.
MipLevel reduceMax(const MipLevel& fine, Wrap wrapS, Wrap wrapT, bool dilate, int threads)
{
    MipLevel coarse;
    coarse.width = std::max(1, fine.width / 2);
    coarse.height = std::max(1, fine.height / 2);
    std::vector<Span> columnSpans(size_t(coarse.width)), rowSpans(size_t(coarse.height));
    for (int x = 0; x < coarse.width; ++x) columnSpans[size_t(x)] = coveredSpan(x, fine.width, coarse.width, dilate);
    for (int y = 0; y < coarse.height; ++y) rowSpans[size_t(y)] = coveredSpan(y, fine.height, coarse.height, dilate);

    // Per coarse row: the max of the fine rows it covers (vertical, vectorised over x), then the
    // max across the columns each coarse texel covers. No full-size intermediate: memory traffic
    // is one read of the fine level and one write of the coarse one. Even widths away from the
    // borders use a pairwise max the compiler vectorises; borders and odd sizes take the general
    // path through the wrap mode.
    coarse.texels.resize(size_t(coarse.width) * size_t(coarse.height));
    const bool evenWidth = fine.width == 2 * coarse.width;
    parallelFor(size_t(coarse.height), threads, [&](size_t begin, size_t end) {
        std::vector<uint16_t> column(size_t(fine.width)), pairMax(size_t(fine.width));
        for (size_t y = begin; y < end; ++y) {
            Span rows = rowSpans[y];
            const uint16_t* first = fine.texels.data() + size_t(wrapIndex(rows.first, fine.height, wrapT)) * size_t(fine.width);
            std::copy(first, first + fine.width, column.begin());
            for (int j = rows.first + 1; j <= rows.last; ++j) {
                const uint16_t* in = fine.texels.data() + size_t(wrapIndex(j, fine.height, wrapT)) * size_t(fine.width);
                for (int x = 0; x < fine.width; ++x) column[size_t(x)] = std::max(column[size_t(x)], in[x]);
            }
            uint16_t* out = coarse.texels.data() + y * size_t(coarse.width);
            int interiorBegin = coarse.width, interiorEnd = coarse.width;
            if (evenWidth) {
                // pairMax[x] = max(column[x], column[x+1]); coarse x covers [2x, 2x+1], dilated [2x-1, 2x+2].
                for (int x = 0; x + 1 < fine.width; ++x) pairMax[size_t(x)] = std::max(column[size_t(x)], column[size_t(x) + 1]);
                interiorBegin = dilate ? 1 : 0;
                interiorEnd = dilate ? coarse.width - 1 : coarse.width;
                if (dilate) {
                    for (int x = interiorBegin; x < interiorEnd; ++x)
                        out[x] = std::max(pairMax[size_t(2 * x - 1)], pairMax[size_t(2 * x + 1)]);
                } else {
                    for (int x = 0; x < coarse.width; ++x) out[x] = pairMax[size_t(2 * x)];
                }
            }
            for (int x = 0; x < coarse.width; ++x) {
                if (x == interiorBegin) x = interiorEnd;
                if (x >= coarse.width) break;
                Span s = columnSpans[size_t(x)];
                uint16_t m = 0;
                for (int i = s.first; i <= s.last; ++i) m = std::max(m, column[size_t(wrapIndex(i, fine.width, wrapS))]);
                out[x] = m;
            }
        }
    });
    return coarse;
}

}  // namespace

int wrapTexel(int i, int n, Wrap wrap) { return wrapIndex(i, n, wrap); }

std::vector<MipLevel> buildMaxMip(MipLevel level0, Wrap wrapS, Wrap wrapT, int threads)
{
    std::vector<MipLevel> levels;
    levels.push_back(std::move(level0));
    while (levels.back().width > 1 || levels.back().height > 1)
        levels.push_back(reduceMax(levels.back(), wrapS, wrapT, levels.size() == 1, threads));
    return levels;
}

}  // namespace ppom::cook
