# Embeds GLSL files into a C++ header as raw string literals, at build time, so the
# shaders are compiled from the very files in the tree (shading/blinn_phong.glsl
# above all) and never from hand-copied strings. Run by raster/CMakeLists.txt as
#   cmake -DOUTPUT=<header> -DROOT=<source dir> -DFILES=<name=relative/path|...> -P embed_glsl.cmake
# Each file becomes
#   inline constexpr EmbeddedSource <name>{"<relative/path>", R"glsl(<text>)glsl"};
# The text is embedded byte for byte; a file that contains the raw string's closing
# delimiter, or a byte outside printable ASCII (GLSL's character set, which the driver
# may reject even inside comments), stops the build with the file and line named.
cmake_minimum_required(VERSION 3.25)

if(NOT OUTPUT OR NOT ROOT OR NOT FILES)
  message(FATAL_ERROR "embed_glsl.cmake needs -DOUTPUT, -DROOT and -DFILES")
endif()

string(REPLACE "|" ";" FILES "${FILES}")
set(delimiter "glsl")
set(header "// Generated from the GLSL files below by raster/embed_glsl.cmake; do not edit.\n")
string(APPEND header "#pragma once\n\n#include \"raster/embedded_source.h\"\n\n")
string(APPEND header "namespace shadecheck::raster::glsl {\n")

foreach(entry IN LISTS FILES)
  string(FIND "${entry}" "=" split)
  string(SUBSTRING "${entry}" 0 ${split} name)
  math(EXPR pathStart "${split} + 1")
  string(SUBSTRING "${entry}" ${pathStart} -1 relativePath)
  set(path "${ROOT}/${relativePath}")
  if(NOT EXISTS "${path}")
    message(FATAL_ERROR "embed_glsl: ${path} does not exist")
  endif()
  file(READ "${path}" text)

  string(FIND "${text}" ")${delimiter}\"" clash)
  if(NOT clash EQUAL -1)
    message(FATAL_ERROR "embed_glsl: ${relativePath} contains the raw-string delimiter ')${delimiter}\"'")
  endif()
  # Printable ASCII, tab, CR and LF only; the message names the first offending line.
  string(REGEX MATCH "[^\t\r\n -~]" bad "${text}")
  if(NOT bad STREQUAL "")
    string(FIND "${text}" "${bad}" at)
    string(SUBSTRING "${text}" 0 ${at} before)
    string(REGEX MATCHALL "\n" newlines "${before}")
    list(LENGTH newlines lineNumber)
    math(EXPR lineNumber "${lineNumber} + 1")
    message(FATAL_ERROR "embed_glsl: ${relativePath}:${lineNumber}: a byte outside printable ASCII")
  endif()

  string(APPEND header "inline constexpr EmbeddedSource ${name}{\"${relativePath}\", R\"${delimiter}(${text})${delimiter}\"};\n")
endforeach()

string(APPEND header "}  // namespace shadecheck::raster::glsl\n")

# Rewrite only on change, so an unchanged shader does not rebuild its users.
if(EXISTS "${OUTPUT}")
  file(READ "${OUTPUT}" previous)
  if(previous STREQUAL header)
    return()
  endif()
endif()
file(WRITE "${OUTPUT}.tmp" "${header}")
file(RENAME "${OUTPUT}.tmp" "${OUTPUT}")
