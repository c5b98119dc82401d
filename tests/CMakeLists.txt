# Each area's tests live in a fragment next to its sources' tests.
include(core_tests.cmake)
include(analysis_tests.cmake)
include(fuzz_tests.cmake)
include(vtk_tests.cmake)
include(plugin_tests.cmake OPTIONAL)
include(indentation_tests.cmake OPTIONAL)
include(impact_tests.cmake OPTIONAL)
include(damage_tests.cmake)
