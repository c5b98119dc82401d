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

# Version and git hash recorded in every run's summary and checkpoint. The version is fixed at
# configure time; the hash is written at every build (cmake/GitHash.cmake), and once now so that the
# source exists before the first build.
configure_file(core/Version.hpp.in ${CMAKE_BINARY_DIR}/generated/spall/Version.hpp @ONLY)
set(SPALL_GIT_HASH_SOURCE ${CMAKE_BINARY_DIR}/generated/GitHash.cpp)
set(SPALL_GIT_HASH_COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
    -DOUT=${SPALL_GIT_HASH_SOURCE} -P ${CMAKE_SOURCE_DIR}/cmake/GitHash.cmake)
execute_process(COMMAND ${SPALL_GIT_HASH_COMMAND})
add_custom_target(spall_git_hash COMMAND ${SPALL_GIT_HASH_COMMAND} BYPRODUCTS ${SPALL_GIT_HASH_SOURCE}
                  COMMENT "git hash for the version stamp")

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
