# cmake -DIN=<file> -DOUT=<file.cc> -DNAME=<C++ name> -DNAMESPACE=<ns> -P EmbedText.cmake
#
# Writes OUT: a C++ source defining `extern const char NAME[]` in NAMESPACE as
# the exact text of IN (raw string literals of at most 16000 characters each,
# concatenated), and `extern const unsigned long NAME_size` (bytes).
file(READ "${IN}" text)
string(FIND "${text}" ")AGTEXT\"" clash)
if(NOT clash EQUAL -1)
  message(FATAL_ERROR "${IN} contains the raw-string delimiter )AGTEXT\"")
endif()
string(LENGTH "${text}" length)
set(body "")
set(offset 0)
while(offset LESS length)
  string(SUBSTRING "${text}" ${offset} 16000 chunk)
  string(APPEND body "R\"AGTEXT(${chunk})AGTEXT\"\n")
  math(EXPR offset "${offset} + 16000")
endwhile()
if(body STREQUAL "")
  set(body "\"\"")
endif()
file(WRITE "${OUT}.tmp"
  "// Generated from ${IN} by cmake/EmbedText.cmake: do not edit.\n"
  "namespace ${NAMESPACE} {\n"
  "extern const char ${NAME}[];\n"
  "extern const unsigned long ${NAME}_size;\n"
  "const char ${NAME}[] =\n${body};\n"
  "const unsigned long ${NAME}_size = sizeof(${NAME}) - 1;\n"
  "}  // namespace ${NAMESPACE}\n")
file(RENAME "${OUT}.tmp" "${OUT}")
