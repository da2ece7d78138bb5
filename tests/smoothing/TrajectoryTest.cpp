// Time parameterization (seed 2.2.2 "discretize s"), costs and their lower bound, verification.
#include "SmoothingTestSupport.h"

#include "ompl_formation/smoothing/SmoothingCost.h"
#include "ompl_formation/smoothing/TimeParameterization.h"
#include "ompl_formation/smoothing/TrajectoryVerifier.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

using namespace ompl_formation;

namespace
{
    double translationCost(const Trajectory &t, CostType type)
    {
        double sum = 0.0;
        for (unsigned int k = 0; k < t.numSteps(); ++k)
            sum += type == CostType::L1 ? t.at(k, 0).force.lpNorm<1>() : t.at(k, 0).force.squaredNorm();
        return sum * t.timeStep();
    }
}  // namespace

TEST_CASE("Straight line of Example A: profiles attain the translation bounds", "[smoothing]")
{
    // Example A (seed 2.4.2): D = [30, 20, 10], 90 deg about z; the scenario's T = 40, dt = 1; the
    // seed's Euler model, whose discrete optima these profiles are.
    const Scenario scenario = smoothing_test::scenario("example_a", Scenario::Dynamics::Euler);
    FormationSetup setup(scenario);
    TimeParameterization tp(setup.getFormationSpace());
    tp.configure(scenario);
    const auto path = smoothing_test::path(setup);
    REQUIRE(tp.numSteps(path) == 40);
    const double k = 40.0, theta = M_PI / 2.0;

    SECTION("constant speed: L1 cost equals the L1 lower bound, translation and rotation")
    {
        tp.setProfile(TimeParameterization::Profile::ConstantSpeed);
        const Trajectory t = tp.compute(path);
        // 2 |D|_1 / ((K-1) dt) + 4 sin(theta / (2 (K-1))) / dt, J = I.
        const double expected = 2.0 * 60.0 / (k - 1.0) + 4.0 * std::sin(theta / (2.0 * (k - 1.0)));
        CHECK(SmoothingCost::evaluate(t, CostType::L1) == Approx(expected).epsilon(1e-12));
        CHECK(SmoothingCost::lowerBound(t, CostType::L1) == Approx(expected).epsilon(1e-12));
        CHECK(translationCost(t, CostType::L1) == Approx(2.0 * 60.0 / (k - 1.0)).epsilon(1e-12));
    }
    SECTION("parabolic speed: quadratic translation cost 12 |D|^2 / (dt^3 K (K^2 - 1))")
    {
        tp.setProfile(TimeParameterization::Profile::ParabolicSpeed);
        const Trajectory t = tp.compute(path);
        CHECK(translationCost(t, CostType::Quadratic) ==
              Approx(12.0 * 1400.0 / (k * (k * k - 1.0))).epsilon(1e-12));
        const double bound = 12.0 * (1400.0 + 2.0) / (k * (k * k - 1.0));  // chord (2 sin 45 deg)^2 = 2
        CHECK(SmoothingCost::lowerBound(t, CostType::Quadratic) == Approx(bound).epsilon(1e-12));
        CHECK(SmoothingCost::evaluate(t, CostType::Quadratic) >= bound);
    }
    SECTION("ends, rest and the fraction profile")
    {
        const Trajectory t = tp.compute(path);
        CHECK(t.numSteps() == 40);
        CHECK(t.duration() == Approx(40.0));
        CHECK((t.at(0, 0).position - Eigen::Vector3d::Zero()).norm() == 0.0);
        CHECK((t.at(40, 0).position - Eigen::Vector3d(30, 20, 10)).norm() < 1e-12);
        CHECK(t.at(0, 0).velocity.norm() == 0.0);
        CHECK(t.at(0, 0).rate.norm() == 0.0);
        CHECK(t.at(40, 0).velocity.norm() == 0.0);
        CHECK(tp.fraction(1, 40) == 0.0);
        CHECK(tp.fraction(40, 40) == 1.0);
        for (unsigned int j = 1; j <= 40; ++j)
            CHECK(tp.fraction(j, 40) >= tp.fraction(j - 1, 40));
        const auto omplPath = t.toPath(setup.getSpaceInformation());
        CHECK(omplPath.getStateCount() == 41);
    }
}

TEST_CASE("Default number of steps: max(10, ceil(L / (v dt)))", "[smoothing]")
{
    const Scenario scenario = smoothing_test::scenario("example_a");
    FormationSetup setup(scenario);
    TimeParameterization tp(setup.getFormationSpace());
    const auto path = smoothing_test::path(setup);
    // L = |D| + Ka * 90 deg = sqrt(1400) + 6 pi / 2 = 46.84 -> 47 steps of 1 s.
    CHECK(tp.numSteps(path) == 47);
    tp.setNominalSpeed(2.0);
    CHECK(tp.numSteps(path) == 24);
    tp.setNominalSpeed(100.0);
    CHECK(tp.numSteps(path) == 10);
    tp.setTotalTime(30.0);
    tp.setTimeStep(0.5);
    CHECK(tp.numSteps(path) == 60);
    CHECK_THROWS_AS(tp.setTimeStep(-1.0), std::invalid_argument);
    tp.setTotalTime(0.4);
    CHECK_THROWS_AS(tp.compute(path), std::invalid_argument);
    CHECK_THROWS_AS(
        Trajectory(0, 1.0, {Eigen::Matrix3d::Identity()}, DynamicsModel::create(Scenario::Dynamics::Euler)),
        std::invalid_argument);
    CHECK_THROWS_AS(
        Trajectory(5, 1.0, {-Eigen::Matrix3d::Identity()}, DynamicsModel::create(Scenario::Dynamics::Euler)),
        std::invalid_argument);
}

TEST_CASE("Straight line of Example A under zoh: at rest at the goal, the motion of its inputs",
          "[smoothing]")
{
    const Scenario scenario = smoothing_test::scenario("example_a");
    REQUIRE(scenario.dynamics == Scenario::Dynamics::Zoh);
    FormationSetup setup(scenario);
    TimeParameterization tp(setup.getFormationSpace());
    tp.configure(scenario);
    const double k = 40.0, theta = M_PI / 2.0;
    for (const auto profile :
         {TimeParameterization::Profile::ConstantSpeed, TimeParameterization::Profile::ParabolicSpeed})
    {
        tp.setProfile(profile);
        const Trajectory t = tp.compute(smoothing_test::path(setup));
        CHECK(t.model().name() == "zoh");
        const TrajectoryVerification v = TrajectoryVerifier(setup).verify(t);
        CHECK(v.maxDynamicsResidual < 1e-12);
        CHECK(v.maxBoundaryError < 1e-12);
        // The held-input bounds: 2 |D|_1 / ((K-1) dt) + 2 J theta / ((K-1) dt), the same argument for the
        // angle as for a distance (docs/smoothing.md); the constant-speed translation attains its part.
        CHECK(SmoothingCost::lowerBound(t, CostType::L1) ==
              Approx(2.0 * (60.0 + theta) / (k - 1.0)).epsilon(1e-12));
        CHECK(SmoothingCost::lowerBound(t, CostType::Quadratic) ==
              Approx(12.0 * (1400.0 + theta * theta) / (k * (k * k - 1.0))).epsilon(1e-12));
        CHECK(SmoothingCost::evaluate(t, CostType::L1) >= SmoothingCost::lowerBound(t, CostType::L1));
        if (profile == TimeParameterization::Profile::ConstantSpeed)
            CHECK(translationCost(t, CostType::L1) == Approx(2.0 * 60.0 / (k - 1.0)).epsilon(1e-9));
    }
}

TEST_CASE("Verifier: dynamics residuals, boundary errors and fine margins", "[smoothing]")
{
    const Scenario scenario = smoothing_test::scenario("example_a", Scenario::Dynamics::Euler);
    FormationSetup setup(scenario);
    TimeParameterization tp(setup.getFormationSpace());
    tp.configure(scenario);
    Trajectory t = tp.compute(smoothing_test::path(setup));
    const TrajectoryVerifier verifier(setup);
    const TrajectoryVerification v = verifier.verify(t);
    CHECK(v.minMarginFine == std::numeric_limits<double>::infinity());
    CHECK(v.maxBoundaryError < 1e-12);
    CHECK(v.maxBoundsViolation == 0.0);
    // Eqs. 2.19-2.21 hold to rounding (Eq. 2.21 up to the norm growth the seed normalizes away).
    CHECK(v.maxDynamicsResidual < 1e-12);
    // Largest turn per step of the parabolic profile: theta * 6 (K/2)^2 / (K (K^2 - 1)) = 0.0589 rad.
    CHECK(v.maxStepRotation == Approx(M_PI / 2.0 * 6.0 * 400.0 / (40.0 * 1599.0)).epsilon(1e-9));
    CHECK(v.ok(1e-3));

    t.at(5, 0).force.x() += 0.1;  // inconsistent with the velocities: Eq. 2.19 off by dt * 0.1
    const TrajectoryVerification bad = verifier.verify(t);
    CHECK(bad.maxDynamicsResidual == Approx(0.1).epsilon(1e-9));
    CHECK(bad.worstResidual == "euler step (velocity) sc 0 step 5");
    t.rebuild();
    // A wrong rate at step 7: Eq. 2.20 from step 6 off by 0.2, Eq. 2.21 at step 7 by
    // dt/2 |Q(q) [0.2, 0, 0, 0]| = 0.1.
    t.at(7, 0).rate.x() += 0.2;
    const TrajectoryVerification badRate = verifier.verify(t);
    CHECK(badRate.maxDynamicsResidual == Approx(0.2).epsilon(1e-9));
    CHECK(badRate.worstResidual == "euler step (rate) sc 0 step 6");
    t.rebuild();
    t.at(40, 0).position.x() += 0.5;
    t.rebuild();
    CHECK(verifier.verify(t).maxBoundaryError == Approx(0.5).epsilon(1e-9));
}

TEST_CASE("Verifier sub-samples the true constraints of the simple maneuver", "[smoothing]")
{
    const Scenario scenario = smoothing_test::scenario("simple_maneuver", Scenario::Dynamics::Euler);
    FormationSetup setup(scenario);
    const auto path = smoothing_test::simpleManeuverPath(setup);
    REQUIRE(setup.verifyPath(path).valid);
    TimeParameterization tp(setup.getFormationSpace());
    tp.configure(scenario);
    const Trajectory t = tp.compute(path);
    TrajectoryVerifier verifier(setup);
    const TrajectoryVerification v = verifier.verify(t);
    // Body X stays >= 45 deg from the sun on this path: margin >= cos 40 - cos 45 = 0.0589.
    CHECK(v.minMarginFine >= std::cos(40.0 * M_PI / 180.0) - std::cos(M_PI / 4.0) - 1e-9);
    CHECK(v.worstConstraint == "sun_avoidance");
    CHECK(SmoothingCost::evaluate(t, CostType::L1) >= SmoothingCost::lowerBound(t, CostType::L1));
    CHECK_THROWS_AS(verifier.setSubSamples(0), std::invalid_argument);
}
