// shader_sources.h - the shader pack, embedded at build time (no files to ship or find at run
// time): GLSL entry points with their includes resolved, and the HLSL entry points as the GLSL
// that SPIRV-Cross made of them.
#pragma once

#include <map>
#include <string>

namespace ppom {

// Embedded files by path relative to shaders/ ("glsl/prism.frag", "core/ppom_core.h", and
// "hlsl-glsl/<entry>.glsl" for cross-compiled HLSL). Defined in the generated shader_embed.cpp.
const std::map<std::string, std::string>& embeddedShaderFiles();

// Complete vertex and fragment sources of program `name` ("prism" or "base") with `define`
// (empty or e.g. "USE_POM") set. False with `error` when a file is missing.
bool shaderProgramSources(const std::string& name, const std::string& define, bool hlsl, std::string& vertex,
                          std::string& fragment, std::string& error);

// `#include "..."` resolved against the embedded files (relative to the including file), the
// include extension line removed, `define` inserted after #version. Exposed for tests.
bool resolveShader(const std::string& path, const std::string& define, std::string& out, std::string& error);

}  // namespace ppom
