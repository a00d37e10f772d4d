#pragma once

#include <string>
#include <string_view>

namespace slipstream {

/// 64-bit FNV-1a of `text` as 16 hex digits: stable across builds and machines (std::hash is not),
/// for the keys of the sweep's rows and of the caches.
std::string StableHash(std::string_view text);

}  // namespace slipstream
