# Writes OUT, a header naming the commit this build is made from (and whether the work tree
# had uncommitted changes) and the build type; rewritten only when that changes, so a build
# recompiles one file when a commit lands. Run at every build by the bowc_build_info target.
set(commit "unknown")
set(dirty "")
find_package(Git QUIET)
if(GIT_FOUND AND EXISTS "${SOURCE_DIR}/.git")
  execute_process(COMMAND "${GIT_EXECUTABLE}" -C "${SOURCE_DIR}" rev-parse --short=12 HEAD
                  OUTPUT_VARIABLE commit OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    set(commit "unknown")
  endif()
  execute_process(COMMAND "${GIT_EXECUTABLE}" -C "${SOURCE_DIR}" status --porcelain --untracked-files=no
                  OUTPUT_VARIABLE changes OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(changes)
    set(dirty "-dirty")
  endif()
endif()
file(WRITE "${OUT}.tmp" "#pragma once\n#define BOWC_GIT_COMMIT \"${commit}${dirty}\"\n#define BOWC_BUILD_TYPE \"${BUILD_TYPE}\"\n")
file(COPY_FILE "${OUT}.tmp" "${OUT}" ONLY_IF_DIFFERENT)
file(REMOVE "${OUT}.tmp")
