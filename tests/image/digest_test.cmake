# The exact check of figures against the committed digests (tests/README.md, "Image tests and
# baselines"): each NAME of NAMES (comma-separated; "referee/x" for a referee scene) must be
# DIR/NAME.png, listed in LIST ("DIGEST  NAME" lines, # comments), with that digest as
# loci_figure_digest computes it (pixels and provenance but the version).
#   cmake -DDIGEST=... -DLIST=... -DDIR=... -DNAMES=a,b,referee/c [-DSCOPE=all|top]
#         [-DONLY_NAMED=ON] -P digest_test.cmake
# SCOPE=all: an entry of LIST not in NAMES fails (a digest without its scene); SCOPE=top (the
# default): so does one without a '/' only (the referee entries are another directory's).
# ONLY_NAMED=ON: a DIR/*.png not in NAMES fails too (a figure without its scene).
cmake_minimum_required(VERSION 3.25)
if(NOT DEFINED SCOPE)
  set(SCOPE top)
endif()
string(REPLACE "," ";" names "${NAMES}")

file(STRINGS "${LIST}" lines)
set(listed "")
foreach(line IN LISTS lines)
  if(line MATCHES "^#" OR line STREQUAL "")
    continue()
  endif()
  if(NOT line MATCHES "^([0-9a-f]+)  (.+)$")
    message(FATAL_ERROR "${LIST}: not a \"DIGEST  NAME\" line: ${line}")
  endif()
  set("digest_${CMAKE_MATCH_2}" "${CMAKE_MATCH_1}")
  list(APPEND listed "${CMAKE_MATCH_2}")
endforeach()

set(problems "")
set(checked 0)
foreach(name IN LISTS names)
  set(file "${DIR}/${name}.png")
  if(NOT EXISTS "${file}")
    string(APPEND problems "  ${name}: ${file} is missing\n")
    continue()
  endif()
  execute_process(COMMAND "${DIGEST}" "${file}" RESULT_VARIABLE status OUTPUT_VARIABLE out
                  ERROR_VARIABLE err)
  if(NOT status EQUAL 0)
    string(APPEND problems "  ${name}: ${err}")
    continue()
  endif()
  string(REGEX MATCH "^[0-9a-f]+" digest "${out}")
  if(NOT DEFINED "digest_${name}")
    string(APPEND problems "  ${name}: no digest in ${LIST} (it is ${digest})\n")
  elseif(NOT digest STREQUAL "${digest_${name}}")
    string(APPEND problems
           "  ${name}: ${file} has digest ${digest}, ${LIST} says ${digest_${name}}\n")
  else()
    math(EXPR checked "${checked} + 1")
  endif()
endforeach()

foreach(name IN LISTS listed)
  if(NOT name IN_LIST names AND (SCOPE STREQUAL "all" OR NOT name MATCHES "/"))
    string(APPEND problems "  ${name}: listed in ${LIST}, but there is no such scene\n")
  endif()
endforeach()

if(ONLY_NAMED)
  file(GLOB pngs "${DIR}/*.png")
  foreach(png IN LISTS pngs)
    get_filename_component(stem "${png}" NAME_WE)
    if(NOT stem IN_LIST names)
      string(APPEND problems "  ${stem}: ${png} is the figure of no scene\n")
    endif()
  endforeach()
endif()

if(problems)
  message(FATAL_ERROR "figures in ${DIR} differ from ${LIST}:\n${problems}"
                      "If the change is deliberate, update the baselines and the list "
                      "(bash scripts/update-baselines.sh; tests/README.md, \"Image tests and "
                      "baselines\"); figures/ is rendered by bash scripts/bootstrap.sh figures.")
endif()
message(STATUS "${checked} figures in ${DIR} match ${LIST}")
