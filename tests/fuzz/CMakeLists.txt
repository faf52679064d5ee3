# libFuzzer target for the deck reader and validator (tests/fuzz/fuzz_deck.cpp).
# Its own project, built with clang (the main build uses g++):
#   cmake -S tests/fuzz -B build-fuzz -DCMAKE_CXX_COMPILER=clang++
#   cmake --build build-fuzz -j2
#   build-fuzz/fuzz_deck -max_total_time=60 tests/fuzz/corpus
# scripts/test does this after its sanitizer stage (README.md, "Tests").
cmake_minimum_required(VERSION 3.22)
project(blastsph_fuzz LANGUAGES CXX)
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "tests/fuzz needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
find_package(tomlplusplus REQUIRED)
find_package(fmt REQUIRED)

get_filename_component(ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)
set(S ${ROOT}/src/blastsph)
# what parses a deck text into a validated RunSpec, and what that needs
# (material library, EOS constants, burn parameters)
file(GLOB EOS_SOURCES ${S}/materials/eos/*.cpp)
add_executable(fuzz_deck fuzz_deck.cpp
  ${S}/io/deck_reader.cpp ${S}/io/json.cpp
  ${S}/scene/deck_schema.cpp ${S}/scene/material_deck.cpp ${S}/scene/gauge_deck.cpp ${S}/scene/image_deck.cpp
  ${S}/materials/library.cpp ${S}/materials/explosives.cpp ${EOS_SOURCES}
  ${S}/materials/burn/programmed_burn.cpp ${S}/materials/burn/detonation_sources.cpp
  ${S}/theory/cj.cpp)
target_include_directories(fuzz_deck PRIVATE ${ROOT}/src)
target_compile_definitions(fuzz_deck PRIVATE BLASTSPH_VERSION="fuzz")
target_compile_options(fuzz_deck PRIVATE -O1 -g -fno-omit-frame-pointer
  -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all)
target_link_options(fuzz_deck PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_libraries(fuzz_deck PRIVATE tomlplusplus::tomlplusplus fmt::fmt)
