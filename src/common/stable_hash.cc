#include "common/stable_hash.h"

#include <fmt/format.h>

#include <cstdint>

namespace slipstream {

std::string StableHash(std::string_view text) {
  std::uint64_t h = 14695981039346656037ull;  // FNV-1a offset basis and prime (64 bit)
  for (const unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return fmt::format("{:016x}", h);
}

}  // namespace slipstream
