# Embeds the HTML report's template files (compare/report/) into a C++ header as raw
# string literals, at build time, so the page is written from the very files in the
# tree, edited as HTML, CSS and JavaScript rather than as C++ strings. Run by
# compare/CMakeLists.txt as
#   cmake -DOUTPUT=<header> -DROOT=<source dir> -DFILES=<name=relative/path|...> -P embed_assets.cmake
# Each file becomes
#   inline constexpr std::string_view <name> = R"asset(<text>)asset";
# in namespace shadecheck::compare::assets. A file containing the raw string's closing
# delimiter, or a byte outside printable ASCII (tab, CR and LF allowed: the page
# declares UTF-8, but ASCII needs no thought about encodings; use HTML entities and
# \u escapes), stops the build with the file and line named.
cmake_minimum_required(VERSION 3.25)

if(NOT OUTPUT OR NOT ROOT OR NOT FILES)
  message(FATAL_ERROR "embed_assets.cmake needs -DOUTPUT, -DROOT and -DFILES")
endif()

string(REPLACE "|" ";" FILES "${FILES}")
set(delimiter "asset")
set(header "// Generated from compare/report/ by compare/embed_assets.cmake; do not edit.\n")
string(APPEND header "#pragma once\n\n#include <string_view>\n\n")
string(APPEND header "namespace shadecheck::compare::assets {\n")

foreach(entry IN LISTS FILES)
  string(FIND "${entry}" "=" split)
  string(SUBSTRING "${entry}" 0 ${split} name)
  math(EXPR pathStart "${split} + 1")
  string(SUBSTRING "${entry}" ${pathStart} -1 relativePath)
  set(path "${ROOT}/${relativePath}")
  if(NOT EXISTS "${path}")
    message(FATAL_ERROR "embed_assets: ${path} does not exist")
  endif()
  file(READ "${path}" text)

  string(FIND "${text}" ")${delimiter}\"" clash)
  if(NOT clash EQUAL -1)
    message(FATAL_ERROR "embed_assets: ${relativePath} contains the raw-string delimiter ')${delimiter}\"'")
  endif()
  string(REGEX MATCH "[^\t\r\n -~]" bad "${text}")
  if(NOT bad STREQUAL "")
    string(FIND "${text}" "${bad}" at)
    string(SUBSTRING "${text}" 0 ${at} before)
    string(REGEX MATCHALL "\n" newlines "${before}")
    list(LENGTH newlines lineNumber)
    math(EXPR lineNumber "${lineNumber} + 1")
    message(FATAL_ERROR "embed_assets: ${relativePath}:${lineNumber}: a byte outside printable ASCII")
  endif()

  string(APPEND header "inline constexpr std::string_view ${name} = R\"${delimiter}(${text})${delimiter}\";\n")
endforeach()

string(APPEND header "}  // namespace shadecheck::compare::assets\n")

# Rewrite only on change, so that an unchanged template does not rebuild its users.
if(EXISTS "${OUTPUT}")
  file(READ "${OUTPUT}" previous)
  if(previous STREQUAL header)
    return()
  endif()
endif()
file(WRITE "${OUTPUT}.tmp" "${header}")
file(RENAME "${OUTPUT}.tmp" "${OUTPUT}")
