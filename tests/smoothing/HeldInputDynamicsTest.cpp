// The zoh model's step (seed Eq. 2.18, HeldInputDynamics): closed forms, accuracy against a fine
// integration, the exact derivatives of the discrete scheme against finite differences, and
// ZohDynamics::steerToRest.
#include "ompl_formation/smoothing/HeldInputDynamics.h"
#include "ompl_formation/smoothing/Trajectory.h"
#include "ompl_formation/smoothing/ZohDynamics.h"

#include <Eigen/Geometry>

#include <catch2/catch.hpp>

#include <cmath>

using namespace ompl_formation;

namespace
{
    Eigen::Matrix3d tumblingInertia()
    {
        Eigen::Matrix3d j;
        j << 2.0, 0.1, 0.0, 0.1, 1.5, 0.2, 0.0, 0.2, 1.0;
        return j;
    }
}  // namespace

TEST_CASE("Held force: closed form r + v tau + tau^2 T / 2", "[smoothing]")
{
    Eigen::Vector3d r, v;
    HeldInputDynamics::translate({1, 2, 3}, {0.5, 0, -1}, {0.2, 0.4, 0}, 2.0, r, v);
    CHECK((r - Eigen::Vector3d(1 + 1 + 0.4, 2 + 0.8, 3 - 2)).norm() < 1e-15);
    CHECK((v - Eigen::Vector3d(0.9, 0.8, -1)).norm() < 1e-15);
}

TEST_CASE("Held torque: torque-free spin about an axis turns by w tau exactly", "[smoothing]")
{
    const HeldInputDynamics d;
    // Spherical inertia, no torque: a constant rate; the turn is the rotation by |w| tau about w.
    const auto r =
        d.rotate(Eigen::Matrix3d::Identity() * 3.0, {0, 0, 0.3}, Eigen::Vector3d::Zero(), 1.0, 1.0);
    CHECK(std::abs(r.turn(2) - std::sin(0.15)) < 1e-10);
    CHECK(std::abs(r.turn(3) - std::cos(0.15)) < 1e-10);
    CHECK((r.rate - Eigen::Vector3d(0, 0, 0.3)).norm() < 1e-15);
    // Spherical inertia j, torque along the rate: the rate grows by M tau / j, the angle by
    // w tau + M tau^2 / (2 j) about the same axis.
    const auto s = d.rotate(Eigen::Matrix3d::Identity() * 2.0, {0.1, 0, 0}, {0.4, 0, 0}, 1.0, 1.0);
    CHECK(s.rate(0) == Approx(0.1 + 0.2).epsilon(1e-13));
    CHECK(std::abs(s.turn(0) - std::sin(0.5 * (0.1 + 0.1))) < 1e-10);
}

TEST_CASE("Held torque: within 1e-9 rad of a 1000-step integration at 0.25 rad per step", "[smoothing]")
{
    const HeldInputDynamics d, fine(1000);  // the default: 10 Runge-Kutta steps per time step
    const Eigen::Matrix3d j = tumblingInertia();
    const Eigen::Vector3d w(0.2, -0.1, 0.15), m(0.05, 0.02, -0.03);
    const auto a = d.rotate(j, w, m, 1.0, 1.0), b = fine.rotate(j, w, m, 1.0, 1.0);
    const Eigen::Quaterniond qa(a.turn(3), a.turn(0), a.turn(1), a.turn(2)),
        qb(b.turn(3), b.turn(0), b.turn(1), b.turn(2));
    CHECK(qa.angularDistance(qb) < 1e-9);
    CHECK((a.rate - b.rate).norm() < 1e-10);
    CHECK(std::abs(a.turn.norm() - 1.0) < 1e-15);
    // Half a step uses half the Runge-Kutta steps of the same size.
    const auto half = d.rotate(j, w, m, 0.5, 1.0), halfFine = fine.rotate(j, w, m, 0.5, 1.0);
    CHECK((half.turn - halfFine.turn).norm() < 1e-9);
}

TEST_CASE("Held torque: derivatives of the discrete scheme against central differences", "[smoothing]")
{
    const HeldInputDynamics d;
    const Eigen::Matrix3d j = tumblingInertia();
    const Eigen::Vector3d w(0.2, -0.1, 0.15), m(0.05, 0.02, -0.03);
    const auto r = d.rotate(j, w, m, 1.0, 1.0, true);
    constexpr double h = 1e-6;
    for (int c = 0; c < 6; ++c)
    {
        Eigen::Vector3d wp = w, wm = w, mp = m, mm = m;
        (c < 3 ? wp(c) : mp(c - 3)) += h;
        (c < 3 ? wm(c) : mm(c - 3)) -= h;
        const auto plus = d.rotate(j, wp, mp, 1.0, 1.0), minus = d.rotate(j, wm, mm, 1.0, 1.0);
        INFO("column " << c);
        CHECK(((plus.turn - minus.turn) / (2 * h) - r.dTurn.col(c)).norm() < 1e-8);
        CHECK(((plus.rate - minus.rate) / (2 * h) - r.dRate.col(c)).norm() < 1e-8);
    }
}

TEST_CASE("Quaternion product and its Jacobians", "[smoothing]")
{
    const Eigen::Vector4d a = Eigen::Vector4d(0.1, 0.2, 0.3, 0.9).normalized(),
                          b = Eigen::Vector4d(-0.3, 0.1, 0.2, 0.8).normalized();
    const Eigen::Quaterniond qa(a(3), a(0), a(1), a(2)), qb(b(3), b(0), b(1), b(2));
    Eigen::Matrix4d da, db;
    const Eigen::Vector4d ab = HeldInputDynamics::compose(a, b, &da, &db);
    CHECK((ab - (qa * qb).coeffs()).norm() < 1e-15);
    CHECK((da * a - ab).norm() < 1e-15);  // bilinear: d(a b)/da a = a b
    CHECK((db * b - ab).norm() < 1e-15);
}

TEST_CASE("Rate bound: |w(t)| <= (|J w| + |M| t) / lambda_min", "[smoothing]")
{
    const HeldInputDynamics d(64);
    const Eigen::Matrix3d j = tumblingInertia();
    const Eigen::Vector3d w(0.2, -0.1, 0.15), m(0.05, 0.02, -0.03);
    const double bound = HeldInputDynamics::rateBound(j, w, m, 2.0);
    for (double t = 0.1; t <= 2.0; t += 0.1)
        CHECK(d.rotate(j, w, m, t, 2.0).rate.norm() <= bound);
}

TEST_CASE("steerToRest: the last two steps end at rest at the goal", "[smoothing]")
{
    const auto model = std::make_shared<const ZohDynamics>();
    Trajectory t(6, 1.0, {tumblingInertia()}, model);
    // Push and turn, then leave it to the last two steps.
    t.at(0, 0).force = {0.3, 0.1, 0.0};
    t.at(0, 0).torque = {0.02, 0.01, 0.03};
    t.rebuild();
    const Eigen::Vector3d goal(1.0, 0.5, 0.0);
    const Eigen::Quaterniond attitude(Eigen::AngleAxisd(0.4, Eigen::Vector3d(0, 0.6, 0.8)));
    const double error = model->steerToRest(t, 0, goal, attitude);
    CHECK(error < 1e-12);
    CHECK((t.at(6, 0).position - goal).norm() < 1e-12);
    CHECK(t.at(6, 0).attitude.angularDistance(attitude) < 1e-12);
    CHECK(t.at(6, 0).velocity.norm() < 1e-12);
    CHECK(t.at(6, 0).rate.norm() < 1e-12);
    // The trajectory is still the propagation of its inputs.
    Trajectory again = t;
    again.rebuild();
    CHECK((again.at(6, 0).position - t.at(6, 0).position).norm() < 1e-14);
}
