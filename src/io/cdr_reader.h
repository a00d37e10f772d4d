#pragma once

#include <fmt/format.h>

#include <bit>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>

#include "common/input_error.h"

namespace slipstream {

/// Reads what CdrWriter writes (XCDR1 little endian behind its 4-byte encapsulation header),
/// checking every length against the bytes there are: a short or corrupt message from another
/// process is an InputError naming `what` and the byte offset, never a read past the end.
class CdrReader {
 public:
  CdrReader(const std::uint8_t* data, std::size_t size, std::string_view what)
      : data_(data), size_(size), what_(what) {
    if (size_ < kHeader || data_[0] != 0x00 || data_[1] != 0x01) {
      throw InputError(
          fmt::format("{}: not little-endian plain CDR (encapsulation {})", what_,
                      size_ < 2 ? "missing" : fmt::format("{:02x}{:02x}", data_[0], data_[1])));
    }
    at_ = kHeader;
  }

  bool Bool() { return Uint8() != 0; }
  std::uint8_t Uint8() { return Get<std::uint8_t>(); }
  std::uint16_t Uint16() { return Get<std::uint16_t>(); }
  std::int32_t Int32() { return Get<std::int32_t>(); }
  std::uint32_t Uint32() { return Get<std::uint32_t>(); }
  float Float32() { return Get<float>(); }
  double Float64() { return Get<double>(); }
  std::string String() {
    const std::uint32_t n = Uint32();
    if (n == 0) throw Error("a string without its NUL");
    const std::uint8_t* bytes = Take(n);
    return std::string(reinterpret_cast<const char*>(bytes), n - 1);
  }
  /// A sequence's element count, checked against the bytes left at `min_element_size` each.
  std::size_t SequenceLength(std::size_t min_element_size) {
    const std::uint32_t n = Uint32();
    if (min_element_size > 0 && n > (size_ - at_) / min_element_size) {
      throw Error(fmt::format("a sequence of {} elements", n));
    }
    return n;
  }
  /// n raw bytes (a uint8[] sequence's elements); valid while the message is.
  const std::uint8_t* Take(std::size_t n) {
    if (n > size_ - at_) throw Error(fmt::format("{} bytes", n));
    const std::uint8_t* p = data_ + at_;
    at_ += n;
    return p;
  }
  std::size_t offset() const { return at_ - kHeader; }

 private:
  static constexpr std::size_t kHeader = 4;

  InputError Error(const std::string& reading) const {
    return InputError(
        fmt::format("{}: message ends at byte {} of {} reading {}", what_, at_, size_, reading));
  }

  template <typename T>
  T Get() {
    static_assert(std::endian::native == std::endian::little, "CDR reader assumes little endian");
    const std::size_t pad = (sizeof(T) - (at_ - kHeader) % sizeof(T)) % sizeof(T);
    if (pad + sizeof(T) > size_ - at_) throw Error(fmt::format("a {}-byte field", sizeof(T)));
    at_ += pad;
    T v;
    std::memcpy(&v, data_ + at_, sizeof(T));
    at_ += sizeof(T);
    return v;
  }

  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t at_ = 0;
  std::string_view what_;
};

}  // namespace slipstream
