#pragma once

#include <cstddef>
#include <cstdint>
#include <exception>
#include <string>
#include <string_view>

#include "common/input_error.h"

namespace slipstream::fuzz {

/// The name every target gives its input in error messages, so that a message can be checked to
/// name its file.
inline constexpr std::string_view kInputName = "fuzz-input";

/// The longest message an input may cause: a message quotes what was wrong (common/quoted.h), not
/// the input; the longest legitimate ones list the keys allowed in a YAML mapping.
inline constexpr std::size_t kMaxErrorLength = 1000;

/// A finding: prints `what` to stderr and aborts, so that libFuzzer (or the replay driver) keeps
/// the input that caused it.
[[noreturn]] void Fail(std::string_view what);

inline void Require(bool condition, std::string_view what) {
  if (!condition) Fail(what);
}

/// The contract of every parser's error (README "Bad input"): one non-empty line, at most
/// kMaxErrorLength characters, that names the input.
void RequireGoodError(const InputError& error);

/// Runs `parse` on the input: it either succeeds (and checks its own invariants) or throws an
/// InputError that keeps the contract above. Any other exception is a finding.
template <class Parse>
void ParseOrReject(Parse&& parse) {
  try {
    parse();
  } catch (const InputError& error) {
    RequireGoodError(error);
  } catch (const std::exception& error) {
    Fail(std::string("an exception other than InputError escaped: ") + error.what());
  }
}

inline std::string_view AsText(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

}  // namespace slipstream::fuzz

/// Every target's entry point, called by libFuzzer or by replay_main.cc.
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);
