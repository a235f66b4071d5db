// shader_sources.h - the shader pack, embedded at build time (no files to ship or find at run
// time): GLSL entry points with their includes resolved, and the HLSL entry points as the GLSL
// that SPIRV-Cross made of them, one file per variant of shaders/ppom_variants.txt.
#pragma once

#include <map>
#include <string>
#include <vector>

#include <ppom/render_plan.h>  // ShaderVariant

namespace ppom {

// Embedded files by path relative to shaders/ ("glsl/prism.frag", "core/ppom_core.h",
// "ppom_variants.txt", and "hlsl-glsl/<variant file>.glsl" for cross-compiled HLSL). Defined in
// the generated shader_embed.cpp.
const std::map<std::string, std::string>& embeddedShaderFiles();

// The variants of shaders/ppom_variants.txt (each listed once, counters on).
std::vector<ShaderVariant> listedShaderVariants();

// A resolved GLSL source: the text, and the files whose contents it holds, by the source-string
// number its #line directives give them (Mesa reports errors as "number:line(column)").
struct ResolvedShader {
    std::string text;
    std::vector<std::string> files;
};

// Complete vertex and fragment sources of a listed variant. False with `error` when the variant
// is not listed or a file is missing.
bool shaderProgramSources(const ShaderVariant& variant, bool hlsl, ResolvedShader& vertex, ResolvedShader& fragment,
                          std::string& error);

// `#include "..."` resolved against the embedded files (relative to the including file), the
// include extension line removed, `defines` inserted after #version, a #line directive at each
// file change. Exposed for tests.
bool resolveShader(const std::string& path, const std::vector<std::string>& defines, ResolvedShader& out, std::string& error);

// A compiler log with "number:line" locations rewritten as "file:line" for the files of `shader`.
std::string describeShaderLog(const std::string& log, const ResolvedShader& shader);

}  // namespace ppom
