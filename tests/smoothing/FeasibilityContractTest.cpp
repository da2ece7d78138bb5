// The smoother's feasibility contract (issue 4): whatever the optimizer does, smooth() returns a
// trajectory that passes the check (true constraints certified between the points, the dynamics of its
// model, ends), never costs more than its input, and says which fallback happened. The Ipopt and the scp
// results (zoh, the default model; scp the default smoother) are written and re-integrated
// independently (Reintegration.h); the SLP smoother runs on the seed's Euler model, which its LPs
// linearize.
//
// Scenarios: every formation file of scenarios/ with at most 4 spacecraft, plus crossing_8 (the
// 16/32/64-spacecraft ones take too long for ctest on 2 cores; benchmarks/SmootherBenchmark.cpp covers
// them, docs/smoothing.md "Results").
#include "Reintegration.h"
#include "SmoothingTestSupport.h"

#include "ompl_formation/smoothing/IpoptSmoother.h"
#include "ompl_formation/smoothing/ScpSmoother.h"
#include "ompl_formation/smoothing/SlpSmoother.h"
#include "ompl_formation/smoothing/TimeParameterization.h"
#include "ompl_formation/smoothing/TrajectoryWriter.h"

#include <ompl/util/RandomNumbers.h>

#include <catch2/catch.hpp>

#include <filesystem>

using namespace ompl_formation;

namespace
{
    const bool seeded = []
    {
        ompl::RNG::setSeed(11);
        return true;
    }();

    Trajectory discretize(const FormationSetup &setup, const ompl::geometric::PathGeometric &path,
                          CostType cost)
    {
        TimeParameterization tp(setup.getFormationSpace());
        tp.configure(setup.getScenario());
        tp.setProfile(TimeParameterization::profileFor(cost));
        return tp.compute(path);
    }

    void checkContract(const SmoothingResult &r)
    {
        CHECK(r.feasible);
        CHECK(r.verification.minMarginCertified >= 0.0);
        CHECK(r.minMarginFine >= r.verification.minMarginCertified);
        CHECK(r.verification.ok(1e-6));
        CHECK(r.costAfter <= r.costBefore * (1.0 + 1e-6));
        CHECK(r.costAfter >= r.costLowerBound * (1.0 - 1e-6));
    }

    /** Writes \a r's trajectory as \a tag.csv and re-integrates the written inputs independently:
        every written state and the goal, at rest, within 1e-6. */
    void checkFlown(const FormationSetup &setup, const Scenario &scenario, const std::string &tag,
                    const SmoothingResult &r)
    {
        const std::filesystem::path csv = std::filesystem::path(FORMATION_BINARY_DIR) / (tag + ".csv");
        TrajectoryWriter(setup).writeCsv(csv.string(), r.trajectory);
        const smoothing_test::Reintegration flown =
            smoothing_test::reintegrate(csv.string(), smoothing_test::expectedOf(scenario));
        CHECK(flown.maxStateError < 1e-6);
        CHECK(flown.maxGoalError < 1e-6);
    }
}  // namespace

TEST_CASE("Every formation scenario: smoothing keeps it feasible at 10x and never raises the cost",
          "[smoothing]")
{
    REQUIRE(seeded);
    unsigned int tested = 0;
    for (const std::string &name : smoothing_test::formationScenarios())
    {
        const Scenario scenario = smoothing_test::scenario(name);
        if (scenario.spacecraft.size() > 4 && name != "crossing_8")
            continue;
        INFO(name);
        FormationSetup setup(scenario);
        const auto path = smoothing_test::planned(setup, 10.0);
        REQUIRE(path.getStateCount() >= 2);
        IpoptSmoother ipopt(setup);
        IpoptSmoother::SolverOptions solver;
        // Not stretched by the test time scale: the contract holds at any limit, and longer limits only
        // make a sanitized run longer.
        solver.timeLimit = 30.0;
        ipopt.setSolverOptions(solver);
        const SmoothingResult r = ipopt.smooth(discretize(setup, path, CostType::L1));
        CHECK(r.verification.maxBoundaryError < 1e-9);
        checkContract(r);
        checkFlown(setup, scenario, "contract_" + name, r);

        // The default smoother under zoh, the same contract and the same independent re-integration.
        ScpSmoother scp(setup);
        scp.setTimeLimit(30.0);
        const SmoothingResult c = scp.smooth(discretize(setup, path, CostType::L1));
        checkContract(c);
        checkFlown(setup, scenario, "contract_scp_" + name, c);

        FormationSetup euler(smoothing_test::scenario(name, Scenario::Dynamics::Euler));
        SlpSmoother slp(euler);
        slp.setTimeLimit(15.0);
        const SmoothingResult s = slp.smooth(discretize(euler, path, CostType::L1));
        CHECK(s.verification.maxBoundaryError < 1e-9);
        checkContract(s);
        ++tested;
    }
    CHECK(tested == 14);  // 13 files with at most 4 spacecraft, plus crossing_8
}

TEST_CASE("Fallback: Ipopt forced to fail returns the input and says so", "[smoothing]")
{
    FormationSetup setup(smoothing_test::scenario("simple_maneuver"));
    const Trajectory initial = discretize(setup, smoothing_test::simpleManeuverPath(setup), CostType::L1);

    // An option Ipopt rejects: the optimizer throws; the input comes back.
    IpoptSmoother broken(setup);
    broken.setStringOption("linear_solver", "no_such_solver");
    const SmoothingResult a = broken.smooth(initial);
    CHECK(a.fallback.find("the optimizer failed") != std::string::npos);
    CHECK(a.fallback.find("returned the initial trajectory") != std::string::npos);
    CHECK(a.outcome == SmoothingOutcome::Exception);
    CHECK(a.feasible);
    CHECK(a.costAfter == a.costBefore);
    CHECK(a.trajectory.at(20, 0).position == initial.at(20, 0).position);

    // One iteration: Ipopt stops unconverged. Its iterate is returned only if it passes the check and
    // costs no more, and the result says the optimizer did not converge; otherwise the input is returned.
    IpoptSmoother stopped(setup);
    IpoptSmoother::SolverOptions oneIteration;
    oneIteration.maxIterations = 1;
    stopped.setSolverOptions(oneIteration);
    stopped.setMarginRetries(0);
    const SmoothingResult b = stopped.smooth(initial);
    CHECK(b.outcome == SmoothingOutcome::IterationLimit);
    CHECK(!b.fallback.empty());
    const bool keptIterate = b.fallback.find("without converging") != std::string::npos;
    const bool returnedInput = b.fallback.find("returned the initial trajectory") != std::string::npos;
    CHECK(keptIterate != returnedInput);
    CHECK(b.feasible);
    CHECK(b.costAfter <= b.costBefore);
    if (returnedInput)
        CHECK(b.costAfter == b.costBefore);
}
