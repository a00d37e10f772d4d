#pragma once

#include <string>

#include "fuzz_invariants.h"

namespace slipstream::fuzz {

/// A file a parser accepted, written back by its formatter, must parse again (under another name)
/// and format to the same text: what `--print-config` and `scenario generate` write is read back
/// bit for bit. `format_parsed(text, name)` parses `text` and formats the result.
template <class FormatParsed>
void RequireRoundTrip(const std::string& formatted, FormatParsed&& format_parsed,
                      std::string_view what) {
  std::string again;
  try {
    again = format_parsed(formatted, "round-trip");
  } catch (const std::exception& error) {
    Fail(std::string(what) + " written back does not parse: " + error.what() + "\n" + formatted);
  }
  Require(again == formatted,
          std::string(what) + " does not round-trip:\n" + formatted + "\n---\n" + again);
}

}  // namespace slipstream::fuzz
