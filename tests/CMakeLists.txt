# Each area's tests live in a fragment next to its sources' tests.

# spall-run on scenes/<scene>.ini plus its smoke preset must give the results of the scene
# executable's smoke test <smoke> (which writes into ${CMAKE_CURRENT_BINARY_DIR}/<smoke>) bit for
# bit: the summary.json values of the given keys and every CSV file.
function(spall_scene_file_test name scene smoke)
  set_tests_properties(${smoke} PROPERTIES FIXTURES_SETUP ${smoke}_run)
  add_test(NAME ${name}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scene_equivalence.sh $<TARGET_FILE:spall-run>
                   ${PROJECT_SOURCE_DIR}/scenes/${scene}.ini
                   ${PROJECT_SOURCE_DIR}/scenes/presets/${scene}_smoke.ini
                   ${CMAKE_CURRENT_BINARY_DIR}/${smoke} ${CMAKE_CURRENT_BINARY_DIR}/${name} ${ARGN})
  set_tests_properties(${name} PROPERTIES TIMEOUT 300 FIXTURES_REQUIRED ${smoke}_run)
endfunction()

include(core_tests.cmake)
include(analysis_tests.cmake)
include(fuzz_tests.cmake)
include(vtk_tests.cmake)
include(plugin_tests.cmake OPTIONAL)
include(indentation_tests.cmake OPTIONAL)
include(impact_tests.cmake OPTIONAL)
include(damage_tests.cmake)
include(sweep_tests.cmake OPTIONAL)
