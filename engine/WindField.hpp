#pragma once
// The air velocity field of a scenario. velocity_W(t_s, p_W) is a pure query (called several
// times per tick: at the vehicle, along the rod, at the mass); stateful fields (Dryden
// turbulence) move forward only in advanceTo(t_s), which the owner calls once per tick, before
// sampling. See engine/AERO.md.

#include <Eigen/Core>
#include <string_view>

namespace slungsim {

class WindField {
 public:
  virtual ~WindField() = default;
  /// Air velocity [m/s, world] at world point p_W [m] and time t_s [s].
  virtual Eigen::Vector3d velocity_W(double t_s, const Eigen::Vector3d& p_W) const = 0;
  /// Advances internal state to time t_s (non-decreasing). Stateless fields ignore it.
  virtual void advanceTo(double /*t_s*/) {}
  virtual std::string_view name() const = 0;
};

}  // namespace slungsim
