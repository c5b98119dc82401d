# spall-analyze: the Oliver-Pharr analysis (analysis/) of a ph.csv file.
add_executable(spall-analyze spall_analyze.cpp)
target_link_libraries(spall-analyze PRIVATE spall spall_options)
