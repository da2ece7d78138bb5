#ifndef OMPL_FORMATION_PLANNERS_COUNTING_STATE_SAMPLER_
#define OMPL_FORMATION_PLANNERS_COUNTING_STATE_SAMPLER_

#include <ompl/base/StateSampler.h>
#include <ompl/base/StateSpace.h>
#include <ompl/geometric/SimpleSetup.h>

#include <atomic>
#include <memory>
#include <optional>
#include <string>

namespace ompl_formation
{
    /** \brief A state sampler that forwards to the space's default sampler and counts the uniform
        samples drawn, for the iteration counts of planners that publish none (OMPL's RRT family):
        RRTConnect and BiTRRT draw exactly one uniform sample per main-loop iteration; RRT, LazyRRT,
        RRT* and TRRT one uniform sample or, with probability goalBias, one goal sample, which
        CountingGoalState counts (install() sets up both; iterationsOf() adds what the planner draws). */
    class CountingStateSampler : public ompl::base::StateSampler
    {
      public:
        /** \brief Shared sample counter. */
        using Counter = std::shared_ptr<std::atomic<unsigned long>>;

        /** \brief Sampler of \a space adding to \a counter. */
        CountingStateSampler(const ompl::base::StateSpace *space, Counter counter);

        void sampleUniform(ompl::base::State *state) override;
        void sampleUniformNear(ompl::base::State *state, const ompl::base::State *near,
                               double distance) override;
        void sampleGaussian(ompl::base::State *state, const ompl::base::State *mean, double stdDev) override;

        /** \brief The counters of one run: uniform samples and goal samples. */
        struct Counts
        {
            Counter uniform, goal;

            /** \brief Both to zero (before each run). */
            void reset() const;
        };

        /** \brief Installs counting samplers on \a setup's space and, if its goal is a GoalState, a
            CountingGoalState of the same state in its problem definition. */
        static Counts install(ompl::geometric::SimpleSetup &setup);

        /** \brief The main-loop iterations of the planner of registry name \a planner (PlannerRegistry)
            from \a counts, if its samples tell them: the uniform samples (rrtconnect, bitrrt), or the
            uniform and goal samples (rrt, lazyrrt, rrtstar, trrt); none for other planners. */
        static std::optional<unsigned long> iterationsOf(const std::string &planner, const Counts &counts);

      private:
        ompl::base::StateSamplerPtr inner_;
        Counter counter_;
    };
}  // namespace ompl_formation

#endif
