# Scene executables share the command line (presets, --resume, --list-engines; the parser itself
# is cli/Options).
include(${PROJECT_SOURCE_DIR}/cmake/Embed.cmake)
add_library(spall_cli STATIC CommandLine.cpp)
target_link_libraries(spall_cli PUBLIC spall spall_options)
target_include_directories(spall_cli PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/embedded)

spall_embed_text(${CMAKE_CURRENT_BINARY_DIR}/embedded/DefaultImpact.hpp kDefaultScene
                 ${CMAKE_CURRENT_SOURCE_DIR}/default_impact.ini)
add_executable(spall-run spall_run.cpp)
target_link_libraries(spall-run PRIVATE spall_cli)
install(TARGETS spall-run RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

include(nanoindentation.cmake OPTIONAL)
include(impact.cmake OPTIONAL)
