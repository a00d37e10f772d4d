#include "fuzz_invariants.h"

#include <cstdio>
#include <cstdlib>
#include <string>

namespace slipstream::fuzz {

void Fail(std::string_view what) {
  std::fprintf(stderr, "fuzz invariant broken: %.*s\n", static_cast<int>(what.size()), what.data());
  std::abort();
}

void RequireGoodError(const InputError& error) {
  const std::string_view message = error.what();
  Require(!message.empty(), "an InputError has an empty message");
  Require(message.find('\n') == std::string_view::npos,
          std::string("an InputError's message is not one line: ") + std::string(message));
  Require(message.size() <= kMaxErrorLength,
          std::string("an InputError's message is longer than 1000 characters: ") +
              std::string(message.substr(0, 200)) + "...");
  Require(message.find(kInputName) != std::string_view::npos,
          std::string("an InputError's message does not name the input: ") + std::string(message));
}

}  // namespace slipstream::fuzz
