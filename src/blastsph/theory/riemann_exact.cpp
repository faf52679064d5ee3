// Exact Riemann solver for stiffened gases, after E. F. Toro, "Riemann Solvers and
// Numerical Methods for Fluid Dynamics", 3rd ed. (2009), chapter 4. See the header.
#include "blastsph/theory/riemann_exact.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace blastsph::theory {

namespace {

struct PressureFunction {
  double f;  // f_K(p)
  double df; // d f_K / dp
};

// Toro eqs. (4.6)-(4.8) and (4.37) in the shifted pressure P = p + p_inf_K.
PressureFunction pressure_function(double p, const RiemannSide& k, double ck) {
  const double g = k.gamma;
  const double P = p + k.p_inf;
  const double Pk = k.p + k.p_inf;
  if (P > Pk) { // shock
    const double a = 2.0 / ((g + 1.0) * k.rho);
    const double b = (g - 1.0) / (g + 1.0) * Pk;
    const double q = std::sqrt(a / (P + b));
    return {(P - Pk) * q, q * (1.0 - 0.5 * (P - Pk) / (P + b))};
  }
  // rarefaction (P may be 0: the vacuum limit f = -2 c / (g - 1))
  const double ratio = P / Pk;
  const double f = 2.0 * ck / (g - 1.0) * (std::pow(ratio, 0.5 * (g - 1.0) / g) - 1.0);
  const double df =
      P > 0.0 ? std::pow(ratio, -0.5 * (g + 1.0) / g) / (k.rho * ck)
              : std::numeric_limits<double>::infinity();
  return {f, df};
}

// Density behind the left/right wave (Toro eqs. 4.50, 4.53, 4.57, 4.60).
double star_density(double p_star, const RiemannSide& k) {
  const double g = k.gamma;
  const double ratio = (p_star + k.p_inf) / (k.p + k.p_inf);
  if (ratio > 1.0) {
    const double gm = (g - 1.0) / (g + 1.0);
    return k.rho * (ratio + gm) / (gm * ratio + 1.0);
  }
  return k.rho * std::pow(ratio, 1.0 / g);
}

void validate(const RiemannSide& k, const char* name) {
  const std::string side(name);
  if (!std::isfinite(k.rho) || !std::isfinite(k.u) || !std::isfinite(k.p) ||
      !std::isfinite(k.gamma) || !std::isfinite(k.p_inf))
    throw std::invalid_argument("ExactRiemann: non-finite " + side + " state");
  if (k.rho <= 0.0) throw std::invalid_argument("ExactRiemann: " + side + " rho <= 0");
  if (k.gamma <= 1.0) throw std::invalid_argument("ExactRiemann: " + side + " gamma <= 1");
  if (k.p + k.p_inf <= 0.0)
    throw std::invalid_argument("ExactRiemann: " + side + " p + p_inf <= 0");
}

} // namespace

ExactRiemann::ExactRiemann(RiemannSide left, RiemannSide right, double x0)
    : l_(left), r_(right), x0_(x0) {
  validate(l_, "left");
  validate(r_, "right");
  if (!std::isfinite(x0)) throw std::invalid_argument("ExactRiemann: non-finite x0");
  cl_ = std::sqrt(l_.gamma * (l_.p + l_.p_inf) / l_.rho);
  cr_ = std::sqrt(r_.gamma * (r_.p + r_.p_inf) / r_.rho);
  const double du = r_.u - l_.u;

  auto F = [&](double p) {
    const PressureFunction a = pressure_function(p, l_, cl_);
    const PressureFunction b = pressure_function(p, r_, cr_);
    return PressureFunction{a.f + b.f + du, a.df + b.df};
  };

  // Lowest admissible pressure: p + p_inf > 0 on both sides (P = 0 is vacuum).
  const double p_min = -std::min(l_.p_inf, r_.p_inf);
  // F is monotone increasing and concave (Toro 4.3.1): a root above p_min exists
  // iff F(p_min) < 0 (pressure positivity condition, Toro eq. 4.40, generalised).
  if (F(p_min).f >= 0.0)
    throw std::invalid_argument("ExactRiemann: data generate vacuum (p* + p_inf <= 0)");

  // Bracket [lo, hi] with F(lo) < 0 < F(hi).
  double lo = p_min;
  double hi = std::max(l_.p, r_.p); // > p_min since p_K + p_inf_K > 0
  while (F(hi).f <= 0.0) {
    lo = hi;
    hi = p_min + 2.0 * (hi - p_min);
    if (!std::isfinite(hi)) throw std::runtime_error("ExactRiemann: no pressure bracket");
  }
  // Initial guess: primitive-variable (PVRS, Toro eq. 4.47) in the shifted variable,
  // kept inside the bracket.
  const double p_pv = 0.5 * (l_.p + r_.p) - 0.125 * du * (l_.rho + r_.rho) * (cl_ + cr_);
  double p = (p_pv > lo && p_pv < hi) ? p_pv : 0.5 * (lo + hi);

  // Safeguarded Newton-Raphson (Toro 4.3.2): bisection whenever Newton leaves the bracket.
  // Converged relative to the distance from vacuum, which is the demanding scale
  // near cavitation, and relative to |p| otherwise; a converged Newton step is
  // taken before the bracket test (p has just become a bracket end: a step that
  // rounds to it would otherwise restart a bisection over the whole bracket).
  constexpr double eps = std::numeric_limits<double>::epsilon();
  auto converged = [&](double change, double at) {
    return change <= 1e-15 * (at - p_min) || change <= 4.0 * eps * std::abs(at);
  };
  for (int it = 0; it < 300; ++it) {
    const PressureFunction v = F(p);
    if (v.f == 0.0) break;
    if (v.f < 0.0) lo = p; else hi = p;
    double p_new = p - v.f / v.df;
    if (converged(std::abs(p_new - p), p)) {
      p = std::clamp(p_new, lo, hi);
      break;
    }
    if (!(p_new > lo && p_new < hi)) p_new = 0.5 * (lo + hi);
    const double change = std::abs(p_new - p);
    p = p_new;
    if (converged(change, p) || hi - lo <= 4.0 * eps * std::max(std::abs(lo), std::abs(hi))) break;
  }
  p_star_ = p;
  const PressureFunction fl = pressure_function(p, l_, cl_);
  const PressureFunction fr = pressure_function(p, r_, cr_);
  u_star_ = 0.5 * (l_.u + r_.u) + 0.5 * (fr.f - fl.f); // Toro eq. (4.9)

  rho_star_l_ = star_density(p_star_, l_);
  rho_star_r_ = star_density(p_star_, r_);
  left_shock_ = p_star_ + l_.p_inf > l_.p + l_.p_inf;
  right_shock_ = p_star_ + r_.p_inf > r_.p + r_.p_inf;

  const double gl = l_.gamma, gr = r_.gamma;
  if (left_shock_) { // Toro eq. (4.52)
    sl_head_ = sl_tail_ = l_.u - cl_ * std::sqrt((gl + 1.0) / (2.0 * gl) * (p_star_ + l_.p_inf) /
                                                     (l_.p + l_.p_inf) +
                                                 (gl - 1.0) / (2.0 * gl));
  } else { // Toro eqs. (4.55), (4.54)
    sl_head_ = l_.u - cl_;
    sl_tail_ = u_star_ - std::sqrt(gl * (p_star_ + l_.p_inf) / rho_star_l_);
  }
  if (right_shock_) { // Toro eq. (4.59)
    sr_head_ = sr_tail_ = r_.u + cr_ * std::sqrt((gr + 1.0) / (2.0 * gr) * (p_star_ + r_.p_inf) /
                                                     (r_.p + r_.p_inf) +
                                                 (gr - 1.0) / (2.0 * gr));
  } else { // Toro eqs. (4.62), (4.61)
    sr_head_ = r_.u + cr_;
    sr_tail_ = u_star_ + std::sqrt(gr * (p_star_ + r_.p_inf) / rho_star_r_);
  }
}

ExactRiemann::Sample ExactRiemann::make(double rho, double u, double p,
                                        const RiemannSide& mat) const {
  const double e = (p + mat.gamma * mat.p_inf) / ((mat.gamma - 1.0) * rho);
  return {rho, u, p, e};
}

ExactRiemann::Sample ExactRiemann::sample_left(double s) const {
  const double g = l_.gamma;
  if (left_shock_) {
    if (s <= sl_head_) return make(l_.rho, l_.u, l_.p, l_);
    return make(rho_star_l_, u_star_, p_star_, l_);
  }
  if (s <= sl_head_) return make(l_.rho, l_.u, l_.p, l_);
  if (s >= sl_tail_) return make(rho_star_l_, u_star_, p_star_, l_);
  // inside the left fan, Toro eq. (4.56)
  const double base = 2.0 / (g + 1.0) + (g - 1.0) / ((g + 1.0) * cl_) * (l_.u - s);
  const double rho = l_.rho * std::pow(base, 2.0 / (g - 1.0));
  const double u = 2.0 / (g + 1.0) * (cl_ + 0.5 * (g - 1.0) * l_.u + s);
  const double P = (l_.p + l_.p_inf) * std::pow(base, 2.0 * g / (g - 1.0));
  return make(rho, u, P - l_.p_inf, l_);
}

ExactRiemann::Sample ExactRiemann::sample_right(double s) const {
  const double g = r_.gamma;
  if (right_shock_) {
    if (s >= sr_head_) return make(r_.rho, r_.u, r_.p, r_);
    return make(rho_star_r_, u_star_, p_star_, r_);
  }
  if (s >= sr_head_) return make(r_.rho, r_.u, r_.p, r_);
  if (s <= sr_tail_) return make(rho_star_r_, u_star_, p_star_, r_);
  // inside the right fan, Toro eq. (4.63)
  const double base = 2.0 / (g + 1.0) - (g - 1.0) / ((g + 1.0) * cr_) * (r_.u - s);
  const double rho = r_.rho * std::pow(base, 2.0 / (g - 1.0));
  const double u = 2.0 / (g + 1.0) * (-cr_ + 0.5 * (g - 1.0) * r_.u + s);
  const double P = (r_.p + r_.p_inf) * std::pow(base, 2.0 * g / (g - 1.0));
  return make(rho, u, P - r_.p_inf, r_);
}

ExactRiemann::Sample ExactRiemann::sample(double x, double t) const {
  if (!(t >= 0.0)) throw std::invalid_argument("ExactRiemann::sample: t < 0");
  if (t == 0.0)
    return x <= x0_ ? make(l_.rho, l_.u, l_.p, l_) : make(r_.rho, r_.u, r_.p, r_);
  const double s = (x - x0_) / t;
  return s <= u_star_ ? sample_left(s) : sample_right(s);
}

} // namespace blastsph::theory
