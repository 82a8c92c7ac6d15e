#include "studies/DecayFit.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>

namespace slungsim {
namespace {

struct Extremum {
  double t_s;
  double value;
};

/// Vertex of the parabola through three samples around index c (c-1, c, c+1); falls back to
/// the sample itself when the neighbours are missing or the vertex leaves their interval.
Extremum refine(const std::vector<double>& t, const std::vector<double>& x, std::size_t c,
                std::size_t lo, std::size_t hi) {
  if (c <= lo || c + 1 > hi) return {t[c], x[c]};
  const double u0 = t[c - 1] - t[c], u2 = t[c + 1] - t[c];
  const double y0 = x[c - 1], y1 = x[c], y2 = x[c + 1];
  // y = y1 + b u + a u^2 through (u0, y0), (0, y1), (u2, y2).
  const double d0 = (y0 - y1) / u0, d2 = (y2 - y1) / u2;
  const double a = (d2 - d0) / (u2 - u0);
  const double b = d0 - a * u0;
  if (!(std::abs(a) > 0.0)) return {t[c], x[c]};
  const double u = -b / (2.0 * a);
  if (u < u0 || u > u2) return {t[c], x[c]};
  return {t[c] + u, y1 + b * u + a * u * u};
}

/// The samples [lo, hi) inside the options' time window.
struct Window {
  std::size_t lo = 0;
  std::size_t hi = 0;  ///< one past the last sample in the window
};

void checkInputs(const std::vector<double>& t_s, const std::vector<double>& x,
                 const DecayFitOptions& options) {
  if (t_s.size() != x.size()) throw std::invalid_argument("DecayFit: t_s and x differ in length");
  for (std::size_t i = 1; i < t_s.size(); ++i) {
    if (!(t_s[i] > t_s[i - 1])) throw std::invalid_argument("DecayFit: t_s must increase");
  }
  if (!(options.hysteresis_rad > 0.0)) {
    throw std::invalid_argument("DecayFit: hysteresis_rad must be > 0");
  }
}

Window windowOf(const std::vector<double>& t_s, const DecayFitOptions& options) {
  Window w;
  while (w.lo < t_s.size() && t_s[w.lo] < options.start_s) ++w.lo;
  w.hi = w.lo;
  while (w.hi < t_s.size() && t_s[w.hi] <= options.end_s) ++w.hi;
  return w;
}

double peakAbs(const std::vector<double>& x, Window w) {
  double peak = 0.0;
  for (std::size_t i = w.lo; i < w.hi; ++i) {
    if (std::isfinite(x[i])) peak = std::max(peak, std::abs(x[i]));
  }
  return peak;
}

/// Turning points with hysteresis: a maximum is confirmed when the signal has dropped
/// hysteresis_rad below the running maximum (and symmetrically for minima). Stops at the first
/// non-finite sample.
std::vector<Extremum> turningPoints(const std::vector<double>& t_s, const std::vector<double>& x,
                                    Window w, const DecayFitOptions& options) {
  std::vector<Extremum> ext;
  if (options.start_is_extremum) ext.push_back({t_s[w.lo], x[w.lo]});
  const double h = options.hysteresis_rad;
  std::size_t cand = w.lo;
  int dir = 0;  // +1: rising (tracking a maximum), -1: falling (tracking a minimum)
  for (std::size_t i = w.lo + 1; i < w.hi; ++i) {
    if (!std::isfinite(x[i])) break;
    if (dir == 0) {
      if (x[i] > x[cand] + h) {
        dir = +1;
        cand = i;
      } else if (x[i] < x[cand] - h) {
        dir = -1;
        cand = i;
      }
    } else if (dir > 0) {
      if (x[i] > x[cand]) {
        cand = i;
      } else if (x[i] < x[cand] - h) {
        ext.push_back(refine(t_s, x, cand, w.lo, w.hi - 1));
        dir = -1;
        cand = i;
      }
    } else {
      if (x[i] < x[cand]) {
        cand = i;
      } else if (x[i] > x[cand] + h) {
        ext.push_back(refine(t_s, x, cand, w.lo, w.hi - 1));
        dir = +1;
        cand = i;
      }
    }
  }
  return ext;
}

/// The equilibrium c: Aitken's delta-squared on the last three extrema, else the mean of the
/// finite samples in the last quarter of the window (0 if there are none).
double equilibrium(const std::vector<Extremum>& ext, const std::vector<double>& x, Window w) {
  if (ext.size() >= 3) {
    const std::size_t n = ext.size();
    const double d1 = ext[n - 2].value - ext[n - 3].value;
    const double d2 = ext[n - 1].value - ext[n - 2].value;
    if (d1 * d2 < 0.0) {
      const double c = ext[n - 2].value - d1 * d2 / (d2 - d1);
      if (std::isfinite(c)) return c;
    }
  }
  const std::size_t tail = w.lo + (w.hi - w.lo) * 3 / 4;
  double sum = 0.0;
  int count = 0;
  for (std::size_t i = tail; i < w.hi; ++i) {
    if (std::isfinite(x[i])) {
      sum += x[i];
      ++count;
    }
  }
  return count > 0 ? sum / count : 0.0;
}

/// The usable peak amplitudes p_k, at the times of their turning points.
struct Amplitudes {
  std::vector<double> t_s;
  std::vector<double> ln_a;
  double first_rad = DecayEstimate::kNaN;  ///< p_0, also when it alone is below the floor
};

/// Amplitudes: at each interior turning point, its distance from the mean of its two
/// neighbours, a_k = |x_k - (x_{k-1} + x_{k+1}) / 2|, while the swing crosses the equilibrium,
/// keeps its trend and is above the noise floor. For A e^{-sigma t} cos(w t + phi) + c + d t
/// this is A_k (1 + cosh(sigma T / 2)): it decays exactly as e^{-sigma t} and is immune to a
/// constant or linearly moving equilibrium (after an abrupt stop the vehicle is still braking
/// and returning, and the swing centre moves with it).
Amplitudes swingAmplitudes(const std::vector<Extremum>& ext, double c,
                           const DecayFitOptions& options) {
  Amplitudes out;
  int trend = 0;  // -1 decaying, +1 growing
  for (std::size_t k = 1; k + 1 < ext.size(); ++k) {
    const double dev_prev = ext[k - 1].value - c, dev = ext[k].value - c,
                 dev_next = ext[k + 1].value - c;
    if (dev * dev_prev >= 0.0 || dev * dev_next >= 0.0) break;  // no longer swinging through c
    const double a = std::abs(ext[k].value - 0.5 * (ext[k - 1].value + ext[k + 1].value));
    if (out.t_s.empty()) {
      out.first_rad = a;
    } else {
      const int step = a < std::exp(out.ln_a.back()) ? -1 : +1;
      if (trend == 0) trend = step;
      if (step != trend) break;
    }
    if (a < options.min_amplitude_rad || a < options.min_relative_amplitude * out.first_rad) {
      break;
    }
    out.t_s.push_back(ext[k].t_s);
    out.ln_a.push_back(std::log(a));
  }
  return out;
}

/// Fits ln p_k = b - sigma t_k by least squares and takes the mean logarithmic decrement and
/// the damped period; needs at least two amplitudes.
void fitDecay(const Amplitudes& amplitudes, DecayEstimate& out) {
  const std::vector<double>& tau = amplitudes.t_s;
  const std::vector<double>& ln_a = amplitudes.ln_a;
  const double n = static_cast<double>(tau.size());
  double mean_t = 0.0, mean_y = 0.0;
  for (std::size_t k = 0; k < tau.size(); ++k) {
    mean_t += tau[k] / n;
    mean_y += ln_a[k] / n;
  }
  double stt = 0.0, sty = 0.0;
  for (std::size_t k = 0; k < tau.size(); ++k) {
    stt += (tau[k] - mean_t) * (tau[k] - mean_t);
    sty += (tau[k] - mean_t) * (ln_a[k] - mean_y);
  }
  out.decay_rate_1_s = -sty / stt;
  double rate_sum = 0.0, spacing_sum = 0.0;
  for (std::size_t k = 0; k + 1 < tau.size(); ++k) {
    const double dt = tau[k + 1] - tau[k];
    rate_sum += (ln_a[k] - ln_a[k + 1]) / dt;
    spacing_sum += dt;
  }
  out.log_decrement_rate_1_s = rate_sum / (n - 1.0);
  out.damped_period_s = 2.0 * spacing_sum / (n - 1.0);
}

}  // namespace

DecayEstimate DecayFit::fit(const std::vector<double>& t_s, const std::vector<double>& x,
                            const DecayFitOptions& options) {
  checkInputs(t_s, x, options);
  DecayEstimate out;
  const Window w = windowOf(t_s, options);
  if (w.hi <= w.lo) return out;
  out.peak_abs_rad = peakAbs(x, w);

  const std::vector<Extremum> ext = turningPoints(t_s, x, w, options);
  for (const Extremum& e : ext) {
    out.extremum_times_s.push_back(e.t_s);
    out.extremum_values.push_back(e.value);
  }
  out.equilibrium_rad = equilibrium(ext, x, w);

  const Amplitudes amplitudes = swingAmplitudes(ext, out.equilibrium_rad, options);
  out.first_amplitude_rad = amplitudes.first_rad;
  out.amplitudes_used = static_cast<int>(amplitudes.t_s.size());
  if (out.amplitudes_used < std::max(2, options.min_amplitudes)) return out;
  fitDecay(amplitudes, out);
  out.valid = true;
  return out;
}

}  // namespace slungsim
