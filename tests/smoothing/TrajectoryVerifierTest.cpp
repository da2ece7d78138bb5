// TrajectoryVerifier: the certified margins between the points, the residual of the trajectory's own
// dynamics model and the workspace box over the whole motion, on hand-built trajectories whose extremes
// are derived by hand.
#include "SmoothingTestSupport.h"

#include "ompl_formation/smoothing/TimeParameterization.h"
#include "ompl_formation/smoothing/TrajectoryVerifier.h"
#include "ompl_formation/spaces/CollisionConstraint.h"

#include <catch2/catch.hpp>

#include <chrono>
#include <cmath>
#include <limits>

using namespace ompl_formation;

namespace
{
    const Eigen::Matrix3d identity = Eigen::Matrix3d::Identity();

    /** A verifier for \a constraints whose start and goal are the ends of \a t, in a box of half-width
        \a half. */
    TrajectoryVerifier verifierFor(const Trajectory &t, std::vector<FormationConstraintPtr> constraints,
                                   double half = 100.0)
    {
        return TrajectoryVerifier(std::move(constraints), t.snapshot(0), t.snapshot(t.numSteps()),
                                  Eigen::Vector3d::Constant(-half), Eigen::Vector3d::Constant(half));
    }

    /** Two spacecraft passing each other rest to rest in 3 steps of 1 s under held forces (zoh).
        Relative position d = r0 - r1 (r0 = d / 2, r1 = -d / 2), a = 6, F = 0.2:
        - x: force a, 0, -a; so x = -1.05 a + a u in step 1 (t = 1 + u), zero at t = 1.55;
        - y: force -0.55 F, F, -0.45 F; so y = D + F / 2 (t - 1.55)^2 in step 1, its vertex at 1.55,
          from y(0) = D + F / 2 0.55^2 + 0.275 F (step 0 from rest lowers it by 0.55 F / 2).
        |d|^2 = 36 (t - 1.55)^2 + (D + 0.1 (t - 1.55)^2)^2 is smallest at t = 1.55: distance D. The
        sub-samples of step 1 nearest to it, t = 1.5 and 1.6, are 0.05 s away: distance
        sqrt(0.09 + (D + 0.00025)^2). Steps 0 and 2 keep |x| >= 0.45 a = 2.7. */
    Trajectory passing(double closest)
    {
        const double a = 6.0, f = 0.2;
        Trajectory t(3, 1.0, {identity, identity}, DynamicsModel::create(Scenario::Dynamics::Zoh));
        const Eigen::Vector3d d0(-1.05 * a, closest + 0.5 * f * 0.3025 + 0.275 * f, 0.0);
        const Eigen::Vector3d force[3] = {{a, -0.55 * f, 0.0}, {0.0, f, 0.0}, {-a, -0.45 * f, 0.0}};
        t.at(0, 0).position = 0.5 * d0;
        t.at(0, 1).position = -0.5 * d0;
        for (unsigned int k = 0; k < 3; ++k)
        {
            t.at(k, 0).force = 0.5 * force[k];
            t.at(k, 1).force = -0.5 * force[k];
        }
        t.rebuild();
        return t;
    }

    std::vector<FormationConstraintPtr> pair(double radius)
    {
        return {std::make_shared<CollisionConstraint>(0, 1, radius, 0.0, "a-b")};
    }
}  // namespace

TEST_CASE("Certified margin: a closest approach between the sub-samples dips inside R", "[smoothing]")
{
    // R = 2, closest distance 1.99 at t = 1.55: true minimum margin -0.01.
    const Trajectory t = passing(1.99);
    const auto constraints = pair(2.0);
    const TrajectoryVerification v = verifierFor(t, constraints).verify(t);
    // The samples see only the distance at 0.05 s from the closest approach.
    CHECK(v.minMarginFine == Approx(std::sqrt(0.09 + 1.99025 * 1.99025) - 2.0).margin(1e-9));
    CHECK(v.minMarginFine >= 0.0);
    CHECK(v.minMarginCertified < 0.0);
    CHECK(v.minMarginCertified <= -0.01 + 1e-12);  // a lower bound of the true minimum
    CHECK(v.minMarginCertified == Approx(-0.01).margin(1e-3));
    CHECK(v.minMarginWitnessed >= -0.01 - 1e-12);  // a margin attained: the violation is real
    CHECK(v.minMarginWitnessed < 0.0);
    CHECK(v.certifiedWorstConstraint == constraints[0]->name());
    CHECK(v.certifiedWorstTime == Approx(1.55).margin(1e-3));
    CHECK(v.certificationIncomplete == 0);
    CHECK(v.maxDynamicsResidual < 1e-12);
    CHECK(v.maxBoundaryError < 1e-12);
    CHECK_FALSE(v.ok(1e-6));
}

TEST_CASE("Certified margin: the same motion passing at R + 0.01 is proven", "[smoothing]")
{
    const Trajectory t = passing(2.01);
    const TrajectoryVerification v = verifierFor(t, pair(2.0)).verify(t);
    CHECK(v.minMarginCertified >= 0.0);
    CHECK(v.minMarginCertified <= 0.01);
    CHECK(v.minMarginFine > 0.01);
    CHECK(v.minMarginWitnessed >= 0.01 - 1e-12);
    CHECK(v.certificationIncomplete == 0);
    CHECK(v.maxDynamicsResidual < 1e-12);
    CHECK(v.maxBoundaryError < 1e-12);
    CHECK(v.maxBoundsViolation == 0.0);
    CHECK(v.ok(1e-6));
}

TEST_CASE("Certified margin of the euler model: the straight line between the points", "[smoothing]")
{
    // sc0 from (-2.2, 1.5, 0) to (1.8, 1.5, 0) in one step, sc1 at the origin, R = 2: both points
    // are outside (distances 2.663 and 2.343), the straight line passes at 1.5 at s = 0.55.
    Trajectory t(1, 1.0, {identity, identity}, DynamicsModel::create(Scenario::Dynamics::Euler));
    t.at(0, 0).position = Eigen::Vector3d(-2.2, 1.5, 0.0);
    t.at(1, 0).position = Eigen::Vector3d(1.8, 1.5, 0.0);
    t.at(1, 0).attitude = Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()));
    t.rebuild();
    const TrajectoryVerification v = verifierFor(t, pair(2.0)).verify(t);
    CHECK(v.minMarginCertified <= -0.5 + 1e-12);
    CHECK(v.minMarginCertified == Approx(-0.5).margin(1e-3));
    CHECK(v.certifiedWorstTime == Approx(0.55).margin(1e-3));
    // Sub-samples s = 0.5, 0.6 are 0.2 off the closest point along x.
    CHECK(v.minMarginFine == Approx(std::sqrt(0.04 + 2.25) - 2.0).margin(1e-9));
    // Eqs. 2.19-2.21 as rebuilt hold (Eq. 2.21 up to the norm growth), although the normalized map
    // misses the 0.3 rad turn by about 0.3^3 / 24 in angle.
    CHECK(v.maxDynamicsResidual < 1e-12);
    CHECK_FALSE(v.ok(1e-6));
}

TEST_CASE("Dynamics residual of the zoh model names the step", "[smoothing]")
{
    Eigen::Matrix3d inertia = Eigen::Vector3d(1.0, 2.0, 3.0).asDiagonal();
    Trajectory t(4, 0.5, {inertia}, DynamicsModel::create(Scenario::Dynamics::Zoh));
    t.at(0, 0).velocity = Eigen::Vector3d(0.3, -0.1, 0.2);
    t.at(0, 0).rate = Eigen::Vector3d(0.1, 0.2, -0.1);
    for (unsigned int k = 0; k < 4; ++k)
    {
        t.at(k, 0).force = Eigen::Vector3d(0.1 * k, -0.2, 0.05);
        t.at(k, 0).torque = Eigen::Vector3d(0.02, -0.01 * k, 0.03);
    }
    t.rebuild();
    const TrajectoryVerifier verifier = verifierFor(t, {});
    const TrajectoryVerification v = verifier.verify(t);
    CHECK(v.maxDynamicsResidual < 1e-12);
    CHECK(v.minMarginCertified == std::numeric_limits<double>::infinity());
    CHECK(v.maxStepRotation > 0.05);

    // The written last point 0.1 off the propagation of step 3 (the verifier's goal is the old one,
    // so the boundary error is 0.1 too).
    t.at(4, 0).position.x() += 0.1;
    const TrajectoryVerification bad = verifier.verify(t);
    CHECK(bad.maxDynamicsResidual == Approx(0.1).margin(1e-9));
    CHECK(bad.worstResidual == "zoh step (position) sc 0 step 3");
    t.rebuild();

    // A written rate 0.2 off at point 2: step 1 off by 0.2 in rate.
    t.at(2, 0).rate.z() += 0.2;
    const TrajectoryVerification badRate = verifier.verify(t);
    CHECK(badRate.maxDynamicsResidual >= 0.2 - 1e-9);
    CHECK(badRate.worstResidual.rfind("zoh step (rate) sc 0 step ", 0) == 0);
}

TEST_CASE("Workspace box: a held-force overshoot between the points", "[smoothing]")
{
    // x = 3 t - 2 t^2 in step 0 (v = 3, T = -4): x(1) = 1, vertex at t = 0.75, x = 1.125; step 1
    // (T = 1) from v = -1 comes to rest at x = 0.5. The box ends at x = 1.1: points inside, the motion
    // 0.025 out (the sub-samples at 0.7 and 0.8 would see 0.02).
    Trajectory t(2, 1.0, {identity}, DynamicsModel::create(Scenario::Dynamics::Zoh));
    t.at(0, 0).velocity = Eigen::Vector3d(3.0, 0.0, 0.0);
    t.at(0, 0).force = Eigen::Vector3d(-4.0, 0.0, 0.0);
    t.at(1, 0).force = Eigen::Vector3d(1.0, 0.0, 0.0);
    t.rebuild();
    REQUIRE(t.at(1, 0).position.x() == Approx(1.0).margin(1e-12));
    REQUIRE(t.at(2, 0).position.x() == Approx(0.5).margin(1e-12));
    const TrajectoryVerifier verifier({}, t.snapshot(0), t.snapshot(2), Eigen::Vector3d::Constant(-10.0),
                                      Eigen::Vector3d(1.1, 10.0, 10.0));
    const TrajectoryVerification v = verifier.verify(t);
    CHECK(v.maxBoundsViolation == Approx(0.025).margin(1e-12));
    CHECK_FALSE(v.ok(1e-6));
}

TEST_CASE("Certified margin at the scale of crossing_64", "[smoothing]")
{
    // 64 spacecraft on an 8 x 8 grid 5 apart (R = 3.5: 2016 pairs), all moving rest to rest with
    // slightly different held forces over 90 steps: every pair is proven, most by one evaluation.
    const unsigned int n = 64, steps = 90;
    Trajectory t(steps, 1.0, std::vector<Eigen::Matrix3d>(n, identity),
                 DynamicsModel::create(Scenario::Dynamics::Zoh));
    std::vector<FormationConstraintPtr> constraints;
    for (unsigned int i = 0; i < n; ++i)
    {
        t.at(0, i).position = Eigen::Vector3d(5.0 * (i % 8), 5.0 * (i / 8), 0.0);
        const Eigen::Vector3d force(0.01 + 0.0001 * i, 0.005, 0.0001 * (i % 3));
        for (unsigned int k = 0; k < steps; ++k)
            t.at(k, i).force = k < steps / 2 ? force : Eigen::Vector3d(-force);
        t.at(0, i).torque = Eigen::Vector3d(0.001, 0.0, 0.0);
        t.at(1, i).torque = Eigen::Vector3d(-0.001, 0.0, 0.0);
        for (unsigned int j = i + 1; j < n; ++j)
            constraints.push_back(std::make_shared<CollisionConstraint>(i, j, 3.5, 0.02, "pair"));
    }
    t.rebuild();
    const TrajectoryVerifier verifier(constraints, t.snapshot(0), t.snapshot(steps),
                                      Eigen::Vector3d::Constant(-1000.0), Eigen::Vector3d::Constant(1000.0));
    const auto begin = std::chrono::steady_clock::now();
    const TrajectoryVerification v = verifier.verify(t);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    WARN("crossing-scale verification: " << seconds << " s, " << v.certificationEvaluations
                                         << " evaluations");
    CHECK(v.minMarginCertified >= 0.0);
    CHECK(v.minMarginCertified <= v.minMarginFine);
    CHECK(v.certificationIncomplete == 0);
    // The work, not the clock: the pairs start 5 apart and drift slowly, so each (pair, step) is proven
    // by its first evaluation, without bisecting.
    CHECK(v.certificationEvaluations <= constraints.size() * steps);
}

TEST_CASE("Certified margin of the straight paths of crossing_64", "[smoothing]")
{
    // Every straight path runs through the origin: many violated pairs, each refined to the tolerance.
    const Scenario scenario = smoothing_test::scenario("crossing_64");
    FormationSetup setup(scenario);
    TimeParameterization tp(setup.getFormationSpace());
    tp.configure(scenario);
    const Trajectory t = tp.compute(smoothing_test::path(setup));
    const TrajectoryVerifier verifier(setup);
    const auto begin = std::chrono::steady_clock::now();
    const TrajectoryVerification v = verifier.verify(t);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    WARN("crossing_64 straight paths ("
         << t.numSteps() << " steps): " << seconds << " s, " << v.certificationEvaluations
         << " evaluations, certified " << v.minMarginCertified << " (" << v.certifiedWorstConstraint << ", "
         << v.certificationIncomplete << " incomplete), fine " << v.minMarginFine);
    CHECK(v.minMarginCertified <= v.minMarginWitnessed);
    CHECK(v.minMarginCertified <= v.minMarginFine);
    CHECK(v.minMarginCertified < 0.0);
    CHECK_FALSE(v.ok(1e-6));
}
