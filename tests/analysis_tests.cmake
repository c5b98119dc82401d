# Oliver-Pharr analysis tests. include() this after find_package(Catch2 2) and include(Catch), in a
# project that has the spall target (analysis/ is part of it).
add_executable(test_oliver_pharr ${CMAKE_CURRENT_LIST_DIR}/test_oliver_pharr.cpp)
target_link_libraries(test_oliver_pharr PRIVATE spall Catch2::Catch2WithMain)
catch_discover_tests(test_oliver_pharr)
