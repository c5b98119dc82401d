# spall_bench: Google Benchmark figures for the hot engines.
# Run through tools/bench.sh, which builds it in Release and prints a table of figures and ratios.
find_package(benchmark REQUIRED)
add_executable(spall_bench spall_bench.cpp)
target_link_libraries(spall_bench PRIVATE spall benchmark::benchmark)
