#pragma once
// A force-free field that reports the wind at the vehicle CoM and at the slung mass in
// ForceAccumulator::aero (wind_vehicle_W, wind_mass_W; assigned, not added).

#include <memory>

#include "engine/ForceField.hpp"
#include "engine/WindField.hpp"

namespace slungsim {

class WindProbe final : public ForceField {
 public:
  explicit WindProbe(std::shared_ptr<const WindField> wind);  ///< throws on null

  void accumulate(double t_s, const BodyKinematics& body, ForceAccumulator& out) override {
    out.aero.wind_vehicle_W = wind_->velocity_W(t_s, body.p_vehicle_W);
    out.aero.wind_mass_W = wind_->velocity_W(t_s, body.p_mass_W);
  }
  std::string_view name() const override { return "wind_probe"; }

 private:
  std::shared_ptr<const WindField> wind_;
};

}  // namespace slungsim
