// [numerics] h_min / h_max clamp the smoothing length the solver stores, not
// only the one a rate evaluation uses (solver/solver.cpp, leapfrog): the time
// step, the snapshots and the sensor's pressure map read the stored h, so a
// stored h above h_max would give a time step for a larger h than the forces
// were computed with. A 1D gas slab expanding into vacuum with Benz h: its
// edge particles' h would grow far beyond h_max = 1.1 h0 within the run; after
// every step each stored h must lie in [h_min, h_max] (exactly: the clamp is
// std::clamp, so the tolerance is zero).
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "blastsph/driver/simulation.hpp"
#include "blastsph/scene/run_spec.hpp"

using namespace blastsph;

TEST(SmoothingLengthClamp, StoredHStaysWithinTheBoundsEveryStep) {
  for (const char* integrator : {"leapfrog", "predictor_corrector"}) {
    const std::string deck = std::string(R"(units = "SI"
geometry = "1d"
[domain]
min = [-2.0]
max = [3.0]
[[materials]]
name = "gas"
eos = "ideal_gas"
gamma = 1.4
[[shapes]]
type = "box"
material = "gas"
min = [0.0]
max = [1.0]
spacing = 0.01
density = 1.0
pressure = 1.0
[numerics]
h_model = "benz"
h_max = 0.0143
t_end = 0.3
integrator = ")") + integrator + R"("
[output]
vtu = false
)";
    ParsedDeck pd = parse_run_spec(deck, "clamp.toml");
    Simulation<Geom1D> sim(pd.spec);
    sim.solver->initialise();
    double h_top = 0.0;
    int steps = 0;
    while (!sim.solver->finished()) {
      ASSERT_TRUE(sim.solver->step()) << sim.solver->failure().reason;
      ++steps;
      for (std::size_t i = 0; i < sim.particles.size(); ++i) {
        if (!sim.particles.active[i]) continue;
        h_top = std::max(h_top, sim.particles.h[i]);
        ASSERT_LE(sim.particles.h[i], 0.0143) << integrator << ": particle " << i << " at step " << steps;
      }
    }
    // the bound was reached (the slab's edges expanded), so the test tests it
    EXPECT_EQ(h_top, 0.0143) << integrator;
  }
}
