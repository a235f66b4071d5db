# A tiny engine-side consumer of the installed package: find_package(ppom), link the runtime and
# the GL backend, and use ppom_cook() from the package.
cmake_minimum_required(VERSION 3.20)
project(ppom_consumer CXX)
find_package(ppom REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE ppom::runtime ppom::gl)
target_compile_features(consumer PRIVATE cxx_std_17)
if(NOT COMMAND ppom_cook)
  message(FATAL_ERROR "ppom_cook() missing from the package")
endif()
