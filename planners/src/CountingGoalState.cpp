#include "ompl_formation/planners/CountingGoalState.h"

namespace ompl_formation
{
    CountingGoalState::CountingGoalState(const ompl::base::GoalState &goal, Counter counter)
        : ompl::base::GoalState(goal.getSpaceInformation()), counter_(std::move(counter))
    {
        setState(goal.getState());
        setThreshold(goal.getThreshold());
    }

    void CountingGoalState::sampleGoal(ompl::base::State *st) const
    {
        ++*counter_;
        GoalState::sampleGoal(st);
    }
}  // namespace ompl_formation
