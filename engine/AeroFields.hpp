#pragma once
// Builds the wind field and the drag force fields of a scenario from AeroParams.
// Per tick the owner calls advanceTo(t_s) once (steps the turbulence), then accumulate(...)
// (or each field's accumulate) with the tick's kinematics.

#include <memory>
#include <vector>

#include "engine/AeroParams.hpp"
#include "engine/DrydenTurbulence.hpp"
#include "engine/ForceField.hpp"
#include "engine/RandomStreams.hpp"
#include "engine/WindField.hpp"

namespace slungsim {

struct AeroFields {
  /// Sum of (sheared) mean wind, gusts and turbulence; null when no wind is configured.
  std::shared_ptr<WindField> wind;
  /// The turbulence inside `wind`, for setAirspeed_m_s; null when none.
  std::shared_ptr<DrydenTurbulence> turbulence;
  /// WindProbe (if wind), QuadraticDrag (if any quadratic part), RotorDrag (if configured).
  std::vector<std::unique_ptr<ForceField>> fields;

  bool empty() const { return !wind && fields.empty(); }
  void advanceTo(double t_s) {
    if (wind) wind->advanceTo(t_s);
  }
  void accumulate(double t_s, const BodyKinematics& body, ForceAccumulator& out) const {
    for (const auto& field : fields) field->accumulate(t_s, body, out);
  }
};

/// Validates params (std::invalid_argument naming the field) and builds the fields; the
/// turbulence draws from streams.stream("turbulence"). Empty when nothing is configured.
AeroFields makeAeroFields(const AeroParams& params, const RandomStreams& streams);

}  // namespace slungsim
