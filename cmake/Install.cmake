# Install rules for libspall and its CMake package, so plugins can be built out of tree:
#   find_package(spall REQUIRED)  ->  target spall::spall (headers, Eigen3, TBB, C++20)
# Layout under the prefix (the include dir of spall::spall is include/spall, as set in
# core/CMakeLists.txt, so code keeps writing "core/Scene.hpp" and <spall/Version.hpp>):
#   lib/libspall.so*                       the library
#   include/spall/core/*.hpp               core headers
#   include/spall/engines/*.hpp            built-in engine headers
#   include/spall/analysis/*.hpp           analysis library (Oliver-Pharr)
#   include/spall/spall/Version.hpp        generated version header
#   lib/cmake/spall/spall*.cmake           package config, version and exported targets
#   bin/spall-run, ...                     the scene executables (scenes/CMakeLists.txt)
# Included at the end of the top-level CMakeLists.txt, after all targets exist.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# The public headers use C++20; consumers of the exported target need it too.
target_compile_features(spall PUBLIC cxx_std_20)

install(TARGETS spall EXPORT spallTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# No trailing slash: installs include/spall/core/, engines/ and analysis/. Directory installs
# glob at install time, so headers added after configuring are picked up.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/core ${PROJECT_SOURCE_DIR}/engines
                  ${PROJECT_SOURCE_DIR}/analysis
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/spall
        FILES_MATCHING PATTERN "*.hpp")
install(FILES ${PROJECT_BINARY_DIR}/generated/spall/Version.hpp
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/spall/spall)

set(SPALL_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/spall)
install(EXPORT spallTargets NAMESPACE spall:: DESTINATION ${SPALL_CMAKE_DIR})
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/spallConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/spallConfig.cmake
                              INSTALL_DESTINATION ${SPALL_CMAKE_DIR})
# Plugins must be built by the same compiler against the same headers: accept only 0.1.x.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/spallConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/spallConfig.cmake ${PROJECT_BINARY_DIR}/spallConfigVersion.cmake
        DESTINATION ${SPALL_CMAKE_DIR})

# Installed executables find the installed libspall relative to themselves (bin/../lib), so
# they run without LD_LIBRARY_PATH. Applies to every executable defined in scenes/.
get_property(_spall_scene_targets DIRECTORY ${PROJECT_SOURCE_DIR}/scenes PROPERTY BUILDSYSTEM_TARGETS)
foreach(_t IN LISTS _spall_scene_targets)
  get_target_property(_type ${_t} TYPE)
  if(_type STREQUAL "EXECUTABLE")
    set_target_properties(${_t} PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
  endif()
endforeach()
unset(_spall_scene_targets)
unset(_type)
