# Plugin tests: the registry's plugin loader and the gravity example plugin, in process
# (test_plugin) and through spall-run. include() this after find_package(Catch2 2) and
# include(Catch), in a project that has the spall, spall-run and spall_gravity targets.
add_executable(test_plugin ${CMAKE_CURRENT_LIST_DIR}/test_plugin.cpp)
target_link_libraries(test_plugin PRIVATE spall Catch2::Catch2WithMain)
target_compile_definitions(test_plugin PRIVATE SPALL_GRAVITY_PLUGIN="$<TARGET_FILE:spall_gravity>")
add_dependencies(test_plugin spall_gravity)
catch_discover_tests(test_plugin)

# A velocity-dependent test plugin (drag) for the critical step and the instability guard.
add_library(spall_drag MODULE ${CMAKE_CURRENT_LIST_DIR}/plugins/DragForce.cpp)
target_link_libraries(spall_drag PRIVATE spall)
set_target_properties(spall_drag PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_link_options(spall_drag PRIVATE -Wl,--no-undefined)

# spall-run with the plugin on a tiny scene: must succeed.
set(_gravity_scene ${CMAKE_CURRENT_LIST_DIR}/data/gravity_scene.ini)
add_test(NAME plugin.spall_run_gravity
         COMMAND spall-run ${_gravity_scene} --plugin $<TARGET_FILE:spall_gravity> --no-progress --overwrite
                 --set run.output=${CMAKE_CURRENT_BINARY_DIR}/gravity_run)
# The same scene without the plugin: the engine name is unknown.
add_test(NAME plugin.spall_run_without_plugin
         COMMAND spall-run ${_gravity_scene} --no-progress
                 --set run.output=${CMAKE_CURRENT_BINARY_DIR}/gravity_run_unused)
set_tests_properties(plugin.spall_run_without_plugin PROPERTIES
                     PASS_REGULAR_EXPRESSION "error: unknown engine 'gravity'")
# A plugin file that does not exist: one clear error line.
add_test(NAME plugin.spall_run_missing_plugin
         COMMAND spall-run ${_gravity_scene} --plugin /nonexistent.so --no-progress
                 --set run.output=${CMAKE_CURRENT_BINARY_DIR}/gravity_run_unused)
set_tests_properties(plugin.spall_run_missing_plugin PROPERTIES
                     PASS_REGULAR_EXPRESSION "error: cannot load plugin '/nonexistent.so'")
unset(_gravity_scene)

# The instability guard with the drag plugin and with a forced time step (exit 1, one line).
add_test(NAME instability_guard
         COMMAND ${CMAKE_CURRENT_LIST_DIR}/instability_guard.sh $<TARGET_FILE:spall-run>
                 $<TARGET_FILE:spall_drag> ${CMAKE_CURRENT_BINARY_DIR}/instability_guard)
