#pragma once
// The lines `slungsim run` prints after a run: what ran, how it ended, the swing metrics (with
// the lateral swing for a 3-D run, each abrupt stop's response measured from the stop, as
// summary.json gives them) and the warnings a study must not read as physics. A value that never
// happened reads "never" (a swing that does not settle) or "n/a" (a window the run ends before).

#include <string>

#include "worlds/Scenario.hpp"
#include "worlds/ScenarioRunner.hpp"

namespace slungsim {

/// |beta| above this (or a lateral reference) makes a run 3-D for the printed line, as for the
/// default plot panels (figures/PlotPanels).
constexpr double kLateralSwingShown_rad = 0.01;

/// Every line, each ending in '\n'; warnings start with "warning: ".
std::string runReportText(const Scenario& scenario, const RunOutput& output);

}  // namespace slungsim
