# spall-sweep (docs/sweeps.md): parameter sweeps over scene executables, locally on a TBB pool
# and, when Boost.MPI is installed (libboost-mpi-dev), over MPI ranks.
spall_embed_text(${CMAKE_CURRENT_BINARY_DIR}/embedded/ThesisTable61.hpp kThesisTable61
                 ${CMAKE_CURRENT_SOURCE_DIR}/thesis_table_6_1.csv)
find_package(Boost 1.74 QUIET OPTIONAL_COMPONENTS mpi serialization)
find_package(MPI QUIET COMPONENTS CXX)
set(_sweep_sources spall_sweep.cpp SweepSpec.cpp SweepRun.cpp Coordinator.cpp LocalPool.cpp
                   Statistics.cpp)
if(Boost_MPI_FOUND AND MPI_CXX_FOUND)
  set(SPALL_SWEEP_MPI ON CACHE INTERNAL "spall-sweep built with MPI")
  list(APPEND _sweep_sources MpiSweep.cpp)
else()
  set(SPALL_SWEEP_MPI OFF CACHE INTERNAL "spall-sweep built with MPI")
  list(APPEND _sweep_sources NoMpi.cpp)
  message(STATUS "spall-sweep without MPI (install libboost-mpi-dev for mpirun support)")
endif()
add_executable(spall-sweep ${_sweep_sources})
target_include_directories(spall-sweep PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/embedded)
target_compile_definitions(spall-sweep PRIVATE
                           SPALL_SWEEP_SCENES_DIR="${PROJECT_BINARY_DIR}/scenes"
                           BOOST_BIND_GLOBAL_PLACEHOLDERS) # property_tree 1.74 includes old bind
target_link_libraries(spall-sweep PRIVATE spall spall_options)
if(SPALL_SWEEP_MPI)
  target_link_libraries(spall-sweep PRIVATE Boost::mpi Boost::serialization MPI::MPI_CXX)
endif()
# Installed next to the scene executables, finding libspall in bin/../lib like them.
set_target_properties(spall-sweep PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
install(TARGETS spall-sweep RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
