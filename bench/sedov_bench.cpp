/// \file sedov_bench.cpp
/// Throughput benchmark: the 3D Sedov-Taylor blast (ideal gas gamma = 1.4,
/// rho = 1, cube lattice in [-0.5, 0.5]^3, E = 1 deposited at the centre)
/// stepped a fixed number of times at given OpenMP thread counts.
///
/// Reported per (particles, threads):
///   - particle-steps/s = sum over the timed steps of active particles, divided
///     by the wall seconds spent inside solver->step() of those steps only
///     (set-up, initialise() and the warm-up steps are excluded);
///   - mean neighbours per particle = neighbours().total_pairs() / active
///     particles after the last step (the list excludes the particle itself),
///     and the same mean over the "bulk" particles, those whose support lies
///     entirely inside the gas cube (the free surface of the cube lowers the
///     all-particle mean);
///   - memory per particle = (peak VmHWM - VmRSS just before the set-up) / N,
///     where the peak is reset (/proc/self/clear_refs, "5") before the set-up
///     so each configuration is measured on its own;
///   - cpu = CPU seconds of the process / (wall seconds x threads) over the
///     timed steps: near 1 on an idle machine, lower when other processes
///     share the cores;
///   - the stepping wall time split by solver stage (stage_times(), differences
///     over the timed steps) plus "other" = the part of step() outside the
///     timed stages (state backup, energy check, time-step estimate).
///
/// Usage: blastsph_bench [--particles N[,N...]] [--threads T[,T...]]
///                       [--steps K] [--warmup W] [--h-factor F]
///                       [--csv FILE] [--json] [--quiet] [--no-header]
///                       [--lists] [--scalar]
#include <omp.h>
#include <sys/resource.h>
#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "blastsph/core/geometry.hpp"
#include "blastsph/core/kernel.hpp"
#include "blastsph/core/simd.hpp"
#include "blastsph/driver/simulation.hpp"
#include "blastsph/parallel/comm.hpp"
#include "blastsph/scene/run_spec.hpp"
#include "blastsph/solver/stage_times.hpp"

namespace {

using Clock = std::chrono::steady_clock;

struct Options {
  std::vector<long> particles = {100000};
  std::vector<int> threads = {1, 2};
  int steps = 20;
  int warmup = 2;
  // On a cube lattice the neighbour count (|x_i - x_j| < 2h, self excluded)
  // is 80 for 1.0 < 2h/dx <= 2.828 (h_factor up to 1.414) and 92 for
  // 2.828 < 2h/dx <= 3 (h_factor up to 1.5); 1.45 sits in the middle of the
  // 92-neighbour plateau, safely away from both shell radii.
  double h_factor = 1.45;
  std::string csv;
  bool json = false;
  bool quiet = false;
  bool lists = false;   // keep neighbour lists (--lists)
  bool scalar = false;  // no AVX-512 loops (--scalar)
  bool header = true;
};

struct Result {
  long requested = 0;
  int n_side = 0;
  std::size_t particles = 0;
  int threads = 0;
  int steps = 0;
  bool lists = false;  // --lists
  int warmup = 0;
  double h_factor = 0.0;
  double spacing = 0.0;
  double setup_s = 0.0;       // Simulation construction + initialise()
  double step_wall_s = 0.0;   // timed steps only
  double particle_steps = 0.0;
  double psps = 0.0;          // particle-steps per second
  double mean_nb = 0.0;       // total_pairs / active
  double bulk_nb = 0.0;       // mean over particles with full support inside the cube
  std::size_t bulk_count = 0;
  std::size_t min_nb = 0, max_nb = 0;
  double rss_base_kib = 0.0, hwm_kib = 0.0, rss_end_kib = 0.0;
  double peak_bytes_per_particle = 0.0;  // (VmHWM - baseline VmRSS) / N
  double nb_list_bytes = 0.0;            // neighbours().bytes()
  bool hwm_reset = false;
  double sim_time = 0.0;
  std::vector<double> stage_s;  // StageTimes::count entries
  double other_s = 0.0;
  double pair_evaluations = 0.0;  // of the rates stage over the timed steps (all ranks)
  double pair_both_halves = 0.0;  // of those, the ones that added both particles' halves
  double cpu_s = 0.0;      // user + system CPU seconds of the process during the timed steps
  double sys_s = 0.0;      // of which system
  long minor_faults = 0;   // minor page faults during the timed steps
};

[[noreturn]] void usage_error(const std::string& msg) {
  std::cerr << "blastsph_bench: " << msg << "\n"
            << "usage: blastsph_bench [--particles N[,N...]] [--threads T[,T...]] [--steps K]\n"
            << "                      [--warmup W] [--h-factor F] [--csv FILE] [--json] [--quiet] [--no-header]\n";
  std::exit(2);
}

template <class T>
std::vector<T> parse_list(const std::string& s, const char* what) {
  std::vector<T> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ',')) {
    if (item.empty()) continue;
    char* end = nullptr;
    const double v = std::strtod(item.c_str(), &end);  // accepts 1e6
    if (end == item.c_str() || *end != '\0' || !(v >= 1.0))
      usage_error(std::string("bad value '") + item + "' for " + what);
    out.push_back(static_cast<T>(std::llround(v)));
  }
  if (out.empty()) usage_error(std::string("empty list for ") + what);
  return out;
}

Options parse_args(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) usage_error("missing value after " + a);
      return argv[++i];
    };
    if (a == "--particles") o.particles = parse_list<long>(value(), "--particles");
    else if (a == "--threads") o.threads = parse_list<int>(value(), "--threads");
    else if (a == "--steps") o.steps = parse_list<int>(value(), "--steps").front();
    else if (a == "--warmup") {
      const std::string v = value();
      o.warmup = std::atoi(v.c_str());
      if (o.warmup < 0 || v.find_first_not_of("0123456789") != std::string::npos)
        usage_error("bad value '" + v + "' for --warmup");
    } else if (a == "--h-factor") {
      const std::string v = value();
      char* end = nullptr;
      o.h_factor = std::strtod(v.c_str(), &end);
      if (*end != '\0' || !(o.h_factor > 0.0)) usage_error("bad value '" + v + "' for --h-factor");
    } else if (a == "--csv") o.csv = value();
    else if (a == "--json") o.json = true;
    else if (a == "--quiet") o.quiet = true;
    else if (a == "--no-header") o.header = false;
    else if (a == "--lists") o.lists = true;
    else if (a == "--scalar") o.scalar = true;
    else if (a == "-h" || a == "--help") {
      std::cout << "blastsph_bench: 3D Sedov throughput benchmark\n"
                   "  --particles N[,N...]  approximate particle counts (cube lattice, round(N^(1/3))^3); default 1e5\n"
                   "  --threads T[,T...]    OpenMP thread counts; default 1,2\n"
                   "  --steps K             timed steps; default 20\n"
                   "  --warmup W            untimed steps before them; default 2\n"
                   "  --h-factor F          h = F dx; default 1.45 (92 lattice neighbours)\n"
                   "  --csv FILE            append one row per configuration (header if new)\n"
                   "  --json                print the results as a JSON array on stdout\n"
                   "  --quiet               no table on stdout\n"
                   "  --no-header           table rows without the header line\n"
                   "  --lists               keep neighbour lists: the query is timed in 'neighbours',\n"
                   "                        'rates' is the pair loop alone (bench/roofline)\n"
                   "  --scalar              the scalar loops even on a CPU with AVX-512 (core/simd.hpp)\n";
      std::exit(0);
    } else usage_error("unknown option '" + a + "'");
  }
  return o;
}

/// A field of /proc/self/status in KiB (VmRSS, VmHWM); NaN if unavailable.
double proc_status_kib(const char* key) {
  std::ifstream f("/proc/self/status");
  std::string line;
  const std::string k = std::string(key) + ":";
  while (std::getline(f, line))
    if (line.compare(0, k.size(), k) == 0) return std::strtod(line.c_str() + k.size(), nullptr);
  return std::nan("");
}

struct Usage {
  double user = 0.0, sys = 0.0;
  long minflt = 0;
};
Usage usage_now() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return {static_cast<double>(u.ru_utime.tv_sec) + 1e-6 * static_cast<double>(u.ru_utime.tv_usec),
          static_cast<double>(u.ru_stime.tv_sec) + 1e-6 * static_cast<double>(u.ru_stime.tv_usec),
          u.ru_minflt};
}

/// Reset VmHWM to the current RSS (Linux >= 4.0); false if not possible.
bool reset_peak_rss() {
  std::FILE* f = std::fopen("/proc/self/clear_refs", "w");
  if (!f) return false;
  const bool ok = std::fputs("5", f) >= 0;
  return std::fclose(f) == 0 && ok;
}

std::string sedov_deck(int n_side, double h_factor) {
  const double dx = 1.0 / n_side;
  std::ostringstream d;
  d.precision(17);
  d << "units = \"SI\"\n"
       "title = \"Sedov-Taylor blast, 3D (benchmark)\"\n"
       "geometry = \"3d\"\n"
       "[domain]\nmin = [-0.6, -0.6, -0.6]\nmax = [0.6, 0.6, 0.6]\n"
       "[[materials]]\nname = \"gas\"\neos = \"ideal_gas\"\ngamma = 1.4\n"
       "[[shapes]]\ntype = \"box\"\nmaterial = \"gas\"\n"
       "min = [-0.5, -0.5, -0.5]\nmax = [0.5, 0.5, 0.5]\n"
    << "spacing = " << dx << "\n"
    << "density = 1.0\npressure = 1.0e-6\n"
       "[[energy_deposits]]\ncenter = [0.0, 0.0, 0.0]\n"
    << "radius = " << 2.5 * dx << "\n"  // 2.5 dx, as cases/sedov at dx = 0.01
    << "energy = 1.0\n"
       "[numerics]\n"
    << "h_factor = " << h_factor << "\n"
    << "alpha = 1.0\nbeta = 2.0\nt_end = 0.1\n"
       "[output]\ninterval = 0.025\n";
  return d.str();
}

Result run_one(long requested, int threads, const Options& o) {
  Result r;
  r.requested = requested;
  r.threads = threads;
  r.steps = o.steps;
  r.warmup = o.warmup;
  r.h_factor = o.h_factor;
  r.lists = o.lists;
  r.n_side = std::max(2, static_cast<int>(std::lround(std::cbrt(static_cast<double>(requested)))));
  r.spacing = 1.0 / r.n_side;
  omp_set_num_threads(threads);

#if defined(__GLIBC__)
  malloc_trim(0);  // hand the heap of an earlier configuration back first
#endif
  r.hwm_reset = reset_peak_rss();
  r.rss_base_kib = proc_status_kib("VmRSS");
  const auto t_setup = Clock::now();
  auto parsed = blastsph::parse_run_spec(sedov_deck(r.n_side, o.h_factor), "<sedov_bench>", 1.0);
  parsed.spec.numerics.keep_neighbour_lists = o.lists;
  auto sim = std::make_unique<blastsph::Simulation<blastsph::Geom3D>>(std::move(parsed.spec));
  auto& solver = *sim->solver;
  r.particles = sim->particles.size();  // every rank builds the whole set (docs/parallel.md)
  solver.initialise();
  r.setup_s = std::chrono::duration<double>(Clock::now() - t_setup).count();

  auto fail = [&](const char* when) {
    throw std::runtime_error(std::string("step failed during ") + when + ": " + solver.failure().reason);
  };
  for (int s = 0; s < o.warmup; ++s)
    if (!solver.step()) fail("warm-up");

  const blastsph::StageTimes before = solver.stage_times();
  const Usage u0 = usage_now();
  for (int s = 0; s < o.steps; ++s) {
    const auto t0 = Clock::now();
    const bool ok = solver.step();
    r.step_wall_s += std::chrono::duration<double>(Clock::now() - t0).count();
    if (!ok) fail("timed steps");
    r.particle_steps += static_cast<double>(solver.active_count());
  }
  const Usage u1 = usage_now();
  // MPI: the slowest rank's wall time (the steps end together: dt is a
  // collective minimum), the CPU time of all ranks
  r.step_wall_s = blastsph::comm::max(r.step_wall_s);
  const blastsph::StageTimes after = solver.stage_times();
  r.cpu_s = blastsph::comm::sum((u1.user - u0.user) + (u1.sys - u0.sys));
  r.sys_s = blastsph::comm::sum(u1.sys - u0.sys);
  r.minor_faults = u1.minflt - u0.minflt;
  r.psps = r.step_wall_s > 0.0 ? r.particle_steps / r.step_wall_s : 0.0;
  double staged = 0.0;
  for (int k = 0; k < blastsph::StageTimes::count; ++k) {
    const auto ku = static_cast<std::size_t>(k);
    r.stage_s.push_back(after.seconds[ku] - before.seconds[ku]);
    staged += r.stage_s.back();
  }
  r.other_s = r.step_wall_s - staged;
  r.pair_evaluations = blastsph::comm::sum(after.pair_evaluations - before.pair_evaluations);
  r.pair_both_halves = blastsph::comm::sum(after.pair_both_halves - before.pair_both_halves);
  r.sim_time = solver.time();

  // neighbour statistics of the lists built in the last step
  const auto& ns = solver.neighbours();
  const auto& P = sim->particles;
  const std::size_t active = solver.active_count();
  // the lists of the owned particles (MPI: not those of the halo)
  double owned_pairs = 0.0;
  for (std::size_t i = 0; i < P.size() && i < ns.size(); ++i) owned_pairs += static_cast<double>(ns.count(i));
  r.mean_nb = active ? blastsph::comm::sum(owned_pairs) / static_cast<double>(active) : 0.0;
  r.nb_list_bytes = static_cast<double>(ns.bytes());
  double bulk_sum = 0.0;
  r.min_nb = static_cast<std::size_t>(-1);
  for (std::size_t i = 0; i < P.size() && i < ns.size(); ++i) {
    if (!P.active[i]) continue;
    const std::size_t c = ns.count(i);
    r.min_nb = std::min(r.min_nb, c);
    r.max_nb = std::max(r.max_nb, c);
    const double reach = blastsph::kernel::kappa * P.h[i] * 1.05;  // 5 % margin for h variation
    bool inner = true;
    for (int k = 0; k < 3; ++k) inner = inner && P.x[i][k] - reach > -0.5 && P.x[i][k] + reach < 0.5;
    if (inner) { bulk_sum += static_cast<double>(c); ++r.bulk_count; }
  }
  if (r.min_nb == static_cast<std::size_t>(-1)) r.min_nb = 0;
  r.bulk_nb = r.bulk_count ? bulk_sum / static_cast<double>(r.bulk_count) : 0.0;

  // MPI: summed over the ranks (each rank's peak includes building the whole
  // set before it keeps its share)
  r.hwm_kib = blastsph::comm::sum(proc_status_kib("VmHWM"));
  r.rss_end_kib = blastsph::comm::sum(proc_status_kib("VmRSS"));
  r.rss_base_kib = blastsph::comm::sum(r.rss_base_kib);
  r.peak_bytes_per_particle = (r.hwm_kib - r.rss_base_kib) * 1024.0 / static_cast<double>(r.particles);
  return r;
}

/// CPU seconds / (wall seconds x threads): about 1 on an idle machine, lower
/// when other processes take the cores (or threads wait).
double cpu_share(const Result& r) {
  return r.step_wall_s > 0.0 ? r.cpu_s / (r.step_wall_s * r.threads * blastsph::comm::size()) : 0.0;
}
/// Particle-steps per CPU second of the process: with 1 thread, about the rate
/// an idle core would give (less sensitive to other processes than the wall rate).
double psps_per_cpu(const Result& r) { return r.cpu_s > 0.0 ? r.particle_steps / r.cpu_s : 0.0; }

std::string csv_header() {
  std::string h =
      "requested,n_side,particles,threads,warmup,steps,h_factor,spacing,setup_s,step_wall_s,"
      "particle_steps,particle_steps_per_s,mean_neighbours,bulk_mean_neighbours,bulk_particles,"
      "min_neighbours,max_neighbours,rss_base_kib,hwm_kib,rss_end_kib,peak_bytes_per_particle,"
      "neighbour_list_bytes,hwm_reset,sim_time";
  for (const char* n : blastsph::StageTimes::names) h += std::string(",stage_") + n + "_s";
  h += ",stage_other_s,cpu_s,sys_s,cpu_per_thread_wall,particle_steps_per_cpu_s,minor_faults,ranks,pair_evaluations,avx512,lists,pair_both_halves";
  return h;
}

std::string csv_row(const Result& r) {
  std::ostringstream s;
  s.precision(6);
  s << r.requested << ',' << r.n_side << ',' << r.particles << ',' << r.threads << ',' << r.warmup << ','
    << r.steps << ',' << r.h_factor << ',' << r.spacing << ',' << r.setup_s << ',' << r.step_wall_s << ','
    << r.particle_steps << ',' << r.psps << ',' << r.mean_nb << ',' << r.bulk_nb << ',' << r.bulk_count
    << ',' << r.min_nb << ',' << r.max_nb << ',' << r.rss_base_kib << ',' << r.hwm_kib << ','
    << r.rss_end_kib << ',' << r.peak_bytes_per_particle << ',' << r.nb_list_bytes << ','
    << (r.hwm_reset ? 1 : 0) << ',' << r.sim_time;
  for (double v : r.stage_s) s << ',' << v;
  s << ',' << r.other_s << ',' << r.cpu_s << ',' << r.sys_s << ',' << cpu_share(r) << ',' << psps_per_cpu(r)
    << ',' << r.minor_faults << ',' << blastsph::comm::size() << ',' << r.pair_evaluations << ','
    << (blastsph::use_avx512() ? 1 : 0) << ',' << (r.lists ? 1 : 0) << ',' << r.pair_both_halves;
  return s.str();
}

std::string json_of(const std::vector<Result>& rs) {
  std::ostringstream s;
  s.precision(9);
  s << "[\n";
  for (std::size_t a = 0; a < rs.size(); ++a) {
    const Result& r = rs[a];
    s << "  {\"requested\": " << r.requested << ", \"n_side\": " << r.n_side
      << ", \"particles\": " << r.particles << ", \"threads\": " << r.threads
      << ", \"warmup\": " << r.warmup << ", \"steps\": " << r.steps << ", \"h_factor\": " << r.h_factor
      << ", \"spacing\": " << r.spacing << ", \"setup_seconds\": " << r.setup_s
      << ", \"step_wall_seconds\": " << r.step_wall_s << ", \"particle_steps\": " << r.particle_steps
      << ", \"particle_steps_per_second\": " << r.psps << ", \"mean_neighbours\": " << r.mean_nb
      << ", \"bulk_mean_neighbours\": " << r.bulk_nb << ", \"bulk_particles\": " << r.bulk_count
      << ", \"min_neighbours\": " << r.min_nb << ", \"max_neighbours\": " << r.max_nb
      << ", \"rss_base_kib\": " << r.rss_base_kib << ", \"hwm_kib\": " << r.hwm_kib
      << ", \"rss_end_kib\": " << r.rss_end_kib
      << ", \"peak_bytes_per_particle\": " << r.peak_bytes_per_particle
      << ", \"neighbour_list_bytes\": " << r.nb_list_bytes
      << ", \"hwm_reset\": " << (r.hwm_reset ? "true" : "false") << ", \"sim_time\": " << r.sim_time
      << ", \"stage_seconds\": {";
    for (int k = 0; k < blastsph::StageTimes::count; ++k)
      s << '"' << blastsph::StageTimes::names[static_cast<std::size_t>(k)] << "\": "
        << r.stage_s[static_cast<std::size_t>(k)] << ", ";
    s << "\"other\": " << r.other_s << "}, \"cpu_seconds\": " << r.cpu_s
      << ", \"system_seconds\": " << r.sys_s << ", \"cpu_per_thread_wall\": " << cpu_share(r)
      << ", \"particle_steps_per_cpu_second\": " << psps_per_cpu(r)
      << ", \"minor_faults\": " << r.minor_faults << ", \"pair_evaluations\": " << r.pair_evaluations
      << ", \"avx512\": " << (blastsph::use_avx512() ? "true" : "false")
      << ", \"lists\": " << (r.lists ? "true" : "false")
      << ", \"pair_both_halves\": " << r.pair_both_halves << "}"
      << (a + 1 < rs.size() ? "," : "") << "\n";
  }
  s << "]\n";
  return s.str();
}

void print_table_header(std::ostream& out) {
  char buf[512];
  std::snprintf(buf, sizeof buf, "%10s %3s %5s %9s %11s %5s %13s %6s %7s %7s  %s\n", "particles", "thr",
                "steps", "wall[s]", "p-steps/s", "cpu", "p-steps/cpu-s", "nb", "nb_bulk", "B/part", "stage share of stepping wall time");
  out << buf;
}

void print_row(std::ostream& out, const Result& r) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "%10zu %3d %5d %9.3f %11.4g %5.2f %13.4g %6.2f %7.2f %7.0f ", r.particles,
                r.threads, r.steps, r.step_wall_s, r.psps, cpu_share(r), psps_per_cpu(r), r.mean_nb,
                r.bulk_nb, r.peak_bytes_per_particle);
  out << buf;
  const double w = r.step_wall_s > 0.0 ? r.step_wall_s : 1.0;
  for (int k = 0; k < blastsph::StageTimes::count; ++k) {
    std::snprintf(buf, sizeof buf, " %s %.1f%%", blastsph::StageTimes::names[static_cast<std::size_t>(k)],
                  100.0 * r.stage_s[static_cast<std::size_t>(k)] / w);
    out << buf;
  }
  std::snprintf(buf, sizeof buf, " other %.1f%%\n", 100.0 * r.other_s / w);
  out << buf;
  out.flush();
}

}  // namespace

int bench_main(int argc, char** argv) {
  const Options o = parse_args(argc, argv);
  if (o.scalar) blastsph::set_avx512(false);
  std::vector<Result> results;
  // with --json the table goes to stderr so stdout stays valid JSON
  std::ostream& table = o.json ? std::cerr : std::cout;
  const bool root = blastsph::comm::root();  // MPI: rank 0 reports
  if (!o.quiet && o.header && root) print_table_header(table);
  try {
    for (long n : o.particles)
      for (int t : o.threads) {
        results.push_back(run_one(n, t, o));
        if (!o.quiet && root) print_row(table, results.back());
        if (!o.csv.empty() && root) {
          const bool fresh = !std::ifstream(o.csv).good();
          std::ofstream f(o.csv, std::ios::app);
          if (!f) throw std::runtime_error("cannot write " + o.csv);
          if (fresh) f << csv_header() << "\n";
          f << csv_row(results.back()) << "\n";
        }
      }
  } catch (const std::exception& e) {
    std::cerr << "blastsph_bench: error: " << e.what() << "\n";
    return 1;
  }
  if (!o.quiet && !results.empty() && !results.front().hwm_reset)
    table << "note: /proc/self/clear_refs not writable; VmHWM is the process peak so far\n";
  if (o.json && blastsph::comm::root()) std::cout << json_of(results);
  return 0;
}

int main(int argc, char** argv) {
  blastsph::comm::init(&argc, &argv);  // under mpirun: one domain per rank (docs/parallel.md)
  const int rc = bench_main(argc, argv);
  blastsph::comm::finalize();
  return rc;
}
