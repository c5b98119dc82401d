# spall-nanoindent (docs/model.md §9-10): the nanoindentation scene with its presets.
# include() this from scenes/CMakeLists.txt after spall_cli exists.
set(_ni ${CMAKE_CURRENT_LIST_DIR})
set(_emb ${CMAKE_CURRENT_BINARY_DIR}/embedded)
spall_embed_text(${_emb}/NanoindentationBase.hpp kNanoindentationBase ${_ni}/nanoindentation.ini)
spall_embed_text(${_emb}/NanoindentationDefault.hpp kNanoindentationDefault
                 ${_ni}/presets/nanoindentation_default.ini)
spall_embed_text(${_emb}/NanoindentationThesis.hpp kNanoindentationThesis
                 ${_ni}/presets/nanoindentation_thesis.ini)
spall_embed_text(${_emb}/NanoindentationThesisProcedure.hpp kNanoindentationThesisProcedure
                 ${_ni}/presets/nanoindentation_thesis_procedure.ini)
spall_embed_text(${_emb}/NanoindentationThesisFullProcedure.hpp kNanoindentationThesisFullProcedure
                 ${_ni}/presets/nanoindentation_thesis_full_procedure.ini)
spall_embed_text(${_emb}/NanoindentationSmoke.hpp kNanoindentationSmoke
                 ${_ni}/presets/nanoindentation_smoke.ini)
add_executable(spall-nanoindent ${_ni}/nanoindentation.cpp)
target_link_libraries(spall-nanoindent PRIVATE spall_cli)
install(TARGETS spall-nanoindent RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
