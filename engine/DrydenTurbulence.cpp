#include "engine/DrydenTurbulence.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace slungsim {

namespace {

constexpr double kFeetPerMetre = 1.0 / 0.3048;

/// J_n(x) = int_0^x u^n exp(-2u) du, n = 0, 1, 2, accurate for all x >= 0 (series for small x,
/// where the closed forms cancel).
std::array<double, 3> expMoments(double x) {
  std::array<double, 3> j{};
  const double y = 2.0 * x;
  if (y < 1.0) {
    for (int n = 0; n < 3; ++n) {
      double term = std::pow(x, n + 1);  // (-2)^k x^(n+k+1) / k!
      double sum = 0.0;
      for (int k = 0; k < 40; ++k) {
        sum += term / (n + k + 1);
        term *= -y / (k + 1);
        if (std::abs(term) < 1e-18 * std::abs(sum)) break;
      }
      j[n] = sum;
    }
  } else {
    const double e = std::exp(-y);
    j[0] = -std::expm1(-y) / 2.0;
    j[1] = (1.0 - e * (1.0 + y)) / 4.0;
    j[2] = (2.0 - e * (2.0 + 2.0 * y + y * y)) / 8.0;
  }
  return j;
}

void checkVector(const char* field, const Eigen::Vector3d& v, bool strictly_positive) {
  if (!v.allFinite() || (v.array() < 0.0).any() ||
      (strictly_positive && !(v.array() > 0.0).all())) {
    throw std::invalid_argument(
        std::string("wind.turbulence.") + field +
        (strictly_positive ? " must have every component > 0" : " must have every component >= 0"));
  }
}

Eigen::Vector3d paramsSigma(const DrydenParams& p) {
  WindParams wind;
  wind.turbulence = p;
  wind.validate();
  return (p.sigma_m_s.array() > 0.0).any()
             ? p.sigma_m_s
             : DrydenTurbulence::milLowAltitudeSigmas_m_s(p.altitude_m, p.wind20ft_m_s);
}

Eigen::Vector3d paramsScale(const DrydenParams& p) {
  return p.scale_length_m.isZero(0.0) ? DrydenTurbulence::milLowAltitudeScaleLengths_m(p.altitude_m)
                                      : p.scale_length_m;
}

double paramsAirspeed(const DrydenParams& p, const Eigen::Vector3d& mean_wind_W) {
  return p.airspeed_m_s > 0.0 ? p.airspeed_m_s : mean_wind_W.head<2>().norm();
}

}  // namespace

DrydenTurbulence::DrydenTurbulence(const Eigen::Vector3d& sigma_m_s,
                                   const Eigen::Vector3d& scale_length_m, double airspeed_m_s,
                                   double min_airspeed_m_s, const Eigen::Matrix3d& R_WT,
                                   std::mt19937_64 rng, double t0_s)
    : sigma_m_s_(sigma_m_s),
      scale_length_m_(scale_length_m),
      min_airspeed_m_s_(min_airspeed_m_s),
      R_WT_(R_WT),
      rng_(std::move(rng)),
      t_s_(t0_s) {
  checkVector("sigma_m_s", sigma_m_s, false);
  checkVector("scale_length_m", scale_length_m, true);
  if (!std::isfinite(min_airspeed_m_s) || !(min_airspeed_m_s > 0.0)) {
    throw std::invalid_argument("wind.turbulence.min_airspeed_m_s must be > 0");
  }
  if (!R_WT.allFinite() || !(R_WT.transpose() * R_WT).isIdentity(1e-9)) {
    throw std::invalid_argument("DrydenTurbulence: R_WT must be a rotation");
  }
  if (!std::isfinite(t0_s)) throw std::invalid_argument("DrydenTurbulence: t0_s must be finite");
  setAirspeed_m_s(airspeed_m_s);
  // Start from the stationary distribution (unit variance in normalised coordinates).
  z_u_ = normal();
  for (auto& z : z_vw_) z = Eigen::Vector2d(normal(), normal());
}

DrydenTurbulence::DrydenTurbulence(const DrydenParams& params,
                                   const Eigen::Vector3d& mean_wind_W_m_s, std::mt19937_64 rng,
                                   double t0_s)
    : DrydenTurbulence(paramsSigma(params), paramsScale(params),
                       paramsAirspeed(params, mean_wind_W_m_s), params.min_airspeed_m_s,
                       turbulenceAxes_W(mean_wind_W_m_s), std::move(rng), t0_s) {}

void DrydenTurbulence::setAirspeed_m_s(double airspeed_m_s) {
  if (!std::isfinite(airspeed_m_s) || airspeed_m_s < 0.0) {
    throw std::invalid_argument("wind.turbulence.airspeed_m_s must be >= 0");
  }
  airspeed_m_s_ = std::max(airspeed_m_s, min_airspeed_m_s_);
}

Eigen::Vector3d DrydenTurbulence::velocity_T_m_s() const {
  constexpr double kSqrt3 = 1.7320508075688772;
  return Eigen::Vector3d(sigma_m_s_.x() * z_u_,
                         sigma_m_s_.y() * 0.5 * (z_vw_[0].x() + kSqrt3 * z_vw_[0].y()),
                         sigma_m_s_.z() * 0.5 * (z_vw_[1].x() + kSqrt3 * z_vw_[1].y()));
}

Eigen::Vector3d DrydenTurbulence::velocity_W(double, const Eigen::Vector3d&) const {
  return R_WT_ * velocity_T_m_s();
}

void DrydenTurbulence::updateCoefficients(double dt_s) {
  if (dt_s == cached_dt_s_ && airspeed_m_s_ == cached_airspeed_m_s_) return;
  cached_dt_s_ = dt_s;
  cached_airspeed_m_s_ = airspeed_m_s_;
  // u: z <- a z + sqrt(1 - a^2) n, a = exp(-dt/T_u)  (exact for the OU process).
  const double x_u = dt_s * airspeed_m_s_ / scale_length_m_.x();
  phi_u_ = std::exp(-x_u);
  noise_u_ = std::sqrt(-std::expm1(-2.0 * x_u));
  // v, w: x'' + 2a x' + a^2 x = white noise, a = 1/T; normalised so the stationary covariance
  // is I: Phi = e^{-x} [[1+x, x], [-x, 1-x]], Q = 4 [[J2, J1-J2], [J1-J2, J0-2J1+J2]], x = dt/T.
  for (int axis = 0; axis < 2; ++axis) {
    const double x = dt_s * airspeed_m_s_ / scale_length_m_[axis + 1];
    const double e = std::exp(-x);
    phi_vw_[axis] << e * (1.0 + x), e * x, -e * x, e * (1.0 - x);
    const auto j = expMoments(x);
    const double q11 = 4.0 * j[2];
    const double q12 = 4.0 * (j[1] - j[2]);
    const double q22 = 4.0 * (j[0] - 2.0 * j[1] + j[2]);
    const double l11 = std::sqrt(q11);
    const double l21 = l11 > 0.0 ? q12 / l11 : 0.0;
    const double l22 = std::sqrt(std::max(0.0, q22 - l21 * l21));
    chol_vw_[axis] << l11, 0.0, l21, l22;
  }
}

void DrydenTurbulence::advanceTo(double t_s) {
  if (!std::isfinite(t_s) || t_s < t_s_) {
    throw std::invalid_argument("DrydenTurbulence::advanceTo: t_s must not decrease");
  }
  const double dt_s = t_s - t_s_;
  if (dt_s == 0.0) return;
  updateCoefficients(dt_s);
  z_u_ = phi_u_ * z_u_ + noise_u_ * normal();
  for (int axis = 0; axis < 2; ++axis) {
    const Eigen::Vector2d n(normal(), normal());
    z_vw_[axis] = phi_vw_[axis] * z_vw_[axis] + chol_vw_[axis] * n;
  }
  t_s_ = t_s;
}

double DrydenTurbulence::normal() {
  if (has_spare_) {
    has_spare_ = false;
    return spare_normal_;
  }
  constexpr double kTwoPow53 = 9007199254740992.0;
  const double u1 = (static_cast<double>(rng_() >> 11) + 1.0) / kTwoPow53;  // (0, 1]
  const double u2 = static_cast<double>(rng_() >> 11) / kTwoPow53;          // [0, 1)
  const double r = std::sqrt(-2.0 * std::log(u1));
  const double angle = 2.0 * std::numbers::pi * u2;
  spare_normal_ = r * std::sin(angle);
  has_spare_ = true;
  return r * std::cos(angle);
}

Eigen::Vector3d DrydenTurbulence::milLowAltitudeScaleLengths_m(double altitude_m) {
  const double h_ft = std::clamp(altitude_m * kFeetPerMetre, 10.0, 1000.0);
  const double l_uv_ft = h_ft / std::pow(0.177 + 0.000823 * h_ft, 1.2);
  return Eigen::Vector3d(l_uv_ft, l_uv_ft, h_ft) / kFeetPerMetre;
}

Eigen::Vector3d DrydenTurbulence::milLowAltitudeSigmas_m_s(double altitude_m, double wind20ft_m_s) {
  const double h_ft = std::clamp(altitude_m * kFeetPerMetre, 10.0, 1000.0);
  const double sigma_w = 0.1 * wind20ft_m_s;
  const double sigma_uv = sigma_w / std::pow(0.177 + 0.000823 * h_ft, 0.4);
  return Eigen::Vector3d(sigma_uv, sigma_uv, sigma_w);
}

Eigen::Matrix3d DrydenTurbulence::turbulenceAxes_W(const Eigen::Vector3d& mean_wind_W_m_s) {
  Eigen::Vector3d u(mean_wind_W_m_s.x(), mean_wind_W_m_s.y(), 0.0);
  const double norm = u.norm();
  u = norm > 1e-9 ? Eigen::Vector3d(u / norm) : Eigen::Vector3d::UnitX();
  const Eigen::Vector3d w = Eigen::Vector3d::UnitZ();
  Eigen::Matrix3d R;
  R.col(0) = u;
  R.col(1) = w.cross(u);
  R.col(2) = w;
  return R;
}

}  // namespace slungsim
