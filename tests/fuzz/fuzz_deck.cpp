/// \file fuzz_deck.cpp
/// libFuzzer target: deck text -> io::Deck (TOML, deck_reader.cpp) -> the
/// validated RunSpec (scene/deck_schema.cpp, material_deck.cpp,
/// gauge_deck.cpp, image_deck.cpp) -> the resolved deck text, without building
/// particles or running. A DeckError (the project's input error, with file,
/// line and key) is the expected answer to a bad deck; anything else that
/// escapes (another exception, a crash, a sanitizer report, a hang) is a
/// finding. Built by tests/fuzz/CMakeLists.txt with clang; run by scripts/test.
#include <cstddef>
#include <cstdint>
#include <string>

#include "blastsph/io/deck_reader.hpp"
#include "blastsph/scene/run_spec.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    blastsph::ParsedDeck parsed = blastsph::parse_run_spec(text, "fuzz.toml", 1.0);
    const std::string resolved = parsed.deck.resolved_text();
    (void)resolved;
  } catch (const blastsph::io::DeckError& e) {
    // a refused deck: the message must name a location
    if (e.file() != "fuzz.toml") __builtin_trap();
  }
  return 0;
}
