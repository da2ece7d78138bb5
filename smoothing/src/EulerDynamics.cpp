#include "ompl_formation/smoothing/EulerDynamics.h"

#include "ompl_formation/smoothing/DiscreteDynamics.h"
#include "ompl_formation/smoothing/Trajectory.h"

#include <stdexcept>
#include <string>

namespace ompl_formation
{
    void EulerDynamics::step(const Eigen::Matrix3d &inertia, const SpacecraftSample &from, double timeStep,
                             SpacecraftSample &to) const
    {
        // Eqs. 2.19-2.21; the first-order attitude map is normalized (Smoother-Step line 4).
        to.position = from.position + timeStep * from.velocity;
        to.velocity = from.velocity + timeStep * from.force;
        to.rate = DiscreteDynamics::rateStep(inertia, from.rate, from.torque, timeStep);
        const Eigen::Vector4d q = DiscreteDynamics::attitudeStep(from.attitude.coeffs(), from.rate, timeStep);
        to.attitude = Eigen::Quaterniond(q(3), q(0), q(1), q(2)).normalized();
    }

    void EulerDynamics::between(const Eigen::Matrix3d &, const SpacecraftSample &from,
                                const SpacecraftSample &to, double, double s, Eigen::Vector3d &position,
                                Eigen::Quaterniond &attitude) const
    {
        position = from.position + s * (to.position - from.position);
        attitude = from.attitude.slerp(s, to.attitude);
    }

    void EulerDynamics::motionBound(const Eigen::Matrix3d &, const SpacecraftSample &from,
                                    const SpacecraftSample &to, double, double s0, double s1,
                                    double &translation, double &rotation) const
    {
        // Constant velocity and a constant turn rate about a fixed axis: half the interval either way.
        const double half = 0.5 * (s1 - s0);
        translation = half * (to.position - from.position).norm();
        rotation = half * from.attitude.angularDistance(to.attitude);
    }

    void EulerDynamics::rebuild(Trajectory &trajectory) const
    {
        const unsigned int n = trajectory.numSpacecraft(), last = trajectory.numSteps();
        const double dt = trajectory.timeStep();
        for (unsigned int i = 0; i < n; ++i)
        {
            trajectory.normalizeAttitudes(i);
            // Eqs. 2.22 and 2.25 for k < K; rest at K.
            for (unsigned int k = 0; k < last; ++k)
            {
                SpacecraftSample &s = trajectory.at(k, i);
                const SpacecraftSample &next = trajectory.at(k + 1, i);
                s.velocity = DiscreteDynamics::difference(s.position, next.position, dt);
                s.rate = DiscreteDynamics::bodyRate(s.attitude.coeffs(), next.attitude.coeffs(), dt);
            }
            trajectory.at(last, i).velocity.setZero();
            trajectory.at(last, i).rate.setZero();
            // Eqs. 2.23 and 2.24 for k < K; no input at K.
            for (unsigned int k = 0; k < last; ++k)
            {
                SpacecraftSample &s = trajectory.at(k, i);
                const SpacecraftSample &next = trajectory.at(k + 1, i);
                s.force = DiscreteDynamics::difference(s.velocity, next.velocity, dt);
                s.torque = DiscreteDynamics::torque(trajectory.inertia(i), s.rate, next.rate, dt);
            }
            trajectory.at(last, i).force.setZero();
            trajectory.at(last, i).torque.setZero();
        }
    }
}  // namespace ompl_formation
