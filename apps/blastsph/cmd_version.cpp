#include <iostream>

#include "blastsph/core/build_info.hpp"
#include "commands.hpp"

namespace blastsph::cli {

Action add_version(CLI::App& app) {
  app.add_subcommand("version", "print the version and build");
  return [] {
    std::cout << "blastsph " << BLASTSPH_VERSION << " (git " << git_hash() << ")\n";
    return 0;
  };
}

}  // namespace blastsph::cli
