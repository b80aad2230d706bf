// FileCursor: little-endian reads that fail with the file, the field's offset and the field.
#include "offline/capture/file_cursor.h"

#include <gtest/gtest.h>

#include "capture_test_files.h"

namespace lfm {
namespace {

namespace fs = std::filesystem;

fs::path writeFile(const std::string& bytes) {
  const fs::path path = testing_files::freshTempFolder() / "data.bin";
  testing_files::writeTextFile(path, bytes);
  return path;
}

TEST(FileCursor, ReadsLittleEndianFieldsNamesAndSkips) {
  const std::string bytes = std::string("\x01\x02\x03\x04", 4) + std::string("\x08\x07\x06\x05\x04\x03\x02\x01", 8) +
                            "name" + '\0' + "xyz" + std::string("\x2a\0\0\0", 4);
  Result<FileCursor> opened = FileCursor::open(writeFile(bytes).string(), "a test file");
  ASSERT_TRUE(opened.isOk()) << opened.status().toString();
  FileCursor& in = opened.value();
  EXPECT_EQ(in.remaining(), bytes.size());
  uint32_t u32 = 0;
  uint64_t u64 = 0;
  std::string name;
  ASSERT_TRUE(in.readU32("a", &u32).isOk());
  EXPECT_EQ(u32, 0x04030201u);
  ASSERT_TRUE(in.readU64("b", &u64).isOk());
  EXPECT_EQ(u64, 0x0102030405060708u);
  ASSERT_TRUE(in.readNulTerminated("name", &name).isOk());
  EXPECT_EQ(name, "name");
  ASSERT_TRUE(in.skip("padding", 3).isOk());
  ASSERT_TRUE(in.readU32("c", &u32).isOk());
  EXPECT_EQ(u32, 42u);
  EXPECT_EQ(in.remaining(), 0u);
}

TEST(FileCursor, EveryFailureNamesFileOffsetAndField) {
  const fs::path path = writeFile(std::string("\x01\x02\x03\x04\x05x", 6));
  Result<FileCursor> opened = FileCursor::open(path.string(), "a test file");
  ASSERT_TRUE(opened.isOk());
  FileCursor& in = opened.value();
  uint32_t u32 = 0;
  uint64_t u64 = 0;
  ASSERT_TRUE(in.readU32("first", &u32).isOk());
  Status short_read = in.readU64("second", &u64);
  EXPECT_EQ(short_read.message(),
            path.string() + " at offset 4: second: needs 8 bytes, only 2 left in " + path.string());
  EXPECT_EQ(in.offset(), 4u) << "a failed read consumes nothing";
  EXPECT_EQ(in.skip("gap", 3).message(),
            path.string() + " at offset 4: gap: needs 3 bytes, only 2 left in " + path.string());
  std::string name;
  EXPECT_EQ(in.readNulTerminated("name", &name).message(),
            path.string() + " at offset 4: name: no terminating NUL byte before the end of the file");
  EXPECT_EQ(FileCursor::open(path.parent_path().string(), "a test file").status().message(),
            path.parent_path().string() + " is a folder, not a test file");
  Result<FileCursor> missing = FileCursor::open((path.parent_path() / "absent").string(), "a test file");
  EXPECT_EQ(missing.status().code(), StatusCode::IoError);
  EXPECT_NE(missing.status().message().find("absent: cannot open: "), std::string::npos);
}

}  // namespace
}  // namespace lfm
