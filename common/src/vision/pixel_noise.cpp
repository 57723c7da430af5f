#include "pixel_noise.hpp"

#include "argus/core/types.hpp"

#include <vector>

namespace argus {

namespace {

// One table of standard normal numbers for every frame, drawn once (a fixed seed: the same on
// every run). 2^20 entries: a 640-pixel row read at a random offset rarely overlaps another.
const std::vector<float>& normal_table() {
  static const std::vector<float> table = [] {
    std::vector<float> t(size_t{1} << 20);
    cv::RNG rng(0x6172677573ULL);
    cv::Mat view(1, static_cast<int>(t.size()), CV_32F, t.data());
    rng.fill(view, cv::RNG::NORMAL, 0.0, 1.0);
    return t;
  }();
  return table;
}

}  // namespace

void add_pixel_noise(cv::Mat& image, double sigma, std::uint64_t seed) {
  const std::vector<float>& table = normal_table();
  const int width = image.cols;
  if (static_cast<size_t>(width) >= table.size()) throw ArgusError("pixel noise: an image row is wider than the noise table");
  cv::RNG rng(seed);
  const auto offsets = static_cast<unsigned>(table.size() - static_cast<size_t>(width));
  const float s = static_cast<float>(sigma);
  for (int y = 0; y < image.rows; ++y) {
    const float* noise = table.data() + rng(offsets);  // uniform in [0, offsets)
    std::uint8_t* row = image.ptr<std::uint8_t>(y);
    for (int x = 0; x < width; ++x) row[x] = cv::saturate_cast<std::uint8_t>(row[x] + s * noise[x]);
  }
}

}  // namespace argus
