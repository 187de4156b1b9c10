#include "asu_eval/npy_writer.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace asu::semantic {
namespace {

std::string ReadAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

std::string TempPath(const std::string& name) {
  return ::testing::TempDir() + "/npy_writer_test_" + std::to_string(::getpid()) + "_" + name;
}

// The header numpy.save (1.24) writes: preamble, dictionary, spaces up to a 64-byte boundary,
// newline. Spelled out here rather than computed, so the test checks the writer's arithmetic.
std::string Expected(const std::string& dict_with_padding) {
  std::string h("\x93NUMPY\x01\x00", 8);
  const std::size_t len = dict_with_padding.size();
  h += static_cast<char>(len & 0xff);
  h += static_cast<char>(len >> 8);
  return h + dict_with_padding;
}

std::string Padded(const std::string& dict, std::size_t total_bytes) {
  return dict + std::string(total_bytes - 10 - dict.size() - 1, ' ') + "\n";
}

TEST(NpyWriterTest, HeaderMatchesNumpySave) {
  // From numpy 1.24: np.save of np.zeros((2, 3), np.uint16) -> 128-byte header.
  EXPECT_EQ(NpyHeader(NpyDtype::kUint16, {2, 3}),
            Expected(Padded("{'descr': '<u2', 'fortran_order': False, 'shape': (2, 3), }", 128)));
  EXPECT_EQ(NpyHeader(NpyDtype::kInt8, {3}),
            Expected(Padded("{'descr': '|i1', 'fortran_order': False, 'shape': (3,), }", 128)));
  EXPECT_EQ(NpyHeader(NpyDtype::kFloat32, {}),
            Expected(Padded("{'descr': '<f4', 'fortran_order': False, 'shape': (), }", 128)));
  EXPECT_EQ(NpyHeader(NpyDtype::kUint8, {12345, 8, 8, 8, 3}),
            Expected(Padded(
                "{'descr': '|u1', 'fortran_order': False, 'shape': (12345, 8, 8, 8, 3), }", 128)));
  EXPECT_EQ(NpyHeader(NpyDtype::kInt32, {0, 3}),
            Expected(Padded("{'descr': '<i4', 'fortran_order': False, 'shape': (0, 3), }", 128)));
}

TEST(NpyWriterTest, HeaderIsAlignedForEveryShape) {
  for (std::size_t rank = 0; rank < 8; ++rank) {
    for (std::size_t d : {1ul, 9ul, 123456789ul}) {
      const std::string h = NpyHeader(NpyDtype::kFloat32, std::vector<std::size_t>(rank, d));
      EXPECT_EQ(h.size() % 64, 0u) << "rank " << rank << " dim " << d;
      EXPECT_EQ(h.back(), '\n');
      EXPECT_EQ(static_cast<unsigned char>(h[8]) + 256u * static_cast<unsigned char>(h[9]),
                h.size() - 10);
    }
  }
}

TEST(NpyWriterTest, DescrAndSizes) {
  EXPECT_STREQ(NpyDescr(NpyDtype::kInt8), "|i1");
  EXPECT_STREQ(NpyDescr(NpyDtype::kUint8), "|u1");
  EXPECT_STREQ(NpyDescr(NpyDtype::kUint16), "<u2");
  EXPECT_STREQ(NpyDescr(NpyDtype::kInt32), "<i4");
  EXPECT_STREQ(NpyDescr(NpyDtype::kFloat32), "<f4");
  EXPECT_EQ(NpyElementBytes(NpyDtype::kInt8), 1u);
  EXPECT_EQ(NpyElementBytes(NpyDtype::kUint16), 2u);
  EXPECT_EQ(NpyElementBytes(NpyDtype::kFloat32), 4u);
}

TEST(NpyWriterTest, WritesLittleEndianDataAfterHeader) {
  const std::string path = TempPath("u2.npy");
  ASSERT_TRUE(WriteNpy(path, {2, 2}, std::vector<std::uint16_t>{1, 0x0203, 0xfffe, 0}).ok());
  const std::string bytes = ReadAll(path);
  const std::string header = NpyHeader(NpyDtype::kUint16, {2, 2});
  ASSERT_EQ(bytes.size(), header.size() + 8);
  EXPECT_EQ(bytes.substr(0, header.size()), header);
  EXPECT_EQ(bytes.substr(header.size()), std::string("\x01\x00\x03\x02\xfe\xff\x00\x00", 8));
  std::remove(path.c_str());
}

TEST(NpyWriterTest, WritesEveryDtype) {
  struct Case {
    std::string name;
    Status status;
    std::string data;
  };
  const std::string dir = ::testing::TempDir();
  std::vector<Case> cases;
  cases.push_back({"i1", WriteNpy(TempPath("i1.npy"), {2}, std::vector<std::int8_t>{-128, 127}),
                   std::string("\x80\x7f", 2)});
  cases.push_back({"u1", WriteNpy(TempPath("u1.npy"), {3}, std::vector<std::uint8_t>{0, 7, 255}),
                   std::string("\x00\x07\xff", 3)});
  cases.push_back({"i4", WriteNpy(TempPath("i4.npy"), {1, 2}, std::vector<std::int32_t>{-2, 258}),
                   std::string("\xfe\xff\xff\xff\x02\x01\x00\x00", 8)});
  cases.push_back({"f4", WriteNpy(TempPath("f4.npy"), {1}, std::vector<float>{1.0f}),
                   std::string("\x00\x00\x80\x3f", 4)});
  for (const Case& c : cases) {
    ASSERT_TRUE(c.status.ok()) << c.name << ": " << c.status.message();
    const std::string bytes = ReadAll(TempPath(c.name + ".npy"));
    ASSERT_GT(bytes.size(), c.data.size()) << c.name;
    EXPECT_EQ(bytes.size() % 64, c.data.size() % 64) << c.name;  // header is a multiple of 64
    EXPECT_EQ(bytes.substr(bytes.size() - c.data.size()), c.data) << c.name;
    std::remove(TempPath(c.name + ".npy").c_str());
  }
}

TEST(NpyWriterTest, EmptyArrayIsHeaderOnly) {
  const std::string path = TempPath("empty.npy");
  ASSERT_TRUE(WriteNpy(path, {0, 3}, std::vector<std::int32_t>{}).ok());
  EXPECT_EQ(ReadAll(path), NpyHeader(NpyDtype::kInt32, {0, 3}));
  std::remove(path.c_str());
}

TEST(NpyWriterTest, ShapeMismatchAndUnwritablePathAreErrorsNamingThePath) {
  const std::string path = TempPath("mismatch.npy");
  const Status mismatch = WriteNpy(path, {2, 2}, std::vector<float>{1.0f, 2.0f, 3.0f});
  EXPECT_FALSE(mismatch.ok());
  EXPECT_NE(mismatch.message().find(path), std::string::npos) << mismatch.message();
  const std::string bad = "/nonexistent_dir_for_npy_test/a.npy";
  const Status unwritable = WriteNpy(bad, {1}, std::vector<float>{1.0f});
  EXPECT_FALSE(unwritable.ok());
  EXPECT_NE(unwritable.message().find(bad), std::string::npos) << unwritable.message();
}

}  // namespace
}  // namespace asu::semantic
