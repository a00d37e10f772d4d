#pragma once

#include <cstdint>
#include <cstdio>
#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "common/enum_names.h"

namespace slipstream {

enum class McapCompression { kNone, kZstd, kLz4 };
inline constexpr EnumNames<McapCompression, 3> kMcapCompressionNames{
    {{McapCompression::kZstd, "zstd"},
     {McapCompression::kLz4, "lz4"},
     {McapCompression::kNone, "none"}}};

/// "none", "zstd", "lz4"; throws InputError naming `field` for anything else.
McapCompression ParseMcapCompression(std::string_view name, std::string_view field);
std::string_view ToString(McapCompression compression);

struct McapWriterOptions {
  /// Chunk records are compressed with this (zstd level 3; lz4 frame format, as the spec's
  /// well-known compressions define them).
  McapCompression compression = McapCompression::kZstd;
  /// A chunk is closed once its uncompressed records reach this many bytes. Foxglove reads a chunk
  /// at a time when seeking; 1 MiB is the size the reference writers default to.
  std::size_t chunk_size = 1u << 20;
  std::string profile = "ros2";
  std::string library = "slipstream";
};

/// Counts for the closing summary, as the Statistics record holds them.
struct McapStatistics {
  std::uint64_t messages = 0;
  std::uint32_t chunks = 0;
  std::uint64_t bytes = 0;  ///< file size once closed
};

/// Writes an MCAP file (https://mcap.dev/spec, version 0) as Foxglove and `ros2 bag` (storage
/// mcap) read it fast: Schema and Channel records inside the chunk open when they are added;
/// messages in compressed chunks, each followed by one Message Index per channel; then Data End
/// with the data section's CRC-32, a summary section (schemas, channels, Statistics, Chunk Indexes,
/// grouped by opcode), Summary Offset records for each group, the Footer with the summary's CRC-32,
/// and the closing magic. Messages must come in non-decreasing log time per channel for the index
/// to be useful; the writer does not reorder.
class McapWriter {
 public:
  /// Creates (truncates) `path`; throws InputError naming it when it cannot be opened.
  McapWriter(const std::string& path, const McapWriterOptions& options = {});
  ~McapWriter();
  McapWriter(const McapWriter&) = delete;
  McapWriter& operator=(const McapWriter&) = delete;

  /// A schema, e.g. ("sensor_msgs/msg/PointCloud2", "ros2msg", definition); ids start at 1.
  std::uint16_t AddSchema(std::string_view name, std::string_view encoding, std::string_view data);
  /// A channel of `schema_id`'s messages, e.g. ("/tf", id, "cdr"); ids start at 0.
  std::uint16_t AddChannel(std::string_view topic, std::uint16_t schema_id,
                           std::string_view message_encoding,
                           const std::map<std::string, std::string>& metadata = {});
  /// One message; times in nanoseconds since the log's epoch (here: the start of the race).
  void Write(std::uint16_t channel_id, std::uint64_t log_time, std::uint64_t publish_time,
             const std::uint8_t* data, std::size_t size);
  void Write(std::uint16_t channel_id, std::uint64_t log_time,
             const std::vector<std::uint8_t>& data) {
    Write(channel_id, log_time, log_time, data.data(), data.size());
  }

  /// Flushes the open chunk and writes the summary and footer. Idempotent; the destructor calls it
  /// (and swallows a write error there, so prefer calling it). Throws InputError on a write error.
  McapStatistics Close();
  bool closed() const { return file_ == nullptr; }
  const std::string& path() const { return path_; }

 private:
  struct Channel {
    std::vector<std::uint8_t> record;  // the serialized Channel record, for the summary
    std::uint32_t sequence = 0;
    std::uint64_t count = 0;
  };
  struct ChunkIndex {
    std::uint64_t start_time, end_time, offset, length, index_length, compressed, uncompressed;
    std::vector<std::pair<std::uint16_t, std::uint64_t>> index_offsets;
  };

  void FlushChunk();
  void WriteFile(const std::vector<std::uint8_t>& bytes);

  std::string path_;
  McapWriterOptions options_;
  std::FILE* file_ = nullptr;
  std::uint64_t offset_ = 0;                        // bytes written to the file so far
  std::uint32_t data_crc_ = 0;                      // running CRC-32 of the data section
  std::vector<std::vector<std::uint8_t>> schemas_;  // serialized Schema records
  std::vector<Channel> channels_;
  // The open chunk: its uncompressed records and, per channel, (log time, offset) of each message.
  std::vector<std::uint8_t> chunk_;
  std::map<std::uint16_t, std::vector<std::pair<std::uint64_t, std::uint64_t>>> chunk_index_;
  std::uint64_t chunk_start_ = 0, chunk_end_ = 0;
  std::vector<ChunkIndex> chunk_indexes_;
  std::uint64_t messages_ = 0, start_time_ = 0, end_time_ = 0;
  std::vector<std::uint8_t> scratch_;
};

}  // namespace slipstream
