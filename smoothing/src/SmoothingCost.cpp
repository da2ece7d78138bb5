#include "ompl_formation/smoothing/SmoothingCost.h"

#include <cmath>
#include <stdexcept>

namespace ompl_formation
{
    std::string costTypeName(CostType type)
    {
        return type == CostType::L1 ? "l1" : "quadratic";
    }

    CostType parseCostType(const std::string &name)
    {
        if (name == "l1")
            return CostType::L1;
        if (name == "quadratic")
            return CostType::Quadratic;
        throw std::invalid_argument("unknown cost '" + name + "': expected l1 or quadratic");
    }

    double SmoothingCost::inputTerm(const SpacecraftSample &s, CostType type)
    {
        return type == CostType::L1 ? s.force.lpNorm<1>() + s.torque.lpNorm<1>()
                                    : s.force.squaredNorm() + s.torque.squaredNorm();
    }

    double SmoothingCost::evaluate(const Trajectory &trajectory, CostType type)
    {
        double sum = 0.0;
        for (unsigned int k = 0; k < trajectory.numSteps(); ++k)
            for (unsigned int i = 0; i < trajectory.numSpacecraft(); ++i)
                sum += inputTerm(trajectory.at(k, i), type);
        return trajectory.timeStep() * sum;
    }

    double SmoothingCost::evaluate(const Trajectory &trajectory, unsigned int i, CostType type)
    {
        double sum = 0.0;
        for (unsigned int k = 0; k < trajectory.numSteps(); ++k)
            sum += inputTerm(trajectory.at(k, i), type);
        return trajectory.timeStep() * sum;
    }

    double SmoothingCost::lowerBound(const Trajectory &trajectory, CostType type)
    {
        const double dt = trajectory.timeStep();
        const double steps = trajectory.numSteps();
        const unsigned int last = trajectory.numSteps();
        if (last < 2)
            return 0.0;  // one step cannot move at all; no useful bound
        double bound = 0.0;
        for (unsigned int i = 0; i < trajectory.numSpacecraft(); ++i)
        {
            const SpacecraftSample &a = trajectory.at(0, i), &b = trajectory.at(last, i);
            const Eigen::Vector3d d = b.position - a.position;
            const double theta = a.attitude.angularDistance(b.attitude);
            const Eigen::Matrix3d &j = trajectory.inertia(i);
            const double scalar = j.trace() / 3.0;
            const bool isotropic = (j - scalar * Eigen::Matrix3d::Identity()).norm() <= 1e-12 * scalar;
            // The turn enters as the distance does: under held torques (zoh) the body rate is piecewise
            // linear, so theta <= integral |w| <= dt sum_{k=1..K-1} |w(k)|; under Euler's map a step of
            // rate w turns by 2 atan(|w| dt / 2), hence the sine and the chord.
            const bool zoh = trajectory.model().type() == Scenario::Dynamics::Zoh;
            if (type == CostType::L1)
            {
                bound += 2.0 * d.lpNorm<1>() / ((steps - 1.0) * dt);
                if (isotropic)
                    bound += zoh ? 2.0 * scalar * theta / ((steps - 1.0) * dt)
                                 : 4.0 * scalar * std::sin(theta / (2.0 * (steps - 1.0))) / dt;
            }
            else
            {
                const double denominator = dt * dt * dt * steps * (steps * steps - 1.0);
                bound += 12.0 * d.squaredNorm() / denominator;
                if (isotropic)
                {
                    const double turn = zoh ? theta : 2.0 * std::sin(0.5 * theta);
                    bound += 12.0 * scalar * scalar * turn * turn / denominator;
                }
            }
        }
        return bound;
    }
}  // namespace ompl_formation
