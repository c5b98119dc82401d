# The command-line parser shared by every executable (scenes/ and tools/analysis/); it depends on
# core's error types only, and Boost.Program_options stays in this one library.
add_library(spall_options STATIC Options.cpp)
target_include_directories(spall_options PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(spall_options PUBLIC cxx_std_20)
target_link_libraries(spall_options PUBLIC Boost::program_options)
