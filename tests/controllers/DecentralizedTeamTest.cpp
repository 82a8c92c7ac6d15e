// DecentralizedTeam: vehicle i's law receives its own observation and exactly the payload
// reference shifted by R_z(yaw) attachment_i + (L_i + h_i) e_z; clone() copies every law's state.

#include "controllers/DecentralizedTeam.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "controllers/TeamControllerRegistry.hpp"
#include "controllers/TeamFixtures.hpp"

namespace slungsim {
namespace {

/// Records what it was given; its command counts its calls (its state).
class SpyLaw final : public Controller {
 public:
  explicit SpyLaw(bool copyable = true) : copyable_(copyable) {}
  Command update(const Observation& o, const Reference& r) override {
    last_observation = o;
    last_reference = r;
    ++calls;
    Command c;
    c.thrust_N = static_cast<double>(calls) + o.p_W.x();
    return c;
  }
  void reset() override { calls = 0; }
  std::string_view name() const override { return "spy"; }
  std::unique_ptr<Controller> clone() const override {
    return copyable_ ? std::make_unique<SpyLaw>(*this) : nullptr;
  }
  Observation last_observation;
  Reference last_reference;
  int calls = 0;

 private:
  bool copyable_;
};

struct SpyTeam {
  TeamPlantModel plant = test::trianglePlate(0.07);
  std::vector<SpyLaw*> spies;
  std::unique_ptr<DecentralizedTeam> team;
  explicit SpyTeam(bool copyable = true) {
    std::vector<std::unique_ptr<Controller>> laws;
    for (std::size_t i = 0; i < plant.size(); ++i) {
      auto spy = std::make_unique<SpyLaw>(copyable);
      spies.push_back(spy.get());
      laws.push_back(std::move(spy));
    }
    team = std::make_unique<DecentralizedTeam>(plant, std::move(laws));
  }
};

std::vector<Observation> observations(std::size_t n) {
  std::vector<Observation> obs(n);
  for (std::size_t i = 0; i < n; ++i) obs[i].p_W = Eigen::Vector3d(10.0 * i, 1.0, 2.0);
  return obs;
}

TEST(DecentralizedTeam, EveryVehicleFliesThePayloadReferencePlusItsFormationOffset) {
  SpyTeam t;
  Reference ref;
  ref.p_W = {1.5, -0.5, 2.0};
  ref.v_W = {0.3, 0.2, -0.1};
  ref.a_W = {0.01, 0.02, 0.03};
  ref.yaw_rad = 0.6;
  const std::vector<Observation> obs = observations(3);
  std::vector<Command> commands(3);
  t.team->update(obs, TeamPayloadState{}, ref, commands);
  const double c = std::cos(ref.yaw_rad), s = std::sin(ref.yaw_rad);
  for (std::size_t i = 0; i < 3; ++i) {
    const Eigen::Vector3d& a = t.plant.attachment_P_m[i];
    // R_z(yaw) a + (L + h) e_z written out: (c a_x - s a_y, s a_x + c a_y, a_z + L + h).
    const Eigen::Vector3d offset(c * a.x() - s * a.y(), s * a.x() + c * a.y(), a.z() + 0.5 + 0.07);
    const Reference& got = t.spies[i]->last_reference;
    // The offset is one rotation and one sum of O(1) m values: round-off ~1e-16 m.
    EXPECT_LT((got.p_W - (ref.p_W + offset)).norm(), 1e-15) << "vehicle " << i;
    EXPECT_EQ(got.v_W, ref.v_W);
    EXPECT_EQ(got.a_W, ref.a_W);
    EXPECT_EQ(got.yaw_rad, ref.yaw_rad);
    EXPECT_EQ(t.spies[i]->last_observation.p_W, obs[i].p_W);  // its own observation
    EXPECT_EQ(commands[i].thrust_N, 1.0 + obs[i].p_W.x());    // its own command
  }
  EXPECT_EQ(t.team->name(), "decentralized:spy");
}

TEST(DecentralizedTeam, CloneReproducesEveryLawsStateAndIsNullWhenOneCannotCopy) {
  SpyTeam t;
  const std::vector<Observation> obs = observations(3);
  std::vector<Command> commands(3), from_copy(3);
  for (int k = 0; k < 4; ++k) t.team->update(obs, {}, Reference{}, commands);
  std::unique_ptr<TeamController> copy = t.team->clone();
  ASSERT_NE(copy, nullptr);
  t.team->update(obs, {}, Reference{}, commands);
  copy->update(obs, {}, Reference{}, from_copy);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(commands[i].thrust_N, 5.0 + obs[i].p_W.x());
    EXPECT_EQ(from_copy[i].thrust_N, commands[i].thrust_N);  // the copy had the 4 calls too
  }
  t.team->reset();
  t.team->update(obs, {}, Reference{}, commands);
  EXPECT_EQ(commands[0].thrust_N, 1.0);
  EXPECT_EQ(SpyTeam(/*copyable=*/false).team->clone(), nullptr);
}

TEST(DecentralizedTeam, ARegisteredLawFailsSafeOnANonFiniteReference) {
  const TeamPlantModel plant = test::trianglePlate();
  std::unique_ptr<TeamController> team =
      TeamControllerRegistry::builtIn().make("decentralized:sliding-mode", "", {}, plant);
  EXPECT_EQ(team->name(), "decentralized:sliding-mode");
  Reference ref;
  ref.yaw_rad = NAN;
  std::vector<Command> commands(3);
  team->update(observations(3), {}, ref, commands);
  for (const Command& c : commands) EXPECT_TRUE(c.fail_safe);
}

TEST(DecentralizedTeam, TheLawCountMustBeTheVehicleCount) {
  std::vector<std::unique_ptr<Controller>> one;
  one.push_back(std::make_unique<SpyLaw>());
  EXPECT_THROW(DecentralizedTeam(test::trianglePlate(), std::move(one)), std::invalid_argument);
}

}  // namespace
}  // namespace slungsim
