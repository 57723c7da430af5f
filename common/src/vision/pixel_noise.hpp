#pragma once
// Pixel noise shared by the renderers of common/vision (internal to the library).

#include <opencv2/core.hpp>

#include <cstdint>

namespace argus {

// Adds N(0, sigma^2) grey levels to every pixel of an 8-bit grey image, row by row from one
// table of Gaussian numbers at offsets `seed` draws, saturating to 0..255.
void add_pixel_noise(cv::Mat& image, double sigma, std::uint64_t seed);

}  // namespace argus
