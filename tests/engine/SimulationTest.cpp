// Simulation preconditions: what the loop refuses to start with.

#include "engine/Simulation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "SimulationTestSupport.hpp"

namespace slungsim {
namespace {

std::string constructionError(const SimulationSetup& setup) {
  try {
    Simulation sim(setup,
                   std::make_unique<ConstantController>(plantModelFor(setup), ConstantGains{}),
                   std::make_shared<testing::HoldStill>());
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(Simulation, RejectsADurationWhoseTickCountIsNotAnExactInteger) {
  // GIVEN durations whose tick count overflows llround (or is not a number at all)
  for (const double duration_s : {1e300, std::numeric_limits<double>::infinity(),
                                  std::numeric_limits<double>::quiet_NaN(), 0.0, -1.0}) {
    SimulationSetup setup = testing::freeSwingSetup(0.0);
    setup.sim.duration_s = duration_s;
    // THEN construction throws, naming duration_s and the rate
    const std::string error = constructionError(setup);
    EXPECT_NE(error.find("duration_s"), std::string::npos) << duration_s << ": " << error;
    EXPECT_NE(error.find("physics rate of"), std::string::npos) << error;
  }
  // AND a huge but exact tick count (2^52) is accepted (nothing is allocated for it up front)
  SimulationSetup setup = testing::freeSwingSetup(0.0);
  setup.sim.duration_s = std::ldexp(1.0, 52) / setup.sim.rates.physics_rate_hz;
  EXPECT_EQ(constructionError(setup), "");
}

}  // namespace
}  // namespace slungsim
