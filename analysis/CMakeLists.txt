# Analysis library (Oliver-Pharr, docs/model.md §10): part of libspall, used by the oliver_pharr
# engine and by tools/analysis/spall-analyze.
add_library(spall_analysis OBJECT OliverPharr.cpp)
target_include_directories(spall_analysis PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(spall_analysis PUBLIC cxx_std_20)
target_sources(spall PRIVATE $<TARGET_OBJECTS:spall_analysis>)
