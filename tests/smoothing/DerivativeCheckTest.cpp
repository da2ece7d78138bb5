// Ipopt's own derivative checker (derivative_test first-order, and second-order for the Hessian) on
// the smoother's NLP: constraint Jacobian and cost gradient against finite differences at the starting
// point, for both costs and both dynamics models (zoh: the multiple-shooting rows of Eq. 2.18), with
// pointing and collision constraints (coupled maneuver) and a sun constraint (simple maneuver).
#include "SmoothingTestSupport.h"

#include "ompl_formation/smoothing/IpoptSmoother.h"
#include "ompl_formation/smoothing/TimeParameterization.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

using namespace ompl_formation;

namespace
{
    std::size_t count(const std::string &text, const std::string &what)
    {
        std::size_t n = 0;
        for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1))
            ++n;
        return n;
    }

    std::string derivativeReport(
        const std::string &scenario, CostType cost, const std::string &file,
        IpoptSmoother::Decomposition decomposition = IpoptSmoother::Decomposition::Joint,
        double trustRegion = std::numeric_limits<double>::infinity(),
        Scenario::Dynamics dynamics = Scenario::Dynamics::Zoh, const std::string &test = "first-order")
    {
        Scenario problem = scenario.find("name:") != std::string::npos
                               ? ScenarioLoader::parse(scenario, "inline")
                               : smoothing_test::scenario(scenario);
        problem.dynamics = dynamics;
        FormationSetup setup(problem);
        TimeParameterization tp(setup.getFormationSpace());
        tp.configure(setup.getScenario());
        // A planned path: the straight one makes the coupled maneuver's spacecraft meet, where the
        // collision and line-of-sight margins are not differentiable.
        const auto path = scenario == "simple_maneuver" ? smoothing_test::simpleManeuverPath(setup)
                          : scenario.find("name:") != std::string::npos
                              ? smoothing_test::path(setup)
                              : smoothing_test::planned(setup, 10.0);
        IpoptSmoother smoother(setup);
        smoother.setCostType(cost);
        IpoptSmoother::SolverOptions solver;
        solver.maxIterations = 1;
        smoother.setSolverOptions(solver);
        smoother.setDecomposition(decomposition);
        smoother.setSweepOptions({1, IpoptSmoother::SweepOptions().tolerance});
        if (std::isfinite(trustRegion))
        {
            IpoptSmoother::RoundOptions rounds;
            rounds.trustRegion = trustRegion;
            rounds.maxRounds = 1;
            smoother.setRoundOptions(rounds);
        }
        smoother.setMarginRetries(0);
        smoother.setStringOption("derivative_test", test);
        smoother.setStringOption("derivative_test_print_all", "no");
        // Check at the starting point itself (a random perturbation could leave the unit sphere far).
        smoother.setNumericOption("point_perturbation_radius", 0.0);
        smoother.setNumericOption("derivative_test_tol", 1e-4);
        smoother.setStringOption("output_file", file);
        smoother.setIntegerOption("file_print_level", 5);
        smoother.smooth(tp.compute(path));
        std::ifstream in(file);
        std::stringstream text;
        text << in.rdbuf();
        return text.str();
    }
}  // namespace

TEST_CASE("Ipopt derivative_test: no errors in the first derivatives", "[smoothing]")
{
    for (const Scenario::Dynamics dynamics : {Scenario::Dynamics::Zoh, Scenario::Dynamics::Euler})
        for (const char *scenario : {"simple_maneuver", "coupled_maneuver"})
            for (const CostType cost : {CostType::L1, CostType::Quadratic})
            {
                const std::string model = dynamics == Scenario::Dynamics::Zoh ? "zoh" : "euler";
                INFO(scenario << " " << costTypeName(cost) << " " << model);
                const std::string file = std::string(FORMATION_BINARY_DIR) + "/derivative_test_" + scenario +
                                         "_" + costTypeName(cost) + "_" + model + ".out";
                const std::string report =
                    derivativeReport(scenario, cost, file, IpoptSmoother::Decomposition::Joint,
                                     std::numeric_limits<double>::infinity(), dynamics);
                CHECK(report.find("Starting derivative checker") != std::string::npos);
                CHECK(report.find("No errors detected by derivative checker") != std::string::npos);
            }
}

TEST_CASE("Ipopt derivative_test second-order: the zoh Hessian blocks (differenced exact gradients)",
          "[smoothing]")
{
    // A slew and a move of one spacecraft of non-spherical inertia in 6 steps: Ipopt differences the
    // gradient of every variable, so the problem is kept small.
    const char *const slew = R"(
name: slew
description: one spacecraft, a slew and a move, non-spherical inertia
seed_reference: "section 2.2.2"
workspace: {lower: [-10, -10, -10], upper: [10, 10, 10]}
collision_radius: 0
inertia: [1, 2, 1.5]
spacecraft:
  - name: sc1
    start: {position: [0, 0, 0], attitude: {quaternion: [0, 0, 0, 1]}}
    goal: {position: [3, 1, 0], attitude: {axis: [0, 0, 1], angle_deg: 60}}
smoother: {total_time: 6, time_step: 1.0}
)";
    for (const CostType cost : {CostType::L1, CostType::Quadratic})
    {
        INFO(costTypeName(cost));
        const std::string report = derivativeReport(
            slew, cost,
            std::string(FORMATION_BINARY_DIR) + "/derivative_test_hessian_" + costTypeName(cost) + ".out",
            IpoptSmoother::Decomposition::Joint, std::numeric_limits<double>::infinity(),
            Scenario::Dynamics::Zoh, "second-order");
        CHECK(report.find("Starting derivative checker for second derivatives") != std::string::npos);
        CHECK(report.find("No errors detected by derivative checker") != std::string::npos);
    }
}

TEST_CASE("Ipopt derivative_test on the per-spacecraft NLPs and on a screened trust-region NLP",
          "[smoothing]")
{
    // One NLP per spacecraft, the others fixed: their coordinates must drop out of every row.
    const std::string sweeps = derivativeReport(
        "coupled_maneuver", CostType::L1, std::string(FORMATION_BINARY_DIR) + "/derivative_test_sweeps.out",
        IpoptSmoother::Decomposition::PerSpacecraft);
    CHECK(count(sweeps, "Starting derivative checker") == 3);
    CHECK(count(sweeps, "No errors detected by derivative checker") == 3);
    // Screened rows and box bounds: the structure changes, the derivatives must not.
    const std::string screened =
        derivativeReport("coupled_maneuver", CostType::Quadratic,
                         std::string(FORMATION_BINARY_DIR) + "/derivative_test_screened.out",
                         IpoptSmoother::Decomposition::Joint, 1.0);
    CHECK(count(screened, "Starting derivative checker") == 1);
    CHECK(count(screened, "No errors detected by derivative checker") == 1);
}
