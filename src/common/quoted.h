#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace slipstream {

/// Text from an input file as an error message may show it: printable ASCII kept, every other
/// byte (a newline, a tab, a byte of UTF-8 or of a binary file) written as \xNN, and cut after
/// `max_chars` with "..." so that a message stays one short line whatever the file holds (the
/// parsers' fuzz targets check both, fuzz/fuzz_invariants.h).
std::string PrintableInput(std::string_view text, std::size_t max_chars = 40);

/// True when `text` has no control character (a byte below 0x20, or 0x7f): what a name or a path
/// read from a file may hold. UTF-8 passes.
bool HasNoControlCharacter(std::string_view text);

/// The rule a string value breaks when HasNoControlCharacter is false, for messages.
inline constexpr const char* kControlCharacterRule =
    "must not contain control characters (a carriage return from a Windows line ending?)";

/// PrintableInput in single quotes: "column 2 is not a number: 'abc'".
std::string QuotedInput(std::string_view text, std::size_t max_chars = 40);

}  // namespace slipstream
