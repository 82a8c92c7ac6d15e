// Every registered closed-loop controller stabilises hover from the paper's Fig. 2 start
// (x = 3, z = 0, theta = 0.1, alpha = 0.1 -> target (2, 5)) on the independent planar model
// (RK4 at 1 kHz, control at 250 Hz, J = 0.0075 kg m^2), 30 s.

#include <gtest/gtest.h>

#include <ostream>
#include <string>

#include "controllers/ControllerRegistry.hpp"
#include "support/ControllerProbes.hpp"

namespace slungsim::test {
namespace {

struct HoverCase {
  std::string controller;
  double settle_s;       ///< from this time on ...
  double pos_tol_m;      ///< ... |x - 2|, |z - 5| below this
  double alpha_tol_rad;  ///< ... and |alpha| below this
};

void PrintTo(const HoverCase& c, std::ostream* os) {
  *os << c.controller;
}

class PaperHoverTest : public ::testing::TestWithParam<HoverCase> {};

TEST_P(PaperHoverTest, SettlesAtTheTarget) {
  // GIVEN the controller with its default gains and the paper's start
  const HoverCase& hc = GetParam();
  auto c = ControllerRegistry::builtIn().make(hc.controller, "", {}, nominalPlant());
  SetpointTrajectory ref(2.0, 5.0);
  // WHEN flown for 30 s
  const PlanarRun run = runPlanar(*c, ref, paperHoverStart(), 30.0);
  // THEN it does not diverge, and from settle_s on the position error, pitch and swing are
  //      within the stated tolerances; the swing envelope at the end is below its early value
  ASSERT_FALSE(run.diverged);
  const double t_end = 30.0;
  const double ex = run.maxOf(hc.settle_s, t_end,
                              [](const PlanarSample& s) { return std::abs(s.state.x_m - 2.0); });
  const double ez = run.maxOf(hc.settle_s, t_end,
                              [](const PlanarSample& s) { return std::abs(s.state.z_m - 5.0); });
  const double th = run.maxOf(hc.settle_s, t_end,
                              [](const PlanarSample& s) { return std::abs(s.state.theta_rad); });
  EXPECT_LT(ex, hc.pos_tol_m);
  EXPECT_LT(ez, hc.pos_tol_m);
  EXPECT_LT(th, 0.02);
  EXPECT_LT(run.maxAbsAlpha(hc.settle_s, t_end), hc.alpha_tol_rad);
  EXPECT_LT(run.maxAbsAlpha(t_end - 3.0, t_end), run.maxAbsAlpha(2.0, 5.0));
  // AND the thrust never left [0, 4 f_max]
  const double thrust_max =
      run.maxOf(0.0, t_end, [](const PlanarSample& s) { return s.command.thrust_N; });
  EXPECT_LE(thrust_max, 16.0);
}

// Tolerances (measured values at the time of writing in brackets, over [settle_s, 30] s):
//  sliding-mode: slow published vertical law (k_z = 0.44, unit rate gain): z within 1 cm only
//                after ~22 s [ez 0.0036 from 25 s; ex 0.0017 = alpha-integral offset of x_d].
//  comparison-37: no alpha feedback, swing decays slowly [alpha 0.061 from 25 s].
//  pid-cascade: [alpha 0.015 from 25 s].  lqr: [all < 1e-3 from 10 s].
//  lqr-no-alpha: [alpha 0.012 from 15 s].
INSTANTIATE_TEST_SUITE_P(Controllers, PaperHoverTest,
                         ::testing::Values(HoverCase{"sliding-mode", 25.0, 0.01, 0.01},
                                           HoverCase{"comparison-37", 25.0, 0.01, 0.08},
                                           HoverCase{"pid-cascade", 25.0, 0.01, 0.03},
                                           HoverCase{"lqr", 10.0, 0.01, 0.01},
                                           HoverCase{"lqr-no-alpha", 15.0, 0.01, 0.03}),
                         [](const auto& info) {
                           std::string n = info.param.controller;
                           for (char& ch : n) {
                             if (ch == '-') ch = '_';
                           }
                           return n;
                         });

}  // namespace
}  // namespace slungsim::test
