# One image test: render SCENE with LOCI into OUT_DIR and compare it with BASELINE (a file of
# tests/baselines/, which no loci command writes).
#   cmake -DLOCI=... -DSCENE=... -DBASELINE=... -DOUT_DIR=... [-DEXPECT=differ] -P image_test.cmake
# EXPECT=match (default): pass when the images match. A missing baseline fails, and the
# rendered image is kept for review. On failure the rendered image and the difference picture
# are kept side by side in OUT_DIR and both paths printed.
# EXPECT=differ: a perturbed scene; pass only when compare reports a difference (exit 1).
cmake_minimum_required(VERSION 3.25)
if(NOT DEFINED EXPECT)
  set(EXPECT match)
endif()
get_filename_component(name "${SCENE}" NAME_WE)
set(image "${OUT_DIR}/${name}.png")
set(diff "${OUT_DIR}/${name}.diff.png")
file(MAKE_DIRECTORY "${OUT_DIR}")
file(REMOVE "${image}" "${diff}")

set(ENV{DISPLAY} "")
unset(ENV{DISPLAY})
execute_process(COMMAND "${LOCI}" render "${SCENE}" -o "${OUT_DIR}"
  RESULT_VARIABLE rendered ERROR_VARIABLE render_err)
if(NOT rendered EQUAL 0)
  message(FATAL_ERROR "loci render ${SCENE} failed (${rendered}):\n${render_err}")
endif()
if(NOT EXISTS "${BASELINE}")
  message(FATAL_ERROR "no baseline ${BASELINE}\n  rendered: ${image}\n"
                      "Look at it; if it is right, bash scripts/update-baselines.sh --write NAME "
                      "makes it the baseline (tests/README.md, \"Image tests and baselines\").")
endif()
execute_process(COMMAND "${LOCI}" compare "${image}" "${BASELINE}" --diff "${diff}"
  RESULT_VARIABLE compared OUTPUT_VARIABLE report ERROR_VARIABLE compare_err)
message(STATUS "${report}")
if(EXPECT STREQUAL "differ")
  if(NOT compared EQUAL 1)
    message(FATAL_ERROR "the perturbed scene ${SCENE} was not told apart from ${BASELINE} "
                        "(compare exit ${compared}):\n${report}${compare_err}")
  endif()
  file(REMOVE "${image}" "${diff}")
  return()
endif()
if(compared EQUAL 0)
  file(REMOVE "${diff}")
  return()
endif()
message(FATAL_ERROR "${name} differs from its baseline (compare exit ${compared}):\n${report}"
                    "${compare_err}\n  rendered:   ${image}\n  difference: ${diff}\n"
                    "  baseline:   ${BASELINE}")
