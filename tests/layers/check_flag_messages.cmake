# Fails when a string below pdw's command line names a flag: a line of src/ (but src/app),
# analysis/ or render/ where a quote is followed by "--word" (the line's text after that quote
# holds no other quote), as `git grep -nE '"[^"]*--[a-z][a-z-]+' -- src analysis render ':!src/app'`
# finds them.  The library names a request's fields (core/field_error.hpp); src/app alone names
# their flags.  Comments count too: a quoted example with a flag reads as the library's message.
#
#   cmake -DROOT=<source root> -P check_flag_messages.cmake
cmake_minimum_required(VERSION 3.16)
if(NOT ROOT)
  message(FATAL_ERROR "check_flag_messages: -DROOT=<source root> is required")
endif()

file(GLOB_RECURSE files RELATIVE "${ROOT}" "${ROOT}/src/*" "${ROOT}/analysis/*" "${ROOT}/render/*")
set(found "")  # the lines, one a line (a list would split them at their ';')
set(n 0)
foreach(f IN LISTS files)
  if(f MATCHES "^src/app/")
    continue()
  endif()
  file(STRINGS "${ROOT}/${f}" lines REGEX "\"[^\"]*--[a-z][a-z-]+")
  foreach(line IN LISTS lines)
    string(STRIP "${line}" line)
    string(APPEND found "\n  ${f}: ${line}")
    math(EXPR n "${n} + 1")
  endforeach()
endforeach()

if(n GREATER 0)
  message(FATAL_ERROR "${n} line(s) below src/app name a command-line flag (name the request's field instead: "
                      "docs/reliability.md, \"Errors about a field\"):${found}")
endif()
message(STATUS "no string below src/app names a flag (${ROOT})")
