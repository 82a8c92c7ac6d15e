#pragma once
// A force-free field that reports the wind at every vehicle's CoM and at the slung mass
// in ForceAccumulator::aero (vehicles[i].wind_W, wind_mass_W; assigned, not added).

#include <memory>

#include "engine/ForceField.hpp"
#include "engine/WindField.hpp"

namespace slungsim {

class WindProbe final : public ForceField {
 public:
  explicit WindProbe(std::shared_ptr<const WindField> wind);  ///< throws on null

  void accumulate(double t_s, const BodyKinematics& body, ForceAccumulator& out) override {
    for (std::size_t i = 0; i < body.vehicles.size(); ++i) {
      out.aero.vehicles[i].wind_W = wind_->velocity_W(t_s, body.vehicles[i].p_W);
    }
    out.aero.wind_mass_W = wind_->velocity_W(t_s, body.p_mass_W);
  }
  std::string_view name() const override { return "wind_probe"; }

 private:
  std::shared_ptr<const WindField> wind_;
};

}  // namespace slungsim
