# spall_embed_text(<header> <symbol> <file>): a header defining `inline constexpr const char
# <symbol>[]` with the file's text, so executables carry their default scene.
function(spall_embed_text header symbol file)
  file(READ ${file} text)
  set(delim "spall_embedded_")
  file(WRITE ${header}.tmp "#pragma once\ninline constexpr const char ${symbol}[] = R\"${delim}(${text})${delim}\";\n")
  file(COPY_FILE ${header}.tmp ${header} ONLY_IF_DIFFERENT)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${file})
endfunction()
