#include "controllers/DecentralizedTeam.hpp"

#include <stdexcept>

namespace slungsim {

DecentralizedTeam::DecentralizedTeam(const TeamPlantModel& plant,
                                     std::vector<std::unique_ptr<Controller>> laws)
    : plant_(plant), laws_(std::move(laws)) {
  checkTeamPlant(plant_);
  if (laws_.size() != plant_.size()) {
    throw std::invalid_argument("decentralized team: " + std::to_string(plant_.size()) +
                                " vehicles need as many laws, got " + std::to_string(laws_.size()));
  }
  bool same = true;
  for (std::size_t i = 0; i < laws_.size(); ++i) {
    if (laws_[i] == nullptr) {
      throw std::invalid_argument("decentralized team: law " + std::to_string(i) + " is null");
    }
    same = same && laws_[i]->name() == laws_[0]->name();
  }
  name_ = same ? "decentralized:" + std::string(laws_[0]->name()) : "decentralized";
}

Reference DecentralizedTeam::vehicleReference(std::size_t i, const Reference& ref) const {
  Reference r = ref;
  r.p_W += formationOffset_W(plant_, i, ref.yaw_rad);
  return r;
}

void DecentralizedTeam::update(std::span<const Observation> vehicles, const TeamPayloadState&,
                               const Reference& payload_reference, std::span<Command> commands) {
  checkTeamSizes(plant_, vehicles.size(), commands.size(), name_);
  // A non-finite reference stays non-finite after the shift, so each law's own fail-safe acts.
  for (std::size_t i = 0; i < laws_.size(); ++i) {
    commands[i] = laws_[i]->update(vehicles[i], vehicleReference(i, payload_reference));
  }
}

void DecentralizedTeam::reset() {
  for (const std::unique_ptr<Controller>& law : laws_) law->reset();
}

std::unique_ptr<TeamController> DecentralizedTeam::clone() const {
  std::vector<std::unique_ptr<Controller>> copies;
  copies.reserve(laws_.size());
  for (const std::unique_ptr<Controller>& law : laws_) {
    std::unique_ptr<Controller> copy = law->clone();
    if (copy == nullptr) return nullptr;
    copies.push_back(std::move(copy));
  }
  return std::make_unique<DecentralizedTeam>(plant_, std::move(copies));
}

}  // namespace slungsim
