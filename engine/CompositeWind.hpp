#pragma once
// Sum of several wind fields (mean + gusts + turbulence ...); advanceTo is forwarded to each.

#include <memory>
#include <vector>

#include "engine/WindField.hpp"

namespace slungsim {

class CompositeWind final : public WindField {
 public:
  CompositeWind() = default;
  explicit CompositeWind(std::vector<std::shared_ptr<WindField>> parts);

  void add(std::shared_ptr<WindField> part);  ///< throws std::invalid_argument on null
  Eigen::Vector3d velocity_W(double t_s, const Eigen::Vector3d& p_W) const override;
  void advanceTo(double t_s) override;
  std::string_view name() const override { return "composite_wind"; }
  const std::vector<std::shared_ptr<WindField>>& parts() const { return parts_; }

 private:
  std::vector<std::shared_ptr<WindField>> parts_;
};

}  // namespace slungsim
