// The seeded multi-start: the perturbation law (GuessPerturbation), determinism, the choice of the kept
// start, and a case where a perturbed start finds a cheaper local optimum than the file's guess.
#include <catch2/catch.hpp>

#include "ompl_formation/ocp/GuessPerturbation.h"
#include "ompl_formation/ocp/OcpScenarioLoader.h"
#include "ompl_formation/ocp/OcpSolver.h"

#include <cmath>
#include <string>

using namespace ompl_formation::ocp;

namespace
{
    OcpScenario load(const std::string &relative)
    {
        return OcpScenarioLoader::load(std::string(FORMATION_SOURCE_DIR) + "/" + relative);
    }

    Eigen::MatrixXd pathOf(const MultiPhaseProblem &p, std::size_t k)
    {
        return p.phases()[k].guess().path();
    }
}  // namespace

TEST_CASE("multi-start: the perturbation keeps the ends and the phase boundaries, with the stated law",
          "[ocp][multistart]")
{
    const OcpScenario s = load("scenarios/ocp/sensor.yaml");
    const MultiPhaseProblem &original = s.problem;
    const double positionSigma = 3.0, durationSigma = 0.3;
    GuessPerturbation perturbation(42, positionSigma, durationSigma);
    const int draws = 4000;
    double sx = 0.0, sxx = 0.0, sl = 0.0, sll = 0.0;
    for (int n = 0; n < draws; ++n)
    {
        const MultiPhaseProblem p = perturbation.next(original);
        // The problem's start and end stay; each phase boundary moves as one point.
        REQUIRE(pathOf(p, 0).row(0) == pathOf(original, 0).row(0));
        REQUIRE(pathOf(p, 2).row(pathOf(p, 2).rows() - 1) ==
                pathOf(original, 2).row(pathOf(original, 2).rows() - 1));
        REQUIRE(pathOf(p, 0).row(1) == pathOf(p, 1).row(0));
        REQUIRE(pathOf(p, 1).row(1) == pathOf(p, 2).row(0));
        const double dx = pathOf(p, 2)(1, 0) - pathOf(original, 2)(1, 0);  // an interior waypoint
        const double l = std::log(p.phases()[1].guess().duration() / original.phases()[1].guess().duration());
        sx += dx;
        sxx += dx * dx;
        sl += l;
        sll += l * l;
    }
    // Offsets N(0, sigma^2) per coordinate, log duration factor N(0, durationSigma^2): means within 4
    // standard errors of 0, standard deviations within 5% (the standard error of a sample standard
    // deviation is sigma / sqrt(2 n) = 1.1% here).
    const double mx = sx / draws, ml = sl / draws;
    CHECK(std::abs(mx) < 4.0 * positionSigma / std::sqrt(draws));
    CHECK(std::abs(ml) < 4.0 * durationSigma / std::sqrt(draws));
    CHECK(std::sqrt(sxx / draws - mx * mx) == Approx(positionSigma).epsilon(0.05));
    CHECK(std::sqrt(sll / draws - ml * ml) == Approx(durationSigma).epsilon(0.05));

    // Same seed, same draws; another seed, other draws.
    GuessPerturbation a(7, positionSigma, durationSigma), b(7, positionSigma, durationSigma),
        c(8, positionSigma, durationSigma);
    const MultiPhaseProblem pa = a.next(original), pb = b.next(original), pc = c.next(original);
    CHECK(pathOf(pa, 2) == pathOf(pb, 2));
    CHECK(pathOf(pa, 2) != pathOf(pc, 2));
    CHECK_THROWS_AS(GuessPerturbation(1, -1.0, 0.1), std::invalid_argument);
}

TEST_CASE("multi-start: same seed, same result; the kept start is the cheapest solved one",
          "[ocp][multistart]")
{
    const OcpScenario s = load("scenarios/ocp/sensor.yaml");
    OcpSolver::Options options = s.solver;
    options.multiStart.starts = 3;
    options.multiStart.seed = 7;
    const OcpSolver solver(options);
    const OcpSolver::Result a = solver.solve(s.problem), b = solver.solve(s.problem);
    REQUIRE(a.starts.size() == 3);
    REQUIRE(b.starts.size() == 3);
    CHECK(a.kept == b.kept);
    CHECK(a.cost == b.cost);  // bit for bit
    int iterations = 0;
    for (std::size_t k = 0; k < a.starts.size(); ++k)
    {
        INFO("start " << k);
        CHECK(a.starts[k].cost == b.starts[k].cost);
        CHECK(a.starts[k].iterations == b.starts[k].iterations);
        iterations += a.starts[k].iterations;
        if (a.starts[k].solved)
            CHECK(a.cost <= a.starts[k].cost + 1e-9 * a.cost);
    }
    REQUIRE(a.trajectories.size() == b.trajectories.size());
    for (std::size_t k = 0; k < a.trajectories.size(); ++k)
        CHECK(a.trajectories[k].points() == b.trajectories[k].points());
    CHECK(a.iterations == iterations);
    CHECK(a.solved == a.starts[a.kept].solved);
    CHECK(a.cost == a.starts[a.kept].cost);
    // Start 0 is the file's guess: the single-start result.
    const OcpSolver::Result single = OcpSolver(s.solver).solve(s.problem);
    REQUIRE(single.starts.size() == 1);
    CHECK(single.kept == 0);
    CHECK(a.starts[0].cost == single.cost);
    CHECK(a.starts[0].iterations == single.iterations);
}

TEST_CASE("multi-start: a perturbed start leaves the file's homotopy for a cheaper one", "[ocp][multistart]")
{
    // uav_obstacles_dido with the guess below obstacle 2 it had before; the file asks for 2 starts.
    const OcpScenario s = load("tests/ocp/data/uav_obstacles_below.yaml");
    REQUIRE(s.solver.multiStart.starts == 2);
    REQUIRE(s.solver.multiStart.seed == 4);
    const OcpSolver::Result r = OcpSolver(s.solver).solve(s.problem);
    REQUIRE(r.starts.size() == 2);
    CHECK(r.starts[0].solved);
    CHECK(r.starts[0].cost == Approx(35.396).epsilon(5e-4));
    REQUIRE(r.solved);
    CHECK(r.kept == 1);
    CHECK(r.cost == Approx(33.954).epsilon(5e-4));  // what the seed file now reaches from its own guess
    // The result's guesses are the kept start's, not the file's.
    CHECK(r.guesses[0].path() != s.problem.phases()[0].guess().path());
}

TEST_CASE("multi-start: problem file keys, and a misspelt one names file, line and field",
          "[ocp][multistart]")
{
    const OcpScenario defaults = load("scenarios/ocp/sensor.yaml");
    CHECK(defaults.solver.multiStart.starts == 1);
    CHECK(defaults.solver.multiStart.positionSigma == 3.0);
    CHECK(defaults.solver.multiStart.durationSigma == 0.3);

    const std::string path = std::string(FORMATION_SOURCE_DIR) + "/tests/ocp/data/bad_multi_start.yaml";
    try
    {
        OcpScenarioLoader::load(path);
        FAIL("no error");
    }
    catch (const ompl_formation::ScenarioError &e)
    {
        CHECK(e.line() == 13);
        CHECK(e.field() == "solver.multi_start.sed");
        CHECK(std::string(e.what()).find(path + ":13: field 'solver.multi_start.sed': unknown field") == 0);
    }
}
