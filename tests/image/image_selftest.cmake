# Tests of the image tests' machinery (label perturbation; tests/README.md).
#   cmake -DCHECK=baselines -DCTEST=... -DBUILD_DIR=... -DSOURCE_DIR=... -P image_selftest.cmake
#     Every registered image test (image.*, perturbed.*) compares with a file of
#     tests/baselines/, and no argument of any names figures/: whatever `bootstrap.sh figures`
#     writes there, they compare with what is committed where no loci command writes.
#   cmake -DCHECK=digests -DDIGEST=... -DWORK_DIR=... -DSOURCE_DIR=... -P image_selftest.cmake
#     digest_test.cmake passes three figures against their own digests, and fails, naming
#     just that figure, when one is replaced by another figure, when one is missing and when a
#     stray figure is there.
cmake_minimum_required(VERSION 3.25)
set(baselines "${SOURCE_DIR}/tests/baselines/")

if(CHECK STREQUAL "baselines")
  execute_process(COMMAND "${CTEST}" --test-dir "${BUILD_DIR}" --show-only=json-v1
                  RESULT_VARIABLE status OUTPUT_VARIABLE json ERROR_VARIABLE err)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "ctest --show-only=json-v1 failed (${status}): ${err}")
  endif()
  string(JSON count LENGTH "${json}" tests)
  math(EXPR last "${count} - 1")
  set(seen 0)
  foreach(k RANGE ${last})
    string(JSON name GET "${json}" tests ${k} name)
    if(NOT name MATCHES "^(image|perturbed)\\.")
      continue()
    endif()
    math(EXPR seen "${seen} + 1")
    string(JSON arguments LENGTH "${json}" tests ${k} command)
    math(EXPR lastArgument "${arguments} - 1")
    set(baseline "")
    foreach(a RANGE ${lastArgument})
      string(JSON argument GET "${json}" tests ${k} command ${a})
      if(argument MATCHES "/figures(/|$)")
        message(FATAL_ERROR "${name} names figures/: ${argument}")
      endif()
      if(argument MATCHES "^-DBASELINE=(.*)$")
        set(baseline "${CMAKE_MATCH_1}")
      endif()
    endforeach()
    string(FIND "${baseline}" "${baselines}" at)
    if(NOT at EQUAL 0)
      message(FATAL_ERROR "${name}: its baseline '${baseline}' is not in ${baselines}")
    endif()
  endforeach()
  if(seen LESS 30)
    message(FATAL_ERROR "only ${seen} image tests found in ${BUILD_DIR}: expected every scene's")
  endif()
  message(STATUS "${seen} image tests, every one against tests/baselines/, none naming figures/")
  return()
endif()

if(NOT CHECK STREQUAL "digests")
  message(FATAL_ERROR "CHECK must be baselines or digests, not '${CHECK}'")
endif()
# Three small referee baselines as a figures/ of their own, and their digests as a list.
set(dir "${WORK_DIR}/figures")
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${dir}")
set(names small_one_panel gimbal_lock_plane uneven_step)
foreach(name IN LISTS names)
  file(COPY_FILE "${baselines}referee/${name}.png" "${dir}/${name}.png")
endforeach()
execute_process(COMMAND "${DIGEST}" "${dir}/small_one_panel.png" "${dir}/gimbal_lock_plane.png"
                        "${dir}/uneven_step.png"
                RESULT_VARIABLE status OUTPUT_VARIABLE list ERROR_VARIABLE err)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "loci_figure_digest failed (${status}): ${err}")
endif()
file(WRITE "${WORK_DIR}/digests.txt" "# made by the test\n${list}")

function(check expect fragment)
  execute_process(COMMAND "${CMAKE_COMMAND}" -DDIGEST=${DIGEST} -DLIST=${WORK_DIR}/digests.txt
                    -DDIR=${dir} -DNAMES=small_one_panel,gimbal_lock_plane,uneven_step
                    -DONLY_NAMED=ON -P ${CMAKE_CURRENT_LIST_DIR}/digest_test.cmake
                  RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(expect STREQUAL "pass" AND NOT status EQUAL 0)
    message(FATAL_ERROR "the digest check failed on figures that match their list:\n${err}")
  endif()
  if(expect STREQUAL "fail")
    if(status EQUAL 0)
      message(FATAL_ERROR "the digest check passed though ${fragment}:\n${out}")
    endif()
    string(FIND "${err}" "${fragment}" at)
    if(at LESS 0)
      message(FATAL_ERROR "the digest check failed without saying '${fragment}':\n${err}")
    endif()
    # Nothing about the figures that still match.
    foreach(name IN LISTS ARGN)
      string(FIND "${err}" "  ${name}:" at)
      if(NOT at LESS 0)
        message(FATAL_ERROR "the digest check blamed ${name}, which matches:\n${err}")
      endif()
    endforeach()
  endif()
endfunction()

check(pass "")
# Another figure's bytes under this name (what a re-render by changed code looks like).
file(COPY_FILE "${baselines}referee/uneven_step.png" "${dir}/gimbal_lock_plane.png")
check(fail "gimbal_lock_plane: ${dir}/gimbal_lock_plane.png has digest" small_one_panel uneven_step)
file(COPY_FILE "${baselines}referee/gimbal_lock_plane.png" "${dir}/gimbal_lock_plane.png")
check(pass "")
# A figure missing, and a stray one.
file(REMOVE "${dir}/uneven_step.png")
check(fail "uneven_step: ${dir}/uneven_step.png is missing" small_one_panel gimbal_lock_plane)
file(COPY_FILE "${baselines}referee/uneven_step.png" "${dir}/uneven_step.png")
file(COPY_FILE "${baselines}referee/uneven_step.png" "${dir}/stray.png")
check(fail "stray: ${dir}/stray.png is the figure of no scene" small_one_panel gimbal_lock_plane
      uneven_step)
file(REMOVE_RECURSE "${WORK_DIR}")
message(STATUS "the digest check tells a replaced, a missing and a stray figure")
