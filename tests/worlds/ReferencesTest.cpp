#include "worlds/References.hpp"

#include <gtest/gtest.h>

namespace slungsim {
namespace {

TEST(SawtoothVelocityReference, RampsToVmaxThenDropsToZeroAtOnce) {
  // GIVEN the paper's sawtooth: 0 -> 8 m/s in 5 s, hold 2 s, two cycles, starting at t = 10 s
  const SawtoothVelocityReference ref({2, 0, 5}, {1, 0, 0}, 8.0, 5.0, 2.0, 2, 10.0, 0.0);
  // THEN before the start it holds the start point
  EXPECT_EQ(ref.at(5.0).p_W, Eigen::Vector3d(2, 0, 5));
  EXPECT_EQ(ref.at(5.0).v_W, Eigen::Vector3d::Zero());
  // ... mid-ramp: v = a t, x = x0 + a t^2 / 2 with a = 1.6 m/s^2
  EXPECT_NEAR(ref.at(12.5).v_W.x(), 4.0, 1e-12);
  EXPECT_NEAR(ref.at(12.5).p_W.x(), 2.0 + 0.5 * 1.6 * 2.5 * 2.5, 1e-12);
  EXPECT_NEAR(ref.at(12.5).a_W.x(), 1.6, 1e-12);
  // ... just before the drop 8 m/s, just after 0 (the abrupt change), position continuous
  EXPECT_NEAR(ref.at(14.999).v_W.x(), 8.0 * 4.999 / 5.0, 1e-9);
  EXPECT_EQ(ref.at(15.001).v_W.x(), 0.0);
  EXPECT_NEAR(ref.at(15.001).p_W.x(), 2.0 + 20.0, 1e-9);
  // ... second cycle starts at 17 s from x = 22; after both cycles it hovers at 42
  EXPECT_NEAR(ref.at(18.0).v_W.x(), 1.6, 1e-12);
  EXPECT_NEAR(ref.at(100.0).p_W.x(), 42.0, 1e-12);
  EXPECT_EQ(ref.at(100.0).v_W.x(), 0.0);
  EXPECT_EQ(ref.abruptChangeTimes_s(), (std::vector<double>{15.0, 22.0}));
}

TEST(ConstantVelocityReference, MovesAtConstantSpeedAfterStart) {
  const ConstantVelocityReference ref({2, 0, 5}, {1, 0, 0}, 10.0, 5.0, 0.0);
  EXPECT_EQ(ref.at(3.0).p_W.x(), 2.0);
  EXPECT_NEAR(ref.at(12.0).p_W.x(), 4.0, 1e-12);
  EXPECT_EQ(ref.at(12.0).v_W.x(), 1.0);
  EXPECT_NEAR(ref.at(20.0).p_W.x(), 7.0, 1e-12);
  EXPECT_EQ(ref.at(20.0).v_W.x(), 0.0);
}

TEST(References, RejectBadParameters) {
  EXPECT_THROW(SawtoothVelocityReference({0, 0, 0}, {0, 0, 0}, 8, 5, 0, 1, 0, 0),
               std::invalid_argument);
  EXPECT_THROW(SawtoothVelocityReference({0, 0, 0}, {1, 0, 0}, 8, 0, 0, 1, 0, 0),
               std::invalid_argument);
  EXPECT_THROW(SawtoothVelocityReference({0, 0, 0}, {1, 0, 0}, 8, 5, 0, 0, 0, 0),
               std::invalid_argument);
}

}  // namespace
}  // namespace slungsim
