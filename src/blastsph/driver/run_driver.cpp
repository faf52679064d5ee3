#include "blastsph/driver/run_driver.hpp"

#include "blastsph/core/build_info.hpp"
#include "blastsph/core/simd.hpp"

#include <omp.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>

#include "blastsph/driver/front_recorder.hpp"
#include "blastsph/driver/gauge_recorder.hpp"
#include "blastsph/driver/material_summary.hpp"
#include "blastsph/driver/sensor_recorder.hpp"
#include "blastsph/solver/dt_limiter.hpp"
#include "blastsph/solver/solid_fields.hpp"
#include "blastsph/driver/image_writer.hpp"
#include "blastsph/driver/output_folder.hpp"
#include "blastsph/driver/restart.hpp"
#include "blastsph/driver/simulation.hpp"
#include "blastsph/driver/state_checkpoint.hpp"
#include "blastsph/driver/stop_signal.hpp"
#include "blastsph/io/checkpoint.hpp"
#include "blastsph/io/csv.hpp"
#include "blastsph/io/deck_reader.hpp"
#include "blastsph/io/json.hpp"
#include "blastsph/io/plot.hpp"
#include "blastsph/io/pvd.hpp"
#include "blastsph/io/snapshot.hpp"
#include "blastsph/parallel/comm.hpp"
#include "blastsph/parallel/domain.hpp"
#include "blastsph/scene/lattice.hpp"

namespace fs = std::filesystem;

namespace blastsph {

namespace {

using Clock = std::chrono::steady_clock;

/// A run that several MPI ranks cannot do yet (docs/parallel.md): exit 2.
struct MpiUnsupported : std::runtime_error {
  using std::runtime_error::runtime_error;
};

std::string hms(double s) {
  if (!std::isfinite(s) || s < 0) return "--:--:--";
  const long t = static_cast<long>(s + 0.5);
  return fmt::format("{:02d}:{:02d}:{:02d}", t / 3600, (t / 60) % 60, t % 60);
}

template <int D>
void check_output_fields(const RunSpec& spec, Particles<D>& P, const io::DeckTable& root) {
  const auto names = io::snapshot_field_names(P);
  const std::set<std::string> known(names.begin(), names.end());
  for (const std::string& f : spec.output.fields)
    if (!known.count(f)) {
      std::string list;
      for (auto& n : names) list += (list.empty() ? "" : ", ") + n;
      throw root.optional_table("output").error("fields", "unknown field '" + f + "'; known: " + list);
    }
}

/// `solid`: a run with strength also has the erosion columns `failed` (the
/// energy of the eroded particles, part of `total`) and `failed_mass`
/// (docs/theory/solids.md 9). Every run ends with the mass and momentum of the
/// deactivated particles (docs/deck.md 13, `energy.csv`).
template <int D>
std::vector<std::string> energy_columns(bool solid) {
  std::vector<std::string> c = {"time", "step", "mass"};
  const char* ax[] = {"x", "y", "z"};
  for (int k = 0; k < D; ++k) c.push_back(std::string("momentum_") + ax[k]);
  for (const char* s : {"kinetic", "internal", "removed", "total", "relative_error", "released"}) c.emplace_back(s);
  if (solid)
    for (const char* s : {"failed", "failed_mass"}) c.emplace_back(s);
  c.emplace_back("removed_mass");
  for (int k = 0; k < D; ++k) c.push_back(std::string("removed_momentum_") + ax[k]);
  return c;
}

template <int D>
std::vector<double> energy_row(const SolverInterface<D>& s, bool solid) {
  const auto c = s.conservation();
  std::vector<double> r = {s.time(), static_cast<double>(s.steps()), c.mass};
  for (int k = 0; k < D; ++k) r.push_back(c.momentum[k]);
  for (double v : {c.kinetic, c.internal, c.removed, c.total(), s.energy_error(), c.released}) r.push_back(v);
  if (solid)
    for (double v : {c.failed, c.failed_mass}) r.push_back(v);
  r.push_back(c.removed_mass);
  for (int k = 0; k < D; ++k) r.push_back(c.removed_momentum[k]);
  return r;
}

/// `deck_text`: the deck as read (stored in the checkpoint, re-parsed by a
/// restart); `restart`: continue the run of that folder from its checkpoint.
template <class G>
int drive(ParsedDeck& parsed, const RunOptions& opt, const std::string& deck_text, const RestartInput* restart) {
  constexpr int D = G::dim;
  RunSpec& spec = parsed.spec;
  if (comm::parallel() && (solid::any_strength(spec.materials) || spec.wall))
    throw MpiUnsupported(fmt::format("{} does not run on several MPI ranks yet (docs/parallel.md); run it on one "
                                     "rank with OpenMP threads",
                                     spec.wall ? "a deck with a [wall]" : "a deck with material strength"));
  Simulation<G> sim(spec);  // may throw DeckError: nothing is written yet
  check_output_fields(spec, sim.particles, parsed.deck.root());
  check_image_fields(spec, sim.particles);
  const io::CheckpointData* ck = restart ? &restart->data : nullptr;
  // MPI (docs/parallel.md): rank 0 writes every file but the snapshot
  // pieces; the recorders read the particles gathered on rank 0
  const bool mpi = comm::parallel(), root = comm::root();
  if (mpi) {
    if (restart) throw MpiUnsupported("--restart does not run on several MPI ranks yet (docs/parallel.md)");
    for (const char* key : {"checkpoint_every", "checkpoint_every_wall_s"})
      if ((std::string(key) == "checkpoint_every" ? spec.output.checkpoint_every : spec.output.checkpoint_every_wall_s) > 0.0)
        throw parsed.deck.root().optional_table("output").error(
            key, "checkpoints are not written by MPI runs yet (docs/parallel.md); run on one rank or leave it out");
  }
  if (ck) {  // refuse a checkpoint whose particles or solver state do not read before the folder is touched
    Particles<D> probe;
    load_particles(*ck, probe);
    (void)load_solver_state<D>(*ck);
  }
  const fs::path out = restart ? restart->dir
                               : (opt.out_dir.empty() ? fs::path(default_output_dir(opt.deck)) : fs::path(opt.out_dir));
  // throws OutputFolderError (exit 2); under MPI rank 0 makes the folder and
  // tells the others whether it could
  std::optional<OutputFolder> folder;
  std::string folder_error;
  if (root) {
    try {
      folder.emplace(restart ? OutputFolder(out, OutputFolder::Existing{}) : OutputFolder(out, opt.force));
      fs::create_directories(out / "particles");
    } catch (const OutputFolderError& e) {
      if (!mpi) throw;
      folder_error = e.what();
    }
  }
  if (mpi) folder_error = comm::broadcast(folder_error, 0);
  if (!folder_error.empty()) throw OutputFolderError(folder_error);
  if (!restart && root)
    parsed.deck.write_resolved((out / "deck.resolved.toml").string(),
                               fmt::format("# blastsph {} (git {}), scale = {}\n", BLASTSPH_VERSION,
                                           git_hash(), opt.scale));
  std::ofstream log;
  if (root) log.open(out / "log.txt", restart ? std::ios::app : std::ios::out);
  auto say = [&](const std::string& line) {
    if (!root) return;
    log << line << '\n';
    log.flush();
  };
  auto write_summary = [&](const io::JsonObject& s) {
    if (root) folder->write_summary(s);
  };
  Particles<D> gathered;  // MPI: every rank's particles, on rank 0
  auto view = [&]() -> Particles<D>& {
    if (!mpi) return sim.particles;
    par::gather_particles(sim.particles, gathered);
    return gathered;
  };
  const int threads = omp_get_max_threads();
  // which form of the vector loops runs (core/simd.hpp): results agree to
  // rounding, not bit for bit, so a run records it
  // ("avx512-clusters": in 3D with the fluid's cluster force loop)
  const char* vector_loops = !use_avx512()                                 ? "scalar"
                             : use_cluster_pairs() && spec.geometry == "3d" ? "avx512-clusters"
                                                                            : "avx512";
  say(fmt::format("blastsph {} (git {}); deck {}; geometry {}; {} particles; {} threads; {} MPI rank(s); "
                  "vector loops {}",
                  BLASTSPH_VERSION, git_hash(), spec.deck_file, spec.geometry, sim.particles.size(), threads,
                  comm::size(), vector_loops));
  io::JsonObject summary;
  summary.set("status", "running").set("deck", spec.deck_file).set("geometry", spec.geometry);
  summary.set("particles", static_cast<std::int64_t>(sim.particles.size())).set("threads", threads);
  summary.set("ranks", comm::size()).set("vector_loops", vector_loops);
  write_summary(summary);

  auto& solver = *sim.solver;
  const auto wall0 = Clock::now();
  // a restart also starts from the initial state (the material summary and
  // the front's stations come from it), then takes the checkpoint's
  solver.initialise();
  // MPI: what each rank holds (docs/parallel.md), in the log
  auto log_ranks = [&](const char* when) {
    if (!mpi) return;
    const double mine[2] = {static_cast<double>(sim.particles.size()),
                            static_cast<double>(solver.domain_stats().halo)};
    const std::vector<char> all = comm::allgather(mine, sizeof mine);
    const double* a = reinterpret_cast<const double*>(all.data());
    std::string per;
    for (int r = 0; r < comm::size(); ++r)
      per += fmt::format("{}{:.0f} (halo {:.0f})", r ? ", " : "", a[2 * r], a[2 * r + 1]);
    const auto st = solver.domain_stats();
    say(fmt::format("MPI: {} ranks {}; particles per rank {}; imbalance {:.3f}, {} rebalance(s)", comm::size(), when,
                    per, st.imbalance, st.rebalances));
  };
  log_ranks("at the start");
  Particles<D>& initial = view();  // rank 0: the whole initial state
  if (root) summary.set("materials", material_summary(spec, initial));
  write_summary(summary);
  FrontRecorder<D> front(spec, initial);  // used on rank 0 only
  const Vec<D> momentum0 = solver.conservation().momentum;  // of the initial state, restart or not
  if (ck) {
    load_particles(*ck, sim.particles);
    solver.restore(load_solver_state<D>(*ck));
    say(fmt::format("restart from {} at t = {:.6e} s step {} dt = {:.3e} s", kCheckpointFile, solver.time(),
                    solver.steps(), solver.dt()));
    summary.set("restarted_at_step", solver.steps()).set("restarted_at_time", solver.time());
  }
  if (front.enabled() && root) {
    summary.set("explosive", front.explosive_json());
    write_summary(summary);
    if (ck) front.resume(out / "front.csv", *ck);
    else {
      front.open(out / "front.csv");
      front.record(solver.time(), initial);
    }
  }
  GaugeRecorder<D> gauges(spec);
  if (gauges.enabled() && root) {
    if (ck) gauges.resume(out, *ck);
    else {
      gauges.open(out);
      gauges.record(solver.time(), initial);
    }
  }
  SensorRecorder<D> sensor(spec);  // [wall] (docs/theory/sensor.md 3)
  if (sensor.enabled() && solver.wall_accelerations()) {
    if (ck) sensor.resume(out, *ck);
    else {
      sensor.open(out);
      sensor.record(solver.time(), sim.particles, *solver.wall_accelerations());
    }
  }
  ImageWriter<D> images(spec, out);  // [[images]]: the steps also stop on their times
  // pictures of the gathered particles on rank 0; the others count them
  auto draw_images = [&] {
    if (!images.due(solver.time())) return;
    Particles<D>& all = view();
    if (root) images.draw_due(solver.time(), all, say);
    else images.skip_due(solver.time());
  };
  if (ck) images.set_drawn(static_cast<std::size_t>(ck->integer("run/images_drawn")));
  else draw_images();
  std::optional<io::PvdWriter> pvd;
  const bool solid = solid::any_strength(spec.materials);
  std::optional<io::CsvWriter> energy;
  if (root) {
    if (ck) pvd.emplace(out / "particles.pvd", load_pvd_entries(*ck));
    else pvd.emplace(out / "particles.pvd");
    if (ck)
      energy.emplace(out / "energy.csv", energy_columns<D>(solid),
                     static_cast<std::uintmax_t>(ck->integer("records/energy_bytes")),
                     static_cast<std::size_t>(ck->integer("records/energy_rows")));
    else energy.emplace(out / "energy.csv", energy_columns<D>(solid));
  }
  int snap = ck ? static_cast<int>(ck->integer("run/snapshots")) : 0;
  // last_good and interrupted states are written even with `vtu = false`:
  // they are what a failed or stopped run keeps (docs/deck.md [output]).
  auto write_snapshot = [&](const std::string& tag, bool always = false) {
    if (spec.output.vtu || always) {
      if (!mpi) {
        const std::string rel = fmt::format("particles/{}.vtu", tag);
        io::write_snapshot(out / rel, sim.particles, spec.output.fields, solver.time());
        pvd->add(solver.time(), rel);
      } else {  // one piece per rank and the .pvtu that lists them (docs/parallel.md)
        auto piece = [&](int r) { return fmt::format("{}_r{}.vtu", tag, r); };
        io::write_snapshot(out / "particles" / piece(comm::rank()), sim.particles, spec.output.fields,
                           solver.time());
        comm::barrier();  // every piece is in place before the set names it
        if (root) {
          std::vector<std::string> pieces;
          for (int r = 0; r < comm::size(); ++r) pieces.push_back(piece(r));
          const std::string rel = fmt::format("particles/{}.pvtu", tag);
          io::write_snapshot_set(out / rel, sim.particles, spec.output.fields, pieces);
          pvd->add(solver.time(), rel);
        }
      }
    }
    if (front.enabled()) {
      Particles<D>& all = view();
      if (root) front.snapshot(solver.time(), all);
    }
    const std::vector<double> row = energy_row(solver, solid);  // collective: every rank
    if (root) {
      energy->row(row);
      energy->flush();
    }
    say(fmt::format("output {} t = {:.6e} s step {} dt = {:.3e} s energy error {:.3e}", tag, solver.time(),
                    solver.steps(), solver.dt(), solver.energy_error()));
  };
  if (!ck) write_snapshot(fmt::format("{:05d}", snap++));
  double next_output = ck ? ck->scalar("run/next_output") : spec.output.interval;
  double last_progress = 0.0;
  double particle_steps = ck ? ck->scalar("run/particle_steps") : 0.0;
  const double wall_before = ck ? ck->scalar("run/wall_seconds") : 0.0;  // of the runs before a restart
  auto wall_now = [&] { return wall_before + std::chrono::duration<double>(Clock::now() - wall0).count(); };
  // checkpoints (docs/checkpoint.md): after the first step at or past each
  // multiple of checkpoint_every, and every checkpoint_every_wall_s wall
  // seconds; they never shorten a step, so a run's steps do not depend on them
  const double ck_every = spec.output.checkpoint_every, ck_wall = spec.output.checkpoint_every_wall_s;
  double next_checkpoint = ck ? ck->scalar("run/next_checkpoint") : ck_every;
  double last_checkpoint_wall = wall_now();
  // returns "" or why it failed (the previous checkpoint is then kept)
  auto checkpoint = [&](const char* why) -> std::string {
    io::CheckpointData c;
    save_header(c, fmt::format("{} (git {})", BLASTSPH_VERSION, git_hash()), deck_text, parsed);
    c.put_int("run/step", solver.steps());
    c.put("run/time", solver.time());
    c.put("run/dt", solver.dt());
    c.put_int("run/snapshots", snap);
    c.put("run/next_output", next_output);
    c.put("run/next_checkpoint", next_checkpoint);
    c.put("run/particle_steps", particle_steps);
    c.put("run/wall_seconds", wall_now());
    c.put_int("run/images_drawn", static_cast<std::int64_t>(images.drawn()));
    save_pvd_entries(pvd->entries(), c);
    c.put_int("records/energy_bytes", static_cast<std::int64_t>(energy->flushed_bytes()));
    c.put_int("records/energy_rows", static_cast<std::int64_t>(energy->rows()));
    save_particles(sim.particles, c);
    save_solver_state(solver.state(), c);
    if (front.enabled()) front.save(c);
    if (gauges.enabled()) gauges.save(c);
    if (sensor.enabled() && solver.wall_accelerations()) sensor.save(c);
    last_checkpoint_wall = wall_now();
    try {
      io::write_checkpoint(out / kCheckpointFile, c);
    } catch (const io::CheckpointError& e) {
      say(fmt::format("warning: checkpoint ({}) at step {} not written: {}", why, solver.steps(), e.what()));
      std::cerr << "blastsph: warning: checkpoint not written: " << e.what() << '\n';
      return e.what();
    }
    say(fmt::format("checkpoint ({}) t = {:.6e} s step {}", why, solver.time(), solver.steps()));
    return {};
  };
  bool ok = true;
  const StopSignal stop_signal;  // SIGINT / SIGTERM: finish the step, write, exit 128 + signal
  // MPI: a signal seen by any rank stops all of them at the same step
  struct {
    const StopSignal& s;
    bool mpi;
    int pending() const {
      return mpi ? static_cast<int>(comm::max(static_cast<std::int64_t>(s.pending()))) : s.pending();
    }
  } stop{stop_signal, mpi};
  const double t_end = spec.numerics.t_end;
  bool force_fell = false;  // [wall] end_force_fraction reached (docs/deck.md 22)
  while (!solver.finished() && !stop.pending() && !force_fell) {
    if (solver.steps() >= spec.numerics.max_steps) {
      ok = false;
      break;
    }
    solver.set_stop_time(std::min({next_output, t_end, images.next_time()}));
    if (!solver.step()) {
      ok = false;
      break;
    }
    particle_steps += static_cast<double>(solver.active_count());
    if (front.enabled() || gauges.enabled()) {  // MPI: gathered every step (docs/parallel.md)
      Particles<D>& all = view();
      if (root && front.enabled()) front.record(solver.time(), all);
      if (root && gauges.enabled()) gauges.record(solver.time(), all);
    }
    if (sensor.enabled() && solver.wall_accelerations())
      sensor.record(solver.time(), sim.particles, *solver.wall_accelerations());
    force_fell = sensor.force_has_fallen();
    draw_images();
    if (solver.time() >= next_output * (1.0 - 1e-12) || solver.finished() || force_fell) {
      write_snapshot(fmt::format("{:05d}", snap++));
      while (next_output <= solver.time() * (1.0 + 1e-12)) next_output += spec.output.interval;
    }
    if (!solver.finished() && !force_fell) {
      std::string failed;
      if (ck_every > 0.0 && solver.time() >= next_checkpoint * (1.0 - 1e-12)) {
        while (next_checkpoint <= solver.time() * (1.0 + 1e-12)) next_checkpoint += ck_every;
        failed = checkpoint("checkpoint_every");
      } else if (ck_wall > 0.0 && wall_now() - last_checkpoint_wall >= ck_wall) {
        failed = checkpoint("checkpoint_every_wall_s");
      }
      // a run that cannot save its state stops (a full disk, a quota): the
      // previous checkpoint.h5 is untouched, the run restarts from it (exit 1)
      if (!failed.empty())
        throw std::runtime_error(fmt::format("{}; the run stops at step {} (t = {:.6e} s); the last checkpoint "
                                             "written, if any, is intact: blastsph run --restart {}",
                                             failed, solver.steps(), solver.time(), out.string()));
    }
    const double wall = wall_now();
    if (root && !opt.quiet && wall - last_progress >= spec.output.progress_interval) {
      last_progress = wall;
      const double eta = wall / solver.time() * (t_end - solver.time());
      const DtLimiter lim = dt_limiter(sim.particles, spec.materials, spec.numerics.cfl);
      std::cerr << fmt::format("step {} t = {:.4e} s dt = {:.3e} s {:.3e} particle-steps/s ETA {} (dt: {} of id {}, {})\n",
                               solver.steps(), solver.time(), solver.dt(), particle_steps / wall, hms(eta),
                               lim.criterion, lim.id, lim.material);
    }
  }
  if (force_fell) {
    const std::string why = fmt::format("the total force on the wall fell below {} of its peak at t = {:.6e} s",
                                        spec.wall->end_force_fraction, solver.time());
    say("end condition: " + why);
    summary.set("end_condition", why);
  }
  log_ranks("at the end");
  const bool interrupted = ok && stop.pending() && !solver.finished() && !force_fell;
  // before the records are closed: a restart continues from here (one rank only)
  const std::string checkpoint_error =
      interrupted ? (mpi ? std::string("no checkpoint under MPI") : checkpoint(StopSignal::name(stop.pending()))) : "";
  const double wall = wall_now();
  summary.set("steps", solver.steps()).set("time", solver.time()).set("wall_seconds", wall);
  summary.set("particle_steps_per_second", wall > 0 ? particle_steps / wall : 0.0);
  summary.set("energy_error", solver.energy_error()).set("deactivated", static_cast<std::int64_t>(solver.deactivated()));
  summary.set("reflected_at_symmetry_planes", static_cast<std::int64_t>(solver.reflected()));
  if (solver.reflected() > 0)
    say(fmt::format("warning: {} real particle crossings of a symmetry plane were reflected back", solver.reflected()));
  if (solid) {  // erosion (docs/theory/solids.md 9)
    const auto c = solver.conservation();
    summary.set("failed_particles", static_cast<std::int64_t>(c.failed_count)).set("failed_mass", c.failed_mass);
    summary.set("failed_energy", c.failed);
    say(fmt::format("eroded solid particles (plastic strain >= eps_fail): {}, mass {:.6e} kg", c.failed_count,
                    c.failed_mass));
  }
  if (spec.geometry == "rz") {
    summary.set("axis_crossings", static_cast<std::int64_t>(solver.axis_crossings()));
    say(fmt::format("axis crossings (real particles reflected back from r < 0): {}", solver.axis_crossings()));
  }
  if (gauges.enabled() && root) gauges.finish(spec.title.empty() ? "run" : spec.title);
  if (sensor.enabled()) {
    // impulse against momentum (docs/theory/sensor.md 3): the normal momentum
    // the fluid gained, particles that left the domain included
    io::JsonObject s = sensor.finish();
    const auto c = solver.conservation();
    const double dpn = sensor.normal_component(c.momentum + c.removed_momentum - momentum0);
    // particles put back at the wall took momentum from it too (not a pair force)
    const double refl = sensor.normal_component(solver.wall_reflection_impulse());
    s.set("fluid_normal_momentum_change", dpn).set("reflection_impulse", refl);
    s.set("impulse_balance", dpn != 0.0 ? (sensor.total_impulse() + refl) / dpn - 1.0 : 0.0);
    summary.set("sensor", s);
    summary.set("reflected_at_wall", static_cast<std::int64_t>(solver.wall_reflected()));
  }
  if (front.enabled()) {
    if (root) front.close();
    summary.set("released_energy", solver.conservation().released);
  }
  double pairs = static_cast<double>(solver.neighbours().total_pairs());
  if (mpi) {  // the lists of the owned particles, not those of the halo
    pairs = 0.0;
    const auto& ns = solver.neighbours();
    for (std::size_t i = 0; i < sim.particles.size() && i < ns.size(); ++i) pairs += static_cast<double>(ns.count(i));
    pairs = comm::sum(pairs);
  }
  summary.set("mean_neighbours", pairs / static_cast<double>(std::max<std::size_t>(1, solver.active_count())));
  io::JsonObject& st = summary.object("stage_seconds");
  for (int k = 0; k < StageTimes::count; ++k)
    st.set(StageTimes::names[static_cast<std::size_t>(k)], solver.stage_times().seconds[static_cast<std::size_t>(k)]);
  if (spec.output.plots && root) {
    if (energy) energy->flush();
    io::plot_csv(out / "energy.csv", out / "energy.png", "time", {"kinetic", "internal", "total"},
                 spec.title.empty() ? "energy" : spec.title, "t [s]", "energy [J]");
    io::plot_csv(out / "energy.csv", out / "energy_error.png", "time", {"relative_error"},
                 "relative energy error", "t [s]", "(E - E0)/|E0|");
  }
  if (interrupted) {
    const int sig = stop.pending();
    const std::string reason = fmt::format("{} received at t = {:.6e} s, step {}", StopSignal::name(sig),
                                           solver.time(), solver.steps());
    write_snapshot("interrupted", true);
    say("INTERRUPTED: " + reason);
    summary.set("status", "interrupted").set("reason", reason);
    write_summary(summary);
    if (root)
      std::cerr << "blastsph: run interrupted: " << reason << "; state written to "
                << (out / "particles" / (mpi ? "interrupted.pvtu" : "interrupted.vtu")).string() << '\n';
    if (checkpoint_error.empty() && root)
      std::cerr << "blastsph: checkpoint written; continue with: blastsph run --restart " << out.string() << '\n';
    return 128 + sig;
  }
  if (!ok) {
    const std::string reason = solver.failure().failed ? solver.failure().reason
                                                       : fmt::format("max_steps = {} reached", spec.numerics.max_steps);
    write_snapshot("last_good", true);
    say("FAILED: " + reason);
    summary.set("status", "failed").set("reason", reason);
    if (solver.failure().particle_id >= 0) summary.set("failed_particle_id", solver.failure().particle_id);
    write_summary(summary);
    if (root)
      std::cerr << "blastsph: run failed: " << reason << "\nblastsph: last good state written to "
                << (out / "particles" / (mpi ? "last_good.pvtu" : "last_good.vtu")).string() << '\n';
    return 3;
  }
  say(fmt::format("finished: {} steps, {:.1f} s wall, {:.3e} particle-steps/s, energy error {:.3e}",
                  solver.steps(), wall, particle_steps / wall, solver.energy_error()));
  summary.set("status", "finished");
  write_summary(summary);
  if (!opt.quiet && root)
    std::cerr << fmt::format("blastsph: finished {} steps in {:.1f} s; results in {}\n", solver.steps(), wall,
                             out.string());
  return 0;
}

/// `blastsph check`: each cylinder_charge shape (docs/deck.md) with the mass
/// and count of its lattice particles, Delta_det and the axis vector.
template <int D>
void print_charges(const RunSpec& spec, const Particles<D>& P) {
  if constexpr (D == 3) {
    for (std::size_t k = 0; k < spec.shapes.size(); ++k) {
      const ShapeSpec& s = spec.shapes[k];
      if (!s.charge) continue;
      const ChargeSpec& c = *s.charge;
      std::size_t n = 0;
      double m = 0.0;
      for (std::size_t i = 0; i < P.size(); ++i)
        if (P.mat[i] == s.material && inside_shape<D>(s, P.x[i])) ++n, m += P.m[i];
      std::cout << fmt::format(
          "cylinder_charge shapes[{}]: d = {:.6g} m, l = {:.6g} m, nominal mass {:.6e} kg; lattice {} particles, "
          "{:.6e} kg ({:+.3f} %)\n",
          k, c.diameter, c.length, c.mass, n, m, 100.0 * (m / c.mass - 1.0));
      std::cout << fmt::format(
          "  phi = {:g} deg, theta = {:g} deg, axis = ({:.6f}, {:.6f}, {:.6f}); delta_bottom = {:.6g} m, "
          "Delta_det = {:.6g} m; centre ({:.6g}, {:.6g}, {:.6g}) m\n",
          c.phi, c.theta, s.axis[0], s.axis[1], s.axis[2], c.delta_bottom, c.delta_det, s.center[0], s.center[1],
          s.center[2]);
    }
  }
}

template <class G>
int check(ParsedDeck& parsed) {
  constexpr int D = G::dim;
  Simulation<G> sim(parsed.spec);
  check_output_fields(parsed.spec, sim.particles, parsed.deck.root());
  check_image_fields(parsed.spec, sim.particles);
  const auto& P = sim.particles;
  std::cout << fmt::format("deck {} ({}), geometry {}, scale {}\n", parsed.spec.deck_file, parsed.spec.title,
                           parsed.spec.geometry, parsed.spec.scale);
  std::cout << fmt::format("{:<20} {:>12} {:>16}\n", "material", "particles", "mass [kg]");
  for (std::size_t k = 0; k < parsed.spec.materials.size(); ++k) {
    std::size_t n = 0;
    double m = 0.0;
    for (std::size_t i = 0; i < P.size(); ++i)
      if (P.mat[i] == static_cast<int>(k)) ++n, m += P.m[i];
    std::cout << fmt::format("{:<20} {:>12} {:>16.6e}\n", parsed.spec.materials[k].name, n, m);
  }
  print_charges<D>(parsed.spec, P);
  if (const auto& w = parsed.spec.wall) {
    const char* ax = "xyz";
    std::cout << fmt::format("wall (sensor): centre ({:.6g}, {:.6g}, {:.6g}) m, normal {}{}, {:.6g} x {:.6g} m "
                             "along {}, {}; {} x {} cells; thickness {:.4g} m\n",
                             w->center[0], w->center[1], w->center[2], w->side > 0 ? '+' : '-', ax[w->axis],
                             w->size[0], w->size[1], ax[w->tangent[0]], ax[w->tangent[1]], w->nx, w->ny, w->thickness);
  }
  double hmin = 1e300, hmax = 0.0;
  for (double h : P.h) hmin = std::min(hmin, h), hmax = std::max(hmax, h);
  sim.solver->initialise();
  std::cout << fmt::format("total particles {}; h in [{:.4e}, {:.4e}] m; mean neighbours {:.1f}\n", P.size(), hmin,
                           hmax, static_cast<double>(sim.solver->neighbours().total_pairs()) / std::max<std::size_t>(1, P.size()));
  std::cout << fmt::format("first dt estimate {:.4e} s; t_end {:.4e} s (~{:.0f} steps at this dt)\n", sim.solver->dt(),
                           parsed.spec.numerics.t_end, parsed.spec.numerics.t_end / sim.solver->dt());
  (void)D;
  return 0;
}

template <class F>
int with_geometry(ParsedDeck& parsed, F&& f) {
  const std::string& g = parsed.spec.geometry;
  if (g == "1d") return f.template operator()<Geom1D>(parsed);
  if (g == "2d") return f.template operator()<Geom2D>(parsed);
  if (g == "3d") return f.template operator()<Geom3D>(parsed);
  if (g == "rz") return f.template operator()<GeomRZ>(parsed);
  std::cerr << "blastsph: geometry '" << g << "' is not available in this build yet\n";
  return 2;
}

}  // namespace

std::string default_output_dir(const std::string& deck) {
  const fs::path p(deck);
  std::string name = p.stem().string();
  if (p.filename() == "case.toml") {
    const fs::path parent = fs::absolute(p).parent_path();
    name = parent.filename().string();
  }
  return (fs::path("runs") / name).string();
}

namespace {

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  if (!in) throw std::runtime_error("cannot read " + path);
  return std::move(ss).str();
}

/// `blastsph run --restart DIR` (docs/checkpoint.md): the deck stored in the
/// checkpoint, parsed at its scale, continued from the checkpoint.
int restart_run(const RunOptions& opt) {
  const RestartInput r = read_restart(opt.restart);
  const io::CheckpointData& c = r.data;
  const std::string& text = c.text("deck/source");
  ParsedDeck parsed = parse_run_spec(text, c.text("deck/file"), c.scalar("deck/scale"));
  if (parsed.spec.geometry != c.text("deck/geometry"))
    throw io::CheckpointError("the deck stored in the checkpoint gives another geometry");
  return with_geometry(parsed, [&]<class G>(ParsedDeck& p) { return drive<G>(p, opt, text, &r); });
}

}  // namespace

int run_deck(const RunOptions& opt) {
  if (opt.threads > 0) omp_set_num_threads(opt.threads);
  try {
    if (!opt.restart.empty()) return restart_run(opt);
    ParsedDeck parsed = load_run_spec(opt.deck, opt.scale);
    const std::string text = read_text(opt.deck);
    return with_geometry(parsed, [&]<class G>(ParsedDeck& p) { return drive<G>(p, opt, text, nullptr); });
  } catch (const io::CheckpointError& e) {
    std::cerr << "blastsph: error: cannot restart " << opt.restart << ": " << e.what() << '\n';
    return 2;
  } catch (const io::DeckError& e) {
    if (comm::root()) std::cerr << "blastsph: error: " << e.what() << '\n';
    return 2;
  } catch (const OutputFolderError& e) {
    if (comm::root()) std::cerr << "blastsph: error: " << e.what() << '\n';
    return 2;
  } catch (const MpiUnsupported& e) {
    if (comm::root()) std::cerr << "blastsph: error: " << e.what() << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "blastsph: error: " << (comm::parallel() ? fmt::format("rank {}: ", comm::rank()) : "") << e.what()
              << '\n';
    // one rank may fail alone (a write error) while the others wait in a
    // collective: end them all
    if (comm::parallel()) comm::abort(1);
    return 1;
  }
}

int check_deck(const std::string& deck, double scale) {
  try {
    ParsedDeck parsed = load_run_spec(deck, scale);
    return with_geometry(parsed, [&]<class G>(ParsedDeck& p) { return check<G>(p); });
  } catch (const io::DeckError& e) {
    std::cerr << "blastsph: error: " << e.what() << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "blastsph: error: " << e.what() << '\n';
    return 1;
  }
}

}  // namespace blastsph
