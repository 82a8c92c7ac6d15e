#pragma once
// Internal to studies/: what the drag-effect study (studies/DragStudy.hpp) writes from its cases:
// the CSV, the Markdown tables, and with figures the decay-rate plots and their data.

#include <string>
#include <vector>

#include "studies/DragStudy.hpp"

namespace slungsim::drag_study {

inline constexpr const char* kInitialSwing = "initial_swing";
inline constexpr const char* kAbruptStop = "abrupt_stop";

/// drag_study.csv: DragStudy::columns(), a row per case, numbers in shortest round-trip form.
std::string csvText(const std::vector<DragStudyCase>& cases);

/// drag_study.md: the base scenario and overrides, then per excitation a table of decay rates
/// (a row per C_d*A, a column per wind speed and gain) with the linear drag estimate
/// rho C_dA V / (2 m) for the payload mass `mass_kg` and air density `rho_kg_m3`.
std::string markdownText(const DragStudyOptions& options, const std::string& path,
                         const std::vector<DragStudyCase>& cases, double mass_kg, double rho_kg_m3);

/// DIR/drag_study.csv and .md, and with figures each excitation's .dat (renamed in together),
/// then the figures drawn from them.
void writeOutputs(const DragStudyOptions& options, const DragStudyResult& out, double mass_kg,
                  double rho_kg_m3);

}  // namespace slungsim::drag_study
