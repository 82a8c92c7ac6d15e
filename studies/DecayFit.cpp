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

}  // namespace

DecayEstimate DecayFit::fit(const std::vector<double>& t_s, const std::vector<double>& x,
                            const DecayFitOptions& options) {
  if (t_s.size() != x.size()) throw std::invalid_argument("DecayFit: t_s and x differ in length");
  for (std::size_t i = 1; i < t_s.size(); ++i) {
    if (!(t_s[i] > t_s[i - 1])) throw std::invalid_argument("DecayFit: t_s must increase");
  }
  if (!(options.hysteresis_rad > 0.0)) {
    throw std::invalid_argument("DecayFit: hysteresis_rad must be > 0");
  }
  DecayEstimate out;
  std::size_t lo = 0;
  while (lo < t_s.size() && t_s[lo] < options.start_s) ++lo;
  std::size_t hi = lo;  // one past the last sample in the window
  while (hi < t_s.size() && t_s[hi] <= options.end_s) ++hi;
  if (hi <= lo) return out;
  for (std::size_t i = lo; i < hi; ++i) {
    if (std::isfinite(x[i])) out.peak_abs_rad = std::max(out.peak_abs_rad, std::abs(x[i]));
  }

  // Turning points with hysteresis: a maximum is confirmed when the signal has dropped
  // hysteresis_rad below the running maximum (and symmetrically for minima).
  std::vector<Extremum> ext;
  if (options.start_is_extremum) ext.push_back({t_s[lo], x[lo]});
  const double h = options.hysteresis_rad;
  std::size_t cand = lo;
  int dir = 0;  // +1: rising (tracking a maximum), -1: falling (tracking a minimum)
  for (std::size_t i = lo + 1; i < hi; ++i) {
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
        ext.push_back(refine(t_s, x, cand, lo, hi - 1));
        dir = -1;
        cand = i;
      }
    } else {
      if (x[i] < x[cand]) {
        cand = i;
      } else if (x[i] > x[cand] + h) {
        ext.push_back(refine(t_s, x, cand, lo, hi - 1));
        dir = +1;
        cand = i;
      }
    }
  }
  for (const Extremum& e : ext) {
    out.extremum_times_s.push_back(e.t_s);
    out.extremum_values.push_back(e.value);
  }

  // Equilibrium: Aitken's delta-squared on the last three extrema, else the tail mean.
  double c = std::numeric_limits<double>::quiet_NaN();
  if (ext.size() >= 3) {
    const std::size_t n = ext.size();
    const double d1 = ext[n - 2].value - ext[n - 3].value;
    const double d2 = ext[n - 1].value - ext[n - 2].value;
    if (d1 * d2 < 0.0) c = ext[n - 2].value - d1 * d2 / (d2 - d1);
  }
  if (!std::isfinite(c)) {
    const std::size_t tail = lo + (hi - lo) * 3 / 4;
    double sum = 0.0;
    int count = 0;
    for (std::size_t i = tail; i < hi; ++i) {
      if (std::isfinite(x[i])) {
        sum += x[i];
        ++count;
      }
    }
    c = count > 0 ? sum / count : 0.0;
  }
  out.equilibrium_rad = c;

  // Amplitudes: at each interior turning point, its distance from the mean of its two
  // neighbours, a_k = |x_k - (x_{k-1} + x_{k+1}) / 2|, while the swing crosses the equilibrium,
  // keeps its trend and is above the noise floor. For A e^{-sigma t} cos(w t + phi) + c + d t
  // this is A_k (1 + cosh(sigma T / 2)): it decays exactly as e^{-sigma t} and is immune to a
  // constant or linearly moving equilibrium (after an abrupt stop the vehicle is still braking
  // and returning, and the swing centre moves with it).
  std::vector<double> tau, ln_a;
  int trend = 0;  // -1 decaying, +1 growing
  for (std::size_t k = 1; k + 1 < ext.size(); ++k) {
    const double dev_prev = ext[k - 1].value - c, dev = ext[k].value - c,
                 dev_next = ext[k + 1].value - c;
    if (dev * dev_prev >= 0.0 || dev * dev_next >= 0.0) break;  // no longer swinging through c
    const double a = std::abs(ext[k].value - 0.5 * (ext[k - 1].value + ext[k + 1].value));
    if (tau.empty()) {
      out.first_amplitude_rad = a;
    } else {
      const int step = a < std::exp(ln_a.back()) ? -1 : +1;
      if (trend == 0) trend = step;
      if (step != trend) break;
    }
    if (a < options.min_amplitude_rad ||
        a < options.min_relative_amplitude * out.first_amplitude_rad) {
      break;
    }
    tau.push_back(ext[k].t_s);
    ln_a.push_back(std::log(a));
  }
  out.amplitudes_used = static_cast<int>(tau.size());
  if (out.amplitudes_used < std::max(2, options.min_amplitudes)) return out;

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
  out.valid = true;
  return out;
}

}  // namespace slungsim
