#include "io/mcap_writer.h"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <lz4frame.h>
#include <unistd.h>
#include <zlib.h>
#include <zstd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "common/input_error.h"

namespace slipstream {
namespace {

// A minimal independent reader of what the spec defines, enough to check every offset and CRC the
// writer claims. (The npm @mcap/core reader checks the same files in tests/mcap_log_test.mjs.)
struct Reader {
  std::vector<std::uint8_t> bytes;
  template <typename T>
  T At(std::size_t offset) const {
    T v;
    std::memcpy(&v, bytes.data() + offset, sizeof(T));
    return v;
  }
  std::string StringAt(std::size_t offset) const {
    const auto n = At<std::uint32_t>(offset);
    return std::string(bytes.begin() + static_cast<long>(offset) + 4,
                       bytes.begin() + static_cast<long>(offset + 4 + n));
  }
};

std::vector<std::uint8_t> ReadAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::vector<std::uint8_t> Decompress(const std::string& compression, const std::uint8_t* data,
                                     std::size_t size, std::size_t uncompressed) {
  std::vector<std::uint8_t> out(uncompressed);
  if (compression == "zstd") {
    EXPECT_EQ(ZSTD_decompress(out.data(), out.size(), data, size), uncompressed);
  } else if (compression == "lz4") {
    LZ4F_dctx* ctx = nullptr;
    LZ4F_createDecompressionContext(&ctx, LZ4F_VERSION);
    std::size_t out_size = out.size(), in_size = size;
    LZ4F_decompress(ctx, out.data(), &out_size, data, &in_size, nullptr);
    LZ4F_freeDecompressionContext(ctx);
    EXPECT_EQ(out_size, uncompressed);
  } else {
    std::memcpy(out.data(), data, size);
  }
  return out;
}

class McapWriterTest : public ::testing::TestWithParam<McapCompression> {};

TEST_P(McapWriterTest, ChunksIndexesAndSummaryAgreeWithTheBytes) {
  const std::string path = (std::filesystem::temp_directory_path() /
                            fmt::format("slipstream_mcap_writer_test_{}_{}.mcap", ::getpid(),
                                        static_cast<int>(GetParam())))
                               .string();
  McapWriterOptions options;
  options.compression = GetParam();
  options.chunk_size = 4096;  // several chunks
  McapWriter writer(path, options);
  const std::uint16_t schema = writer.AddSchema("std_msgs/msg/String", "ros2msg", "string data\n");
  const std::uint16_t a = writer.AddChannel("/a", schema, "cdr");
  const std::uint16_t b = writer.AddChannel("/b", schema, "cdr", {{"offered_qos_profiles", ""}});
  std::vector<std::uint8_t> payload(300);
  for (int i = 0; i < 100; ++i) {
    payload[0] = static_cast<std::uint8_t>(i);
    writer.Write(i % 3 == 0 ? b : a, 1000u * static_cast<std::uint64_t>(i + 1), payload);
  }
  const McapStatistics stats = writer.Close();
  EXPECT_EQ(stats.messages, 100u);
  EXPECT_GT(stats.chunks, 3u);

  Reader r{ReadAll(path)};
  ASSERT_EQ(r.bytes.size(), stats.bytes);
  const std::uint8_t magic[8] = {0x89, 'M', 'C', 'A', 'P', 0x30, '\r', '\n'};
  ASSERT_EQ(std::memcmp(r.bytes.data(), magic, 8), 0);
  ASSERT_EQ(std::memcmp(r.bytes.data() + r.bytes.size() - 8, magic, 8), 0);
  EXPECT_EQ(r.At<std::uint8_t>(8), 0x01);
  EXPECT_EQ(r.StringAt(17), "ros2");

  // Footer → summary offsets → groups.
  const std::size_t footer = r.bytes.size() - 8 - 29;
  ASSERT_EQ(r.At<std::uint8_t>(footer), 0x02);
  const auto summary_start = r.At<std::uint64_t>(footer + 9);
  const auto summary_offset_start = r.At<std::uint64_t>(footer + 17);
  const auto summary_crc = r.At<std::uint32_t>(footer + 25);
  EXPECT_EQ(summary_crc,
            static_cast<std::uint32_t>(crc32(0, r.bytes.data() + summary_start,
                                             static_cast<uInt>(footer + 25 - summary_start))));
  // Data End just before the summary, with the CRC of everything before it.
  const std::size_t data_end = summary_start - 13;
  ASSERT_EQ(r.At<std::uint8_t>(data_end), 0x0F);
  EXPECT_EQ(r.At<std::uint32_t>(data_end + 9),
            static_cast<std::uint32_t>(crc32(0, r.bytes.data(), static_cast<uInt>(data_end))));

  std::map<std::uint8_t, std::pair<std::uint64_t, std::uint64_t>> groups;
  for (std::size_t at = summary_offset_start; at < footer; at += 9 + 17) {
    ASSERT_EQ(r.At<std::uint8_t>(at), 0x0E);
    groups[r.At<std::uint8_t>(at + 9)] = {r.At<std::uint64_t>(at + 10),
                                          r.At<std::uint64_t>(at + 18)};
  }
  ASSERT_EQ(groups.count(0x03), 1u);
  ASSERT_EQ(groups.count(0x04), 1u);
  ASSERT_EQ(groups.count(0x0B), 1u);
  ASSERT_EQ(groups.count(0x08), 1u);
  EXPECT_EQ(r.At<std::uint8_t>(groups[0x04].first), 0x04);
  const std::size_t stats_at = groups[0x0B].first;
  EXPECT_EQ(r.At<std::uint64_t>(stats_at + 9), 100u);
  EXPECT_EQ(r.At<std::uint32_t>(stats_at + 9 + 8 + 2 + 4 + 4 + 4), stats.chunks);

  // Every chunk index: the chunk is where it says, decompresses to its CRC, and each message index
  // entry points at a Message record of that channel and log time.
  int messages = 0;
  std::uint64_t last_end = 0;
  const auto [index_start, index_length] = groups[0x08];
  for (std::size_t at = index_start; at < index_start + index_length;
       at += 9 + r.At<std::uint64_t>(at + 1)) {
    ASSERT_EQ(r.At<std::uint8_t>(at), 0x08);
    const auto start_time = r.At<std::uint64_t>(at + 9);
    const auto end_time = r.At<std::uint64_t>(at + 17);
    EXPECT_GE(start_time, last_end);
    last_end = end_time;
    const auto chunk = r.At<std::uint64_t>(at + 25);
    ASSERT_EQ(r.At<std::uint8_t>(chunk), 0x06);
    const auto uncompressed = r.At<std::uint64_t>(chunk + 9 + 16);
    const auto crc = r.At<std::uint32_t>(chunk + 9 + 24);
    const std::string compression = r.StringAt(chunk + 9 + 28);
    EXPECT_EQ(compression, ToString(GetParam()));
    const std::size_t records_at = chunk + 9 + 28 + 4 + compression.size();
    const auto compressed = r.At<std::uint64_t>(records_at);
    const std::vector<std::uint8_t> records =
        Decompress(compression, r.bytes.data() + records_at + 8, compressed, uncompressed);
    EXPECT_EQ(crc, static_cast<std::uint32_t>(
                       crc32(0, records.data(), static_cast<uInt>(records.size()))));
    const std::size_t map_at = at + 9 + 32;
    const auto map_length = r.At<std::uint32_t>(map_at);
    for (std::size_t e = map_at + 4; e < map_at + 4 + map_length; e += 10) {
      const auto channel = r.At<std::uint16_t>(e);
      const auto index = r.At<std::uint64_t>(e + 2);
      ASSERT_EQ(r.At<std::uint8_t>(index), 0x07);
      EXPECT_EQ(r.At<std::uint16_t>(index + 9), channel);
      const auto entries = r.At<std::uint32_t>(index + 11);
      for (std::size_t k = index + 15; k < index + 15 + entries; k += 16) {
        const auto time = r.At<std::uint64_t>(k);
        const auto offset = r.At<std::uint64_t>(k + 8);
        ASSERT_LT(offset, records.size());
        EXPECT_EQ(records[offset], 0x05);
        std::uint16_t message_channel;
        std::uint64_t message_time;
        std::memcpy(&message_channel, records.data() + offset + 9, 2);
        std::memcpy(&message_time, records.data() + offset + 15, 8);
        EXPECT_EQ(message_channel, channel);
        EXPECT_EQ(message_time, time);
        EXPECT_GE(time, start_time);
        EXPECT_LE(time, end_time);
        ++messages;
      }
    }
  }
  EXPECT_EQ(messages, 100);
  std::filesystem::remove(path);
}

INSTANTIATE_TEST_SUITE_P(Compressions, McapWriterTest,
                         ::testing::Values(McapCompression::kZstd, McapCompression::kLz4,
                                           McapCompression::kNone));

TEST(McapWriter, AnEmptyLogIsStillAValidFile) {
  const std::string path = (std::filesystem::temp_directory_path() /
                            fmt::format("slipstream_mcap_empty_{}.mcap", ::getpid()))
                               .string();
  { McapWriter writer(path); }  // the destructor closes it
  const std::vector<std::uint8_t> bytes = ReadAll(path);
  ASSERT_GT(bytes.size(), 16u);
  EXPECT_EQ(bytes[bytes.size() - 8 - 29], 0x02);
  std::filesystem::remove(path);
}

TEST(McapWriter, AnUnwritablePathIsAnInputErrorNamingIt) {
  try {
    McapWriter writer("/nonexistent-dir/x.mcap");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-dir/x.mcap"), std::string::npos);
  }
}

TEST(McapWriter, CompressionNames) {
  EXPECT_EQ(ParseMcapCompression("lz4", "--log-compression"), McapCompression::kLz4);
  EXPECT_THROW(ParseMcapCompression("gzip", "--log-compression"), InputError);
}

}  // namespace
}  // namespace slipstream
