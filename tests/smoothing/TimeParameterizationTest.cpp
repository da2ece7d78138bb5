// TimeParameterization::computeOnPath: the plan itself, flown rest to rest on every direct motion
// (Eq. 2.17) of a hand-built path of two spacecraft. Its points and its mid-step configurations lie on
// the path, it rests at every waypoint, and its inputs re-propagated by an independent fine RK4 of
// Eqs. 2.6-2.8 reproduce its states.
#include "ompl_formation/smoothing/TimeParameterization.h"

#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

namespace ob = ompl::base;
namespace og = ompl::geometric;
using namespace ompl_formation;

namespace
{
    /** One waypoint: (position, attitude) per spacecraft. */
    using Waypoint = std::vector<std::pair<Eigen::Vector3d, Eigen::Quaterniond>>;

    struct Fixture
    {
        FormationStateSpacePtr space;
        ob::SpaceInformationPtr si;

        Fixture()
        {
            ob::RealVectorBounds bounds(3);
            bounds.setLow(-10);
            bounds.setHigh(10);
            space = std::make_shared<FormationStateSpace>(2, bounds);
            space->setup();
            si = std::make_shared<ob::SpaceInformation>(space);
        }

        og::PathGeometric path(const std::vector<Waypoint> &waypoints) const
        {
            og::PathGeometric p(si);
            ob::ScopedState<> state(space);
            for (const Waypoint &w : waypoints)
            {
                for (unsigned int i = 0; i < w.size(); ++i)
                {
                    space->setPosition(state.get(), i, w[i].first);
                    space->setAttitude(state.get(), i, w[i].second);
                }
                p.append(state.get());
            }
            return p;
        }

        /** K_m of every motion by the documented rule (zero-length motions skipped). */
        std::vector<unsigned int> motionSteps(const og::PathGeometric &p, double speed, double dt) const
        {
            std::vector<unsigned int> steps;
            for (std::size_t w = 1; w < p.getStateCount(); ++w)
            {
                double longest = 0.0;
                for (unsigned int i = 0; i < 2; ++i)
                    longest = std::max(
                        longest,
                        (space->getPosition(p.getState(w), i) - space->getPosition(p.getState(w - 1), i))
                                .norm() +
                            space->getOrientationWeight() *
                                FormationStateSpace::rotationAngle(space->getAttitude(p.getState(w - 1), i),
                                                                   space->getAttitude(p.getState(w), i)));
                if (longest > 0.0)
                    steps.push_back(
                        std::max(2u, static_cast<unsigned int>(std::ceil(longest / (speed * dt)))));
            }
            return steps;
        }

        /** Distance of \a snap to the path's configuration of the motion a -> b at the fraction that
            spacecraft 0's position has along its line (every test spacecraft translates). */
        double distanceToMotion(const FormationSnapshot &snap, const ob::State *a, const ob::State *b) const
        {
            const Eigen::Vector3d ra = space->getPosition(a, 0), dr = space->getPosition(b, 0) - ra;
            const double f = (snap.position[0] - ra).dot(dr) / dr.squaredNorm();
            ob::ScopedState<> onPath(space), point(space);
            space->interpolate(a, b, f, onPath.get());
            for (unsigned int i = 0; i < 2; ++i)
            {
                space->setPosition(point.get(), i, snap.position[i]);
                space->setAttitude(point.get(), i, snap.attitude[i]);
            }
            return space->distance(onPath.get(), point.get());
        }
    };

    /** The state of one rigid body of unit mass, Eqs. 2.6-2.8. */
    struct Body
    {
        Eigen::Vector3d r, v, w;
        Eigen::Quaterniond q;
    };

    Body derivative(const Body &b, const Eigen::Matrix3d &inertia, const Eigen::Vector3d &force,
                    const Eigen::Vector3d &torque)
    {
        Body d;
        d.r = b.v;
        d.v = force;
        // q-dot = 1/2 q * [w; 0] (body rate), w-dot = J^-1 (M - w x J w).
        const Eigen::Quaterniond rate(0.0, b.w.x(), b.w.y(), b.w.z());
        d.q.coeffs() = 0.5 * (b.q * rate).coeffs();
        d.w = inertia.ldlt().solve(torque - b.w.cross(inertia * b.w));
        return d;
    }

    Body plus(const Body &b, const Body &d, double h)
    {
        Body out;
        out.r = b.r + h * d.r;
        out.v = b.v + h * d.v;
        out.w = b.w + h * d.w;
        out.q.coeffs() = b.q.coeffs() + h * d.q.coeffs();
        return out;
    }

    /** Classical RK4 over \a dt with the inputs held, in \a substeps steps; q normalized at the end. */
    void propagate(Body &b, const Eigen::Matrix3d &inertia, const Eigen::Vector3d &force,
                   const Eigen::Vector3d &torque, double dt, unsigned int substeps = 100)
    {
        const double h = dt / substeps;
        for (unsigned int s = 0; s < substeps; ++s)
        {
            const Body k1 = derivative(b, inertia, force, torque);
            const Body k2 = derivative(plus(b, k1, h / 2), inertia, force, torque);
            const Body k3 = derivative(plus(b, k2, h / 2), inertia, force, torque);
            const Body k4 = derivative(plus(b, k3, h), inertia, force, torque);
            b.r += h / 6 * (k1.r + 2 * k2.r + 2 * k3.r + k4.r);
            b.v += h / 6 * (k1.v + 2 * k2.v + 2 * k3.v + k4.v);
            b.w += h / 6 * (k1.w + 2 * k2.w + 2 * k3.w + k4.w);
            b.q.coeffs() += h / 6 * (k1.q.coeffs() + 2 * k2.q.coeffs() + 2 * k3.q.coeffs() + k4.q.coeffs());
        }
        b.q.normalize();
    }

    /** Largest deviation of the trajectory's states from the fine re-propagation of its inputs. */
    double repropagationError(const Trajectory &t)
    {
        double worst = 0.0;
        for (unsigned int i = 0; i < t.numSpacecraft(); ++i)
        {
            const SpacecraftSample &s0 = t.at(0, i);
            Body b{s0.position, s0.velocity, s0.rate, s0.attitude};
            for (unsigned int k = 0; k < t.numSteps(); ++k)
            {
                propagate(b, t.inertia(i), t.at(k, i).force, t.at(k, i).torque, t.timeStep());
                const SpacecraftSample &s = t.at(k + 1, i);
                worst = std::max({worst, (b.r - s.position).norm(), (b.v - s.velocity).norm(),
                                  (b.w - s.rate).norm(), s.attitude.angularDistance(b.q)});
            }
        }
        return worst;
    }

    Eigen::Quaterniond about(const Eigen::Vector3d &axis, double angle)
    {
        return Eigen::Quaterniond(Eigen::AngleAxisd(angle, axis.normalized()));
    }

    /** 2 or 3 waypoints; both spacecraft translate and turn in every motion. */
    std::vector<Waypoint> waypoints(bool three)
    {
        std::vector<Waypoint> w;
        w.push_back({{{0, 0, 0}, Eigen::Quaterniond::Identity()}, {{3, 0, 0}, about({0, 0, 1}, 0.3)}});
        w.push_back({{{2, 1, -1}, about({1, 1, 0}, 1.1)}, {{4, 2, 1}, about({0, 1, 1}, -0.9)}});
        if (three)
            w.push_back({{{-1, 3, 0}, about({1, -2, 3}, 2.5)}, {{1, 1, 2}, about({0, 0, 1}, 2.0)}});
        return w;
    }

    /** Checks the on-path, rest and re-propagation properties of computeOnPath's trajectory. */
    void checkOnPath(const Fixture &fx, const TimeParameterization &tp, const og::PathGeometric &path)
    {
        const Trajectory t = tp.computeOnPath(path);
        CHECK(t.model().name() == "zoh");
        const std::vector<unsigned int> steps = fx.motionSteps(path, tp.getNominalSpeed(), tp.getTimeStep());
        unsigned int total = 0;
        for (unsigned int s : steps)
            total += s;
        REQUIRE(t.numSteps() == total);

        unsigned int k0 = 0;
        std::size_t from = 0;
        std::size_t motion = 0;
        for (std::size_t w = 1; w < path.getStateCount(); ++w)
        {
            const auto *a = path.getState(from), *b = path.getState(w);
            if (fx.space->distance(a, b) == 0.0)
                continue;
            const unsigned int km = steps[motion++];
            for (unsigned int k = k0; k <= k0 + km; ++k)
            {
                INFO("motion " << motion << ", point " << k);
                CHECK(fx.distanceToMotion(t.snapshot(k), a, b) < 1e-9);
                if (k < k0 + km)
                    CHECK(fx.distanceToMotion(t.snapshot(k, 0.5), a, b) < 1e-9);
            }
            // At rest on the waypoints, which are points of the trajectory.
            for (unsigned int i = 0; i < 2; ++i)
            {
                for (unsigned int k : {k0, k0 + km})
                {
                    CHECK(t.at(k, i).velocity.norm() < 1e-12);
                    CHECK(t.at(k, i).rate.norm() < 1e-12);
                }
                CHECK((t.at(k0, i).position - fx.space->getPosition(a, i)).norm() < 1e-10);
                CHECK(t.at(k0, i).attitude.angularDistance(fx.space->getAttitude(a, i)) < 1e-10);
                CHECK((t.at(k0 + km, i).position - fx.space->getPosition(b, i)).norm() < 1e-10);
                CHECK(t.at(k0 + km, i).attitude.angularDistance(fx.space->getAttitude(b, i)) < 1e-10);
            }
            k0 += km;
            from = w;
        }
        CHECK(repropagationError(t) < 1e-8);
    }
}  // namespace

TEST_CASE("computeOnPath flies the path rest to rest on its direct motions (zoh)", "[smoothing]")
{
    const Fixture fx;
    TimeParameterization tp(fx.space);
    tp.setTimeStep(0.5);
    tp.setNominalSpeed(0.8);
    // A spherical, non-unit inertia: the torque must carry j.
    tp.setInertia({Eigen::Matrix3d::Identity(), 2.5 * Eigen::Matrix3d::Identity()});
    for (const auto profile :
         {TimeParameterization::Profile::ParabolicSpeed, TimeParameterization::Profile::ConstantSpeed})
    {
        tp.setProfile(profile);
        for (const bool three : {false, true})
        {
            INFO((three ? "3" : "2") << " waypoints, profile " << static_cast<int>(profile));
            checkOnPath(fx, tp, fx.path(waypoints(three)));
        }
    }
}

TEST_CASE("computeOnPath: the profiles' inputs and the duration", "[smoothing]")
{
    const Fixture fx;
    TimeParameterization tp(fx.space);
    tp.setTotalTime(1000.0);  // ignored: the nominal speed sets the duration
    const auto path = fx.path(waypoints(false));
    const unsigned int km = fx.motionSteps(path, 1.0, 1.0).front();

    tp.setProfile(TimeParameterization::Profile::ConstantSpeed);
    Trajectory t = tp.computeOnPath(path);
    REQUIRE(t.numSteps() == km);
    // Push, coast, stop: a = 1 / ((K - 1) dt^2) per unit of dr.
    const Eigen::Vector3d dr =
        fx.space->getPosition(path.getState(1), 0) - fx.space->getPosition(path.getState(0), 0);
    CHECK((t.at(0, 0).force - dr / (km - 1.0)).norm() < 1e-12);
    CHECK((t.at(km - 1, 0).force + dr / (km - 1.0)).norm() < 1e-12);
    for (unsigned int k = 1; k + 1 < km; ++k)
        CHECK(t.at(k, 0).force.norm() == 0.0);

    tp.setProfile(TimeParameterization::Profile::ParabolicSpeed);
    t = tp.computeOnPath(path);
    // a_j proportional to K - 1 - 2 j.
    for (unsigned int k = 1; k < km; ++k)
        CHECK((t.at(k, 0).force * (km - 1.0) - t.at(0, 0).force * (km - 1.0 - 2.0 * k)).norm() < 1e-12);

    // A repeated waypoint is skipped; a path without motion rests at its start.
    auto repeated = waypoints(false);
    repeated.insert(repeated.begin() + 1, repeated[0]);
    CHECK(tp.computeOnPath(fx.path(repeated)).numSteps() == km);
    const Trajectory still = tp.computeOnPath(fx.path({waypoints(false)[1]}));
    CHECK(still.numSteps() == 2);
    CHECK((still.at(2, 1).position - waypoints(false)[1][1].first).norm() == 0.0);

    CHECK_THROWS_AS(tp.computeOnPath(og::PathGeometric(fx.si)), std::invalid_argument);
}

TEST_CASE("computeOnPath with a non-spherical inertia stays close to the path", "[smoothing]")
{
    // The gyroscopic term is held at its mid-step value, so the propagation is not exactly on the
    // path (the certified check decides); with the default 1 s steps it stays close.
    const Fixture fx;
    TimeParameterization tp(fx.space);
    const Eigen::Matrix3d inertia = Eigen::Vector3d(1.0, 2.0, 3.0).asDiagonal();
    tp.setInertia({inertia, inertia});
    const auto path = fx.path(waypoints(true));
    const Trajectory t = tp.computeOnPath(path);
    CHECK(repropagationError(t) < 1e-8);
    const auto *goal = path.getState(path.getStateCount() - 1);
    for (unsigned int i = 0; i < 2; ++i)
    {
        CHECK((t.at(t.numSteps(), i).position - fx.space->getPosition(goal, i)).norm() < 1e-10);
        CHECK(t.at(t.numSteps(), i).attitude.angularDistance(fx.space->getAttitude(goal, i)) < 1e-2);
        CHECK(t.at(t.numSteps(), i).rate.norm() < 1e-2);
    }
}

TEST_CASE("computeOnPath with EulerDynamics: the path's configurations, a hold at every waypoint",
          "[smoothing]")
{
    const Fixture fx;
    TimeParameterization tp(fx.space);
    tp.setDynamics(DynamicsModel::create(Scenario::Dynamics::Euler));
    const auto path = fx.path(waypoints(true));
    const std::vector<unsigned int> steps = fx.motionSteps(path, 1.0, 1.0);
    const Trajectory t = tp.computeOnPath(path);
    CHECK(t.model().name() == "euler");
    REQUIRE(t.numSteps() == steps[0] + steps[1] + 2);
    unsigned int k0 = 0;
    for (std::size_t m = 0; m < 2; ++m)
    {
        const auto *a = path.getState(m), *b = path.getState(m + 1);
        for (unsigned int k = k0 + 1; k <= k0 + 1 + steps[m]; ++k)
        {
            CHECK(fx.distanceToMotion(t.snapshot(k), a, b) < 1e-9);
            if (k < k0 + 1 + steps[m])
                CHECK(fx.distanceToMotion(t.snapshot(k, 0.5), a, b) < 1e-9);
        }
        for (unsigned int i = 0; i < 2; ++i)
        {
            // Euler's velocity and rate at the waypoint (forward differences) are zero.
            CHECK(t.at(k0, i).velocity.norm() < 1e-12);
            CHECK(t.at(k0, i).rate.norm() < 1e-12);
        }
        k0 += 1 + steps[m];
    }
    CHECK(t.at(t.numSteps(), 0).velocity.norm() == 0.0);
}
