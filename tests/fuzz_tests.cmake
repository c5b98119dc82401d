# Fuzz targets (tests/fuzz): the scene-file parser, --set, the particles CSV and the P-h reader.
# ctest runs each through the bounded randomized driver (a fixed seed, so a failure reproduces);
# with SPALL_LIBFUZZER=ON (clang, tools/fuzz.sh) they are libFuzzer targets instead.
option(SPALL_LIBFUZZER "build the fuzz targets for libFuzzer (clang)" OFF)
set(_fuzz ${CMAKE_CURRENT_LIST_DIR}/fuzz)
foreach(_t scene_file set particles_csv ph_csv)
  if(SPALL_LIBFUZZER)
    add_executable(fuzz_${_t} ${_fuzz}/fuzz_${_t}.cpp)
    target_link_options(fuzz_${_t} PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(fuzz_${_t} ${_fuzz}/fuzz_${_t}.cpp ${_fuzz}/fuzz_driver.cpp)
    add_test(NAME fuzz_${_t} COMMAND fuzz_${_t} ${_fuzz}/corpus/${_t} 3000 1)
    set_tests_properties(fuzz_${_t} PROPERTIES TIMEOUT 300)
  endif()
  target_include_directories(fuzz_${_t} PRIVATE ${_fuzz})
  target_link_libraries(fuzz_${_t} PRIVATE spall)
endforeach()
unset(_fuzz)
