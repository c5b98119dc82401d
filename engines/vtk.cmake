# The VTK adapter: the only sources that include VTK headers. include() this from
# engines/CMakeLists.txt after the spall target exists and find_package(VTK ... IOXML) ran.
target_sources(spall PRIVATE ${CMAKE_CURRENT_LIST_DIR}/VtkRecorder.cpp
                             ${CMAKE_CURRENT_LIST_DIR}/VtkErrors.cpp
                             ${CMAKE_CURRENT_LIST_DIR}/VtkReader.cpp)
target_link_libraries(spall PRIVATE VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
vtk_module_autoinit(TARGETS spall MODULES VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
