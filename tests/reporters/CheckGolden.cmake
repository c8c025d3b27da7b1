# cmake -P script: runs PROGRAM (under EMULATOR when set), requires exit
# status EXPECTED, and compares its output (stdout and stderr) with GOLDEN.
#
# In the output, ROOT/ (the source tree, or any other checkout's) is removed
# from every path, and
# addresses and code bytes are replaced by 0xADDRESS and BYTES, and a line
# of 20 or more separator characters (~ - . =) by 20 of them. In
# GOLDEN, @name@ stands for the number of the line of MARKERS (a source file)
# that carries the comment `// @name`, so the golden text pins the file:line
# of each failure without breaking when lines are added above.
# MUTATE=ON: the check must be able to fail. The golden is changed once in a
# message (MUTATE_FROM -> MUTATE_TO) and once in a line number, and each
# change must be refused.
# Variables: PROGRAM EXPECTED GOLDEN MARKERS ROOT [EMULATOR MUTATE MUTATE_FROM MUTATE_TO]
cmake_minimum_required(VERSION 3.20)

if(EMULATOR)
  set(cmd ${EMULATOR} ${PROGRAM})
else()
  set(cmd ${PROGRAM})
endif()
execute_process(COMMAND ${cmd} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
string(REPLACE "${ROOT}/" "" out "${out}")
# A compiler cache shared between checkouts (tools/test-all keeps one with
# CCACHE_BASEDIR) may hand back an object compiled in another checkout, whose
# __FILE__ names that one: any directory before tests/ goes too.
string(REGEX REPLACE "[^ \n\t(]*/tests/reporters/" "tests/reporters/" out "${out}")
# What differs from run to run and from compiler to compiler: addresses, and
# the first bytes of an uninstrumented function.
string(REGEX REPLACE "0x[0-9a-f]+" "0xADDRESS" out "${out}")
# The once-per-process note of a platform without a debug-information reader
# (Windows images) is the platform's, not the reporter's: not in the golden.
string(REGEX REPLACE "[^\n]*MockItNow note: inlined copies[^\n]*\n" "" out "${out}")
string(REPLACE ".exe is a Catch" " is a Catch" out "${out}")  # Catch2 names the program
string(REGEX REPLACE "first bytes: [0-9a-f ]+\\)" "first bytes: BYTES)" out "${out}")
# Separator lines as wide as the console width a suite chose: 20 characters.
foreach(c "~" "-" "." "=")
  string(REPEAT "${c}" 20 sep)
  string(REPLACE "." "\\." pattern "${sep}")
  string(REGEX REPLACE "${pattern}+" "${sep}" out "${out}")
endforeach()
if(NOT rc STREQUAL "${EXPECTED}")
  message(FATAL_ERROR "${PROGRAM} exited with '${rc}', expected ${EXPECTED}; output:\n${out}")
endif()

# name -> line: the lines of MARKERS that end in `// @name` (a list of
# name=line). Semicolons are masked first so that the lines are list items.
file(READ "${MARKERS}" source)
string(REPLACE ";" "," source "${source}")
string(REPLACE "\n" ";|" source_lines "${source}")
set(marks)
set(line 0)
foreach(text IN LISTS source_lines)
  math(EXPR line "${line} + 1")
  if(text MATCHES "// @([a-z_0-9]+)[ \t]*$")
    list(APPEND marks "${CMAKE_MATCH_1}=${line}")
  endif()
endforeach()
# Replaces each @name@ of the text in `var` with its line; with `shifted`,
# the first marker's line is one more (MUTATE).
function(substitute var shifted)
  set(text "${${var}}")
  set(first ON)
  foreach(mark IN LISTS marks)
    string(REPLACE "=" ";" mark "${mark}")
    list(GET mark 0 name)
    list(GET mark 1 line)
    if(first AND shifted)
      math(EXPR line "${line} + 1")
    endif()
    set(first OFF)
    string(REPLACE "@${name}@" "${line}" text "${text}")
  endforeach()
  set(${var} "${text}" PARENT_SCOPE)
endfunction()
file(READ "${GOLDEN}" template)
set(golden "${template}")
substitute(golden OFF)
if(golden MATCHES "@[a-z_0-9]+@")
  message(FATAL_ERROR "${GOLDEN}: ${CMAKE_MATCH_0} has no `// @` marker in ${MARKERS}")
endif()

if(NOT MUTATE)
  if(NOT out STREQUAL golden)
    get_filename_component(name "${GOLDEN}" NAME)
    file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/${name}.actual" "${out}")
    message(FATAL_ERROR "output differs from ${GOLDEN} "
      "(written to ${CMAKE_CURRENT_BINARY_DIR}/${name}.actual)\n"
      "--- expected ---\n${golden}\n--- actual ---\n${out}")
  endif()
  return()
endif()

# MUTATE: the real golden matches, and both changed ones are refused.
if(NOT out STREQUAL golden)
  message(FATAL_ERROR "MUTATE: the unchanged golden ${GOLDEN} does not match to begin with")
endif()
string(REPLACE "${MUTATE_FROM}" "${MUTATE_TO}" changed "${golden}")
if(changed STREQUAL golden)
  message(FATAL_ERROR "MUTATE: '${MUTATE_FROM}' is not in ${GOLDEN}")
endif()
if(out STREQUAL changed)
  message(FATAL_ERROR "MUTATE: a golden with '${MUTATE_TO}' for '${MUTATE_FROM}' matched")
endif()
set(changed "${template}")
substitute(changed ON)
if(out STREQUAL changed)
  message(FATAL_ERROR "MUTATE: a golden with the first marker's line moved by one matched")
endif()
message(STATUS "MUTATE: both changed goldens were refused")
