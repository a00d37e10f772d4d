#include "common/text_file.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "common/input_error.h"

namespace slipstream {
namespace {

TEST(TextFile, WritesAndReadsBack) {
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("slipstream_text_file_test_" + std::to_string(::getpid()) + ".txt"))
                               .string();
  WriteTextFile(path, "a\nb\n");
  EXPECT_EQ(ReadTextFile(path), "a\nb\n");
  std::filesystem::remove(path);
}

TEST(TextFile, MissingFileNamesThePath) {
  try {
    ReadTextFile("/nonexistent/track.csv");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/track.csv: cannot read: No such file or directory");
  }
}

TEST(TextFile, DirectoryIsAnError) { EXPECT_THROW(ReadTextFile("/tmp"), InputError); }

}  // namespace
}  // namespace slipstream
