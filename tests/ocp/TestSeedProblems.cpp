// Every seed problem file (scenarios/ocp) solves with all path constraints met between nodes, against
// the seed's reported costs (Tables 4.1-4.2, appendix A) or bounds derived by hand.
#include <catch2/catch.hpp>

#include "ompl_formation/ocp/MinimumTimeBound.h"
#include "ompl_formation/ocp/OcpScenarioLoader.h"
#include "ompl_formation/ocp/OcpSolver.h"
#include "ompl_formation/ocp/PathConstraintCheck.h"

#include <cmath>
#include <fstream>
#include <string>

using namespace ompl_formation::ocp;

namespace
{
    std::string scenario(const std::string &name)
    {
        return std::string(FORMATION_SOURCE_DIR) + "/scenarios/ocp/" + name + ".yaml";
    }

    struct Solved
    {
        OcpScenario scenario;
        OcpSolver::Result result;
    };

    Solved solve(const std::string &name)
    {
        Solved s{OcpScenarioLoader::load(scenario(name)), {}};
        s.result = OcpSolver(s.scenario.solver).solve(s.scenario.problem);
        // Independent re-check on a finer resampling (100 per interval) than the solver's (20).
        const PathConstraintCheck fine(s.scenario.problem, s.result.trajectories, 100);
        CHECK(fine.worst().violation <= 10 * s.scenario.solver.checkTolerance);
        // The heading-free lower bound holds (docs/ocp.md).
        const MinimumTimeBound bound(s.scenario);
        REQUIRE(bound.applicable());
        CHECK(bound.cost() <= s.result.cost);
        return s;
    }

    double bestSeedCost(const OcpScenario &s)
    {
        double best = INFINITY;
        for (const auto &r : s.seedResults)
            best = std::min(best, r.cost);
        return best;
    }
}  // namespace

TEST_CASE("appendix A, DIDO's obstacles: no worse than DIDO's 35.5 s", "[ocp][seed]")
{
    const Solved s = solve("uav_obstacles_dido");
    REQUIRE(s.result.solved);
    CHECK(s.result.maxViolation <= s.scenario.solver.checkTolerance);
    CHECK(s.result.cost <= bestSeedCost(s.scenario));
    // Hand bound: at most 1.1 L/s over at least the straight distance sqrt(30^2 + 10^2).
    CHECK(s.result.cost >= std::sqrt(1000.0) / 1.1);
    // The homotopy above both obstacles (found by the multi-start, docs/ocp.md), not 35.396 below.
    CHECK(s.result.cost == Approx(33.954).epsilon(5e-4));
}

TEST_CASE("appendix A, NTG's obstacles: no worse than NTG's 36.45 s", "[ocp][seed]")
{
    const Solved s = solve("uav_obstacles_ntg");
    REQUIRE(s.result.solved);
    CHECK(s.result.cost <= bestSeedCost(s.scenario));
    CHECK(s.result.cost >= std::sqrt(1000.0) / 1.1);
    // Below obstacle 1 and above obstacle 2 (multi-start, docs/ocp.md), not 35.192 below both.
    CHECK(s.result.cost == Approx(34.419).epsilon(5e-4));
}

TEST_CASE("sensor problem: three phases, at least 9 s within 5 of (20, -2)", "[ocp][seed]")
{
    const Solved s = solve("sensor");
    REQUIRE(s.result.solved);
    REQUIRE(s.result.trajectories.size() == 3);
    CHECK(s.result.trajectories[1].duration() >= 9.0 - 1e-8);
    // Hand lower bound at 1.1 L/s: reach the disc (|r1| - R1), stay 9 s, leave for the goal
    // (|x_f - r1| - R1), headings ignored.
    const double reach = (std::hypot(20.0, -2.0) - 5.0) / 1.1, leave = (std::hypot(10.0, 12.0) - 5.0) / 1.1;
    CHECK(s.result.trajectories[0].duration() >= reach - 1e-6);
    CHECK(s.result.cost >= reach + 9.0 + leave - 1e-6);
    // The seed's 33.8 s (DIDO) is not reached: see docs/ocp.md, "Results".
}

TEST_CASE("sensor problem, the text's goal (10, 30): solves, above the bound that exceeds the seed's cost",
          "[ocp][seed]")
{
    const Solved s = solve("sensor_text_goal");
    REQUIRE(s.result.solved);
    REQUIRE(s.result.trajectories.size() == 3);
    CHECK(s.result.trajectories[1].duration() >= 9.0 - 1e-8);
    // Within 2% of the heading-free bound (48.66 s): the end heading costs a little more than 0.8 s.
    CHECK(s.result.cost <= 1.02 * MinimumTimeBound(s.scenario).cost());
}

TEST_CASE("weighted shortest path, both weightings: within 1.5% of Table 4.2", "[ocp][seed]")
{
    for (const char *name : {"weighted_cheap_box", "weighted_costly_box"})
    {
        INFO(name);
        const Solved s = solve(name);
        REQUIRE(s.result.solved);
        REQUIRE(s.result.trajectories.size() == 3);
        // 1.5%, not 1%: the areas are reconstructed (Fig. 4.7 is missing, docs/ocp.md) and the files
        // keep a 2e-3 speed margin at the points (about +0.1% cost) so that one solve suffices.
        CHECK(s.result.cost <= 1.015 * bestSeedCost(s.scenario));
    }
}

TEST_CASE("a bad problem file names the file, line and field", "[ocp]")
{
    const std::string path = std::string(FORMATION_SOURCE_DIR) + "/tests/ocp/data/bad_nodes.yaml";
    try
    {
        OcpScenarioLoader::load(path);
        FAIL("no error");
    }
    catch (const ompl_formation::ScenarioError &e)
    {
        CHECK(e.line() == 9);
        CHECK(e.field() == "phases[0].nodes");
        CHECK(std::string(e.what()).find(
                  path + ":9: field 'phases[0].nodes': expected an integer in [2, 10000]") == 0);
    }
    const std::string missing = std::string(FORMATION_BINARY_DIR) + "/no_such_problem.yaml";
    CHECK_THROWS_AS(OcpScenarioLoader::load(missing), ompl_formation::ScenarioError);
}
