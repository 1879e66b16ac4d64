#pragma once
// Training data for the vocabulary tests (images of descriptors drawn around random "landmark"
// descriptors) and a check that loading bytes fails with an InputError naming the file and saying
// what is wrong.
#include <gtest/gtest.h>

#include <functional>
#include <random>
#include <string>
#include <vector>

#include "core/error.h"
#include "features/descriptors.h"
#include "place_test_data.h"

namespace df::test {

/// `images` images of `per_image` descriptors, each a copy with 20 flipped bits of one of
/// `landmarks` random descriptors (image k draws from landmarks near k·step, so words repeat
/// across neighbouring images as in a sequence).
inline std::vector<Descriptors> landmark_images(int images, int per_image, int landmarks, unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<std::vector<std::uint8_t>> marks;
  for (int k = 0; k < landmarks; ++k) marks.push_back(random_descriptor(rng));
  std::vector<Descriptors> out;
  for (int i = 0; i < images; ++i) {
    Descriptors d(64);
    for (int k = 0; k < per_image; ++k) {
      const int m = (i * landmarks / images + static_cast<int>(rng() % static_cast<unsigned>(landmarks / 4 + 1))) % landmarks;
      d.push_back(flipped(marks[static_cast<std::size_t>(m)], 20, rng).data());
    }
    out.push_back(std::move(d));
  }
  return out;
}

/// Expects `load` to throw InputError whose message names `file` and contains `what`.
inline void expect_refused(const std::function<void()>& load, const std::string& file, const std::string& what) {
  try {
    load();
    ADD_FAILURE() << "accepted, expected an error containing '" << what << "'";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(file), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << "message: " << e.what() << "\nexpected: " << what;
  }
}

}  // namespace df::test
