# Writes the GLSL files of shaders/ into a C++ header as raw string literals (no file I/O at run time).
file(WRITE ${OUT} "// Generated from shaders/ by embed_shaders.cmake\n#pragma once\n")
string(REPLACE "," ";" NAMES "${NAMES}")
foreach(name IN LISTS NAMES)
  file(READ ${SRC}/${name} text)
  string(MAKE_C_IDENTIFIER ${name} id)
  file(APPEND ${OUT} "inline constexpr const char* kShader_${id} = R\"GLSL(${text})GLSL\";\n")
endforeach()
