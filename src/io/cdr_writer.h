#pragma once

#include <bit>
#include <cstdint>
#include <cstring>
#include <string_view>
#include <vector>

namespace slipstream {

/// Serializes a ROS 2 message the way rmw implementations put it on the wire and rosbag2 stores it:
/// OMG CDR (XCDR1, "PLAIN_CDR"), little endian, behind the 4-byte encapsulation header
/// {0x00, 0x01, 0x00, 0x00}. Every primitive is aligned to its own size, counted from the end of
/// that header (so a float64 after a uint8 skips 7 bytes). Strings are a uint32 length that counts
/// the terminating NUL, the bytes and the NUL; sequences are a uint32 element count and the
/// elements; fixed arrays are the elements alone. Fields are written in the order of the .msg
/// definition.
class CdrWriter {
 public:
  CdrWriter() { Reset(); }

  /// Starts a new message, keeping the buffer's capacity.
  void Reset() { buffer_.assign({0x00, 0x01, 0x00, 0x00}); }

  void Bool(bool v) { Uint8(v ? 1 : 0); }
  void Uint8(std::uint8_t v) { Put(v); }
  void Uint16(std::uint16_t v) { Put(v); }
  void Int32(std::int32_t v) { Put(v); }
  void Uint32(std::uint32_t v) { Put(v); }
  void Float32(float v) { Put(v); }
  void Float64(double v) { Put(v); }
  void String(std::string_view s) {
    Uint32(static_cast<std::uint32_t>(s.size() + 1));
    buffer_.insert(buffer_.end(), s.begin(), s.end());
    buffer_.push_back(0);
  }
  /// The element count of a sequence (T[]); the caller writes the elements next.
  void SequenceLength(std::size_t n) { Uint32(static_cast<std::uint32_t>(n)); }
  /// A uint8[] sequence in one copy (PointCloud2.data).
  void Bytes(const std::uint8_t* data, std::size_t n) {
    SequenceLength(n);
    buffer_.insert(buffer_.end(), data, data + n);
  }

  const std::vector<std::uint8_t>& buffer() const { return buffer_; }

 private:
  static constexpr std::size_t kHeader = 4;

  template <typename T>
  void Put(T v) {
    static_assert(std::endian::native == std::endian::little, "CDR writer assumes little endian");
    const std::size_t offset = buffer_.size() - kHeader;
    const std::size_t pad = (sizeof(T) - offset % sizeof(T)) % sizeof(T);
    buffer_.insert(buffer_.end(), pad, 0);
    std::uint8_t bytes[sizeof(T)];
    std::memcpy(bytes, &v, sizeof(T));
    buffer_.insert(buffer_.end(), bytes, bytes + sizeof(T));
  }

  std::vector<std::uint8_t> buffer_;
};

}  // namespace slipstream
