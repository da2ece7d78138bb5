// The decoupled sequential convex programming smoother (issue 15) on problems with known answers and
// against the joint Ipopt optimum.
#include "SmoothingTestSupport.h"

#include "ompl_formation/smoothing/IpoptSmoother.h"
#include "ompl_formation/smoothing/ScpSmoother.h"
#include "ompl_formation/smoothing/SmoothingCost.h"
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

namespace
{
    // sc1 passes sc2, which is at rest at the origin and must end there (R = 2, 20 steps of 1 s).
    const char *const passing = R"(
name: passing_at_rest
description: one spacecraft passes another that is at rest on its straight line
seed_reference: "section 2.2.2, Eq. 2.35"
workspace: {lower: [-12, -12, -12], upper: [12, 12, 12]}
collision_radius: 2
safety_margin: 0.02
inertia: [1, 1, 1]
spacecraft:
  - name: sc1
    start: {position: [-10, 0, 0], attitude: {quaternion: [0, 0, 0, 1]}}
    goal: {position: [10, 0, 0], attitude: {quaternion: [0, 0, 0, 1]}}
  - name: sc2
    start: {position: [0, 0, 0], attitude: {quaternion: [0, 0, 0, 1]}}
    goal: {position: [0, 0, 0], attitude: {quaternion: [0, 0, 0, 1]}}
smoother: {total_time: 20, time_step: 1}
)";
}  // namespace

TEST_CASE("SCP: a pass by a spacecraft at rest shares the clearance in a cluster, not in the split",
          "[smoothing]")
{
    // Quadratic cost, no turn, held inputs: J = dt sum |u|^2 over the forces u, linear in the motion.
    // Alone, sc1's optimum u* is the straight line, J* = 12 |D|^2 / (dt^3 K (K^2 - 1)) = 12 * 400 /
    // (20 * 399) (ClosedFormTest). Any other sc1 is u* + e with e of zero ends, which is orthogonal to
    // u* (the least-norm input of the end conditions), so it costs J* + J(e); sc2 at rest costs 0.
    // The split's result (sc2 at rest, sc1 = u* + e) has the same relative motion as sc1 = u* + e / 2,
    // sc2 = -e / 2, which costs J* + J(e) / 2: the joint optimum is at most J* + (J_split - J*) / 2,
    // and it shares the deviation (swapping e1 and -e2 keeps the relative motion and the cost). The
    // split cannot share: at rest sc2's rows hold and any move costs, so its program keeps it at rest.
    Scenario scenario = ScenarioLoader::parse(passing, "passing_at_rest");
    scenario.dynamics = Scenario::Dynamics::Zoh;
    FormationSetup setup(scenario);
    const Eigen::Quaterniond identity = Eigen::Quaterniond::Identity();
    const Trajectory initial =
        discretize(setup, smoothing_test::path(setup, {{{Eigen::Vector3d(0.0, 3.0, 0.0), identity},
                                                        {Eigen::Vector3d::Zero(), identity}}}));
    REQUIRE(initial.numSteps() == 20);
    const double alone = 12.0 * 400.0 / (20.0 * 399.0);
    ScpSmoother split(setup), clustered(setup);
    split.setCostType(CostType::Quadratic);
    split.setClusterSize(1);
    clustered.setCostType(CostType::Quadratic);
    REQUIRE(clustered.getClusterSize() >= 2);
    const SmoothingResult a = split.smooth(initial), b = clustered.smooth(initial);
    checkSound(a);
    checkSound(b);
    CHECK(a.costLowerBound == Approx(alone).epsilon(1e-9));
    CHECK(SmoothingCost::evaluate(a.trajectory, 1, CostType::Quadratic) == 0.0);
    REQUIRE(a.costAfter > 1.1 * alone);
    CHECK(b.costAfter <= (alone + 0.5 * (a.costAfter - alone)) * 1.01);
    CHECK(SmoothingCost::evaluate(b.trajectory, 1, CostType::Quadratic) ==
          Approx(SmoothingCost::evaluate(b.trajectory, 0, CostType::Quadratic) - alone).epsilon(0.15));
    IpoptSmoother ipopt(setup);
    ipopt.setCostType(CostType::Quadratic);
    const SmoothingResult reference = ipopt.smooth(initial);
    REQUIRE(reference.feasible);
    CHECK(b.costAfter <= 1.03 * reference.costAfter);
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
    CHECK_THROWS_AS(scp.setClusterSize(0), std::invalid_argument);
}
