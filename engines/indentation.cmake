# Nanoindentation engines (docs/model.md §9): the load schedule and the controller/P-h recorder.
# include() this from engines/CMakeLists.txt after the spall target exists.
target_sources(spall PRIVATE ${CMAKE_CURRENT_LIST_DIR}/IndenterLoad.cpp
                             ${CMAKE_CURRENT_LIST_DIR}/IndenterController.cpp)
