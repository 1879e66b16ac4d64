#include <gtest/gtest.h>

#include <cstring>

#include "io/atomic_file.h"
#include "io/ply_file.h"
#include "io_test_util.h"

namespace df {
namespace {

PointCloud sample_cloud(bool colours, bool normals) {
  PointCloud c;
  for (int i = 0; i < 5; ++i) {
    c.positions.emplace_back(0.5f * i, -1.25f * i, 3.0f + i);
    if (colours) c.colours.push_back({static_cast<std::uint8_t>(10 * i), 200, static_cast<std::uint8_t>(255 - i)});
    if (normals) c.normals.emplace_back(0.f, 0.f, i % 2 ? 1.f : -1.f);
  }
  return c;
}

void expect_equal(const PointCloud& a, const PointCloud& b) {
  ASSERT_EQ(a.size(), b.size());
  ASSERT_EQ(a.colours.size(), b.colours.size());
  ASSERT_EQ(a.normals.size(), b.normals.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a.positions[i], b.positions[i]);
    if (a.has_colours()) {
      EXPECT_EQ(a.colours[i], b.colours[i]);
    }
    if (a.has_normals()) {
      EXPECT_EQ(a.normals[i], b.normals[i]);
    }
  }
}

TEST(PlyFile, HeaderAndLittleEndianLayout) {
  const std::string bytes = encode_ply(sample_cloud(true, false));
  const std::string header_end = "end_header\n";
  const auto pos = bytes.find(header_end);
  ASSERT_NE(pos, std::string::npos);
  const std::string header = bytes.substr(0, pos);
  EXPECT_EQ(header.rfind("ply\nformat binary_little_endian 1.0\n", 0), 0u);
  EXPECT_NE(header.find("element vertex 5\n"), std::string::npos);
  EXPECT_NE(header.find("property float x\nproperty float y\nproperty float z\n"), std::string::npos);
  EXPECT_NE(header.find("property uchar red\nproperty uchar green\nproperty uchar blue\n"), std::string::npos);
  const std::string body = bytes.substr(pos + header_end.size());
  ASSERT_EQ(body.size(), 5u * 15);
  // Point 1 x = 0.5f = 0x3f000000, stored least significant byte first.
  const unsigned char expected_x[4] = {0x00, 0x00, 0x00, 0x3f};
  EXPECT_EQ(std::memcmp(body.data() + 15, expected_x, 4), 0);
  EXPECT_EQ(static_cast<unsigned char>(body[15 + 12]), 10);  // red of point 1
}

TEST(PlyFile, RoundTripsWithAndWithoutColoursAndNormals) {
  for (bool colours : {false, true})
    for (bool normals : {false, true}) {
      const PointCloud c = sample_cloud(colours, normals);
      expect_equal(decode_ply(encode_ply(c), "x.ply"), c);
    }
}

TEST(PlyFile, ConfidenceRoundTripsAsVertexQuality) {
  PointCloud c = sample_cloud(true, true);
  for (std::size_t i = 0; i < c.size(); ++i) c.confidence.push_back(0.1f * float(i));
  const std::string bytes = encode_ply(c);
  EXPECT_NE(bytes.find("property float quality\n"), std::string::npos);
  const PointCloud back = decode_ply(bytes, "c.ply");
  expect_equal(c, back);
  ASSERT_EQ(back.confidence.size(), c.size());
  for (std::size_t i = 0; i < c.size(); ++i) EXPECT_EQ(back.confidence[i], c.confidence[i]);
  c.confidence.pop_back();
  EXPECT_THROW(encode_ply(c), std::invalid_argument);
}

TEST(PlyFile, ReadsAsciiAndBigEndianAndSkipsFaces) {
  const std::string ascii =
      "ply\nformat ascii 1.0\ncomment hi\nelement vertex 2\nproperty double x\nproperty double y\n"
      "property double z\nproperty uchar red\nproperty uchar green\nproperty uchar blue\nproperty float quality\n"
      "element face 1\nproperty list uchar int vertex_indices\nend_header\n"
      "1 2 3 255 0 1 0.5\n-1 -2 -3.5 4 5 6 1e3\n3 0 1 1\n";
  const PointCloud a = decode_ply(ascii, "a.ply");
  ASSERT_EQ(a.size(), 2u);
  EXPECT_EQ(a.positions[1], Eigen::Vector3f(-1, -2, -3.5));
  EXPECT_EQ(a.colours[0], (Rgb8{255, 0, 1}));

  std::string big =
      "ply\nformat binary_big_endian 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
      "property float z\nend_header\n";
  const unsigned char v[12] = {0x3f, 0x80, 0, 0, 0x40, 0, 0, 0, 0xbf, 0, 0, 0};  // 1, 2, -0.5
  big.append(reinterpret_cast<const char*>(v), 12);
  const PointCloud b = decode_ply(big, "b.ply");
  ASSERT_EQ(b.size(), 1u);
  EXPECT_EQ(b.positions[0], Eigen::Vector3f(1, 2, -0.5));
}

TEST(PlyFile, MalformedFilesAreInputErrors) {
  EXPECT_INPUT_ERROR(decode_ply("not ply\n", "m.ply"), "m.ply:1");
  EXPECT_INPUT_ERROR(decode_ply("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n", "m.ply"), "end_header");
  EXPECT_INPUT_ERROR(decode_ply("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nend_header\n1\n", "m.ply"),
                     "x, y and z");
  const std::string truncated = encode_ply(sample_cloud(true, true));
  EXPECT_INPUT_ERROR(decode_ply(truncated.substr(0, truncated.size() - 1), "t.ply"), "truncated");
  EXPECT_INPUT_ERROR(decode_ply("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
                                "property float z\nproperty uchar red\nproperty uchar green\nproperty uchar blue\n"
                                "end_header\n1 2 3 300 0 0\n",
                                "r.ply"),
                     "range");
}

TEST(PlyFile, WriterRefusesToOverwriteAndChecksSizes) {
  test::TempDir dir;
  write_ply(dir / "c.ply", sample_cloud(true, true));
  expect_equal(read_ply(dir / "c.ply"), sample_cloud(true, true));
  EXPECT_INPUT_ERROR(write_ply(dir / "c.ply", sample_cloud(true, false)), "c.ply");
  PointCloud bad = sample_cloud(true, false);
  bad.colours.pop_back();
  EXPECT_THROW(encode_ply(bad), std::invalid_argument);
}

}  // namespace
}  // namespace df
