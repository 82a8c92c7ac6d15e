#pragma once
// Altitude shear: a modifier that scales an inner (mean) wind by a factor of the height
// z = p_W.z() above the ground plane z = 0:
//   power law:   f(z) = (z / z_ref)^p            for z > 0, 0 otherwise;
//   logarithmic: f(z) = ln(z / z0) / ln(z_ref / z0) for z > z0, 0 otherwise;
//   none:        f(z) = 1.

#include <memory>

#include "engine/AeroParams.hpp"
#include "engine/WindField.hpp"

namespace slungsim {

class ShearProfile final : public WindField {
 public:
  /// Throws std::invalid_argument (naming wind.shear.*) for invalid parameters or a null inner.
  ShearProfile(std::shared_ptr<WindField> inner, const ShearParams& params);

  Eigen::Vector3d velocity_W(double t_s, const Eigen::Vector3d& p_W) const override {
    return factor(p_W.z()) * inner_->velocity_W(t_s, p_W);
  }
  void advanceTo(double t_s) override { inner_->advanceTo(t_s); }
  std::string_view name() const override { return "shear_profile"; }

  /// f(z) [-] at height z_m [m].
  double factor(double z_m) const;

 private:
  std::shared_ptr<WindField> inner_;
  ShearParams params_;
};

}  // namespace slungsim
