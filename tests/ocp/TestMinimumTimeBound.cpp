// The heading-free lower bound (MinimumTimeBound) against hand formulas on the seed files, and against
// a case whose optimum is known in closed form.
#include <catch2/catch.hpp>

#include "ompl_formation/ocp/MinimumTimeBound.h"
#include "ompl_formation/ocp/OcpScenarioLoader.h"
#include "ompl_formation/ocp/OcpSolver.h"

#include <cmath>
#include <string>

using namespace ompl_formation::ocp;

namespace
{
    const double vMax = 1.1, uMax = 0.5, tMin = 9.0, radius = 5.0;

    OcpScenario load(const std::string &relative)
    {
        return OcpScenarioLoader::load(std::string(FORMATION_SOURCE_DIR) + "/" + relative);
    }

    // (distance from p to the sensing disc's centre (20, -2)) - R_1: the closest approach to the disc.
    double toDisc(double x, double y)
    {
        return std::hypot(x - 20.0, y + 2.0) - radius;
    }
}  // namespace

TEST_CASE("bound: the sensor files give the hand formula, and the literal goal is above the seed's 33.8",
          "[ocp][bound]")
{
    const OcpScenario sensor = load("scenarios/ocp/sensor.yaml");
    const MinimumTimeBound b(sensor);
    REQUIRE(b.applicable());
    REQUIRE(b.phaseDurations().size() == 3);
    // Reach the disc at V_max (Eq. 4.41), stay T_min (4.53), leave it for the goal at V_max.
    CHECK(b.phaseDurations()[0] == Approx(toDisc(0.0, 0.0) / vMax).epsilon(1e-12));
    CHECK(b.phaseDurations()[1] == Approx(tMin).epsilon(1e-12));
    CHECK(b.phaseDurations()[2] == Approx(toDisc(30.0, 10.0) / vMax).epsilon(1e-12));
    CHECK(b.cost() == Approx((toDisc(0.0, 0.0) + toDisc(30.0, 10.0)) / vMax + tMin).epsilon(1e-12));

    const OcpScenario text = load("scenarios/ocp/sensor_text_goal.yaml");
    const MinimumTimeBound t(text);
    REQUIRE(t.applicable());
    CHECK(t.cost() == Approx((toDisc(0.0, 0.0) + toDisc(10.0, 30.0)) / vMax + tMin).epsilon(1e-12));
    // The goal as printed cannot reach DIDO's (or NTG's) cost, whatever the solver.
    for (const auto &seed : text.seedResults)
        CHECK(seed.cost < t.cost());
    // ... while the (30, 10) reading leaves room for it.
    for (const auto &seed : sensor.seedResults)
        CHECK(b.cost() < seed.cost);
}

TEST_CASE("bound: appendix A and the weighted areas", "[ocp][bound]")
{
    // One phase, obstacles ignored: the straight distance at V_max.
    for (const char *name : {"uav_obstacles_dido", "uav_obstacles_ntg"})
    {
        const MinimumTimeBound b(load(std::string("scenarios/ocp/") + name + ".yaml"));
        REQUIRE(b.applicable());
        CHECK(b.cost() == Approx(std::hypot(30.0, 10.0) / vMax).epsilon(1e-12));
    }
    // The phase boundaries are the box's sides x = 12 and x = 18, 0 <= y <= 6 (area intersections):
    // 12 to reach x = 12, 6 across, |(30, 10) - (18, 6)| to the goal; J = sum W_k d_k / V_max.
    const MinimumTimeBound cheap(load("scenarios/ocp/weighted_cheap_box.yaml"));
    REQUIRE(cheap.applicable());
    REQUIRE(cheap.phaseDistances().size() == 3);
    CHECK(cheap.phaseDistances()[0] == Approx(12.0).epsilon(1e-12));
    CHECK(cheap.phaseDistances()[1] == Approx(6.0).epsilon(1e-12));
    CHECK(cheap.phaseDistances()[2] == Approx(std::hypot(12.0, 4.0)).epsilon(1e-12));
    CHECK(cheap.cost() ==
          Approx((1.5 * 12.0 + 0.3 * 6.0 + 1.5 * std::hypot(12.0, 4.0)) / vMax).epsilon(1e-12));
}

TEST_CASE("bound: within the derived gap of a straight flight through a sensing disc", "[ocp][bound]")
{
    // (0,0) -> (40,0), both ends at speed v0 = 1 heading +x, disc (20,0) R 5 on the line. Optimum: the
    // straight flight, accelerating to V_max and back at U_max: 40/V_max + (V_max - v0)^2/(U_max V_max)
    // (0.2 s of ramp at each end, 0.21 L covered instead of 0.22). The bound counts 15 + 15 at V_max
    // plus T_min, so it misses the 2R - V_max T_min = 0.1 L flown in the disc beyond T_min and the
    // ramps: gap = (0.1 + 0.02)/1.1 = 0.109 s, 0.30% of the optimum.
    const OcpScenario s = load("tests/ocp/data/straight_sensing.yaml");
    const MinimumTimeBound b(s);
    REQUIRE(b.applicable());
    const double v0 = 1.0;
    const double optimum = 40.0 / vMax + (vMax - v0) * (vMax - v0) / (uMax * vMax);
    const double gap = ((2.0 * radius - vMax * tMin) + (vMax - v0) * (vMax - v0) / uMax) / vMax;
    CHECK(b.cost() == Approx(30.0 / vMax + tMin).epsilon(1e-12));
    CHECK(optimum - b.cost() == Approx(gap).epsilon(1e-12));

    const OcpSolver::Result r = OcpSolver(s.solver).solve(s.problem);
    REQUIRE(r.solved);
    CHECK(b.cost() <= r.cost);
    // The solver's cost is the analytic optimum to 0.05%: the 0.2 s ramps fall inside mesh intervals
    // of 0.45 s with inputs linear between nodes (measured: +0.026% with 31 nodes, +0.11% with 15).
    CHECK(r.cost == Approx(optimum).epsilon(5e-4));
    // So the bound is within the derived 0.30% (+ that 0.05%) of the solver's optimum.
    CHECK((r.cost - b.cost()) / r.cost < gap / optimum + 5e-4);
    CHECK(gap / optimum == Approx(0.0030).epsilon(0.01));
}
