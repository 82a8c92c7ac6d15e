#include "worlds/References.hpp"

#include <gtest/gtest.h>

#include <limits>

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
  EXPECT_EQ(ref.abruptChangeTimes_s(100.0, 0.01), (std::vector<double>{15.0, 22.0}));
  // ... and only the stops within the horizon are listed (a stop at the horizon counts)
  EXPECT_EQ(ref.abruptChangeTimes_s(22.0, 0.01), (std::vector<double>{15.0, 22.0}));
  EXPECT_EQ(ref.abruptChangeTimes_s(21.9, 0.01), (std::vector<double>{15.0}));
  EXPECT_TRUE(ref.abruptChangeTimes_s(14.9, 0.01).empty());
}

TEST(SawtoothVelocityReference, ChangeTimesAreBoundedByTheHorizonNotByTheCycleCount) {
  // GIVEN INT_MAX cycles of 5 s + 2 s (this used to push one entry per cycle: 16 GB and a hang)
  const int cycles = std::numeric_limits<int>::max();
  const SawtoothVelocityReference ref({0, 0, 0}, {1, 0, 0}, 8.0, 5.0, 2.0, cycles, 0.0, 0.0);
  // THEN a 0.5 s horizon has no stop and a 30 s one has the four at 5, 12, 19, 26 s
  EXPECT_TRUE(ref.abruptChangeTimes_s(0.5, 0.01).empty());
  EXPECT_EQ(ref.abruptChangeTimes_s(30.0, 0.01), (std::vector<double>{5.0, 12.0, 19.0, 26.0}));
  // ... and far into the run the position is that of whole cycles, not of all INT_MAX
  EXPECT_NEAR(ref.at(7.0 * 1000).p_W.x(), 1000 * 20.0, 1e-6);
}

TEST(SawtoothVelocityReference, ChangeTimesCloserThanTheSpacingAreMerged) {
  // GIVEN INT_MAX cycles of 1 us (ramp and no hold): 500000 stops in 0.5 s
  const SawtoothVelocityReference ref({0, 0, 0}, {1, 0, 0}, 1.0, 1e-6, 0.0,
                                      std::numeric_limits<int>::max(), 0.0, 0.0);
  // WHEN asked with a 10 ms spacing (one log period at 100 Hz)
  const std::vector<double> times = ref.abruptChangeTimes_s(0.5, 0.01);
  // THEN there is one stop per 10 ms at most, the first at the first stop, ascending, in range
  ASSERT_FALSE(times.empty());
  EXPECT_LE(times.size(), 51u);
  EXPECT_GE(times.size(), 49u);
  EXPECT_DOUBLE_EQ(times.front(), 1e-6);
  for (size_t i = 1; i < times.size(); ++i) EXPECT_GE(times[i] - times[i - 1], 0.01 - 1e-12);
  EXPECT_LE(times.back(), 0.5);
}

TEST(References, ChangeTimesRejectAnInfiniteHorizon) {
  const SawtoothVelocityReference ref({0, 0, 0}, {1, 0, 0}, 8.0, 5.0, 2.0, 3, 0.0, 0.0);
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_THROW(ref.abruptChangeTimes_s(inf, 0.01), std::invalid_argument);
  EXPECT_THROW(ref.abruptChangeTimes_s(10.0, -1.0), std::invalid_argument);
  const ConstantVelocityReference cv({0, 0, 0}, {1, 0, 0}, 1.0, inf, 0.0);
  EXPECT_TRUE(cv.abruptChangeTimes_s(100.0, 0.01).empty());  // never stops
  const ConstantVelocityReference stopping({0, 0, 0}, {1, 0, 0}, 1.0, 5.0, 0.0);
  EXPECT_EQ(stopping.abruptChangeTimes_s(100.0, 0.01), (std::vector<double>{6.0}));
  EXPECT_TRUE(stopping.abruptChangeTimes_s(5.0, 0.01).empty());  // stops after the horizon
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
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_THROW(SawtoothVelocityReference({0, 0, 0}, {1, 0, 0}, 8, inf, 0, 1, 0, 0),
               std::invalid_argument);
  EXPECT_THROW(SawtoothVelocityReference({0, 0, 0}, {1, 0, 0}, 8, 5, inf, 1, 0, 0),
               std::invalid_argument);
  EXPECT_THROW(SawtoothVelocityReference({0, 0, 0}, {1, 0, 0}, inf, 5, 0, 1, 0, 0),
               std::invalid_argument);
}

}  // namespace
}  // namespace slungsim
