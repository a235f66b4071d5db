// shader_sources.cpp - see shader_sources.h.
#include "shader_sources.h"

#include <regex>
#include <sstream>

namespace ppom {
namespace {

std::string directoryOf(const std::string& path)
{
    size_t slash = path.rfind('/');
    return slash == std::string::npos ? "" : path.substr(0, slash + 1);
}

// "glsl/../core/x.h" -> "core/x.h"
std::string normalise(const std::string& path)
{
    std::vector<std::string> parts;
    std::stringstream in(path);
    std::string part;
    while (std::getline(in, part, '/')) {
        if (part == "..") {
            if (!parts.empty()) parts.pop_back();
        } else if (!part.empty() && part != ".") {
            parts.push_back(part);
        }
    }
    std::string out;
    for (size_t i = 0; i < parts.size(); ++i) out += (i ? "/" : "") + parts[i];
    return out;
}

std::string trimmed(const std::string& line)
{
    size_t first = line.find_first_not_of(" \t");
    return first == std::string::npos ? "" : line.substr(first);
}

std::string lineDirective(int nextLine, size_t file) { return "#line " + std::to_string(nextLine) + " " + std::to_string(file) + "\n"; }

struct Expansion {
    ResolvedShader& out;
    const std::vector<std::string>& defines;
    std::string& error;
};

bool expand(const std::string& path, Expansion& x, int depth)
{
    const auto& files = embeddedShaderFiles();
    auto it = files.find(path);
    if (it == files.end()) {
        x.error = "shader file " + path + " is not in the build";
        return false;
    }
    if (depth > 16) {
        x.error = "shader includes nest too deep at " + path;
        return false;
    }
    size_t number = x.out.files.size();
    x.out.files.push_back(path);
    // #line may not precede #version: the entry file announces itself after it.
    if (depth > 0) x.out.text += lineDirective(1, number);
    std::stringstream in(it->second);
    std::string line;
    for (int lineNumber = 1; std::getline(in, line); ++lineNumber) {
        std::string t = trimmed(line);
        if (t.rfind("#extension GL_GOOGLE_include_directive", 0) == 0) {
            x.out.text += "\n";  // keeps the line count
            continue;
        }
        // #include <...> appears only in C++ branches, which GLSL skips: left as is.
        if (t.rfind("#include", 0) == 0 && t.find('"') != std::string::npos) {
            size_t open = t.find('"'), close = t.rfind('"');
            if (close <= open) {
                x.error = path + ":" + std::to_string(lineNumber) + ": malformed #include";
                return false;
            }
            if (!expand(normalise(directoryOf(path) + t.substr(open + 1, close - open - 1)), x, depth + 1)) return false;
            x.out.text += lineDirective(lineNumber + 1, number);
            continue;
        }
        x.out.text += line + "\n";
        if (depth == 0 && t.rfind("#version", 0) == 0) {
            for (const std::string& d : x.defines) x.out.text += "#define " + d + " 1\n";
            x.out.text += lineDirective(lineNumber + 1, number);
        }
    }
    return true;
}

// "<program>.<stage>[.<feature>][.PPOM_USE_COUNTERS].glsl", as cmake/PpomShaderVariants.cmake.
std::string crossCompiledFile(const ShaderVariant& v, const char* stage)
{
    return "hlsl-glsl/" + variantFileName(v, stage) + ".glsl";
}

bool isListed(const ShaderVariant& v)
{
    for (const ShaderVariant& listed : listedShaderVariants())
        if (listed.program == v.program && listed.feature == v.feature) return true;
    return false;
}

}  // namespace

std::vector<ShaderVariant> listedShaderVariants()
{
    std::vector<ShaderVariant> variants;
    auto it = embeddedShaderFiles().find("ppom_variants.txt");
    if (it == embeddedShaderFiles().end()) return variants;
    std::stringstream in(it->second);
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        std::stringstream fields(line);
        ShaderVariant v;
        fields >> v.program >> v.feature;
        if (v.feature == "-") v.feature.clear();
        if (!v.program.empty()) variants.push_back(v);
    }
    return variants;
}

bool resolveShader(const std::string& path, const std::vector<std::string>& defines, ResolvedShader& out, std::string& error)
{
    out = ResolvedShader{};
    Expansion x{out, defines, error};
    if (!expand(path, x, 0)) return false;
    if (out.text.find("#version") == std::string::npos) {
        error = path + ": no #version line";
        return false;
    }
    return true;
}

bool shaderProgramSources(const ShaderVariant& variant, bool hlsl, ResolvedShader& vertex, ResolvedShader& fragment,
                          std::string& error)
{
    if (!isListed(variant)) {
        error = "shader variant " + variant.program + (variant.feature.empty() ? "" : " " + variant.feature) +
                " is not in shaders/ppom_variants.txt";
        return false;
    }
    if (!variant.probe.empty()) {
        // A cost probe is one of the PPOM_COST_* switches ppom_fragment.h documents, GLSL only
        // (the HLSL is cross-compiled at build time, without probes).
        auto fragmentLayer = embeddedShaderFiles().find("frame/ppom_fragment.h");
        bool known = variant.probe.rfind("PPOM_COST_", 0) == 0 && fragmentLayer != embeddedShaderFiles().end() &&
                     fragmentLayer->second.find("//   " + variant.probe + " ") != std::string::npos;
        if (!known || hlsl) {
            error = "cost probe " + variant.probe + (known ? " is GLSL only" : " is not one of shaders/frame/ppom_fragment.h's");
            return false;
        }
    }
    if (hlsl)  // cross-compiled ahead of time, the switches baked in
        return resolveShader(crossCompiledFile(variant, "vert"), {}, vertex, error) &&
               resolveShader(crossCompiledFile(variant, "frag"), {}, fragment, error);
    std::vector<std::string> defines;
    // The feature: switches joined by '+' (shaders/ppom_variants.txt).
    for (size_t start = 0; start < variant.feature.size();) {
        size_t end = std::min(variant.feature.find('+', start), variant.feature.size());
        defines.push_back(variant.feature.substr(start, end - start));
        start = end + 1;
    }
    if (variant.counters) defines.push_back("PPOM_USE_COUNTERS");
    if (!variant.probe.empty()) defines.push_back(variant.probe);
    return resolveShader("glsl/" + variant.program + ".vert", defines, vertex, error) &&
           resolveShader("glsl/" + variant.program + ".frag", defines, fragment, error);
}

std::string describeShaderLog(const std::string& log, const ResolvedShader& shader)
{
    static const std::regex location(R"((^|\n)(\d+):(\d+)\()");
    std::string out;
    auto begin = std::sregex_iterator(log.begin(), log.end(), location);
    size_t copied = 0;
    for (auto m = begin; m != std::sregex_iterator(); ++m) {
        size_t number = std::stoul((*m)[2].str());
        if (number >= shader.files.size()) continue;
        out += log.substr(copied, size_t(m->position(2)) - copied) + shader.files[number] + ":" + (*m)[3].str() + "(";
        copied = size_t(m->position(0) + m->length(0));
    }
    return out + log.substr(copied);
}

}  // namespace ppom
