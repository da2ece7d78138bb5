#include "ompl_formation/smoothing/ZohDynamics.h"

#include "ompl_formation/smoothing/Trajectory.h"

#include <Eigen/LU>

#include <algorithm>
#include <cassert>

namespace ompl_formation
{
    namespace
    {
        Eigen::Quaterniond turned(const Eigen::Quaterniond &attitude, const Eigen::Vector4d &turn)
        {
            const Eigen::Vector4d q = HeldInputDynamics::compose(attitude.coeffs(), turn);
            return Eigen::Quaterniond(q(3), q(0), q(1), q(2));
        }
    }  // namespace

    ZohDynamics::ZohDynamics(HeldInputDynamics integrator) : integrator_(integrator) {}

    void ZohDynamics::step(const Eigen::Matrix3d &inertia, const SpacecraftSample &from, double timeStep,
                           SpacecraftSample &to) const
    {
        HeldInputDynamics::translate(from.position, from.velocity, from.force, timeStep, to.position,
                                     to.velocity);
        const HeldInputDynamics::Rotation r =
            integrator_.rotate(inertia, from.rate, from.torque, timeStep, timeStep);
        to.attitude = turned(from.attitude, r.turn).normalized();
        to.rate = r.rate;
    }

    void ZohDynamics::between(const Eigen::Matrix3d &inertia, const SpacecraftSample &from,
                              const SpacecraftSample &, double timeStep, double s, Eigen::Vector3d &position,
                              Eigen::Quaterniond &attitude) const
    {
        const double tau = s * timeStep;
        Eigen::Vector3d velocity;
        HeldInputDynamics::translate(from.position, from.velocity, from.force, tau, position, velocity);
        attitude =
            turned(from.attitude, integrator_.rotate(inertia, from.rate, from.torque, tau, timeStep).turn);
    }

    void ZohDynamics::motionBound(const Eigen::Matrix3d &inertia, const SpacecraftSample &from,
                                  const SpacecraftSample &, double timeStep, double s0, double s1,
                                  double &translation, double &rotation) const
    {
        // About the middle m of the interval, h its half-width in time: r(t) - r(m) = v(m) u + 1/2 T u^2
        // with |u| <= h, and the turn is at most h times the largest body rate of the step.
        const double h = 0.5 * (s1 - s0) * timeStep, middle = 0.5 * (s0 + s1) * timeStep;
        const Eigen::Vector3d velocity = from.velocity + middle * from.force;
        translation = velocity.norm() * h + 0.5 * from.force.norm() * h * h;
        // Plus the integrator's own error over the step, so that the bound holds for the motion itself,
        // not only for its integration.
        const double rate = HeldInputDynamics::rateBound(inertia, from.rate, from.torque, timeStep);
        rotation = rate * h + integrator_.errorBound(rate * timeStep);
    }

    void ZohDynamics::rebuild(Trajectory &trajectory) const
    {
        const unsigned int n = trajectory.numSpacecraft(), last = trajectory.numSteps();
        for (unsigned int i = 0; i < n; ++i)
        {
            SpacecraftSample &first = trajectory.at(0, i);
            first.attitude.normalize();
            for (unsigned int k = 0; k < last; ++k)
                step(trajectory.inertia(i), trajectory.at(k, i), trajectory.timeStep(),
                     trajectory.at(k + 1, i));
            trajectory.at(last, i).force.setZero();
            trajectory.at(last, i).torque.setZero();
        }
    }

    double ZohDynamics::steerToRest(Trajectory &trajectory, unsigned int i,
                                    const Eigen::Vector3d &goalPosition,
                                    const Eigen::Quaterniond &goalAttitude) const
    {
        const unsigned int last = trajectory.numSteps();
        assert(last >= 2);
        const double dt = trajectory.timeStep();
        const Eigen::Matrix3d &inertia = trajectory.inertia(i);
        SpacecraftSample &a = trajectory.at(last - 2, i), &b = trajectory.at(last - 1, i);
        // Two held forces from (r, v): v + dt (Ta + Tb) = 0 and r + 1.5 dt v + dt^2 Ta = goal.
        a.force = (goalPosition - a.position - 1.5 * dt * a.velocity) / (dt * dt);
        b.force = -a.velocity / dt - a.force;
        // Two held torques: Newton on [vec(conj(goal) * q(K)); w(K)] = 0, Jacobian by central differences.
        using Vector6d = Eigen::Matrix<double, 6, 1>;
        const auto residual = [&](const Vector6d &torques)
        {
            SpacecraftSample from = a, middle, end;
            from.torque = torques.head<3>();
            step(inertia, from, dt, middle);
            middle.force.setZero();
            middle.torque = torques.tail<3>();
            step(inertia, middle, dt, end);
            Vector6d r;
            r.head<3>() = (goalAttitude.conjugate() * end.attitude).vec();
            if ((goalAttitude.conjugate() * end.attitude).w() < 0.0)
                r.head<3>() = -r.head<3>();
            r.tail<3>() = end.rate;
            return r;
        };
        Vector6d torques;
        torques << a.torque, b.torque;
        for (int iteration = 0; iteration < 20; ++iteration)
        {
            const Vector6d r = residual(torques);
            if (r.lpNorm<Eigen::Infinity>() < 1e-14)
                break;
            Eigen::Matrix<double, 6, 6> jacobian;
            const double h = 1e-7 * std::max(1.0, torques.lpNorm<Eigen::Infinity>());
            for (int c = 0; c < 6; ++c)
            {
                Vector6d plus = torques, minus = torques;
                plus(c) += h;
                minus(c) -= h;
                jacobian.col(c) = (residual(plus) - residual(minus)) / (2.0 * h);
            }
            torques -= jacobian.partialPivLu().solve(r);
        }
        a.torque = torques.head<3>();
        b.torque = torques.tail<3>();
        step(inertia, a, dt, b);
        step(inertia, b, dt, trajectory.at(last, i));
        const SpacecraftSample &end = trajectory.at(last, i);
        return std::max({(end.position - goalPosition).norm(), end.attitude.angularDistance(goalAttitude),
                         end.velocity.norm(), end.rate.norm()});
    }
}  // namespace ompl_formation
