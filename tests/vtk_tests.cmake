# VTK recorder tests. include() this after find_package(Catch2 2) and include(Catch), in a project
# that has the spall target.
add_executable(test_vtk ${CMAKE_CURRENT_LIST_DIR}/test_vtk.cpp)
target_link_libraries(test_vtk PRIVATE spall Catch2::Catch2WithMain)
catch_discover_tests(test_vtk)
