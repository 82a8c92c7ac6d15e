#include "engine/AeroFields.hpp"

#include "engine/CompositeWind.hpp"
#include "engine/ConstantWind.hpp"
#include "engine/DiscreteGust.hpp"
#include "engine/QuadraticDrag.hpp"
#include "engine/RotorDrag.hpp"
#include "engine/ShearProfile.hpp"
#include "engine/WindProbe.hpp"

namespace slungsim {

AeroFields makeAeroFields(const AeroParams& params, const RandomStreams& streams) {
  params.validate();
  AeroFields result;
  const WindParams& w = params.wind;

  if (w.enabled()) {
    auto composite = std::make_shared<CompositeWind>();
    const Eigen::Vector3d mean_W = w.mean.resolvedVelocity_W_m_s();
    if (w.mean.enabled()) {
      std::shared_ptr<WindField> mean = std::make_shared<ConstantWind>(mean_W);
      if (w.shear.kind != ShearKind::None) {
        mean = std::make_shared<ShearProfile>(std::move(mean), w.shear);
      }
      composite->add(std::move(mean));
    }
    for (const GustParams& gust : w.gusts) composite->add(std::make_shared<DiscreteGust>(gust));
    if (w.turbulence.enabled()) {
      result.turbulence =
          std::make_shared<DrydenTurbulence>(w.turbulence, mean_W, streams.stream("turbulence"));
      composite->add(result.turbulence);
    }
    result.wind = composite;
    result.fields.push_back(std::make_unique<WindProbe>(result.wind));
  }

  const DragParams& d = params.drag;
  if (d.vehicleEnabled() || d.massEnabled() || d.rodEnabled()) {
    result.fields.push_back(std::make_unique<QuadraticDrag>(d, result.wind));
  }
  if (d.rotorEnabled()) {
    result.fields.push_back(
        std::make_unique<RotorDrag>(d.rotor_drag_coefficients_B_N_s_m, result.wind));
  }
  return result;
}

}  // namespace slungsim
