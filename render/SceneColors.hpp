#pragma once
// Colours the scene and the HUD legend share (linear 0..1 RGB, as written to the framebuffer).

#include <Eigen/Core>

namespace slungsim::scene_colors {

inline const Eigen::Vector3f kTrail{1.0f, 0.80f, 0.15f};
inline const Eigen::Vector3f kReference{0.10f, 0.55f, 0.95f};
inline const Eigen::Vector3f kAxisX{0.80f, 0.18f, 0.15f};  ///< the ground's x axis line
inline const Eigen::Vector3f kAxisY{0.20f, 0.60f, 0.20f};  ///< the ground's y axis line
inline const Eigen::Vector3f kWind{0.15f, 0.70f, 0.95f};
inline const Eigen::Vector3f kGhost{0.55f, 0.80f, 1.0f};
inline const Eigen::Vector3f kContact{0.98f, 0.98f, 0.98f};   ///< ground contact rings
inline const Eigen::Vector3f kDropLine{0.72f, 0.36f, 0.86f};  ///< the ground cue (height line)

}  // namespace slungsim::scene_colors
