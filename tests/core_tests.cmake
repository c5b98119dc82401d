# Unit and physics tests of the core and the built-in engines.
add_executable(test_core
  ${CMAKE_CURRENT_LIST_DIR}/test_body_groups.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_bond_law.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_bond_force_laws.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_bond_lengths.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_central_forces.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_collider.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_config.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_damper.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_determinism.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_elastic_plastic.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_energy.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_energy_guard.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_face_contacts.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_hertz.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_integrator_loops.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_lattice_bonds.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_lattice_elasticity.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_mass_rupture.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_microstructure.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_rk4_order.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_rng.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_rupture_limit.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_rupture_log.cpp)
target_link_libraries(test_core PRIVATE spall Catch2::Catch2WithMain)
catch_discover_tests(test_core)
# The names of the SPALL_REGISTER_ENGINE lines in engines/*.cpp, for test_config: every one must be
# registered in libspall (a new engine file without its CMake line fails too).
file(GLOB _engine_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/engines/*.cpp)
string(REPLACE ";" "|" _engine_list "${_engine_sources}")
set(_engine_names ${CMAKE_CURRENT_BINARY_DIR}/generated/BuiltinEngineNames.hpp)
add_custom_command(OUTPUT ${_engine_names}
                   COMMAND ${CMAKE_COMMAND} -DOUT=${_engine_names} -DSOURCES=${_engine_list}
                           -P ${PROJECT_SOURCE_DIR}/cmake/BuiltinEngines.cmake
                   DEPENDS ${_engine_sources} ${PROJECT_SOURCE_DIR}/cmake/BuiltinEngines.cmake
                   VERBATIM)
target_sources(test_core PRIVATE ${_engine_names})
target_include_directories(test_core PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)

# Hostile input to every executable: one error line, exit 1, no new files, earlier results kept.
add_test(NAME cli_errors
         COMMAND ${CMAKE_CURRENT_LIST_DIR}/cli_errors.sh $<TARGET_FILE:spall-run>
                 $<TARGET_FILE:spall-impact> $<TARGET_FILE:spall-nanoindent>
                 $<TARGET_FILE:spall-analyze> ${CMAKE_CURRENT_BINARY_DIR}/cli_errors)
set_tests_properties(cli_errors PROPERTIES TIMEOUT 600)
# Interrupted, repeated and disk-full runs: never a directory that looks complete.
add_test(NAME run_directory
         COMMAND ${CMAKE_CURRENT_LIST_DIR}/run_directory.sh $<TARGET_FILE:spall-run>
                 $<TARGET_FILE:spall-nanoindent> $<TARGET_FILE:spall-analyze>
                 ${CMAKE_CURRENT_BINARY_DIR}/run_directory)
set_tests_properties(run_directory PROPERTIES TIMEOUT 600)

# Registration: the core's objects without any engine, plus one engine defined in the test.
add_executable(test_registration ${CMAKE_CURRENT_LIST_DIR}/test_registration.cpp)
target_link_libraries(test_registration PRIVATE spall_core Catch2::Catch2WithMain)
catch_discover_tests(test_registration)

# Nothing in the repository points outside it: physics is cited as docs/model.md sections.
add_test(NAME self_contained_docs COMMAND ${CMAKE_CURRENT_LIST_DIR}/self_contained_docs.sh
                                          ${PROJECT_SOURCE_DIR})
