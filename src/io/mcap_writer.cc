#include "io/mcap_writer.h"

#include <fmt/format.h>
#include <lz4frame.h>
#include <zlib.h>
#include <zstd.h>

#include <cerrno>
#include <cstring>

#include "common/input_error.h"

namespace slipstream {
namespace {

// Record opcodes (spec, "Records").
constexpr std::uint8_t kHeader = 0x01, kFooter = 0x02, kSchema = 0x03, kChannel = 0x04,
                       kMessage = 0x05, kChunk = 0x06, kMessageIndex = 0x07, kChunkIndex = 0x08,
                       kStatistics = 0x0B, kSummaryOffset = 0x0E, kDataEnd = 0x0F;
constexpr std::uint8_t kMagic[8] = {0x89, 'M', 'C', 'A', 'P', 0x30, '\r', '\n'};

// Little-endian serialization into a byte vector (spec, "Serialization").
class Bytes {
 public:
  explicit Bytes(std::vector<std::uint8_t>& out) : out_(&out) {}
  template <typename T>
  void Put(T v) {
    static_assert(std::endian::native == std::endian::little);
    std::uint8_t bytes[sizeof(T)];
    std::memcpy(bytes, &v, sizeof(T));
    out_->insert(out_->end(), bytes, bytes + sizeof(T));
  }
  void Raw(const void* data, std::size_t size) {
    const auto* p = static_cast<const std::uint8_t*>(data);
    out_->insert(out_->end(), p, p + size);
  }
  void String(std::string_view s) {
    Put(static_cast<std::uint32_t>(s.size()));
    Raw(s.data(), s.size());
  }
  // Opens a record: opcode and a length to patch when it closes.
  std::size_t Begin(std::uint8_t opcode) {
    Put(opcode);
    const std::size_t at = out_->size();
    Put(std::uint64_t{0});
    return at;
  }
  void End(std::size_t at) {
    const std::uint64_t length = out_->size() - at - 8;
    std::memcpy(out_->data() + at, &length, 8);
  }
  // A uint32 byte-length prefix to patch (maps and arrays).
  std::size_t BeginPrefixed() {
    const std::size_t at = out_->size();
    Put(std::uint32_t{0});
    return at;
  }
  void EndPrefixed(std::size_t at) {
    const auto length = static_cast<std::uint32_t>(out_->size() - at - 4);
    std::memcpy(out_->data() + at, &length, 4);
  }

 private:
  std::vector<std::uint8_t>* out_;
};

std::uint32_t Crc32(std::uint32_t crc, const std::uint8_t* data, std::size_t size) {
  // zlib's crc32 is the CRC-32 (ISO-HDLC) the spec names; it takes at most uInt bytes at a time.
  while (size > 0) {
    const auto n = static_cast<uInt>(std::min<std::size_t>(size, 1u << 30));
    crc = static_cast<std::uint32_t>(::crc32(crc, data, n));
    data += n;
    size -= n;
  }
  return crc;
}

}  // namespace

McapCompression ParseMcapCompression(std::string_view name, std::string_view field) {
  if (const auto c = ValueOf(kMcapCompressionNames, name)) return *c;
  throw InputError(
      fmt::format("{} '{}': expected {}", field, name, ListNames(kMcapCompressionNames)));
}

std::string_view ToString(McapCompression compression) {
  switch (compression) {
    case McapCompression::kZstd:
      return "zstd";
    case McapCompression::kLz4:
      return "lz4";
    case McapCompression::kNone:
      break;
  }
  return "";
}

McapWriter::McapWriter(const std::string& path, const McapWriterOptions& options)
    : path_(path), options_(options) {
  file_ = std::fopen(path.c_str(), "wb");
  if (file_ == nullptr) {
    throw InputError(fmt::format("{}: cannot write: {}", path, std::strerror(errno)));
  }
  std::vector<std::uint8_t> out(kMagic, kMagic + 8);
  Bytes b(out);
  const std::size_t header = b.Begin(kHeader);
  b.String(options_.profile);
  b.String(options_.library);
  b.End(header);
  WriteFile(out);
}

McapWriter::~McapWriter() {
  try {
    Close();
  } catch (const std::exception&) {
    // Destructors must not throw; a caller that cares calls Close() itself.
  }
}

std::uint16_t McapWriter::AddSchema(std::string_view name, std::string_view encoding,
                                    std::string_view data) {
  const auto id = static_cast<std::uint16_t>(schemas_.size() + 1);
  std::vector<std::uint8_t> record;
  Bytes b(record);
  const std::size_t at = b.Begin(kSchema);
  b.Put(id);
  b.String(name);
  b.String(encoding);
  b.Put(static_cast<std::uint32_t>(data.size()));
  b.Raw(data.data(), data.size());
  b.End(at);
  chunk_.insert(chunk_.end(), record.begin(), record.end());
  schemas_.push_back(std::move(record));
  return id;
}

std::uint16_t McapWriter::AddChannel(std::string_view topic, std::uint16_t schema_id,
                                     std::string_view message_encoding,
                                     const std::map<std::string, std::string>& metadata) {
  const auto id = static_cast<std::uint16_t>(channels_.size());
  Channel channel;
  Bytes b(channel.record);
  const std::size_t at = b.Begin(kChannel);
  b.Put(id);
  b.Put(schema_id);
  b.String(topic);
  b.String(message_encoding);
  const std::size_t map = b.BeginPrefixed();
  for (const auto& [key, value] : metadata) {
    b.String(key);
    b.String(value);
  }
  b.EndPrefixed(map);
  b.End(at);
  chunk_.insert(chunk_.end(), channel.record.begin(), channel.record.end());
  channels_.push_back(std::move(channel));
  return id;
}

void McapWriter::Write(std::uint16_t channel_id, std::uint64_t log_time, std::uint64_t publish_time,
                       const std::uint8_t* data, std::size_t size) {
  if (file_ == nullptr) throw std::logic_error("McapWriter::Write after Close");
  if (channel_id >= channels_.size()) throw std::logic_error("McapWriter::Write: unknown channel");
  Channel& channel = channels_[channel_id];
  if (chunk_index_.empty()) {
    chunk_start_ = log_time;
    chunk_end_ = log_time;
  }
  chunk_start_ = std::min(chunk_start_, log_time);
  chunk_end_ = std::max(chunk_end_, log_time);
  chunk_index_[channel_id].emplace_back(log_time, chunk_.size());
  Bytes b(chunk_);
  b.Put(kMessage);
  b.Put(static_cast<std::uint64_t>(2 + 4 + 8 + 8 + size));
  b.Put(channel_id);
  b.Put(channel.sequence++);
  b.Put(log_time);
  b.Put(publish_time);
  b.Raw(data, size);
  start_time_ = messages_ == 0 ? log_time : std::min(start_time_, log_time);
  end_time_ = messages_ == 0 ? log_time : std::max(end_time_, log_time);
  ++messages_;
  ++channel.count;
  if (chunk_.size() >= options_.chunk_size) FlushChunk();
}

void McapWriter::FlushChunk() {
  if (chunk_.empty()) return;
  const char* compression = ToString(options_.compression).data();
  const std::uint8_t* records = chunk_.data();
  std::size_t records_size = chunk_.size();
  if (options_.compression == McapCompression::kZstd) {
    scratch_.resize(ZSTD_compressBound(chunk_.size()));
    const std::size_t n =
        ZSTD_compress(scratch_.data(), scratch_.size(), chunk_.data(), chunk_.size(), 3);
    if (ZSTD_isError(n)) throw InputError(fmt::format("{}: zstd: {}", path_, ZSTD_getErrorName(n)));
    records = scratch_.data();
    records_size = n;
  } else if (options_.compression == McapCompression::kLz4) {
    scratch_.resize(LZ4F_compressFrameBound(chunk_.size(), nullptr));
    const std::size_t n =
        LZ4F_compressFrame(scratch_.data(), scratch_.size(), chunk_.data(), chunk_.size(), nullptr);
    if (LZ4F_isError(n)) throw InputError(fmt::format("{}: lz4: {}", path_, LZ4F_getErrorName(n)));
    records = scratch_.data();
    records_size = n;
  }
  const bool has_messages = !chunk_index_.empty();
  ChunkIndex index{};
  index.start_time = has_messages ? chunk_start_ : 0;
  index.end_time = has_messages ? chunk_end_ : 0;
  index.offset = offset_;
  index.compressed = records_size;
  index.uncompressed = chunk_.size();

  std::vector<std::uint8_t> out;
  Bytes b(out);
  const std::size_t at = b.Begin(kChunk);
  b.Put(index.start_time);
  b.Put(index.end_time);
  b.Put(static_cast<std::uint64_t>(chunk_.size()));
  b.Put(Crc32(0, chunk_.data(), chunk_.size()));
  b.String(compression);
  b.Put(static_cast<std::uint64_t>(records_size));
  b.Raw(records, records_size);
  b.End(at);
  index.length = out.size();
  for (const auto& [channel, entries] : chunk_index_) {
    index.index_offsets.emplace_back(channel, offset_ + out.size());
    const std::size_t record = b.Begin(kMessageIndex);
    b.Put(channel);
    b.Put(static_cast<std::uint32_t>(entries.size() * 16));
    for (const auto& [time, offset] : entries) {
      b.Put(time);
      b.Put(offset);
    }
    b.End(record);
  }
  index.index_length = out.size() - index.length;
  WriteFile(out);
  chunk_indexes_.push_back(std::move(index));
  chunk_.clear();
  chunk_index_.clear();
}

void McapWriter::WriteFile(const std::vector<std::uint8_t>& bytes) {
  if (std::fwrite(bytes.data(), 1, bytes.size(), file_) != bytes.size()) {
    throw InputError(fmt::format("{}: write failed: {}", path_, std::strerror(errno)));
  }
  data_crc_ = Crc32(data_crc_, bytes.data(), bytes.size());
  offset_ += bytes.size();
}

McapStatistics McapWriter::Close() {
  McapStatistics stats;
  stats.messages = messages_;
  if (file_ == nullptr) {
    stats.chunks = static_cast<std::uint32_t>(chunk_indexes_.size());
    stats.bytes = offset_;
    return stats;
  }
  FlushChunk();
  std::vector<std::uint8_t> out;
  Bytes b(out);
  const std::size_t end = b.Begin(kDataEnd);
  b.Put(data_crc_);
  b.End(end);
  WriteFile(out);

  // The summary: one group per opcode, each remembered for its Summary Offset record.
  const std::uint64_t summary_start = offset_;
  std::vector<std::uint8_t> summary;
  Bytes s(summary);
  std::vector<std::tuple<std::uint8_t, std::uint64_t, std::uint64_t>> groups;
  auto group = [&](std::uint8_t opcode, auto&& write) {
    const std::size_t begin = summary.size();
    write();
    if (summary.size() > begin) {
      groups.emplace_back(opcode, summary_start + begin, summary.size() - begin);
    }
  };
  group(kSchema, [&] {
    for (const auto& r : schemas_) s.Raw(r.data(), r.size());
  });
  group(kChannel, [&] {
    for (const auto& c : channels_) s.Raw(c.record.data(), c.record.size());
  });
  group(kStatistics, [&] {
    const std::size_t at = s.Begin(kStatistics);
    s.Put(messages_);
    s.Put(static_cast<std::uint16_t>(schemas_.size()));
    s.Put(static_cast<std::uint32_t>(channels_.size()));
    s.Put(std::uint32_t{0});  // attachments
    s.Put(std::uint32_t{0});  // metadata
    s.Put(static_cast<std::uint32_t>(chunk_indexes_.size()));
    s.Put(messages_ ? start_time_ : 0);
    s.Put(messages_ ? end_time_ : 0);
    const std::size_t map = s.BeginPrefixed();
    for (std::size_t i = 0; i < channels_.size(); ++i) {
      s.Put(static_cast<std::uint16_t>(i));
      s.Put(channels_[i].count);
    }
    s.EndPrefixed(map);
    s.End(at);
  });
  group(kChunkIndex, [&] {
    for (const ChunkIndex& c : chunk_indexes_) {
      const std::size_t at = s.Begin(kChunkIndex);
      s.Put(c.start_time);
      s.Put(c.end_time);
      s.Put(c.offset);
      s.Put(c.length);
      const std::size_t map = s.BeginPrefixed();
      for (const auto& [channel, offset] : c.index_offsets) {
        s.Put(channel);
        s.Put(offset);
      }
      s.EndPrefixed(map);
      s.Put(c.index_length);
      s.String(ToString(options_.compression));
      s.Put(c.compressed);
      s.Put(c.uncompressed);
      s.End(at);
    }
  });
  const std::uint64_t summary_offset_start = summary_start + summary.size();
  for (const auto& [opcode, start, length] : groups) {
    const std::size_t at = s.Begin(kSummaryOffset);
    s.Put(opcode);
    s.Put(start);
    s.Put(length);
    s.End(at);
  }
  // The footer's CRC covers the summary and summary offsets and the footer up to the CRC field.
  s.Put(kFooter);
  s.Put(std::uint64_t{8 + 8 + 4});
  s.Put(summary_start);
  s.Put(summary_offset_start);
  s.Put(Crc32(0, summary.data(), summary.size()));
  s.Raw(kMagic, 8);
  WriteFile(summary);
  std::FILE* file = file_;
  file_ = nullptr;
  if (std::fclose(file) != 0) {
    throw InputError(fmt::format("{}: close failed: {}", path_, std::strerror(errno)));
  }
  stats.chunks = static_cast<std::uint32_t>(chunk_indexes_.size());
  stats.bytes = offset_;
  return stats;
}

}  // namespace slipstream
