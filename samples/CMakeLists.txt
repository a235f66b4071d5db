# The viewer cooks the built-in sample with the cooker library, so it needs the tools built too.
# (The sample geometry itself lives in scenes/, below the cooker.)
if(PPOM_BUILD_SAMPLES AND PPOM_BUILD_TOOLS)
  add_subdirectory(viewer)
endif()
