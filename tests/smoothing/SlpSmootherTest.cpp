// The seed's SLP smoother (section 2.2.2, Smoother-Step with GLPK) on the seed's small examples.
#include "SmoothingTestSupport.h"

#include "ompl_formation/smoothing/IpoptSmoother.h"
#include "ompl_formation/smoothing/SlpSmoother.h"
#include "ompl_formation/smoothing/TimeParameterization.h"

#include <ompl/util/RandomNumbers.h>

#include <catch2/catch.hpp>

#include <cmath>

using namespace ompl_formation;

namespace
{
    const bool seeded = []
    {
        ompl::RNG::setSeed(3);
        return true;
    }();

    /** The scenario \a name with the seed's Euler model, the one the SLP smoother's LPs linearize. */
    Scenario eulerScenario(const std::string &name)
    {
        return smoothing_test::scenario(name, Scenario::Dynamics::Euler);
    }

    Trajectory discretize(const FormationSetup &setup, const ompl::geometric::PathGeometric &path,
                          TimeParameterization::Profile profile)
    {
        TimeParameterization tp(setup.getFormationSpace());
        tp.configure(setup.getScenario());
        tp.setProfile(profile);
        return tp.compute(path);
    }

    /** ConnectorRRT's plan of \a setup (10 s), at the constant-speed profile. */
    Trajectory plannedStart(FormationSetup &setup)
    {
        REQUIRE(seeded);
        const auto path = smoothing_test::planned(setup, 10.0);
        REQUIRE(path.getStateCount() >= 2);
        return discretize(setup, path, TimeParameterization::Profile::ConstantSpeed);
    }
}  // namespace

TEST_CASE("SLP: Example A, L1 cost reaches the L1 lower bound", "[smoothing]")
{
    // K = 40, dt = 1: bound 2 |D|_1 / (K-1) + 4 sin(theta / (2 (K-1))) with |D|_1 = 60, theta = pi/2.
    FormationSetup setup(eulerScenario("example_a"));
    SlpSmoother slp(setup);
    int calls = 0;
    slp.setProgressCallback([&](int, double, double) { ++calls; });
    const SmoothingResult r = slp.smooth(
        discretize(setup, smoothing_test::path(setup), TimeParameterization::Profile::ParabolicSpeed));
    const double bound = 2.0 * 60.0 / 39.0 + 4.0 * std::sin(M_PI / (4.0 * 39.0));
    CHECK(r.feasible);
    CHECK(r.costLowerBound == Approx(bound).epsilon(1e-12));
    CHECK(r.costAfter == Approx(bound).epsilon(1e-4));
    CHECK(calls == r.iterations + 1);
    CHECK(slp.getLpCount() >= static_cast<unsigned int>(r.iterations));
}

TEST_CASE("SLP: simple maneuver stays out of the sun cone and gets cheaper, both LP methods", "[smoothing]")
{
    FormationSetup setup(eulerScenario("simple_maneuver"));
    const Trajectory initial = discretize(setup, smoothing_test::simpleManeuverPath(setup),
                                          TimeParameterization::Profile::ConstantSpeed);
    for (const auto method : {SlpSmoother::LpMethod::Simplex, SlpSmoother::LpMethod::InteriorPoint})
    {
        SlpSmoother slp(setup);
        slp.setLpMethod(method);
        slp.setMaxIterations(60);
        const SmoothingResult r = slp.smooth(initial);
        CHECK(r.feasible);
        CHECK(r.minMarginFine >= 0.0);
        CHECK(r.maxDynamicsResidual < 1e-9);
        CHECK(r.costAfter < 0.9 * r.costBefore);
        CHECK(r.costAfter >= r.costLowerBound);
    }
}

TEST_CASE("SLP: per spacecraft (seed) and joint LPs on the coupled maneuver", "[smoothing]")
{
    FormationSetup setup(eulerScenario("coupled_maneuver"));
    const Trajectory initial = plannedStart(setup);
    for (const auto d : {SlpSmoother::Decomposition::PerSpacecraft, SlpSmoother::Decomposition::Joint})
    {
        SlpSmoother slp(setup);
        slp.setDecomposition(d);
        slp.setMaxIterations(40);
        const SmoothingResult r = slp.smooth(initial);
        CHECK(r.feasible);
        CHECK(r.costAfter < r.costBefore);
        CHECK(r.costAfter >= r.costLowerBound);
    }
    SlpSmoother slp(setup);
    CHECK_THROWS_AS(slp.setTrustRegion(0.0), std::invalid_argument);
    CHECK_THROWS_AS(slp.setMaxIterations(0), std::invalid_argument);
}

TEST_CASE("SLP: star_rotation_8 reaches Ipopt's cost (no step costs more than staying put)", "[smoothing]")
{
    // The rotating ring members' torque Jacobians hold round-off entries of 1e-18. Loaded into GLPK
    // they spoiled its scaling, and its "optimal" steps violated rows by half the trust region and
    // cost more than dx = 0, so SLP stopped after two sweeps at 8.80 against Ipopt's 8.41.
    FormationSetup setup(eulerScenario("star_rotation_8"));
    const Trajectory initial = plannedStart(setup);
    SlpSmoother slp(setup);
    const SmoothingResult r = slp.smooth(initial);
    IpoptSmoother ipopt(setup);
    const SmoothingResult reference = ipopt.smooth(initial);
    CHECK(r.feasible);
    CHECK(reference.feasible);
    CHECK(r.costAfter < 0.97 * r.costBefore);
    CHECK(r.costAfter <= 1.01 * reference.costAfter);
}

TEST_CASE("SLP under zoh: the LPs of the held-input program, exact and as cheap as Ipopt", "[smoothing]")
{
    // The same SmoothingProgram that Ipopt solves, linearized: the multiple-shooting defects of Eq. 2.18
    // become LP rows, and every accepted step is the propagation of its inputs, steered to rest.
    for (const char *name : {"example_a", "simple_maneuver"})
    {
        INFO(name);
        FormationSetup setup(smoothing_test::scenario(name));
        TimeParameterization tp(setup.getFormationSpace());
        tp.configure(setup.getScenario());
        const Trajectory initial =
            tp.compute(std::string(name) == "example_a" ? smoothing_test::path(setup)
                                                        : smoothing_test::simpleManeuverPath(setup));
        REQUIRE(initial.model().type() == Scenario::Dynamics::Zoh);
        SlpSmoother slp(setup);
        const SmoothingResult r = slp.smooth(initial);
        IpoptSmoother ipopt(setup);
        const SmoothingResult reference = ipopt.smooth(initial);
        CHECK(r.feasible);
        CHECK(r.verification.minMarginCertified >= 0.0);
        CHECK(r.maxDynamicsResidual < 1e-9);
        CHECK(r.costAfter < 0.9 * r.costBefore);
        CHECK(r.costAfter >= r.costLowerBound);
        CHECK(r.costAfter <= 1.01 * reference.costAfter);
    }
}
