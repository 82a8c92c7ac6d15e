#include "render/scenario/ScenarioScene.hpp"

#include <algorithm>

#include "render/SceneBlock.hpp"
#include "worlds/SceneSummary.hpp"

namespace slungsim {

SceneInfo sceneInfoFor(const Scenario& sc) {
  const nlohmann::ordered_json summary = {{"scenario", sc.name}, {"scene", sceneSummary(sc)}};
  SceneInfo info = sceneFromSummary(summary, "scenario '" + sc.name + "'").scene;
  const auto reference = makeReference(sc.reference);
  const double duration = sc.setup.sim.duration_s;
  const int n = static_cast<int>(std::clamp(duration * 20.0, 2.0, 4000.0));
  info.reference_path_W.reserve(static_cast<std::size_t>(n) + 1);
  for (int i = 0; i <= n; ++i) {
    const Eigen::Vector3d p = reference->at(duration * i / n).p_W;
    if (p.allFinite()) info.reference_path_W.push_back(p);
  }
  return info;
}

}  // namespace slungsim
