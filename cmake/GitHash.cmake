# Writes OUT, a source defining spall::kGitHash as `git describe` of SOURCE_DIR says now. Run at
# every build (target spall_git_hash), not only at configure, so a rebuild after a commit or an
# edit does not stamp runs and checkpoints with a stale hash. OUT is rewritten only when the hash
# changed, so an unchanged tree rebuilds nothing.
execute_process(COMMAND git describe --always --dirty --abbrev=12
                WORKING_DIRECTORY ${SOURCE_DIR} OUTPUT_VARIABLE hash
                OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT hash)
  set(hash "unknown")
endif()
file(WRITE ${OUT}.tmp "#include <spall/Version.hpp>\nnamespace spall {\nconst char* const kGitHash = \"${hash}\";\n}\n")
file(COPY_FILE ${OUT}.tmp ${OUT} ONLY_IF_DIFFERENT)
file(REMOVE ${OUT}.tmp)
