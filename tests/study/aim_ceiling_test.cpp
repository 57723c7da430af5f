#include "argus/study/aim_ceiling.hpp"

#include <gtest/gtest.h>

#include <string>

namespace argus {
namespace {

const Scenario& parabola() {
  static const Scenario s = load_scenario(ARGUS_SOURCE_DIR "/deploy/scenarios/naish2001-parabolic.yaml");
  return s;
}

// Aimed exactly, the fixed carriages see the object about as well as at a planned point; a
// miss of millimetres costs most of the bearing's information; a miss far wider than the
// cell leaves what the ranges alone give, which is still something.
TEST(AimCeiling, FallsAsTheAimMissesTowardsWhatTheRangesAloneGive) {
  AimCeilingOptions options;
  options.sigmas = {0.0, 0.002, 0.005, 0.015, 1.0};
  options.draws = 200;
  const auto rows = aim_ceiling(parabola(), parabola().system("rotate-only"), options);
  ASSERT_EQ(rows.size(), options.sigmas.size());
  EXPECT_GT(rows[0].mean_v_n_true, 0.5);
  EXPECT_LE(rows[0].mean_v_n_true, 1.0 + 1e-9);
  for (size_t i = 1; i < rows.size(); ++i) {
    EXPECT_DOUBLE_EQ(rows[i].sigma, options.sigmas[i]);
    EXPECT_LT(rows[i].mean_v_n_true, rows[i - 1].mean_v_n_true) << "sigma " << rows[i].sigma;
  }
  EXPECT_LT(rows[1].mean_v_n_true, 0.6 * rows[0].mean_v_n_true);
  EXPECT_GT(rows.back().mean_v_n_true, 0.05);
}

TEST(AimCeiling, IsForCarriagesThatStayAndRefusesBadOptions) {
  try {
    aim_ceiling(parabola(), parabola().system("slow"), {});
    ADD_FAILURE() << "slow moves its carriages";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("moves sensor S1's carriage"), std::string::npos) << e.what();
  }
  AimCeilingOptions negative;
  negative.sigmas = {-0.001};
  EXPECT_THROW(aim_ceiling(parabola(), parabola().system("rotate-only"), negative), InputError);
  AimCeilingOptions none;
  none.draws = 0;
  EXPECT_THROW(aim_ceiling(parabola(), parabola().system("rotate-only"), none), InputError);
  // With slow's carriages all fixed it is a rotate-only system at slow's turning speed.
  SystemSpec fixed = parabola().system("slow");
  for (const auto& s : parabola().sensors) fixed.fixed_carriages.insert(s.sensor.id);
  AimCeilingOptions exact;
  exact.sigmas = {0.0};
  EXPECT_GT(aim_ceiling(parabola(), fixed, exact).front().mean_v_n_true, 0.5);
}

}  // namespace
}  // namespace argus
