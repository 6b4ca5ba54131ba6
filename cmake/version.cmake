# Writes drlab/version.h with the current git revision and the compiler, build type and flags
# recorded at configure time in BUILD_INFO. Runs at every build (not only at
# configure time), so that run.json never names a stale revision; the header is replaced
# only when its content changes, so nothing recompiles needlessly.
execute_process(COMMAND git rev-parse --short=12 HEAD
                WORKING_DIRECTORY "${SRC_DIR}"
                OUTPUT_VARIABLE DRLAB_GIT_REVISION OUTPUT_STRIP_TRAILING_WHITESPACE
                ERROR_QUIET)
if(NOT DRLAB_GIT_REVISION)
  set(DRLAB_GIT_REVISION "unknown")
endif()
execute_process(COMMAND git status --porcelain --untracked-files=no
                WORKING_DIRECTORY "${SRC_DIR}"
                OUTPUT_VARIABLE dirty OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(dirty)
  set(DRLAB_GIT_REVISION "${DRLAB_GIT_REVISION}-dirty")
endif()
include("${BUILD_INFO}")
configure_file("${SRC_DIR}/engine/core/version.h.in" "${OUT_FILE}.tmp" @ONLY)
execute_process(COMMAND ${CMAKE_COMMAND} -E copy_if_different "${OUT_FILE}.tmp" "${OUT_FILE}")
file(REMOVE "${OUT_FILE}.tmp")
