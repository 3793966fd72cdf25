# cmake -DINPUT=<file> -DOUTPUT=<header> -DNAME=<identifier> -P EmbedText.cmake
# Writes a header holding the text of INPUT as `inline constexpr const char NAME[]`, so that a
# source file of the tree (the viewer's HTML template) is embedded into the binary at build time.
file(READ "${INPUT}" text)
string(FIND "${text}" ")JUNCTION_EMBED\"" clash)
if(NOT clash EQUAL -1)
  message(FATAL_ERROR "${INPUT} contains the raw-string delimiter )JUNCTION_EMBED\"")
endif()
file(WRITE "${OUTPUT}.tmp" "// Generated from ${INPUT} by cmake/EmbedText.cmake; do not edit.\n#pragma once\n"
     "inline constexpr const char ${NAME}[] = R\"JUNCTION_EMBED(${text})JUNCTION_EMBED\";\n")
file(RENAME "${OUTPUT}.tmp" "${OUTPUT}")
