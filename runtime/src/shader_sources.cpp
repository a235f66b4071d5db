// shader_sources.cpp - see shader_sources.h.
#include "shader_sources.h"

#include <sstream>
#include <vector>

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

bool expand(const std::string& path, std::string& out, int depth, std::string& error)
{
    const auto& files = embeddedShaderFiles();
    auto it = files.find(path);
    if (it == files.end()) {
        error = "shader file " + path + " is not in the build";
        return false;
    }
    if (depth > 16) {
        error = "shader includes nest too deep at " + path;
        return false;
    }
    std::stringstream in(it->second);
    std::string line;
    while (std::getline(in, line)) {
        size_t first = line.find_first_not_of(" \t");
        std::string trimmed = first == std::string::npos ? "" : line.substr(first);
        if (trimmed.rfind("#extension GL_GOOGLE_include_directive", 0) == 0) continue;
        // #include <...> appears only in the core's C++ branch, which GLSL skips: left as is.
        if (trimmed.rfind("#include", 0) == 0 && trimmed.find('"') != std::string::npos) {
            size_t open = trimmed.find('"'), close = trimmed.rfind('"');
            if (open == std::string::npos || close <= open) {
                error = path + ": malformed #include";
                return false;
            }
            if (!expand(normalise(directoryOf(path) + trimmed.substr(open + 1, close - open - 1)), out, depth + 1, error))
                return false;
            continue;
        }
        out += line + "\n";
    }
    return true;
}

}  // namespace

bool resolveShader(const std::string& path, const std::string& define, std::string& out, std::string& error)
{
    std::string body;
    if (!expand(path, body, 0, error)) return false;
    size_t version = body.find("#version");
    size_t lineEnd = version == std::string::npos ? std::string::npos : body.find('\n', version);
    if (lineEnd == std::string::npos) {
        error = path + ": no #version line";
        return false;
    }
    out = body.substr(0, lineEnd + 1) + (define.empty() ? "" : "#define " + define + " 1\n") + body.substr(lineEnd + 1);
    return true;
}

bool shaderProgramSources(const std::string& name, const std::string& define, bool hlsl, std::string& vertex,
                          std::string& fragment, std::string& error)
{
    if (hlsl) {
        // Cross-compiled ahead of time, one file per variant (defines are baked in).
        std::string suffix = define == "USE_POM" ? "_pom" : define == "PPOM_INSIDE_PASS" ? "_inside" : "";
        if (!define.empty() && suffix.empty()) {
            error = "no HLSL build of the " + define + " variant";
            return false;
        }
        std::string vertexVariant = name + (define == "PPOM_INSIDE_PASS" ? suffix : "");
        return resolveShader("hlsl-glsl/" + vertexVariant + ".vert.glsl", "", vertex, error) &&
               resolveShader("hlsl-glsl/" + name + suffix + ".frag.glsl", "", fragment, error);
    }
    return resolveShader("glsl/" + name + ".vert", define, vertex, error) &&
           resolveShader("glsl/" + name + ".frag", define, fragment, error);
}

}  // namespace ppom
