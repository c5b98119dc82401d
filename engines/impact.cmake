# Impact engines (docs/model.md §8): the impact recorder and the spall (fragment) detector.
# include() this from engines/CMakeLists.txt after the spall target exists.
target_sources(spall PRIVATE ${CMAKE_CURRENT_LIST_DIR}/ImpactRecorder.cpp
                             ${CMAKE_CURRENT_LIST_DIR}/SpallDetector.cpp)
