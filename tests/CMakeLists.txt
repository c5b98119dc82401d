include(analysis_tests.cmake)
