#pragma once
// The SceneInfo of a live render (`slungsim render`, `run --video`, the benches): the scenario's
// "scene" block of summary.json (worlds/SceneSummary.hpp) read by the same function a replay uses
// (render/SceneBlock.hpp), plus the reference path sampled over the duration. A live run and its
// replay therefore draw the same geometry, names, payload and ground.

#include "render/SceneInfo.hpp"
#include "worlds/Scenario.hpp"

namespace slungsim {

/// Names, geometry (rod, arm, hinge offset, bob radius, rotor hubs), payload, ground and the
/// reference path: 20 points per second of the duration (at least 2, at most 4000 intervals),
/// the non-finite ones left out.
SceneInfo sceneInfoFor(const Scenario& scenario);

}  // namespace slungsim
