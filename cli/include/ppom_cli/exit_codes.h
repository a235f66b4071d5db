// exit_codes.h - the exit-code classes of every ppom command-line program (the table in README.md,
// "Exit codes"). A script tells a bad command line from a bad file, a missing capability or a full
// disk by the status alone. The values are part of the command-line contract: never renumber.
#pragma once

namespace ppom::cli {

enum class Exit : int {
    Ok = 0,
    // The command line: an unknown flag, a bad value, conflicting options. Refused before any work.
    Usage = 1,
    // An input cannot be read or is malformed (the message names the file).
    Load = 2,
    // A valid input or request this build or machine cannot handle: an already cooked file given to
    // the cooker, more than 2^30 - 1 triangles, no OpenGL 4.5 context, shaders that do not compile.
    Unsupported = 3,
    // An output cannot be written. Nothing partial is left behind.
    Write = 4,
};

// For `return exitStatus(Exit::Load);` from main.
constexpr int exitStatus(Exit e) { return static_cast<int>(e); }

}  // namespace ppom::cli
