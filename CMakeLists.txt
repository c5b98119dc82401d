cmake_minimum_required(VERSION 3.25)
project(spall VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
add_compile_options(-Wall -Wextra)
# No FMA contraction anywhere: results must not depend on the instruction set a loop runs on
# (core/VectorClones.hpp) nor on -march flags a user adds.
add_compile_options(-ffp-contract=off)

include(GNUInstallDirs)
find_package(Eigen3 3.4 CONFIG REQUIRED)
find_package(TBB 2021 CONFIG REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonDataModel IOXML)

# Version and git hash recorded in every run's summary.
execute_process(COMMAND git describe --always --dirty --abbrev=12
                WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} OUTPUT_VARIABLE SPALL_GIT_HASH
                OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT SPALL_GIT_HASH)
  set(SPALL_GIT_HASH "unknown")
endif()
configure_file(core/Version.hpp.in ${CMAKE_BINARY_DIR}/generated/spall/Version.hpp @ONLY)

add_subdirectory(core)
add_subdirectory(analysis)
add_subdirectory(engines)
add_subdirectory(cli)
add_subdirectory(tools/analysis)
add_subdirectory(scenes)
add_subdirectory(tools/sweep)
add_subdirectory(plugins/gravity)
add_subdirectory(bench)

include(CTest)
if(BUILD_TESTING)
  find_package(Catch2 2 REQUIRED)
  include(Catch)
  add_subdirectory(tests)
endif()

include(cmake/Install.cmake)
