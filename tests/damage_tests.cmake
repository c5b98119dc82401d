# Damage thresholds of the default bond reading, end to end through both scene executables.
add_test(NAME damage_thresholds
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_LIST_DIR}/damage_thresholds.py
                 $<TARGET_FILE:spall-nanoindent> $<TARGET_FILE:spall-impact>
                 ${CMAKE_CURRENT_BINARY_DIR}/damage_thresholds)
set_tests_properties(damage_thresholds PROPERTIES TIMEOUT 300)
