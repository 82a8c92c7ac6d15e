#include "engine/AeroFields.hpp"

#include <gtest/gtest.h>

#include <numbers>
#include <stdexcept>
#include <string>

namespace slungsim {
namespace {

std::string messageOf(const AeroParams& params) {
  try {
    (void)makeAeroFields(params, RandomStreams(1));
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(AeroFieldsTest, GivenDefaults_ThenNothingIsBuilt) {
  const AeroParams params;
  EXPECT_FALSE(params.enabled());
  const AeroFields fields = makeAeroFields(params, RandomStreams(1));
  EXPECT_TRUE(fields.empty());
  EXPECT_EQ(fields.wind, nullptr);
  EXPECT_EQ(fields.turbulence, nullptr);
}

TEST(AeroFieldsTest, GivenDragOnly_ThenQuadraticDragInStillAir) {
  AeroParams params;
  params.drag.mass_diameter_m = 0.05;
  const AeroFields fields = makeAeroFields(params, RandomStreams(1));
  EXPECT_EQ(fields.wind, nullptr);
  ASSERT_EQ(fields.fields.size(), 1u);
  EXPECT_EQ(fields.fields[0]->name(), "quadratic_drag");
}

TEST(AeroFieldsTest, GivenFullScenario_ThenWindSumsPartsAndFieldsReportIt) {
  // GIVEN 10 m/s from +x, a return-to-zero gust of (0, 2, 0) over [1, 3] s, rotor and mass drag
  AeroParams params;
  params.wind.mean.speed_m_s = 10.0;
  params.wind.mean.from_azimuth_deg = 0.0;
  GustParams gust;
  gust.shape = GustShape::ReturnToZero;
  gust.onset_s = 1.0;
  gust.duration_s = 1.0;
  gust.amplitude_W_m_s = Eigen::Vector3d(0.0, 2.0, 0.0);
  params.wind.gusts.push_back(gust);
  params.drag.mass_diameter_m = 0.05;
  params.drag.rotor_drag_coefficients_B_N_s_m = Eigen::Vector3d(0.05, 0.05, 0.0);
  AeroFields fields = makeAeroFields(params, RandomStreams(1));
  ASSERT_NE(fields.wind, nullptr);
  ASSERT_EQ(fields.fields.size(), 3u);
  EXPECT_EQ(fields.fields[0]->name(), "wind_probe");
  EXPECT_EQ(fields.fields[1]->name(), "quadratic_drag");
  EXPECT_EQ(fields.fields[2]->name(), "rotor_drag");
  // WHEN sampled at the gust peak (t = 2 s)
  fields.advanceTo(2.0);
  BodyKinematics body;
  ForceAccumulator acc;
  fields.accumulate(2.0, body, acc);
  // THEN the wind is mean + gust, rotor drag pushes the still vehicle downwind
  EXPECT_TRUE(acc.aero.vehicles.front().wind_W.isApprox(Eigen::Vector3d(-10.0, 2.0, 0.0), 1e-12));
  EXPECT_TRUE(acc.aero.wind_mass_W.isApprox(Eigen::Vector3d(-10.0, 2.0, 0.0), 1e-12));
  EXPECT_TRUE(acc.aero.vehicles.front().drag_W.isApprox(Eigen::Vector3d(-0.5, 0.1, 0.0), 1e-12));
  // and the still mass feels 1/2 rho C_d A |w| w (defaults rho 1.225, C_d 0.47)
  const Eigen::Vector3d w(-10.0, 2.0, 0.0);
  const double cd_area = 0.47 * std::numbers::pi / 4.0 * 0.05 * 0.05;
  EXPECT_TRUE(acc.aero.drag_mass_W.isApprox(0.5 * 1.225 * cd_area * w.norm() * w, 1e-12));
}

TEST(AeroFieldsTest, GivenShear_ThenOnlyTheMeanWindIsScaled) {
  AeroParams params;
  params.wind.mean.velocity_W_m_s = Eigen::Vector3d(4.0, 0.0, 0.0);
  params.wind.shear.kind = ShearKind::PowerLaw;
  params.wind.shear.reference_height_m = 10.0;
  GustParams gust;
  gust.duration_s = 0.5;
  gust.amplitude_W_m_s = Eigen::Vector3d(0.0, 0.0, 1.0);
  params.wind.gusts.push_back(gust);
  AeroFields fields = makeAeroFields(params, RandomStreams(1));
  // at ground level the mean wind vanishes, the gust (held at V_m after 0.5 s) does not
  EXPECT_TRUE(fields.wind->velocity_W(1.0, Eigen::Vector3d(0, 0, 0))
                  .isApprox(Eigen::Vector3d(0.0, 0.0, 1.0), 1e-14));
  EXPECT_TRUE(fields.wind->velocity_W(1.0, Eigen::Vector3d(0, 0, 10.0))
                  .isApprox(Eigen::Vector3d(4.0, 0.0, 1.0), 1e-14));
}

TEST(AeroFieldsTest, GivenTurbulence_ThenItIsExposedAndUsesMeanWindAxes) {
  AeroParams params;
  params.wind.mean.speed_m_s = 6.0;
  params.wind.mean.from_azimuth_deg = 90.0;
  params.wind.turbulence.wind20ft_m_s = 6.0;
  const AeroFields fields = makeAeroFields(params, RandomStreams(5));
  ASSERT_NE(fields.turbulence, nullptr);
  EXPECT_NEAR(fields.turbulence->airspeed_m_s(), 6.0, 1e-12);
  EXPECT_TRUE(fields.turbulence->R_WT().col(0).isApprox(Eigen::Vector3d(0.0, -1.0, 0.0), 1e-12));
}

TEST(AeroFieldsTest, GivenInvalidParameters_ThenMessagesNameTheField) {
  AeroParams params;
  GustParams good;
  good.duration_s = 1.0;
  params.wind.gusts = {good, GustParams{}};
  EXPECT_NE(messageOf(params).find("wind.gusts[1].duration_s must be > 0"), std::string::npos)
      << messageOf(params);

  params = AeroParams{};
  params.drag.air_density_kg_m3 = 0.0;
  EXPECT_NE(messageOf(params).find("drag.air_density_kg_m3 must be > 0"), std::string::npos);

  params = AeroParams{};
  params.wind.mean.speed_m_s = 3.0;
  params.wind.mean.velocity_W_m_s = Eigen::Vector3d(1.0, 0.0, 0.0);
  EXPECT_NE(messageOf(params).find("wind.mean.speed_m_s"), std::string::npos);

  params = AeroParams{};
  params.wind.turbulence.wind20ft_m_s = 5.0;
  params.wind.turbulence.min_airspeed_m_s = 0.0;
  EXPECT_NE(messageOf(params).find("wind.turbulence.min_airspeed_m_s must be > 0"),
            std::string::npos);
}

}  // namespace
}  // namespace slungsim
