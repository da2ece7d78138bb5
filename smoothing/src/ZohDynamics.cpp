#include "ompl_formation/smoothing/ZohDynamics.h"

#include "ompl_formation/smoothing/Trajectory.h"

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

    ZohDynamics::ZohDynamics(HeldInputDynamics integrator) : integrator_(integrator)
    {
    }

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
        attitude = turned(from.attitude, integrator_.rotate(inertia, from.rate, from.torque, tau, timeStep).turn);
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
        rotation = HeldInputDynamics::rateBound(inertia, from.rate, from.torque, timeStep) * h +
                   integrationAllowance;
    }

    void ZohDynamics::rebuild(Trajectory &trajectory) const
    {
        const unsigned int n = trajectory.numSpacecraft(), last = trajectory.numSteps();
        for (unsigned int i = 0; i < n; ++i)
        {
            SpacecraftSample &first = trajectory.at(0, i);
            first.attitude.normalize();
            for (unsigned int k = 0; k < last; ++k)
                step(trajectory.inertia(i), trajectory.at(k, i), trajectory.timeStep(), trajectory.at(k + 1, i));
            trajectory.at(last, i).force.setZero();
            trajectory.at(last, i).torque.setZero();
        }
    }
}  // namespace ompl_formation
