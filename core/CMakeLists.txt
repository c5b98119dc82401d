# libspall: the core and the built-in engines (engines/ adds its sources to this target). Shared,
# so plugins loaded at run time link against the same registry and types as the host.
add_library(spall SHARED
  AtomicFile.cpp Bodies.cpp Bonds.cpp Config.cpp Csr.cpp CsvSeries.cpp Json.cpp MemoryBudget.cpp RunDirectory.cpp Microstructure.cpp Placement.cpp SceneFile.cpp Runner.cpp
  Checkpoint.cpp Stability.cpp StateIO.cpp
  Parallel.cpp ParticleCsv.cpp Registry.cpp Rng.cpp Scene.cpp Types.cpp)
add_library(spall::spall ALIAS spall)
target_include_directories(spall PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/spall>)
target_link_libraries(spall PUBLIC Eigen3::Eigen TBB::tbb PRIVATE ${CMAKE_DL_LIBS})
set_target_properties(spall PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION 0)
