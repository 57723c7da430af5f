#include "argus/tracker/chi_square.hpp"

#include "argus/core/types.hpp"

#include <gtest/gtest.h>

namespace argus {
namespace {

TEST(ChiSquare, QuantilesMatchTables) {
  // Standard table values.
  EXPECT_NEAR(chi_square_quantile(0.95, 1), 3.841459, 1e-5);
  EXPECT_NEAR(chi_square_quantile(0.95, 2), 5.991465, 1e-5);
  EXPECT_NEAR(chi_square_quantile(0.95, 3), 7.814728, 1e-5);
  EXPECT_NEAR(chi_square_quantile(0.5, 3), 2.365974, 1e-5);
  EXPECT_NEAR(chi_square_cdf(chi_square_quantile(0.3, 2), 2), 0.3, 1e-10);
  EXPECT_THROW(chi_square_quantile(1.0, 2), ArgusError);
  EXPECT_THROW(chi_square_cdf(1.0, 4), ArgusError);
}

}  // namespace
}  // namespace argus
