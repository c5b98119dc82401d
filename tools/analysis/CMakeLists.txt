# Oliver-Pharr analysis of P-h curves (docs/model.md §10): library and the spall-analyze tool.
add_library(spall_analysis STATIC OliverPharr.cpp)
target_include_directories(spall_analysis PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_features(spall_analysis PUBLIC cxx_std_20)

add_executable(spall-analyze spall_analyze.cpp)
target_link_libraries(spall-analyze PRIVATE spall_analysis)
