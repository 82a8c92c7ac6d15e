#include "engine/CompositeWind.hpp"

#include <stdexcept>

namespace slungsim {

CompositeWind::CompositeWind(std::vector<std::shared_ptr<WindField>> parts) {
  for (auto& part : parts) add(std::move(part));
}

void CompositeWind::add(std::shared_ptr<WindField> part) {
  if (!part) throw std::invalid_argument("CompositeWind: part must not be null");
  parts_.push_back(std::move(part));
}

Eigen::Vector3d CompositeWind::velocity_W(double t_s, const Eigen::Vector3d& p_W) const {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const auto& part : parts_) sum += part->velocity_W(t_s, p_W);
  return sum;
}

void CompositeWind::advanceTo(double t_s) {
  for (const auto& part : parts_) part->advanceTo(t_s);
}

}  // namespace slungsim
