#ifndef OMPL_FORMATION_PLANNERS_COUNTING_GOAL_STATE_
#define OMPL_FORMATION_PLANNERS_COUNTING_GOAL_STATE_

#include <ompl/base/goals/GoalState.h>

#include <atomic>
#include <memory>

namespace ompl_formation
{
    /** \brief A GoalState that counts the goal samples drawn from it (sampleGoal()), so that a goal-biased
        planner's iterations (one uniform or one goal sample each, RRT's goalBias) can be counted; see
        CountingStateSampler::install(). */
    class CountingGoalState : public ompl::base::GoalState
    {
      public:
        /** \brief Shared sample counter. */
        using Counter = std::shared_ptr<std::atomic<unsigned long>>;

        /** \brief The goal \a goal (its state and threshold), counting into \a counter. */
        CountingGoalState(const ompl::base::GoalState &goal, Counter counter);

        void sampleGoal(ompl::base::State *st) const override;

      private:
        Counter counter_;
    };
}  // namespace ompl_formation

#endif
