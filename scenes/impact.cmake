# spall-impact (docs/model.md §7-8): the impact scene with its presets. include() this from
# scenes/CMakeLists.txt after spall_cli exists.
set(_im ${CMAKE_CURRENT_LIST_DIR})
set(_emb ${CMAKE_CURRENT_BINARY_DIR}/embedded)
spall_embed_text(${_emb}/ImpactBase.hpp kImpactBase ${_im}/impact.ini)
spall_embed_text(${_emb}/ImpactDefault.hpp kImpactDefault ${_im}/presets/impact_default.ini)
spall_embed_text(${_emb}/ImpactSmoke.hpp kImpactSmoke ${_im}/presets/impact_smoke.ini)
add_executable(spall-impact ${_im}/impact.cpp)
target_link_libraries(spall-impact PRIVATE spall_cli)
install(TARGETS spall-impact RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
