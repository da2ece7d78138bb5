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
            // Before the cast, which is undefined beyond unsigned int (scenario files are checked at load).
            if (steps > Scenario::SmootherSettings::maxSteps)
                throw std::invalid_argument("TimeParameterization: the total time must be at most " +
                                            std::to_string(Scenario::SmootherSettings::maxSteps) +
                                            " time steps");
            return static_cast<unsigned int>(steps);
        }
        double longest = 0.0;
        for (unsigned int i = 0; i < space_->getNumSpacecraft(); ++i)
        {
            double length = 0.0;
            for (std::size_t w = 1; w < path.getStateCount(); ++w)
                length += motionLength(path.getState(w - 1), path.getState(w), i);
            longest = std::max(longest, length);
        }
        return std::max(minSteps_, stepsForLength(longest));
    }

    double TimeParameterization::motionLength(const ompl::base::State *a, const ompl::base::State *b,
                                              unsigned int i) const
    {
        return (space_->getPosition(b, i) - space_->getPosition(a, i)).norm() +
               space_->getOrientationWeight() *
                   FormationStateSpace::rotationAngle(space_->getAttitude(a, i), space_->getAttitude(b, i));
    }

    unsigned int TimeParameterization::stepsForLength(double length) const
    {
        return static_cast<unsigned int>(std::min(std::ceil(length / (nominalSpeed_ * timeStep_)), 1e6));
    }

    TimeParameterization::RestToRest TimeParameterization::restToRest(unsigned int steps) const
    {
        RestToRest p;
        p.acceleration.assign(steps, 0.0);
        if (profile_ == Profile::ConstantSpeed)
        {
            p.acceleration.front() = 1.0;
            p.acceleration.back() = -1.0;
        }
        else
            for (unsigned int j = 0; j < steps; ++j)
                p.acceleration[j] = steps - 1.0 - 2.0 * j;
        // The held-input recursion is linear in the accelerations: run it once with the unscaled shape,
        // then scale everything by 1 / f_K so that the motion ends exactly at its waypoint.
        const double dt = timeStep_;
        p.fraction.assign(steps + 1, 0.0);
        p.speed.assign(steps + 1, 0.0);
        for (unsigned int j = 0; j < steps; ++j)
        {
            p.fraction[j + 1] = p.fraction[j] + p.speed[j] * dt + 0.5 * p.acceleration[j] * dt * dt;
            p.speed[j + 1] = p.speed[j] + p.acceleration[j] * dt;
        }
        const double scale = 1.0 / p.fraction.back();
        for (auto *values : {&p.acceleration, &p.fraction, &p.speed})
            for (double &v : *values)
                v *= scale;
        // Both are exact in exact arithmetic; the rounding is not kept.
        p.fraction.back() = 1.0;
        p.speed.back() = 0.0;
        return p;
    }

    Trajectory TimeParameterization::computeOnPath(const ompl::geometric::PathGeometric &path) const
    {
        const std::size_t count = path.getStateCount();
        if (count == 0)
            throw std::invalid_argument("TimeParameterization::computeOnPath: the path is empty");
        const unsigned int n = space_->getNumSpacecraft();
        const bool euler = model_->type() == Scenario::Dynamics::Euler;
        // Euler's velocity at a point is the forward difference to the next one: one step holding the
        // waypoint makes the formation rest there.
        const unsigned int hold = euler ? 1 : 0;

        struct Motion
        {
            std::size_t from, to;
            unsigned int steps;
        };
        std::vector<Motion> motions;
        unsigned int total = 0;
        std::size_t from = 0;
        for (std::size_t w = 1; w < count; ++w)
        {
            double longest = 0.0;
            for (unsigned int i = 0; i < n; ++i)
                longest = std::max(longest, motionLength(path.getState(from), path.getState(w), i));
            if (longest == 0.0)
                continue;
            motions.push_back({from, w, std::max(2u, stepsForLength(longest))});
            total += motions.back().steps + hold;
            from = w;
        }

        Trajectory trajectory(std::max(total, 2u), timeStep_, inertia_, model_);
        const auto *first = path.getState(0);
        for (unsigned int k = 0; k <= trajectory.numSteps(); ++k)
            for (unsigned int i = 0; i < n; ++i)
            {
                trajectory.at(k, i).position = space_->getPosition(first, i);
                trajectory.at(k, i).attitude = space_->getAttitude(first, i);
            }

        ompl::base::State *state = space_->allocState();
        unsigned int k = 0;
        for (const Motion &m : motions)
        {
            const RestToRest profile = restToRest(m.steps);
            const auto *a = path.getState(m.from), *b = path.getState(m.to);
            if (euler)
            {
                for (unsigned int j = 0; j <= m.steps; ++j)
                {
                    space_->interpolate(a, b, profile.fraction[j], state);
                    for (unsigned int i = 0; i < n; ++i)
                    {
                        trajectory.at(k + hold + j, i).position = space_->getPosition(state, i);
                        trajectory.at(k + hold + j, i).attitude = space_->getAttitude(state, i);
                    }
                }
            }
            else
            {
                for (unsigned int i = 0; i < n; ++i)
                {
                    const Eigen::Vector3d dr = space_->getPosition(b, i) - space_->getPosition(a, i);
                    // The shortest-arc body-frame turn q(w-1)^-1 q(w), as the space's slerp takes it:
                    // slerp(q0, q1, f) = q0 * exp(f theta u / 2), about the fixed body axis u.
                    Eigen::Quaterniond turn =
                        space_->getAttitude(a, i).conjugate() * space_->getAttitude(b, i);
                    if (turn.w() < 0.0)
                        turn.coeffs() = -turn.coeffs();
                    const double sine = turn.vec().norm();
                    const Eigen::Vector3d axisAngle =
                        sine > 0.0 ? Eigen::Vector3d(2.0 * std::atan2(sine, turn.w()) / sine * turn.vec())
                                   : Eigen::Vector3d::Zero();
                    const Eigen::Matrix3d &inertia = inertia_[i];
                    for (unsigned int j = 0; j < m.steps; ++j)
                    {
                        const double accel = profile.acceleration[j];
                        const Eigen::Vector3d middle =
                            (profile.speed[j] + 0.5 * accel * timeStep_) * axisAngle;
                        SpacecraftSample &s = trajectory.at(k + j, i);
                        s.force = accel * dr;
                        // Euler's equation (2.8) along w = f-dot theta u. The gyroscopic term is exactly
                        // zero for a spherical inertia (w parallel to J w, also in floating point), so
                        // the one formula is exact there and a mid-step estimate otherwise.
                        s.torque = inertia * (accel * axisAngle) + middle.cross(inertia * middle);
                    }
                }
            }
            k += hold + m.steps;
        }
        space_->freeState(state);
        trajectory.rebuild();
        return trajectory;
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
                zoh->steerToRest(propagated, i, trajectory.at(steps, i).position,
                                 trajectory.at(steps, i).attitude);
        return propagated;
    }
}  // namespace ompl_formation
