// tinygltf's implementation, compiled here rather than linked from Debian's prebuilt library so
// the structure layout always matches the header we compile against. Images are never decoded
// or encoded through tinygltf (load.cpp passes them through), so stb is left out (the
// TINYGLTF_NO_STB_* definitions are set for every file of the target in CMakeLists.txt).
#define TINYGLTF_IMPLEMENTATION
#include <tiny_gltf.h>
