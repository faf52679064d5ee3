// measure_pulse (analysis/pulse_measures.hpp, docs/theory/underwater.md
// "Reading a gauge record") on synthetic records whose answers are closed
// forms: an ambient level, a linear rise over tr, then P exp(-(t - t_p)/theta).
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "blastsph/analysis/pulse_measures.hpp"

using blastsph::analysis::measure_pulse;
using blastsph::analysis::WindowLimit;

namespace {

struct Record {
  std::vector<double> t, p;
};

// ambient pa until t0, linear rise to pa + P at t0 + tr, exponential decay after.
Record exponential_record(double pa, double P, double theta, double t0, double tr, double t_end, double dt,
                          double negative_after = -1.0) {
  Record r;
  for (double s = 0.0; s <= t_end + 1e-15; s += dt) {
    double over = 0.0;
    if (s >= t0 + tr) over = P * std::exp(-(s - t0 - tr) / theta);
    else if (s > t0) over = P * (s - t0) / tr;
    if (negative_after > 0.0 && s >= negative_after) over = -0.2 * P;
    r.t.push_back(s);
    r.p.push_back(pa + over);
  }
  return r;
}

}  // namespace

// Pure exponential, sampled at theta/2000: the fit returns theta to round-off
// (ln of an exponential is exactly linear), theta_e to the interpolation error
// of one sample (~(dt/theta)^2), the impulse and energy flux to the
// trapezoid's O(dt^2) plus the rise's known share.
TEST(PulseMeasures, ExponentialRecordGivesItsConstants) {
  const double pa = 1e5, P = 2e7, theta = 2e-4, t0 = 1e-3, tr = 1e-6, dt = 1e-7, rho_c = 1.5e6;
  const Record r = exponential_record(pa, P, theta, t0, tr, 3e-3, dt);
  const auto m = measure_pulse(r.t, r.p, rho_c, 5.0);
  EXPECT_DOUBLE_EQ(m.p_ambient, pa);
  EXPECT_NEAR(m.peak, P, 1e-9 * P);
  EXPECT_NEAR(m.t_peak, t0 + tr, 1e-12);
  EXPECT_NEAR(m.t_arrival, t0 + 0.1 * tr, 1e-12);
  EXPECT_NEAR(m.t_half, t0 + 0.5 * tr, 1e-12);
  EXPECT_NEAR(m.theta_fit, theta, 1e-9 * theta);
  EXPECT_NEAR(m.fit_amplitude, P, 1e-9 * P);
  EXPECT_NEAR(m.theta_e, theta, 1e-6 * theta);
  EXPECT_EQ(m.limit, WindowLimit::Thetas);
  EXPECT_NEAR(m.t_window_end, m.t_arrival + 5.0 * theta, 1e-9 * theta);
  // exact integrals over [t0 + 0.1 tr, t0 + 0.1 tr + 5 theta]: the part of
  // the ramp after the arrival plus the exponential up to the window's end.
  const double tau = 0.1 * tr + 5.0 * theta - tr;  // exponential part of the window
  const double I_exact = P * tr * (1.0 - 0.01) / 2.0 + P * theta * (1.0 - std::exp(-tau / theta));
  const double E_exact =
      (P * P * tr * (1.0 - 0.001) / 3.0 + P * P * theta / 2.0 * (1.0 - std::exp(-2.0 * tau / theta))) / rho_c;
  // Trapezoid errors: on the exponential (dt/theta)^2/12 ~ 2e-8 relative; on
  // the ramp, exact for p, and for p^2 (a parabola) P^2 dt^2/(6 tr) / rho_c
  // = 0.44 J/m^2 = 1.7e-5 of E. Tolerances just above those.
  EXPECT_NEAR(m.impulse, I_exact, 1e-6 * I_exact);
  EXPECT_NEAR(m.energy_flux, E_exact, 2e-5 * E_exact);
}

// A given cut time (a reflection's arrival) before 5 theta ends the window
// there, and says so; t_zero is the first return to zero after the peak,
// which does not end the window by itself.
TEST(PulseMeasures, CutTimeEndsTheWindow) {
  const double P = 1e7, theta = 1e-4, t0 = 1e-4, tr = 1e-6;
  const Record r = exponential_record(0.0, P, theta, t0, tr, 2e-3, 1e-7);
  const auto m = measure_pulse(r.t, r.p, 1.5e6, 5.0, t0 + 2.0 * theta);
  EXPECT_EQ(m.limit, WindowLimit::Cut);
  EXPECT_DOUBLE_EQ(m.t_window_end, t0 + 2.0 * theta);
  // exact: the ramp after the arrival plus the exponential from t0 + tr to the cut
  const double I_exact = P * tr * 0.99 / 2.0 + P * theta * (1.0 - std::exp(-(2.0 * theta - tr) / theta));
  EXPECT_NEAR(m.impulse, I_exact, 1e-6 * I_exact);
  EXPECT_TRUE(std::isnan(m.t_zero));

  const Record neg = exponential_record(0.0, P, theta, t0, tr, 2e-3, 1e-7, t0 + 2.0 * theta);
  const auto n = measure_pulse(neg.t, neg.p, 1.5e6);
  EXPECT_NEAR(n.t_zero, t0 + 2.0 * theta, 1e-7);  // within the one sample of the drop
  EXPECT_NEAR(n.theta_fit, theta, 1e-9 * theta);  // the fit's window [t_p, t_p + theta] ends before it
  EXPECT_EQ(n.limit, WindowLimit::Thetas);
}

// A record shorter than the window ends it; a record that never decays to
// peak/e has no theta and integrates to its end.
TEST(PulseMeasures, RecordEndAndNoDecay) {
  const double P = 1e7, theta = 1e-4;
  const Record r = exponential_record(0.0, P, theta, 1e-5, 1e-6, 1e-5 + 3.0 * theta, 1e-7);
  const auto m = measure_pulse(r.t, r.p, 1.5e6);
  EXPECT_EQ(m.limit, WindowLimit::RecordEnd);
  EXPECT_NEAR(m.theta_fit, theta, 1e-9 * theta);
  const Record flat = exponential_record(0.0, P, 1.0, 1e-5, 1e-6, 1e-4, 1e-7);
  const auto f = measure_pulse(flat.t, flat.p, 1.5e6);
  EXPECT_TRUE(std::isnan(f.theta_e));
  EXPECT_TRUE(std::isnan(f.theta_fit));
  EXPECT_EQ(f.limit, WindowLimit::RecordEnd);
}

TEST(PulseMeasures, RefusesBadRecords) {
  EXPECT_THROW(measure_pulse({0.0, 1.0}, {0.0, 1.0}, 1.0), std::invalid_argument);
  EXPECT_THROW(measure_pulse({0.0, 1.0, 1.0}, {0.0, 1.0, 0.0}, 1.0), std::invalid_argument);
  EXPECT_THROW(measure_pulse({0.0, 1.0, 2.0}, {5.0, 5.0, 4.0}, 1.0), std::invalid_argument);
  EXPECT_THROW(measure_pulse({0.0, 1.0, 2.0}, {0.0, 1.0, 0.0}, 0.0), std::invalid_argument);
}

#include "blastsph/analysis/gauge_cole.hpp"

TEST(GaugeCole, ChargeRadiusAndGaugeDistance) {
  // 8 kg of TNT at 1630 kg/m^3: the sphere of cases/free-field-8kg, r = 0.1054 m
  blastsph::analysis::RunCharge c;
  c.mass = 8.0;
  c.explosive_density = 1630.0;
  c.centre = {0.0, 0.5};
  EXPECT_NEAR(blastsph::analysis::charge_radius(c), 0.10541, 5e-5);
  blastsph::analysis::GaugeRecord g{"g", {3.0, 4.5}, {}, {}};
  EXPECT_DOUBLE_EQ(blastsph::analysis::gauge_distance(g, c), 5.0);
  c.explosive_density = 0.0;  // not known (an older summary.json or --mass): no gauge is left out
  EXPECT_EQ(blastsph::analysis::charge_radius(c), 0.0);
  blastsph::analysis::GaugeRecord g3{"g3", {1.0, 2.0, 3.0}, {}, {}};
  EXPECT_THROW(blastsph::analysis::gauge_distance(g3, c), blastsph::analysis::InputError);
}
