# Unit and physics tests of the core and the built-in engines.
add_executable(test_core
  ${CMAKE_CURRENT_LIST_DIR}/test_bond_law.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_collider.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_config.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_damper.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_determinism.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_energy.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_hertz.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_lattice_elasticity.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_microstructure.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_rk4_order.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_rng.cpp)
target_link_libraries(test_core PRIVATE spall Catch2::Catch2WithMain)
catch_discover_tests(test_core)

# The command line: bad input gives one error line, exit 1, and leaves earlier results alone.
add_test(NAME cli_errors COMMAND ${CMAKE_CURRENT_LIST_DIR}/cli_errors.sh $<TARGET_FILE:spall-run>
                                 ${CMAKE_CURRENT_BINARY_DIR}/cli_errors)
