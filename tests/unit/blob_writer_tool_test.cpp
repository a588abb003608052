// The offline writer produces blobs the engine's reader accepts, with sections intact.
#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "engine/blob/blob_reader.h"
#include "models/format/blob_writer.h"

namespace ubd {
namespace {

struct Params {
  std::int32_t a;
  float b;
};

TEST(BlobWriter, RoundTripsSectionsThroughTheReader) {
  BlobWriter w(blob::kKindPoseClassifier);
  std::vector<float> values(1000);
  for (std::size_t i = 0; i < values.size(); ++i) values[i] = static_cast<float>(i) * 0.5f - 7.f;
  std::vector<std::uint8_t> bytes3 = {1, 2, 3};
  ASSERT_TRUE(w.add_array(3, values));
  ASSERT_TRUE(w.add_array(4, bytes3));
  ASSERT_TRUE(w.add_struct(5, Params{42, 2.5f}));
  ASSERT_TRUE(w.add_array(6, std::vector<std::int32_t>{}));  // empty sections are legal
  EXPECT_FALSE(w.add_array(3, values)) << "duplicate id accepted";
  std::vector<std::uint8_t> blob = w.finish();
  EXPECT_EQ(blob.size() % 64, 0u);

  BlobReader r;
  ASSERT_EQ(r.open(blob.data(), blob.size(), blob::kKindPoseClassifier), Status::kOk) << r.error();
  ASSERT_EQ(r.section_count(), 4);
  for (int i = 0; i < r.section_count(); ++i)
    EXPECT_EQ(static_cast<std::size_t>(r.section_at(i).data - blob.data()) % 64, 0u);
  const float* f = nullptr;
  std::size_t n = 0;
  ASSERT_EQ(r.section_array(3, &f, &n), Status::kOk);
  ASSERT_EQ(n, values.size());
  EXPECT_EQ(std::memcmp(f, values.data(), n * sizeof(float)), 0);
  const Params* p = nullptr;
  ASSERT_EQ(r.section_array(5, &p, &n), Status::kOk);
  EXPECT_EQ(p->a, 42);
  EXPECT_EQ(r.open(blob.data(), blob.size(), blob::kKindDetector), Status::kBadModel);
}

TEST(BlobWriter, ResealMakesAnEditedBlobPassTheCrcOnly) {
  BlobWriter w(blob::kKindDetector);
  ASSERT_TRUE(w.add_array(1, std::vector<float>{1.f, 2.f}));
  std::vector<std::uint8_t> blob = w.finish();
  blob[blob.size() - 1] ^= 1;
  BlobReader r;
  EXPECT_EQ(r.open(blob.data(), blob.size(), 0), Status::kBadModel);
  reseal_blob_crc(&blob);
  EXPECT_EQ(r.open(blob.data(), blob.size(), 0), Status::kOk) << r.error();
}

}  // namespace
}  // namespace ubd
