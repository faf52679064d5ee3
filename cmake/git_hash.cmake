# Writes OUT (the generated git_hash.cpp) from IN with the source tree's
# current commit, run at every build (CMakeLists.txt, target
# blastsph_git_hash), so that log.txt, deck.resolved.toml and checkpoints
# name the commit the binary was built from, not the one the build was
# configured at; "-dirty" when tracked files differ from that commit.
# configure_file leaves OUT untouched when the text is the same, so an
# unchanged tree recompiles nothing. Usage:
#   cmake -DSRC=<source dir> -DIN=<git_hash.cpp.in> -DOUT=<git_hash.cpp> -P git_hash.cmake
execute_process(COMMAND git rev-parse --short HEAD
  WORKING_DIRECTORY ${SRC} RESULT_VARIABLE rc
  OUTPUT_VARIABLE BLASTSPH_GIT_HASH OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT rc EQUAL 0 OR NOT BLASTSPH_GIT_HASH)
  set(BLASTSPH_GIT_HASH "unknown")
else()
  execute_process(COMMAND git diff --quiet HEAD --
    WORKING_DIRECTORY ${SRC} RESULT_VARIABLE dirty ERROR_QUIET)
  if(dirty EQUAL 1)
    string(APPEND BLASTSPH_GIT_HASH "-dirty")
  endif()
endif()
configure_file(${IN} ${OUT} @ONLY)
