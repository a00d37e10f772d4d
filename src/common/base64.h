#pragma once

#include <cstddef>
#include <string>

namespace slipstream {

/// RFC 4648 base64 (with padding) of `size` bytes at `data`: how the race report carries packed
/// binary (its scan points as little-endian int16 triplets, a third of the size of JSON text).
std::string Base64(const void* data, std::size_t size);

}  // namespace slipstream
