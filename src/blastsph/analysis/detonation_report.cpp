/// \file detonation_report.cpp
/// The outputs of `blastsph detonation-params`: detonation_params.csv / .md,
/// the fit tables and their plots; see detonation_params.hpp.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "blastsph/analysis/detonation_params.hpp"
#include "blastsph/io/csv.hpp"
#include "blastsph/io/json.hpp"
#include "blastsph/io/plot.hpp"

namespace blastsph::detonation {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double rel_err(double measured, double theory) {
  if (!std::isfinite(measured) || !std::isfinite(theory) || theory == 0.0) return kNaN;
  return measured / theory - 1.0;
}

std::string csv_number(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return fmt::format("{}", v);
}

std::string fixed(double v, int decimals) {
  if (!std::isfinite(v)) return "n/a";
  return fmt::format("{:.{}f}", v, decimals);
}

std::string percent(double rel) {
  if (!std::isfinite(rel)) return "n/a";
  return fmt::format("{:+.2f} %", 100.0 * rel);
}

/// Two significant digits without an exponent for usual magnitudes (106.5
/// -> "110", 0.0153 -> "0.015").
std::string sig2(double v) {
  if (!std::isfinite(v)) return "n/a";
  if (v == 0.0) return "0";
  const int decimals = 1 - static_cast<int>(std::floor(std::log10(std::abs(v))));
  if (decimals > 8 || decimals < -8) return fmt::format("{:.2g}", v);
  if (decimals <= 0) {
    const double f = std::pow(10.0, -decimals);
    return fmt::format("{:.0f}", std::round(v / f) * f);
  }
  return fmt::format("{:.{}f}", v, decimals);
}

/// One quantity of the comparison, SI.
struct Quantity {
  std::string name;      // CSV name
  std::string label;     // Markdown label ("" = CSV only)
  const char* unit;      // SI unit (CSV)
  const char* md_unit;   // unit in the Markdown table
  double md_scale;       // SI value times this = Markdown value
  int decimals;          // Markdown decimals
  double measured, jwl, gamma_law, burn;
  double uncertainty;    // standard error / sample sd (SI), NaN if none
};

std::vector<Quantity> quantities(const Result& r) {
  const Measured& m = r.measured;
  const ProfileResult& p = r.profile;
  const analysis::ArrivalFit& a = r.arrival;
  const bool j = r.jwl.has_value(), g = r.gamma_law.has_value();
  using S = theory::CjState;
  auto jv = [&](double S::*f) { return j ? (*r.jwl).*f : kNaN; };
  auto gv = [&](double S::*f) { return g ? (*r.gamma_law).*f : kNaN; };
  auto q = [&](std::string name, std::string label, const char* unit, const char* md_unit, double md_scale,
               int dec, double value, double S::*f, double unc) {
    return Quantity{std::move(name), std::move(label), unit, md_unit, md_scale, dec, value,
                    jv(f), gv(f), r.burn.*f, unc};
  };
  const double rho0 = r.explosive.rho0, D = a.D;
  std::vector<Quantity> out = {
      // the rows of the first version (D now from the arrival stations)
      q("D", "", "m/s", "m/s", 1.0, 1, D, &S::D, a.D_stderr),
      q("P_CJ", "", "Pa", "GPa", 1e-9, 3, m.P_CJ, &S::P_CJ, m.P_CJ_stddev),
      q("rho_CJ", "", "kg/m^3", "kg/m^3", 1.0, 1, m.rho_CJ, &S::rho_CJ, kNaN),
      q("V_CJ", "", "-", "-", 1.0, 4, m.V, &S::V_CJ, kNaN),
      // Markdown table, in its order
      q("D_arrival", "D (u_D)", "m/s", "m/s", 1.0, 1, D, &S::D, a.D_stderr),
      q("D_front", "D, front.csv (secondary)", "m/s", "m/s", 1.0, 1, m.D, &S::D, m.D_stderr),
      q("D_lower_half", "D, lower half of the window", "m/s", "m/s", 1.0, 1,
        r.arrival_lower ? r.arrival_lower->D : kNaN, &S::D, r.arrival_lower ? r.arrival_lower->D_stderr : kNaN),
      q("D_upper_half", "D, upper half of the window", "m/s", "m/s", 1.0, 1,
        r.arrival_upper ? r.arrival_upper->D : kNaN, &S::D, r.arrival_upper ? r.arrival_upper->D_stderr : kNaN),
      q("P_CJ_peak", "P_CJ (a) peak", "Pa", "GPa", 1e-9, 3, m.P_CJ, &S::P_CJ, m.P_CJ_stddev),
      q("P_CJ_extrapolated", "P_CJ (b) extrapolated", "Pa", "GPa", 1e-9, 3, p.P_ext, &S::P_CJ, p.P_ext_sd),
      q("P_CJ_rayleigh", "P_CJ (c) Rayleigh rho0 D u_f", "Pa", "GPa", 1e-9, 3, p.P_rayleigh, &S::P_CJ,
        rho0 * D * p.u_f_sd),
      q("P_CJ_taylor_fit", "P_CJ (d) Taylor-wave fit", "Pa", "GPa", 1e-9, 3,
        r.taylor.cj ? r.taylor.amplitude_mean * r.taylor.cj->P_CJ : kNaN, &S::P_CJ,
        r.taylor.cj ? r.taylor.amplitude_sd * r.taylor.cj->P_CJ : kNaN),
      q("rho_CJ_peak", "rho_CJ (a) peak", "kg/m^3", "kg/m^3", 1.0, 1, m.rho_CJ, &S::rho_CJ, kNaN),
      q("rho_CJ_extrapolated", "rho_CJ (b) extrapolated", "kg/m^3", "kg/m^3", 1.0, 1, p.rho_ext, &S::rho_CJ,
        p.rho_ext_sd),
      q("rho_CJ_rayleigh", "rho_CJ (c) rho0/(1 - u_f/D)", "kg/m^3", "kg/m^3", 1.0, 1, p.rho_rayleigh, &S::rho_CJ,
        kNaN),
      q("V_CJ_peak", "V (a) rho0/rho peak", "-", "-", 1.0, 4, m.V, &S::V_CJ, kNaN),
      q("V_CJ_extrapolated", "V (b) rho0/rho extrapolated", "-", "-", 1.0, 4, p.V_ext, &S::V_CJ, kNaN),
      q("V_CJ_rayleigh", "V (c) 1 - u_f/D", "-", "-", 1.0, 4, p.V_rayleigh, &S::V_CJ, p.u_f_sd / D),
      q("u_CJ_extrapolated", "u_CJ (b) extrapolated, u_f", "m/s", "m/s", 1.0, 1, p.u_f, &S::u_CJ, p.u_f_sd),
  };
  for (const WindowResult& w : p.windows) {
    const std::string tag = fmt::format("_s{:g}", w.s_window);
    out.push_back(q("P_CJ_extrapolated" + tag, "", "Pa", "GPa", 1e-9, 3, w.pressure, &S::P_CJ, w.pressure_sd));
    out.push_back(q("rho_CJ_extrapolated" + tag, "", "kg/m^3", "kg/m^3", 1.0, 1, w.density, &S::rho_CJ,
                    w.density_sd));
    out.push_back(q("u_CJ_extrapolated" + tag, "", "m/s", "m/s", 1.0, 1, w.velocity, &S::u_CJ, w.velocity_sd));
  }
  // the profile against the Taylor wave: no theory columns
  const TaylorComparison& t = r.taylor;
  out.push_back(Quantity{"L1_p_taylor", "", "-", "-", 1.0, 4, t.l1_mean, kNaN, kNaN, kNaN, t.l1_sd});
  out.push_back(Quantity{"L1_p_taylor_wave", "", "-", "-", 1.0, 4, t.l1_wave_mean, kNaN, kNaN, kNaN, t.l1_wave_sd});
  return out;
}

}  // namespace

std::string csv_table(const Result& r) {
  std::string out =
      "quantity,measured,jwl_cj,gamma_law_cj,rel_err_vs_jwl,rel_err_vs_gamma_law,programmed_burn,"
      "rel_err_vs_programmed_burn,unit,uncertainty\n";
  for (const Quantity& q : quantities(r)) {
    if (q.name == "D_arrival") continue;  // the same as D
    out += fmt::format("{},{},{},{},{},{},{},{},{},{}\n", q.name, csv_number(q.measured), csv_number(q.jwl),
                       csv_number(q.gamma_law), csv_number(rel_err(q.measured, q.jwl)),
                       csv_number(rel_err(q.measured, q.gamma_law)), csv_number(q.burn),
                       csv_number(rel_err(q.measured, q.burn)), q.unit, csv_number(q.uncertainty));
  }
  return out;
}

std::string markdown_report(const Result& r, const std::filesystem::path& run_dir) {
  const ExplosiveInfo& x = r.explosive;
  const Measured& m = r.measured;
  const analysis::ArrivalFit& a = r.arrival;
  const ProfileResult& p = r.profile;
  const Options& o = r.options;
  std::string out = fmt::format("# Detonation parameters: {}\n\n", run_dir.string());
  out += fmt::format("- Explosive: material `{}`{}, rho0 = {:.6g} kg/m^3, E0 = {:.6g} GJ/m^3 (JWL A = {:.6g} GPa, "
                     "B = {:.6g} GPa, R1 = {:.6g}, R2 = {:.6g}, omega = {:.6g}).\n",
                     x.material, x.library.empty() ? std::string(" (not from the library)")
                                                   : fmt::format(" (library `{}`)", x.library),
                     x.rho0, x.E0 * 1e-9, x.A * 1e-9, x.B * 1e-9, x.R1, x.R2, x.omega);
  if (!r.run_status.empty() && r.run_status != "finished")
    out += fmt::format("- **Run status is `{}`, not `finished`.**\n", r.run_status);
  double d_min = std::numeric_limits<double>::infinity();
  for (const auto& st : r.stations) d_min = std::min(d_min, st.distance);
  const double u_thr = x.arrival_velocity > 0.0 ? x.arrival_velocity : 0.5 * r.burn.u_CJ;
  out += fmt::format(
      "- Detonation velocity from the arrival stations (arrivals.csv: the time each explosive particle's outward "
      "velocity first reaches u_CJ/2 = {:.1f} m/s): least-squares line of distance vs arrival time over the "
      "{} of {} stations in the window {:.4g} to {:.4g} mm ({:g} to {:g} of the largest arrival distance "
      "{:.4g} mm; used stations at {:.4g} to {:.4g} mm, t = {:.4g} to {:.4g} us; smallest arrival distance "
      "{:.4g} mm): D = {:.1f} +/- {} m/s (standard error), RMS residual {:.3g} mm.\n",
      u_thr, a.stations_used, a.stations_total, a.x_from * 1e3, a.x_to * 1e3, o.steady_from, o.steady_to,
      a.x_max * 1e3, a.d_from * 1e3, a.d_to * 1e3, a.t_from * 1e6, a.t_to * 1e6, d_min * 1e3, a.D, sig2(a.D_stderr),
      a.residual_rms * 1e3);
  if (a.d_from > a.x_from + 0.1 * (a.x_to - a.x_from))
    out += fmt::format("- **No arrival station below {:.4g} mm: the front had not reached u_CJ/2 there. D comes from "
                       "the part of the window above it only.**\n",
                       a.d_from * 1e3);
  {
    const double lo = r.arrival_lower ? r.arrival_lower->D : kNaN, hi = r.arrival_upper ? r.arrival_upper->D : kNaN;
    out += fmt::format("- Steadiness: the same fit over the lower / upper half of the window gives D = {} / {} m/s"
                       "{}.\n",
                       fixed(lo, 1), fixed(hi, 1),
                       std::isfinite(lo) && std::isfinite(hi) && std::abs(hi / lo - 1.0) > 0.01
                           ? fmt::format(" (**{:+.1f} %: not a steady front**)", 100.0 * (hi / lo - 1.0))
                           : std::string(""));
  }
  out += fmt::format(
      "- Secondary, front.csv (highest-pressure burning particle, its current distance): slope {:.1f} +/- {} "
      "m/s over {} of {} rows at {:.4g} to {:.4g} mm, t = {:.4g} to {:.4g} us.\n",
      m.D, sig2(m.D_stderr), m.rows_steady, m.rows_total, m.x_from * 1e3, m.x_to * 1e3, m.t_from * 1e6, m.t_to * 1e6);
  out += fmt::format("- (a) peak: mean peak pressure of front.csv over those rows, {:.3f} GPa (standard deviation "
                     "{:.3f} GPa), and the mean peak density.\n",
                     m.P_CJ * 1e-9, m.P_CJ_stddev * 1e-9);
  out += fmt::format(
      "- (b) extrapolated: at each snapshot with R_f = D t + intercept in the steady window, the binned profile "
      "(front_profiles.csv) fitted over s = 1 - r/R_f from 3 h_f / R_f (past the smeared front; h_f the mean "
      "smoothing length at the front) to that plus {:g}, form {}, evaluated at r = R_f; mean over the snapshots "
      "(+/- their standard deviation).\n",
      o.profile_window, p.form_source);
  out += "- (c) Rayleigh line and mass conservation with the extrapolated front velocity u_f and the arrival D: "
         "P = rho0 D u_f, V = 1 - u_f/D, rho = rho0/V.\n";
  if (r.taylor.amplitude_used > 0)
    out += fmt::format(
        "- (d) Taylor-wave fit: the shape of the similarity solution, A P_CJ p_TW(r/R_c)/P_CJ, fitted over the same "
        "window with the amplitude A and the front R_c free (R_c scanned over R_f - 3 h_f ... R_f + h_f), mean over "
        "{} snapshots; the fitted front sits {:+.2f} h_f from the arrival line on average. It does not hang on where "
        "the smeared front is put, as (b) does (docs/theory/burn_front.md 6).\n",
        r.taylor.amplitude_used, r.taylor.offset_h_mean);
  if (!p.available) out += fmt::format("- **Profile extrapolation not available: {}.**\n", p.note);
  {
    const TaylorComparison& t = r.taylor;
    if (t.cj && !t.snapshots.empty()) {
      out += fmt::format(
          "- Pressure profile against the Taylor wave (similarity solution behind a C-J front): reference {} "
          "(symmetry {}; D_CJ = {:.1f} m/s, P_CJ = {:.3f} GPa, rest point xi_0 = {:.4f}, p_0 = {:.3f} GPa), "
          "p_ref(r, t) = TaylorWave::pressure(xi), xi = r / R_f(t) with R_f = D t + intercept of the arrival line "
          "(the measured front, not D_CJ t: the small difference between the measured and the C-J velocity and "
          "the intercept drop out, so the figure is the error of the profile's shape). L1 = (1 / (r_b - r_a)) "
          "int |p - p_ref| dr / P_CJ (trapezoidal rule over the bins) over 0 <= r <= R_f - {:g} h_f, and over the "
          "wave only, xi_0 R_f <= r <= R_f - {:g} h_f; mean over the {} of {} snapshots with R_f in the steady "
          "window {:.4g} to {:.4g} mm: **L1_p_taylor = {}** (sd {}), L1_p_taylor_wave = {} (sd {}).\n",
          t.reference, t.symmetry_source, t.cj->D, t.cj->P_CJ * 1e-9, t.xi0, t.p0 * 1e-9, o.exclude_h,
          o.exclude_h, t.snapshots_used, t.snapshots.size(), t.x_from * 1e3, t.x_to * 1e3, fixed(t.l1_mean, 4),
          fixed(t.l1_sd, 4), fixed(t.l1_wave_mean, 4), fixed(t.l1_wave_sd, 4));
      if (!t.note.empty())
        out += t.available ? fmt::format("- Note on the Taylor-wave comparison: {}.\n", t.note)
                           : fmt::format("- **Taylor-wave L1 (L1_p_taylor) not available: {}.**\n", t.note);
    } else {
      out += fmt::format("- **Taylor-wave L1 (L1_p_taylor) not available: {}.**{}\n", t.note,
                         t.cj ? fmt::format(" (Reference: {}.)", t.reference) : std::string(""));
    }
  }
  out += "\n";

  const std::string gamma_head =
      r.gamma_law ? fmt::format("gamma-law C-J (gamma = {:.6g})", r.gamma) : std::string("gamma-law C-J");
  out += fmt::format("| quantity | unit | measured | +/- | JWL C-J | rel. err. vs JWL | {} | rel. err. vs "
                     "gamma-law | programmed burn | rel. err. vs burn |\n",
                     gamma_head);
  out += "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const Quantity& q : quantities(r)) {
    if (q.label.empty()) continue;
    const std::string unc = std::isfinite(q.uncertainty) && std::isfinite(q.measured)
                                ? sig2(q.uncertainty * q.md_scale)
                                : std::string("");
    out += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", q.label, q.md_unit,
                       fixed(q.measured * q.md_scale, q.decimals), unc,
                       fixed(q.jwl * q.md_scale, q.decimals), percent(rel_err(q.measured, q.jwl)),
                       fixed(q.gamma_law * q.md_scale, q.decimals), percent(rel_err(q.measured, q.gamma_law)),
                       fixed(q.burn * q.md_scale, q.decimals), percent(rel_err(q.measured, q.burn)));
  }
  out += "\n";

  if (!p.windows.empty() && p.windows[p.primary].snapshots_tried > 0) {
    out += "Window sensitivity of (b) and (c) (fit window length in s beyond the excluded zone; mean and standard "
           "deviation over the snapshots):\n\n";
    out += "| window s | mean excluded s | snapshots used / tried | P_f [GPa] | rho_f [kg/m^3] | u_f [m/s] | "
           "V = rho0/rho_f | P Rayleigh [GPa] | V = 1 - u_f/D |\n";
    out += "|---|---:|---:|---:|---:|---:|---:|---:|---:|\n";
    for (std::size_t k = 0; k < p.windows.size(); ++k) {
      const WindowResult& w = p.windows[k];
      out += fmt::format("| {:g}{} | {} | {} / {} | {} +/- {} | {} +/- {} | {} +/- {} | {} | {} | {} |\n",
                         w.s_window, k == p.primary ? " (primary)" : "", fixed(w.s_exclude_mean, 3),
                         w.snapshots_used, w.snapshots_tried, fixed(w.pressure * 1e-9, 3),
                         fixed(w.pressure_sd * 1e-9, 3), fixed(w.density, 1), fixed(w.density_sd, 1),
                         fixed(w.velocity, 1), fixed(w.velocity_sd, 1),
                         fixed(w.density > 0 ? x.rho0 / w.density : kNaN, 4),
                         fixed(x.rho0 * a.D * w.velocity * 1e-9, 3), fixed(1.0 - w.velocity / a.D, 4));
    }
    out += "\n";
    const WindowResult& w = p.windows[p.primary];
    out += fmt::format("Snapshots of the primary window (s = {:g}):\n\n", w.s_window);
    out += "| t [us] | R_f [mm] | pressure peak at [mm] | h_f [mm] | fit s range | bins | P_f [GPa] | "
           "rho_f [kg/m^3] | u_f [m/s] | RMS residual p [GPa] | L1 p vs Taylor | L1 p vs Taylor, wave | note |\n";
    out += "|---:|---:|---:|---:|---|---:|---:|---:|---:|---:|---:|---:|---|\n";
    for (const analysis::FrontExtrapolation& e : w.snapshots) {
      double r_peak = kNaN, p_peak = -std::numeric_limits<double>::infinity();
      for (const auto& s : r.profiles)
        if (s.time == e.time)
          for (const auto& b : s.bins)
            if (b.pressure > p_peak) p_peak = b.pressure, r_peak = b.distance;
      double l1 = kNaN, l1w = kNaN;
      for (const TaylorSnapshot& ts : r.taylor.snapshots)
        if (ts.time == e.time) l1 = ts.l1, l1w = ts.l1_wave;
      out += fmt::format(
          "| {:.4g} | {:.4g} | {:.4g} | {:.4g} | {:.3f}-{:.3f} | {} | {} | {} | {} | {} | {} | {} | {} |\n",
          e.time * 1e6, e.R_f * 1e3, r_peak * 1e3, e.h_f * 1e3, e.s_from, e.s_to, e.bins,
          fixed(e.ok ? e.pressure.front_value() * 1e-9 : kNaN, 3), fixed(e.ok ? e.density.front_value() : kNaN, 1),
          fixed(e.ok ? e.velocity.front_value() : kNaN, 1), fixed(e.ok ? e.pressure.residual_rms * 1e-9 : kNaN, 4),
          fixed(l1, 4), fixed(l1w, 4), e.ok ? "" : e.why);
    }
    out += "\n";
  }
  out += r.jwl ? std::string("- JWL C-J: tangency of the Rayleigh line to the JWL products Hugoniot "
                             "for the constants above (docs/theory/materials.md 9.2).\n")
               : fmt::format("- JWL C-J: not available ({}).\n", r.jwl_note);
  out += fmt::format("- Gamma-law C-J: {}{}.\n", r.gamma_source,
                     r.gamma_law ? ", with the run's rho0 and E0 (docs/theory/materials.md 9.1)" : "");
  out += "- Programmed burn: the D and P_CJ the burn used; V = 1 - P_CJ/(rho0 D^2) (its Rayleigh "
         "line, docs/theory/materials.md 2), rho_CJ = rho0/V and u_CJ = P_CJ/(rho0 D).\n";
  out += "- rel. err. = measured/theory - 1.\n";
  return out;
}

bool write_outputs(const Result& r, const std::filesystem::path& run_dir, bool plot) {
  io::write_text_atomic(run_dir / "detonation_params.csv", csv_table(r));
  io::write_text_atomic(run_dir / "detonation_params.md", markdown_report(r, run_dir));

  const analysis::ArrivalFit& a = r.arrival;
  const auto arr_csv = run_dir / "arrivals_fit.csv";
  {
    std::vector<analysis::ArrivalStation> st = r.stations;
    std::sort(st.begin(), st.end(), [](const auto& p, const auto& q) { return p.time < q.time; });
    const std::size_t stride = std::max<std::size_t>(1, st.size() / 10000);  // at most ~10^4 rows
    io::CsvTable w(arr_csv, {"time_us", "distance_mm", "steady_part_mm", "fit_mm"});
    for (std::size_t k = 0; k < st.size(); k += stride) {
      const auto& s = st[k];
      const bool steady = s.distance >= a.x_from && s.distance <= a.x_to;
      w.row({s.time * 1e6, s.distance * 1e3, steady ? s.distance * 1e3 : kNaN, a.front_position(s.time) * 1e3});
    }
    w.commit();
  }
  const auto fit_csv = run_dir / "front_fit.csv";
  {
    io::CsvTable w(fit_csv, {"time_us", "front_position_mm", "steady_part_mm", "fit_mm"});
    const Measured& m = r.measured;
    for (const auto& s : r.rows) {
      if (!std::isfinite(s.time) || !std::isfinite(s.front_position)) continue;
      const bool steady = s.front_position >= m.x_from && s.front_position <= m.x_to && s.time <= m.t_to;
      w.row({s.time * 1e6, s.front_position * 1e3, steady ? s.front_position * 1e3 : kNaN,
             (m.intercept + m.D * s.time) * 1e3});
    }
    w.commit();
  }
  // one profile and its fit
  const ProfileResult& p = r.profile;
  const auto prof_csv = run_dir / "front_profile_fit.csv";
  const analysis::FrontExtrapolation* e = nullptr;
  const analysis::ProfileSnapshot* snap = nullptr;
  if (p.available && p.plot_snapshot >= 0) {
    e = &p.windows[p.primary].snapshots[static_cast<std::size_t>(p.plot_snapshot)];
    for (const auto& s : r.profiles)
      if (s.time == e->time) snap = &s;
  }
  if (e && snap) {
    io::CsvTable w(prof_csv, {"distance_mm", "pressure_GPa", "fit_window_GPa", "fit_GPa"});
    bool front_written = false;
    const double r_from = std::max(0.0, e->R_f * (1.0 - 2.0 * e->s_to));  // the fit window and as much again
    for (const analysis::ProfileBin& b : snap->bins) {
      if (b.distance < r_from) continue;
      if (b.distance > e->R_f + 5.0 * e->h_f) break;
      if (!front_written && b.distance >= e->R_f) {
        w.row({e->R_f * 1e3, kNaN, kNaN, e->pressure.front_value() * 1e-9});
        front_written = true;
      }
      const double s = 1.0 - b.distance / e->R_f;
      const bool in_window = s >= e->s_from && s <= e->s_to;
      const bool on_curve = s >= 0.0 && s <= e->s_to;
      w.row({b.distance * 1e3, b.pressure * 1e-9, in_window ? b.pressure * 1e-9 : kNaN,
             on_curve ? e->pressure.at(p.form, s) * 1e-9 : kNaN});
    }
    if (!front_written) w.row({e->R_f * 1e3, kNaN, kNaN, e->pressure.front_value() * 1e-9});
    w.commit();
  }
  if (!plot) return true;
  bool ok = io::plot_csv(arr_csv, run_dir / "arrivals.png", "time_us", {"fit_mm", "distance_mm", "steady_part_mm"},
                         fmt::format("{}: arrival stations, D = {:.1f} m/s (fit over the steady part)",
                                     r.explosive.material, a.D),
                         "arrival time [us]", "distance from the initiation [mm]");
  ok = io::plot_csv(fit_csv, run_dir / "front.png", "time_us", {"fit_mm", "front_position_mm", "steady_part_mm"},
                    fmt::format("{}: highest-pressure particle (front.csv), slope {:.1f} m/s", r.explosive.material,
                                r.measured.D),
                    "time [us]", "front position [mm]") &&
       ok;
  if (e && snap)
    ok = io::plot_csv(prof_csv, run_dir / "front_profile.png", "distance_mm", {"pressure_GPa", "fit_GPa", "fit_window_GPa"},
                      fmt::format("t = {:.3g} us, {} fit, s = {:.3f}-{:.3f}: P_f = {:.2f} GPa at R_f = {:.2f} mm",
                                  e->time * 1e6, analysis::form_name(p.form), e->s_from, e->s_to,
                                  e->pressure.front_value() * 1e-9, e->R_f * 1e3),
                      "distance from the initiation [mm]", "pressure [GPa]") &&
         ok;
  return ok;
}

}  // namespace blastsph::detonation
