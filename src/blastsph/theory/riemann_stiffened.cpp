// Exact two-material stiffened-gas Riemann solver; see riemann_stiffened.hpp and
// docs/theory/riemann_stiffened.md (Toro 2009, ch. 4, in the shifted pressure
// P = p + p_inf of each material).
#include "blastsph/theory/riemann_stiffened.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace blastsph::theory {

namespace {

struct Curve {
  double f;   // velocity change across the wave of side K at star pressure p
  double df;  // df/dp
};

// Wave curve f_K(p) of side K (Toro eqs. 4.6-4.8 with p -> p + p_inf,K).
// Shock (P > P_K): f = (P - P_K) / W_K with the mass flux
//   W_K = sqrt(rho_K ((g + 1)/2 P + (g - 1)/2 P_K)).
// Rarefaction: f = 2 c_K / (g - 1) ((P / P_K)^((g - 1)/(2 g)) - 1).
// P - P_K is formed as p - p_K, exact in p, so that a large p_inf does not cost
// digits of a weak wave; the rarefaction uses expm1/log1p for the same reason.
Curve wave_curve(double p, const RiemannSide& k, double ck) {
  const double g = k.gamma;
  const double Pk = k.p + k.p_inf;
  const double dp = p - k.p;  // = P - P_K
  if (dp > 0.0) {
    const double P = p + k.p_inf;
    const double W2 = k.rho * (0.5 * (g + 1.0) * P + 0.5 * (g - 1.0) * Pk);
    const double W = std::sqrt(W2);
    return {dp / W, (1.0 - 0.25 * (g + 1.0) * k.rho * dp / W2) / W};
  }
  const double lr = std::log1p(dp / Pk);  // log(P / P_K), -inf at P = 0
  const double f = 2.0 * ck / (g - 1.0) * std::expm1(0.5 * (g - 1.0) / g * lr);
  const double df = std::isfinite(lr) ? std::exp(-0.5 * (g + 1.0) / g * lr) / (k.rho * ck)
                                      : std::numeric_limits<double>::infinity();
  return {f, df};
}

void check_side(const RiemannSide& k, const char* side) {
  const std::string s(side);
  if (!std::isfinite(k.rho) || !std::isfinite(k.u) || !std::isfinite(k.p) || !std::isfinite(k.gamma) ||
      !std::isfinite(k.p_inf))
    throw std::invalid_argument("StiffenedRiemann: non-finite " + s + " state");
  if (!(k.rho > 0.0)) throw std::invalid_argument("StiffenedRiemann: " + s + " rho <= 0");
  if (!(k.gamma > 1.0)) throw std::invalid_argument("StiffenedRiemann: " + s + " gamma <= 1");
  if (!(k.p + k.p_inf > 0.0)) throw std::invalid_argument("StiffenedRiemann: " + s + " p + p_inf <= 0");
}

}  // namespace

StiffenedRiemann::StiffenedRiemann(RiemannSide left, RiemannSide right, double x0)
    : l_(left), r_(right), x0_(x0) {
  check_side(l_, "left");
  check_side(r_, "right");
  if (!std::isfinite(x0_)) throw std::invalid_argument("StiffenedRiemann: non-finite x0");
  cl_ = std::sqrt(l_.gamma * (l_.p + l_.p_inf) / l_.rho);
  cr_ = std::sqrt(r_.gamma * (r_.p + r_.p_inf) / r_.rho);
  const double du = r_.u - l_.u;
  auto F = [&](double p) {
    const Curve a = wave_curve(p, l_, cl_), b = wave_curve(p, r_, cr_);
    return Curve{a.f + b.f + du, a.df + b.df};
  };

  // F is increasing and concave in p. The admissible pressures are those with
  // p + p_inf,K > 0 on both sides, p > p_vac = -min(p_inf,L, p_inf,R); a root
  // exists there iff F(p_vac) < 0 (generalised pressure-positivity condition).
  const double p_vac = -std::min(l_.p_inf, r_.p_inf);
  if (!(F(p_vac).f < 0.0))
    throw std::invalid_argument("StiffenedRiemann: the data open a vacuum (p* + p_inf <= 0)");
  double lo = p_vac;
  double hi = std::max(l_.p, r_.p);
  while (!(F(hi).f > 0.0)) {
    lo = hi;
    hi = p_vac + 2.0 * (hi - p_vac);
    if (!std::isfinite(hi)) throw std::runtime_error("StiffenedRiemann: no pressure bracket");
  }

  // First guess: the acoustic (linearised) solution with impedances Z = rho c.
  const double zl = l_.rho * cl_, zr = r_.rho * cr_;
  double p = (zr * l_.p + zl * r_.p - zl * zr * du) / (zl + zr);
  if (!(p > lo && p < hi)) p = 0.5 * (lo + hi);

  // Newton-Raphson kept inside the bracket [lo, hi] (bisection when a step
  // leaves it). Converged when a step is below 4 ulp of the distance from the
  // vacuum pressure, the natural scale of P = p + p_inf. A converged Newton
  // step is taken before the bracket test: p itself has just become a bracket
  // end, so a step that rounds to p (or an ulp past it) would otherwise count
  // as leaving the bracket and restart a bisection from the whole interval
  // (seen on Sod in a build with fused multiply-adds: 39 iterations, not 6).
  constexpr double eps = std::numeric_limits<double>::epsilon();
  for (iterations_ = 1; iterations_ <= 200; ++iterations_) {
    const Curve v = F(p);
    if (v.f == 0.0) break;
    if (v.f < 0.0) lo = p; else hi = p;
    double pn = p - v.f / v.df;
    if (std::abs(pn - p) <= 4.0 * eps * (p - p_vac)) {
      p = std::clamp(pn, lo, hi);
      break;
    }
    if (!(pn > lo && pn < hi)) pn = 0.5 * (lo + hi);
    const double step = std::abs(pn - p);
    p = pn;
    if (step <= 4.0 * eps * (p - p_vac) || hi - lo <= 4.0 * eps * (std::abs(hi) + std::abs(lo))) break;
  }
  p_star_ = p;
  const Curve fl = wave_curve(p, l_, cl_), fr = wave_curve(p, r_, cr_);
  u_star_ = 0.5 * (l_.u + r_.u) + 0.5 * (fr.f - fl.f);

  // Left wave.
  {
    const double g = l_.gamma, Pk = l_.p + l_.p_inf, Ps = p_star_ + l_.p_inf;
    if (p_star_ > l_.p) {
      left_wave_ = Wave::shock;
      const double W = std::sqrt(l_.rho * (0.5 * (g + 1.0) * Ps + 0.5 * (g - 1.0) * Pk));
      sl_head_ = sl_tail_ = l_.u - W / l_.rho;
      rho_star_l_ = W / (u_star_ - sl_head_);  // mass flux through the shock
    } else {
      left_wave_ = Wave::rarefaction;
      const double lr = std::log1p((p_star_ - l_.p) / Pk);
      rho_star_l_ = l_.rho * std::exp(lr / g);  // isentrope
      sl_head_ = l_.u - cl_;
      sl_tail_ = u_star_ - std::sqrt(g * Ps / rho_star_l_);
    }
  }
  // Right wave.
  {
    const double g = r_.gamma, Pk = r_.p + r_.p_inf, Ps = p_star_ + r_.p_inf;
    if (p_star_ > r_.p) {
      right_wave_ = Wave::shock;
      const double W = std::sqrt(r_.rho * (0.5 * (g + 1.0) * Ps + 0.5 * (g - 1.0) * Pk));
      sr_head_ = sr_tail_ = r_.u + W / r_.rho;
      rho_star_r_ = W / (sr_head_ - u_star_);
    } else {
      right_wave_ = Wave::rarefaction;
      const double lr = std::log1p((p_star_ - r_.p) / Pk);
      rho_star_r_ = r_.rho * std::exp(lr / g);
      sr_head_ = r_.u + cr_;
      sr_tail_ = u_star_ + std::sqrt(g * Ps / rho_star_r_);
    }
  }
}

StiffenedRiemann::Sample StiffenedRiemann::state(double rho, double u, double p, int material,
                                                 Region region) const {
  const RiemannSide& m = material == kLeftMaterial ? l_ : r_;
  const double e = (p + m.gamma * m.p_inf) / ((m.gamma - 1.0) * rho);
  const double c = std::sqrt(m.gamma * (p + m.p_inf) / rho);
  return {rho, u, p, e, c, material, region};
}

StiffenedRiemann::Sample StiffenedRiemann::sample_ray(double s) const {
  if (s <= u_star_) {
    if (s <= sl_head_) return state(l_.rho, l_.u, l_.p, kLeftMaterial, Region::left);
    if (left_wave_ == Wave::shock || s >= sl_tail_)
      return state(rho_star_l_, u_star_, p_star_, kLeftMaterial, Region::left_star);
    // inside the left fan: u - c = s and u + 2c/(g - 1) = u_L + 2 c_L/(g - 1)
    const double g = l_.gamma;
    const double c = (2.0 * cl_ + (g - 1.0) * (l_.u - s)) / (g + 1.0);
    const double ratio = c / cl_;
    const double rho = l_.rho * std::pow(ratio, 2.0 / (g - 1.0));
    const double P = (l_.p + l_.p_inf) * std::pow(ratio, 2.0 * g / (g - 1.0));
    return state(rho, s + c, P - l_.p_inf, kLeftMaterial, Region::left_fan);
  }
  if (s >= sr_head_) return state(r_.rho, r_.u, r_.p, kRightMaterial, Region::right);
  if (right_wave_ == Wave::shock || s <= sr_tail_)
    return state(rho_star_r_, u_star_, p_star_, kRightMaterial, Region::right_star);
  // inside the right fan: u + c = s and u - 2c/(g - 1) = u_R - 2 c_R/(g - 1)
  const double g = r_.gamma;
  const double c = (2.0 * cr_ + (g - 1.0) * (s - r_.u)) / (g + 1.0);
  const double ratio = c / cr_;
  const double rho = r_.rho * std::pow(ratio, 2.0 / (g - 1.0));
  const double P = (r_.p + r_.p_inf) * std::pow(ratio, 2.0 * g / (g - 1.0));
  return state(rho, s - c, P - r_.p_inf, kRightMaterial, Region::right_fan);
}

StiffenedRiemann::Sample StiffenedRiemann::sample(double x, double t) const {
  if (!(t >= 0.0)) throw std::invalid_argument("StiffenedRiemann::sample: t < 0");
  if (t == 0.0)
    return x <= x0_ ? state(l_.rho, l_.u, l_.p, kLeftMaterial, Region::left)
                    : state(r_.rho, r_.u, r_.p, kRightMaterial, Region::right);
  return sample_ray((x - x0_) / t);
}

}  // namespace blastsph::theory
