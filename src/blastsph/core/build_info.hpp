#pragma once
/// \file build_info.hpp
/// The git commit the binary was configured from (printed by `blastsph
/// version`, log.txt and checkpoints). Defined in a source file that CMake
/// generates (cmake/git_hash.cpp.in), not as a compile definition: a
/// definition changes every target's flags, and the whole library was
/// recompiled after each commit.
namespace blastsph {
const char* git_hash();
}  // namespace blastsph
