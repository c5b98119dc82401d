# The gravity example plugin (docs/plugins.md). This directory builds either inside the spall tree
# (add_subdirectory from the top-level CMakeLists.txt) or on its own against an installed spall:
#   cmake -S plugins/gravity -B build-gravity -DCMAKE_PREFIX_PATH=/path/to/spall/prefix
#   cmake --build build-gravity
# Copy it as the starting point of your own plugin.
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  cmake_minimum_required(VERSION 3.25)
  project(spall_gravity LANGUAGES CXX)
  set(CMAKE_CXX_STANDARD 20)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  set(CMAKE_CXX_EXTENSIONS OFF)
  if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
  endif()
endif()
if(NOT TARGET spall::spall)
  find_package(spall REQUIRED) # also finds Eigen3 and TBB
endif()

# MODULE: a library that is only dlopen'ed, never linked against.
add_library(spall_gravity MODULE GravityForce.cpp)
target_link_libraries(spall_gravity PRIVATE spall::spall)
target_compile_options(spall_gravity PRIVATE -Wall -Wextra)
# Export nothing but the extern "C" entry point (SPALL_PLUGIN_EXPORT).
set_target_properties(spall_gravity PROPERTIES CXX_VISIBILITY_PRESET hidden
                                               VISIBILITY_INLINES_HIDDEN ON)
# A MODULE links even with undefined symbols; make that a link error instead of a dlopen error.
target_link_options(spall_gravity PRIVATE -Wl,--no-undefined)
