# Impact engines and the impact scene (docs/model.md §7-8). include() this after find_package(Catch2 2)
# and include(Catch), in a project with the spall target and scenes/impact.cmake (spall-impact).
add_executable(test_impact ${CMAKE_CURRENT_LIST_DIR}/test_impact.cpp)
target_link_libraries(test_impact PRIVATE spall Catch2::Catch2WithMain)
catch_discover_tests(test_impact)

# End to end: the smoke preset runs to completion and prints the impact summary.
add_test(NAME impact_smoke
         COMMAND spall-impact --preset smoke --no-progress --overwrite
                 --set run.output=${CMAKE_CURRENT_BINARY_DIR}/impact_smoke)
set_tests_properties(impact_smoke PROPERTIES TIMEOUT 120
  PASS_REGULAR_EXPRESSION
  "max contact force [0-9.e+-]+ mN.*crater depth [-0-9.e+]+ nm.*outcome (rebound|residual|perforated).*broken bonds [0-9]+.*fragments [0-9]+.*results in")

# spall-run on the scene file and the smoke preset gives spall-impact's smoke results bit for bit.
spall_scene_file_test(impact_scene_file impact impact_smoke crater_depth_m penetration_max_m final_velocity_m_s
                      steps)
# Checkpoint/restart of the impact scene, at a speed that breaks bonds (docs/checkpoint.md).
add_test(NAME impact_restart_equality
         COMMAND ${CMAKE_CURRENT_LIST_DIR}/restart_equality.sh $<TARGET_FILE:spall-impact>
                 ${CMAKE_CURRENT_BINARY_DIR}/impact_restart run.duration 0.7e-9 0.35e-9 50
                 --preset smoke --set impact.speed=400 --set energy_tracker.interval=20
                 --set impact_recorder.interval=10 --set spall_detector.interval=20
                 --set vtk_recorder.interval=50)
set_tests_properties(impact_restart_equality PROPERTIES TIMEOUT 300)
