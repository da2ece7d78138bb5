#include "ompl_formation/smoothing/TimeParameterization.h"

#include "ompl_formation/smoothing/ZohDynamics.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace ompl_formation
{
    TimeParameterization::TimeParameterization(FormationStateSpacePtr space) : space_(std::move(space))
    {
        if (!space_)
            throw std::invalid_argument("TimeParameterization: null state space");
        inertia_.assign(space_->getNumSpacecraft(), Eigen::Matrix3d::Identity());
    }

    void TimeParameterization::configure(const Scenario &scenario)
    {
        if (scenario.spacecraft.size() != space_->getNumSpacecraft())
            throw std::invalid_argument("TimeParameterization::configure: the scenario has " +
                                        std::to_string(scenario.spacecraft.size()) +
                                        " spacecraft, the space " +
                                        std::to_string(space_->getNumSpacecraft()));
        if (scenario.smoother.timeStep)
            setTimeStep(*scenario.smoother.timeStep);
        setTotalTime(scenario.smoother.totalTime);
        std::vector<Eigen::Matrix3d> inertia;
        for (const auto &s : scenario.spacecraft)
            inertia.push_back(s.inertia);
        setInertia(std::move(inertia));
        setDynamics(DynamicsModel::create(scenario.dynamics));
    }

    void TimeParameterization::setDynamics(DynamicsModelPtr model)
    {
        if (!model)
            throw std::invalid_argument("TimeParameterization: a dynamics model is needed");
        model_ = std::move(model);
    }

    void TimeParameterization::setTimeStep(double dt)
    {
        if (!(dt > 0.0) || !std::isfinite(dt))
            throw std::invalid_argument("TimeParameterization: the time step must be positive, got " +
                                        std::to_string(dt));
        timeStep_ = dt;
    }

    void TimeParameterization::setTotalTime(std::optional<double> total)
    {
        if (total && (!(*total > 0.0) || !std::isfinite(*total)))
            throw std::invalid_argument("TimeParameterization: the total time must be positive, got " +
                                        std::to_string(*total));
        totalTime_ = total;
    }

    void TimeParameterization::setNominalSpeed(double speed)
    {
        if (!(speed > 0.0) || !std::isfinite(speed))
            throw std::invalid_argument("TimeParameterization: the nominal speed must be positive");
        nominalSpeed_ = speed;
    }

    void TimeParameterization::setMinSteps(unsigned int steps)
    {
        if (steps < 2)
            throw std::invalid_argument("TimeParameterization: at least 2 steps are needed");
        minSteps_ = steps;
    }

    void TimeParameterization::setInertia(std::vector<Eigen::Matrix3d> inertia)
    {
        if (inertia.size() != space_->getNumSpacecraft())
            throw std::invalid_argument("TimeParameterization: one inertia matrix per spacecraft is needed");
        inertia_ = std::move(inertia);
    }

    unsigned int TimeParameterization::numSteps(const ompl::geometric::PathGeometric &path) const
    {
        if (totalTime_)
        {
            // The small tolerance keeps T = K dt from rounding up to K + 1.
            const double steps = std::ceil(*totalTime_ / timeStep_ - 1e-9);
            if (steps < 2.0)
                throw std::invalid_argument(
                    "TimeParameterization: the total time must be at least 2 time steps");
            return static_cast<unsigned int>(steps);
        }
        double longest = 0.0;
        const double ka = space_->getOrientationWeight();
        for (unsigned int i = 0; i < space_->getNumSpacecraft(); ++i)
        {
            double length = 0.0;
            for (std::size_t w = 1; w < path.getStateCount(); ++w)
            {
                const auto *a = path.getState(w - 1), *b = path.getState(w);
                length += (space_->getPosition(b, i) - space_->getPosition(a, i)).norm() +
                          ka * FormationStateSpace::rotationAngle(space_->getAttitude(a, i),
                                                                  space_->getAttitude(b, i));
            }
            longest = std::max(longest, length);
        }
        const double steps = std::ceil(longest / (nominalSpeed_ * timeStep_));
        return std::max(minSteps_, static_cast<unsigned int>(std::min(steps, 1e6)));
    }

    double TimeParameterization::fraction(unsigned int k, unsigned int steps) const
    {
        if (k <= 1)
            return 0.0;
        if (k >= steps)
            return 1.0;
        const double n = steps;
        if (profile_ == Profile::ConstantSpeed)
            return (k - 1.0) / (n - 1.0);
        // sum_{m<k} m (K - m) over its total K (K^2 - 1) / 6, in closed form.
        const double m = k;
        const double partial = n * m * (m - 1.0) / 2.0 - (m - 1.0) * m * (2.0 * m - 1.0) / 6.0;
        return partial / (n * (n * n - 1.0) / 6.0);
    }

    Trajectory TimeParameterization::compute(const ompl::geometric::PathGeometric &path) const
    {
        const std::size_t count = path.getStateCount();
        if (count == 0)
            throw std::invalid_argument("TimeParameterization::compute: the path is empty");
        const unsigned int steps = numSteps(path);
        std::vector<double> cumulative(count, 0.0);
        for (std::size_t w = 1; w < count; ++w)
            cumulative[w] = cumulative[w - 1] + space_->distance(path.getState(w - 1), path.getState(w));
        const double total = cumulative.back();

        const DynamicsModelPtr euler = DynamicsModel::create(Scenario::Dynamics::Euler);
        Trajectory trajectory(steps, timeStep_, inertia_, euler);
        ompl::base::State *state = space_->allocState();
        std::size_t segment = 1;
        for (unsigned int k = 0; k <= steps; ++k)
        {
            const double target = fraction(k, steps) * total;
            while (segment + 1 < count && cumulative[segment] < target)
                ++segment;
            if (count == 1 || total <= 0.0)
                space_->copyState(state, path.getState(0));
            else
            {
                const double length = cumulative[segment] - cumulative[segment - 1];
                const double t =
                    length > 0.0 ? std::clamp((target - cumulative[segment - 1]) / length, 0.0, 1.0) : 1.0;
                space_->interpolate(path.getState(segment - 1), path.getState(segment), t, state);
            }
            for (unsigned int i = 0; i < space_->getNumSpacecraft(); ++i)
            {
                trajectory.at(k, i).position = space_->getPosition(state, i);
                trajectory.at(k, i).attitude = space_->getAttitude(state, i);
            }
        }
        space_->freeState(state);
        trajectory.rebuild();
        if (model_->type() == Scenario::Dynamics::Euler)
            return trajectory;
        // The same inputs, propagated by the model.
        Trajectory propagated(steps, timeStep_, inertia_, model_);
        for (unsigned int k = 0; k <= steps; ++k)
            for (unsigned int i = 0; i < space_->getNumSpacecraft(); ++i)
                propagated.at(k, i) = trajectory.at(k, i);
        propagated.rebuild();
        // Held Euler torques drift from the path's attitudes; the last two steps bring it to the goal.
        if (const auto *zoh = dynamic_cast<const ZohDynamics *>(model_.get()))
            for (unsigned int i = 0; i < space_->getNumSpacecraft(); ++i)
                zoh->steerToRest(propagated, i, trajectory.at(steps, i).position, trajectory.at(steps, i).attitude);
        return propagated;
    }
}  // namespace ompl_formation
