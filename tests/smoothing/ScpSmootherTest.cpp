// The decoupled sequential convex programming smoother (issue 15) on problems with known answers and
// against the joint Ipopt optimum.
#include "SmoothingTestSupport.h"

#include "ompl_formation/smoothing/IpoptSmoother.h"
#include "ompl_formation/smoothing/ScpSmoother.h"
#include "ompl_formation/smoothing/TimeParameterization.h"

#include <ompl/util/RandomNumbers.h>

#include <catch2/catch.hpp>

#include <cmath>

using namespace ompl_formation;

namespace
{
    Trajectory discretize(const FormationSetup &setup, const ompl::geometric::PathGeometric &path)
    {
        TimeParameterization tp(setup.getFormationSpace());
        tp.configure(setup.getScenario());
        return tp.compute(path);
    }

    const bool seeded = []
    {
        ompl::RNG::setSeed(5);
        return true;
    }();

    /** ConnectorRRT's plan of \a setup, discretized. */
    Trajectory plannedStart(FormationSetup &setup)
    {
        REQUIRE(seeded);
        const auto path = smoothing_test::planned(setup, 10.0);
        REQUIRE(path.getStateCount() >= 2);
        return discretize(setup, path);
    }

    /** Checks what every accepted result must be: certified, the motion of its inputs, not above the
        start, not below the bound. */
    void checkSound(const SmoothingResult &r)
    {
        CHECK(r.feasible);
        CHECK(r.verification.minMarginCertified >= 0.0);
        CHECK(r.maxDynamicsResidual < 1e-9);
        CHECK(r.verification.maxBoundaryError < 1e-9);
        CHECK(r.costAfter <= r.costBefore);
        CHECK(r.costAfter >= r.costLowerBound * (1.0 - 1e-9));
    }

    /** Smooths \a initial with ScpSmoother, checks the result is sound and within 3% of the joint
        Ipopt optimum from the same start; returns it. */
    SmoothingResult smoothNearIpopt(const FormationSetup &setup, const Trajectory &initial)
    {
        ScpSmoother scp(setup);
        const SmoothingResult r = scp.smooth(initial);
        IpoptSmoother ipopt(setup);
        const SmoothingResult reference = ipopt.smooth(initial);
        checkSound(r);
        REQUIRE(reference.feasible);
        CHECK(r.costAfter <= 1.03 * reference.costAfter);
        return r;
    }
}  // namespace

TEST_CASE("SCP: Example A reaches the L1 lower bound under zoh", "[smoothing]")
{
    // One spacecraft, no constraint: translation bang-coast-bang per axis and a turn about body Z
    // attain 2 |D|_1 / ((K-1) dt) + 2 j theta / ((K-1) dt) (SmoothingCost::lowerBound), |D|_1 = 60,
    // theta = pi/2, j = 1, K = 40, dt = 1.
    FormationSetup setup(smoothing_test::scenario("example_a"));
    const Trajectory initial = discretize(setup, smoothing_test::path(setup));
    REQUIRE(initial.numSteps() == 40);
    ScpSmoother scp(setup);
    int calls = 0;
    scp.setProgressCallback([&](int, double, double) { ++calls; });
    const SmoothingResult r = scp.smooth(initial);
    const double bound = (2.0 * 60.0 + 2.0 * M_PI / 2.0) / 39.0;
    checkSound(r);
    CHECK(r.outcome == SmoothingOutcome::Converged);
    CHECK(r.costLowerBound == Approx(bound).epsilon(1e-12));
    CHECK(r.costAfter == Approx(bound).epsilon(1e-4));
    CHECK(calls == r.iterations + 1);
    CHECK(scp.getQpCount() >= static_cast<unsigned int>(r.iterations));
    CHECK(scp.getQpFailures() == 0);
}

TEST_CASE("SCP: the sun cone of the simple maneuver holds over the whole motion, as cheap as Ipopt",
          "[smoothing]")
{
    FormationSetup setup(smoothing_test::scenario("simple_maneuver"));
    const SmoothingResult r =
        smoothNearIpopt(setup, discretize(setup, smoothing_test::simpleManeuverPath(setup)));
    CHECK(r.costAfter < 0.9 * r.costBefore);
}

TEST_CASE("SCP: crossing pairs, pointing at each other, within 3% of the joint Ipopt optimum", "[smoothing]")
{
    // Pairs that swap places pass each other only through their own half-spaces, each spacecraft
    // moving at once with the others held; relative pointing rows are split between the pair.
    for (const char *name : {"three_spacecraft", "formation_shape_change", "diagonal_to_star_8"})
    {
        INFO(name);
        FormationSetup setup(smoothing_test::scenario(name));
        smoothNearIpopt(setup, plannedStart(setup));
    }
}

TEST_CASE("SCP: one thread or two give the same trajectory", "[smoothing]")
{
    // The spacecraft's programs are independent within an iteration, so the threads change nothing.
    FormationSetup setup(smoothing_test::scenario("formation_reflection"));
    const Trajectory initial = plannedStart(setup);
    ScpSmoother one(setup), two(setup);
    one.setThreads(1);
    two.setThreads(2);
    const SmoothingResult a = one.smooth(initial), b = two.smooth(initial);
    checkSound(a);
    REQUIRE(a.trajectory.numSteps() == b.trajectory.numSteps());
    CHECK(a.costAfter == b.costAfter);
    for (unsigned int k = 0; k <= a.trajectory.numSteps(); ++k)
        for (unsigned int i = 0; i < a.trajectory.numSpacecraft(); ++i)
            CHECK(a.trajectory.at(k, i).force == b.trajectory.at(k, i).force);
}

TEST_CASE("SCP: the euler model is refused, settings are checked", "[smoothing]")
{
    FormationSetup setup(smoothing_test::scenario("example_a", Scenario::Dynamics::Euler));
    const Trajectory initial = discretize(setup, smoothing_test::path(setup));
    ScpSmoother scp(setup);
    const SmoothingResult r = scp.smooth(initial);
    CHECK(r.outcome == SmoothingOutcome::Failed);
    CHECK(r.costAfter == r.costBefore);
    CHECK_THROWS_AS(scp.setTrustRegion(0.0), std::invalid_argument);
    CHECK_THROWS_AS(scp.setAttitudeTrustRegion(-1.0), std::invalid_argument);
    CHECK_THROWS_AS(scp.setMaxIterations(0), std::invalid_argument);
    CHECK_THROWS_AS(scp.setTolerance(0.0), std::invalid_argument);
}
