# The core: scene, bodies, interactions, engine interfaces, registry and plugin loader,
# configuration. It knows no engine by name and links on its own (tests/test_registration.cpp).
add_library(spall_core OBJECT
  AtomicFile.cpp BodyGroups.cpp Bodies.cpp BondLengths.cpp Bonds.cpp Config.cpp Csr.cpp CsvSeries.cpp Json.cpp MemoryBudget.cpp
  CentralForces.cpp Microstructure.cpp Parallel.cpp ParticleCsv.cpp PeriodicRecorder.cpp Placement.cpp Projectile.cpp
  Registry.cpp Rng.cpp RunDirectory.cpp Runner.cpp Scene.cpp SceneFile.cpp Checkpoint.cpp
  SpatialHash.cpp Stability.cpp StateIO.cpp ${SPALL_GIT_HASH_SOURCE})
add_dependencies(spall_core spall_git_hash)
target_include_directories(spall_core PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/generated)
target_link_libraries(spall_core PUBLIC Eigen3::Eigen TBB::tbb ${CMAKE_DL_LIBS})

# libspall: the core plus the built-in engines (engines/CMakeLists.txt adds their objects). Shared,
# so plugins loaded at run time link against the same registry and types as the host, and every
# engine's self-registration line is part of the library (no archive member is left out).
add_library(spall SHARED $<TARGET_OBJECTS:spall_core>)
add_library(spall::spall ALIAS spall)
target_include_directories(spall PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/spall>)
target_link_libraries(spall PUBLIC Eigen3::Eigen TBB::tbb PRIVATE ${CMAKE_DL_LIBS})
set_target_properties(spall PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION 0)
