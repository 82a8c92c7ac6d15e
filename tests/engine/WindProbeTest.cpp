#include "engine/WindProbe.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

#include "engine/AeroParams.hpp"
#include "engine/ConstantWind.hpp"
#include "engine/ShearProfile.hpp"

namespace slungsim {
namespace {

TEST(WindProbeTest, GivenShearedWind_ThenReportsWindAtVehicleAndAtMassSeparately_NoForces) {
  ShearParams shear;
  shear.kind = ShearKind::PowerLaw;
  shear.exponent = 0.5;
  shear.reference_height_m = 4.0;
  auto wind = std::make_shared<ShearProfile>(
      std::make_shared<ConstantWind>(Eigen::Vector3d(-2.0, 0.0, 0.0)), shear);
  WindProbe probe(wind);
  BodyKinematics body;
  body.vehicles.front().p_W = Eigen::Vector3d(0.0, 0.0, 4.0);
  body.p_mass_W = Eigen::Vector3d(0.0, 0.0, 1.0);
  ForceAccumulator acc;
  probe.accumulate(0.0, body, acc);
  EXPECT_TRUE(acc.forces.empty());
  EXPECT_TRUE(acc.aero.vehicles.front().wind_W.isApprox(Eigen::Vector3d(-2.0, 0.0, 0.0), 1e-14));
  EXPECT_TRUE(acc.aero.wind_mass_W.isApprox(Eigen::Vector3d(-1.0, 0.0, 0.0), 1e-14));
  EXPECT_THROW(WindProbe(nullptr), std::invalid_argument);
}

}  // namespace
}  // namespace slungsim
