#pragma once
// The adaptor that flies a team with N single-vehicle laws (any registered Controller, one per
// vehicle, not necessarily the same law): vehicle i flies the payload reference shifted by its
// formation offset,
//   p_i,ref = p_ref + offset_i,  offset_i = R_z(yaw_ref) attachment_P_m[i] + (L_i + h_i) e_z,
// (formationOffset_W: the lines plumb and the payload level at rest), with the reference's
// velocity, acceleration and yaw shared. Each law sees its own Observation unchanged: its
// alpha/beta are those of its own line at the vehicle's attachment, so alpha feedback damps each
// line's swing. The team's payload state is not used. A point mass (every attachment at the
// CoM) gives every vehicle the same offset: fly it with the cooperative law and a splay angle.

#include <string>
#include <vector>

#include "controllers/TeamController.hpp"

namespace slungsim {

class DecentralizedTeam final : public TeamController {
 public:
  /// One law per vehicle (non-null); throws std::invalid_argument for a bad plant
  /// (checkTeamPlant) or a law count that is not the vehicle count.
  DecentralizedTeam(const TeamPlantModel& plant, std::vector<std::unique_ptr<Controller>> laws);
  void update(std::span<const Observation> vehicles, const TeamPayloadState& payload,
              const Reference& payload_reference, std::span<Command> commands) override;
  void reset() override;
  /// "decentralized:<law>" when every vehicle flies the same law, else "decentralized".
  std::string_view name() const override { return name_; }
  /// A deep copy (every law cloned with its state), or null when some law cannot be copied.
  std::unique_ptr<TeamController> clone() const override;

  std::size_t size() const { return laws_.size(); }
  const Controller& law(std::size_t i) const { return *laws_.at(i); }
  /// The reference vehicle i flies for the payload reference `payload_reference`.
  Reference vehicleReference(std::size_t i, const Reference& payload_reference) const;

 private:
  TeamPlantModel plant_;
  std::vector<std::unique_ptr<Controller>> laws_;
  std::string name_;
};

}  // namespace slungsim
