#include "common/quoted.h"

#include <fmt/format.h>

namespace slipstream {

std::string PrintableInput(std::string_view text, std::size_t max_chars) {
  std::string out;
  std::size_t shown = 0;
  for (const char c : text) {
    if (shown == max_chars) {
      out.append("...");
      return out;
    }
    const auto byte = static_cast<unsigned char>(c);
    if (byte >= 0x20 && byte < 0x7f && byte != '\\') {
      out += c;
    } else {
      out += fmt::format("\\x{:02x}", byte);
    }
    ++shown;
  }
  return out;
}

bool HasNoControlCharacter(std::string_view text) {
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte < 0x20 || byte == 0x7f) return false;
  }
  return true;
}

std::string QuotedInput(std::string_view text, std::size_t max_chars) {
  // Appended, not "'" + ... + "'": GCC 12 warns (-Wrestrict, a false positive) on that form.
  std::string quoted(1, '\'');
  quoted.append(PrintableInput(text, max_chars));
  quoted.push_back('\'');
  return quoted;
}

}  // namespace slipstream
