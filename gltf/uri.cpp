// uri.cpp - URI helpers shared by the loader and the cooker's writer: percent-decoding, data URIs
// (decoded here, never by tinygltf, which knows only a fixed list of media types and reads any
// other data URI, image/webp included, as a file name) and image signatures.
#include "gltf_asset.h"

#include <cctype>
#include <cstring>

namespace ppom::gltf {

std::string percentDecode(const std::string& uri)
{
    std::string out;
    for (size_t i = 0; i < uri.size(); ++i) {
        if (uri[i] == '%' && i + 2 < uri.size() && std::isxdigit(uint8_t(uri[i + 1])) && std::isxdigit(uint8_t(uri[i + 2]))) {
            out += char(std::stoi(uri.substr(i + 1, 2), nullptr, 16));
            i += 2;
        } else {
            out += uri[i];
        }
    }
    return out;
}

bool isDataUri(const std::string& uri) { return uri.rfind("data:", 0) == 0; }

namespace {

int base64Value(char c)
{
    if (c >= 'A' && c <= 'Z') return c - 'A';
    if (c >= 'a' && c <= 'z') return c - 'a' + 26;
    if (c >= '0' && c <= '9') return c - '0' + 52;
    if (c == '+') return 62;
    if (c == '/') return 63;
    return -1;
}

// RFC 4648 base64 with optional '=' padding; false on any other character or a dangling sextet.
bool decodeBase64(const char* text, size_t length, std::vector<uint8_t>& out)
{
    while (length > 0 && text[length - 1] == '=') --length;
    out.clear();
    out.reserve(length / 4 * 3 + 2);
    uint32_t bits = 0;
    int count = 0;
    for (size_t i = 0; i < length; ++i) {
        int v = base64Value(text[i]);
        if (v < 0) return false;
        bits = (bits << 6) | uint32_t(v);
        if (++count == 4) {
            out.push_back(uint8_t(bits >> 16));
            out.push_back(uint8_t(bits >> 8));
            out.push_back(uint8_t(bits));
            bits = 0;
            count = 0;
        }
    }
    if (count == 1) return false;
    if (count == 2) out.push_back(uint8_t(bits >> 4));
    if (count == 3) {
        out.push_back(uint8_t(bits >> 10));
        out.push_back(uint8_t(bits >> 2));
    }
    return true;
}

}  // namespace

bool decodeDataUri(const std::string& uri, DataUri& out)
{
    // data:[<media type>][;base64],<data> (RFC 2397); glTF data is always base64.
    size_t comma = uri.find(',');
    if (!isDataUri(uri) || comma == std::string::npos) return false;
    std::string header = uri.substr(5, comma - 5);
    const std::string marker = ";base64";
    if (header.size() < marker.size() || header.compare(header.size() - marker.size(), marker.size(), marker) != 0)
        return false;
    out.mimeType = header.substr(0, header.size() - marker.size());
    return decodeBase64(uri.data() + comma + 1, uri.size() - comma - 1, out.bytes);
}

std::string imageMimeType(const uint8_t* bytes, size_t size)
{
    auto starts = [&](const char* magic, size_t n) { return size >= n && std::memcmp(bytes, magic, n) == 0; };
    if (starts("\x89PNG\r\n\x1a\n", 8)) return "image/png";
    if (starts("\xFF\xD8\xFF", 3)) return "image/jpeg";
    if (size >= 12 && std::memcmp(bytes, "RIFF", 4) == 0 && std::memcmp(bytes + 8, "WEBP", 4) == 0) return "image/webp";
    if (starts("\xABKTX 20\xBB", 8)) return "image/ktx2";
    return "";
}

}  // namespace ppom::gltf
