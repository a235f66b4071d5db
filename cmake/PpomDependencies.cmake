# Dependencies, all from Debian 12 packages (scripts/install-deps.sh). Workarounds for Debian's
# packaging bugs are documented in ../shared/PLATFORM.md.
find_package(Threads REQUIRED)
find_package(glm REQUIRED)
find_package(nlohmann_json REQUIRED)

find_package(draco REQUIRED)
find_package(meshoptimizer REQUIRED)  # EXT_meshopt_compression (gltf/meshopt.cpp)
if(PPOM_BUILD_TOOLS)
  # tinygltf is header-only for us: gltf/tinygltf_impl.cpp compiles its implementation.
  find_package(CLI11 REQUIRED)
  find_package(OpenImageIO REQUIRED)
  # Debian's OpenImageIO config lists /usr/include/opencv4, which does not exist.
  foreach(prop INTERFACE_INCLUDE_DIRECTORIES INTERFACE_SYSTEM_INCLUDE_DIRECTORIES)
    get_target_property(dirs OpenImageIO::OpenImageIO ${prop})
    if(dirs)
      list(FILTER dirs EXCLUDE REGEX "opencv4")
      set_target_properties(OpenImageIO::OpenImageIO PROPERTIES ${prop} "${dirs}")
    endif()
  endforeach()
endif()
if(PPOM_BUILD_TESTS AND PPOM_BUILD_TOOLS)
  find_package(GTest REQUIRED)
  find_package(OpenMesh REQUIRED)
endif()
