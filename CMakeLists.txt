cmake_minimum_required(VERSION 3.22)
project(blastsph VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
add_compile_options(-Wall -Wextra)

# Off by default so that packages run on any x86-64; scripts/bench turns it on
# (docs/performance.md: the pair loop's gain from AVX-512/FMA code)
option(BLASTSPH_NATIVE "compile for the building machine's CPU (-march=native)" OFF)
if(BLASTSPH_NATIVE)
  add_compile_options(-march=native)
endif()
# AddressSanitizer + UndefinedBehaviorSanitizer (scripts/test's sanitizer stage
# builds build-asan with -DCMAKE_BUILD_TYPE=Debug -DBLASTSPH_SANITIZE=ON)
option(BLASTSPH_SANITIZE "build with -fsanitize=address,undefined" OFF)
if(BLASTSPH_SANITIZE)
  add_compile_options(-O1 -g1 -fno-omit-frame-pointer -fsanitize=address,undefined -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(OpenMP REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark QUIET)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(OpenTURNS REQUIRED)  # target OT: samplers and Kriging of src/blastsph/study
find_package(nlohmann_json 3 REQUIRED)  # JSON writing and reading (io/json, analysis/json_reader)
find_package(PNG REQUIRED)  # PNG target maps of `blastsph study match` (study/match.cpp)

file(GLOB_RECURSE BLASTSPH_LIB_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/blastsph/*.cpp)
list(FILTER BLASTSPH_LIB_SOURCES EXCLUDE REGEX "/src/blastsph/study/")
add_library(blastsph_lib STATIC ${BLASTSPH_LIB_SOURCES})
target_include_directories(blastsph_lib PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_compile_definitions(blastsph_lib PUBLIC BLASTSPH_VERSION="${PROJECT_VERSION}")
# the git hash in a generated source (core/build_info.hpp), written at every
# build by cmake/git_hash.cmake (only when it changed), so that a new commit
# recompiles that one file, not every object of the library, and a binary
# never names a commit older than the one it was built from
set(BLASTSPH_GIT_HASH_ARGS -DSRC=${CMAKE_SOURCE_DIR} -DIN=${CMAKE_SOURCE_DIR}/cmake/git_hash.cpp.in
    -DOUT=${CMAKE_BINARY_DIR}/generated/git_hash.cpp)
execute_process(COMMAND ${CMAKE_COMMAND} ${BLASTSPH_GIT_HASH_ARGS} -P ${CMAKE_SOURCE_DIR}/cmake/git_hash.cmake)
add_custom_target(blastsph_git_hash
  COMMAND ${CMAKE_COMMAND} ${BLASTSPH_GIT_HASH_ARGS} -P ${CMAKE_SOURCE_DIR}/cmake/git_hash.cmake
  BYPRODUCTS ${CMAKE_BINARY_DIR}/generated/git_hash.cpp
  COMMENT "git hash for log.txt" VERBATIM)
target_sources(blastsph_lib PRIVATE ${CMAKE_BINARY_DIR}/generated/git_hash.cpp)
add_dependencies(blastsph_lib blastsph_git_hash)
target_link_libraries(blastsph_lib PUBLIC OpenMP::OpenMP_CXX tomlplusplus::tomlplusplus fmt::fmt nlohmann_json::nlohmann_json)
# HDF5 checkpoints (docs/checkpoint.md): only io/checkpoint.cpp sees the C API headers
enable_language(C)  # FindHDF5 probes its C component with the C compiler
find_package(HDF5 REQUIRED COMPONENTS C)
set_source_files_properties(${CMAKE_SOURCE_DIR}/src/blastsph/io/checkpoint.cpp
  PROPERTIES INCLUDE_DIRECTORIES "${HDF5_C_INCLUDE_DIRS};${HDF5_INCLUDE_DIRS}")
target_link_libraries(blastsph_lib PRIVATE ${HDF5_C_LIBRARIES})
# MPI domain decomposition (docs/parallel.md): only parallel/comm.cpp includes
# <mpi.h>; without Open MPI the build is serial and every run is one rank
find_package(MPI COMPONENTS CXX)
if(MPI_CXX_FOUND)
  set_property(SOURCE ${CMAKE_SOURCE_DIR}/src/blastsph/parallel/comm.cpp APPEND PROPERTY
    COMPILE_DEFINITIONS BLASTSPH_HAVE_MPI=1)
  target_link_libraries(blastsph_lib PRIVATE MPI::MPI_CXX)
else()
  message(STATUS "blastsph: MPI not found, building the serial code only")
endif()

# parametric studies (src/blastsph/study, docs/study.md): samplers, design
# runner, metamodels; its own library so that only it sees Eigen and OpenTURNS
# (whose headers are included by its *_ot.cpp files only)
file(GLOB BLASTSPH_STUDY_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/blastsph/study/*.cpp)
add_library(blastsph_study STATIC ${BLASTSPH_STUDY_SOURCES})
target_link_libraries(blastsph_study PUBLIC blastsph_lib PRIVATE OT Eigen3::Eigen PNG::PNG)

file(GLOB BLASTSPH_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/apps/blastsph/*.cpp)
add_executable(blastsph ${BLASTSPH_APP_SOURCES})
target_link_libraries(blastsph PRIVATE blastsph_study blastsph_lib CLI11::CLI11)

# the plotting helpers beside the executable (build/tools/*.py), found through
# /proc/self/exe like the installed share/blastsph/tools (io/plot.cpp)
file(GLOB BLASTSPH_TOOLS CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tools/*.py)
foreach(t ${BLASTSPH_TOOLS})
  get_filename_component(n ${t} NAME)
  configure_file(${t} ${CMAKE_BINARY_DIR}/tools/${n} COPYONLY)
endforeach()

include(GNUInstallDirs)
install(TARGETS blastsph RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${BLASTSPH_TOOLS} DESTINATION ${CMAKE_INSTALL_DATADIR}/blastsph/tools)
install(DIRECTORY ${CMAKE_SOURCE_DIR}/cases/ DESTINATION ${CMAKE_INSTALL_DATADIR}/blastsph/cases
  USE_SOURCE_PERMISSIONS)

enable_testing()
add_subdirectory(tests)
if(benchmark_FOUND)
  add_subdirectory(bench)
endif()
