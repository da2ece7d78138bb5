#include "ompl_formation/planners/CountingStateSampler.h"

#include "ompl_formation/planners/CountingGoalState.h"

#include <set>

namespace ob = ompl::base;

namespace ompl_formation
{
    CountingStateSampler::CountingStateSampler(const ob::StateSpace *space, Counter counter)
        : ob::StateSampler(space), inner_(space->allocDefaultStateSampler()), counter_(std::move(counter))
    {
    }

    void CountingStateSampler::sampleUniform(ob::State *state)
    {
        ++*counter_;
        inner_->sampleUniform(state);
    }

    void CountingStateSampler::sampleUniformNear(ob::State *state, const ob::State *near, double distance)
    {
        inner_->sampleUniformNear(state, near, distance);
    }

    void CountingStateSampler::sampleGaussian(ob::State *state, const ob::State *mean, double stdDev)
    {
        inner_->sampleGaussian(state, mean, stdDev);
    }

    void CountingStateSampler::Counts::reset() const
    {
        uniform->store(0);
        goal->store(0);
    }

    CountingStateSampler::Counts CountingStateSampler::install(ompl::geometric::SimpleSetup &setup)
    {
        Counts counts{std::make_shared<std::atomic<unsigned long>>(0),
                      std::make_shared<std::atomic<unsigned long>>(0)};
        setup.getStateSpace()->setStateSamplerAllocator(
            [counter = counts.uniform](const ob::StateSpace *s)
            { return std::make_shared<CountingStateSampler>(s, counter); });
        if (const auto *goal = dynamic_cast<const ob::GoalState *>(setup.getGoal().get()))
            setup.setGoal(std::make_shared<CountingGoalState>(*goal, counts.goal));
        return counts;
    }

    std::optional<unsigned long> CountingStateSampler::iterationsOf(const std::string &planner,
                                                                    const Counts &counts)
    {
        static const std::set<std::string> uniformOnly{"rrtconnect", "bitrrt"};
        static const std::set<std::string> goalBiased{"rrt", "lazyrrt", "rrtstar", "trrt"};
        if (uniformOnly.count(planner) != 0)
            return counts.uniform->load();
        if (goalBiased.count(planner) != 0)
            return counts.uniform->load() + counts.goal->load();
        return std::nullopt;
    }
}  // namespace ompl_formation
