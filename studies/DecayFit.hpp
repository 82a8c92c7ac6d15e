#pragma once
// Decay-rate estimator for a swing (the drag-effect study, issue 3). From a sampled signal x(t)
// (the slung angle alpha) in a time window it
//  1. finds the turning points (extrema, with hysteresis against jitter; refined by a parabola
//     through the three samples around each),
//  2. estimates the equilibrium c the swing decays to (e.g. the drag angle in a steady wind) from
//     the last three extrema by Aitken's delta-squared formula, exact for a damped sinusoid plus
//     a constant (fewer extrema: the mean of the last quarter of the window),
//  3. takes at each interior turning point the amplitude p_k = |x_k - (x_{k-1} + x_{k+1})/2|
//     (its distance from the mean of its neighbours) while the swing still crosses c, keeps the
//     trend (decaying or growing) and stays above a noise floor; for a damped sinusoid this is
//     proportional to its envelope and immune to a constant or linearly moving equilibrium (the
//     swing after an abrupt stop, while the vehicle still brakes and returns),
//  4. fits ln p_k = b - sigma t_k by least squares: sigma is the decay rate [1/s].
// Cross-check: the logarithmic decrement, the mean of ln(p_k / p_{k+1}) / (t_{k+1} - t_k).
// For A e^{-sigma t} cos(w t + phi) + c both give sigma exactly (up to sampling).
#include <limits>
#include <string>
#include <vector>

namespace slungsim {

struct DecayFitOptions {
  double start_s = 0.0;                                    ///< ignore samples before [s]
  double end_s = std::numeric_limits<double>::infinity();  ///< ignore samples after [s]
  /// A turning point is confirmed once the signal has moved this far back from it [rad]; it
  /// rejects jitter smaller than this.
  double hysteresis_rad = 1e-3;
  /// Amplitudes below this (absolute) end the fit: the swing has reached the noise floor [rad].
  double min_amplitude_rad = 2e-3;
  /// Amplitudes below this fraction of the first amplitude also end the fit [-].
  double min_relative_amplitude = 0.01;
  int min_amplitudes = 2;  ///< fewer usable peaks: no estimate (NaN); at least 2
  /// The first sample of the window is a turning point (a swing released from rest there).
  bool start_is_extremum = false;
};

struct DecayEstimate {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  bool valid = false;                    ///< false: too few turning points (rates are NaN)
  double decay_rate_1_s = kNaN;          ///< sigma from the log-linear least-squares fit
  double log_decrement_rate_1_s = kNaN;  ///< sigma from the mean logarithmic decrement
  double damped_period_s = kNaN;         ///< 2 x mean spacing of the turning points
  double first_amplitude_rad = kNaN;     ///< p_0 [rad]
  double equilibrium_rad = kNaN;         ///< c, the level the swing decays to [rad]
  double peak_abs_rad = 0.0;             ///< max |x| in the window [rad]
  int amplitudes_used = 0;               ///< number of peaks p_k in the fit
  std::vector<double> extremum_times_s;  ///< turning points found (refined), all of them
  std::vector<double> extremum_values;   ///< x at those turning points
};

class DecayFit {
 public:
  /// `t_s` increasing, same length as `x`; throws std::invalid_argument otherwise.
  static DecayEstimate fit(const std::vector<double>& t_s, const std::vector<double>& x,
                           const DecayFitOptions& options = {});
};

}  // namespace slungsim
