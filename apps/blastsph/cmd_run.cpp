#include <iostream>
#include <memory>

#include "blastsph/driver/run_driver.hpp"
#include "commands.hpp"

namespace blastsph::cli {

Action add_run(CLI::App& app) {
  auto opt = std::make_shared<RunOptions>();
  CLI::App* sub = app.add_subcommand("run", "run a deck");
  auto* deck = sub->add_option("deck", opt->deck, "input deck (TOML)");
  auto* out = sub->add_option("-o,--output", opt->out_dir, "output folder (default runs/<case>)");
  sub->add_option("--threads", opt->threads, "OpenMP threads (default: all)")->check(CLI::PositiveNumber);
  auto* scale = sub->add_option("--scale", opt->scale, "particles per unit length times S")->check(CLI::PositiveNumber);
  auto* force = sub->add_flag("--force", opt->force, "overwrite an existing output folder");
  // the deck, its scale and the folder of a restart come from the checkpoint
  sub->add_option("--restart", opt->restart, "continue the run in this folder from its checkpoint.h5 "
                                             "(docs/checkpoint.md)")
      ->excludes(deck)
      ->excludes(out)
      ->excludes(scale)
      ->excludes(force);
  sub->add_flag("-q,--quiet", opt->quiet, "no progress lines");
  return [opt] {
    if (opt->deck.empty() && opt->restart.empty()) {
      std::cerr << "blastsph run: give a deck, or --restart DIR\n";
      return 2;
    }
    return run_deck(*opt);
  };
}

}  // namespace blastsph::cli
