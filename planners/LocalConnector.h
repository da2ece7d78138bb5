#ifndef OMPL_FORMATION_PLANNERS_LOCAL_CONNECTOR_
#define OMPL_FORMATION_PLANNERS_LOCAL_CONNECTOR_

#include "ompl_formation/spaces/ConstraintModel.h"

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/SpaceInformation.h>

#include <memory>
#include <string>
#include <vector>

namespace ompl_formation
{
    /** \brief The Connect function of Rrt-Bidirectional (seed section 2.2.1): grows a branch from a
        tree state toward a target, one Extend at a time, until it reaches the target or cannot
        advance. Every appended state is valid and the motion from its predecessor is certified by
        the space information's motion validator.

        Implementations: DirectConnector (the seed's direct motion, as RRTConnect extends),
        PotentialConnector (Potential-Extend, 3.2.1) and RandomConnector (Random-Extend, 3.2.2). */
    class LocalConnector
    {
      public:
        /** \brief A connector on \a si with the constraints \a model. */
        LocalConnector(ompl::base::SpaceInformationPtr si, ConstraintModelPtr model);
        virtual ~LocalConnector() = default;

        /** \brief Short name: "direct", "potential" or "random". */
        virtual std::string getName() const = 0;

        /** \brief Extends from \a from toward \a target, appending new states (allocated from the
            space information; the caller owns them) to \a branch in order. Returns true iff the last
            appended state equals \a target. Polls \a ptc before every Extend. */
        virtual bool connect(const ompl::base::State *from, const ompl::base::State *target,
                             const ompl::base::PlannerTerminationCondition &ptc,
                             std::vector<ompl::base::State *> &branch) = 0;

        /** \brief Most Extend steps per connect() call (default 1000; 0 = unlimited). */
        void setMaxSteps(unsigned int steps) { maxSteps_ = steps; }
        /** \brief See setMaxSteps(). */
        unsigned int getMaxSteps() const { return maxSteps_; }

        /** \brief Whether the branch is traversed toward \a from (a goal tree of a directed planner):
            each motion is then checked from the new state back to its predecessor, as RRTConnect
            checks its goal tree (default false). */
        void setReversed(bool reversed) { reversed_ = reversed; }
        /** \brief See setReversed(). */
        bool isReversed() const { return reversed_; }

        /** \brief Extend steps taken since construction (accepted or not). */
        unsigned long getStepCount() const { return steps_; }

      protected:
        /** \brief Whether another Extend may run after \a taken steps in this call. */
        bool mayStep(unsigned int taken, const ompl::base::PlannerTerminationCondition &ptc) const
        {
            return (maxSteps_ == 0 || taken < maxSteps_) && !ptc;
        }

        /** \brief Whether the motion \a a -> \a b is certified and \a b valid. */
        bool acceptable(const ompl::base::State *a, const ompl::base::State *b) const;

        /** \brief Whether the motion from tree state \a a to new state \a b is certified in the
            direction a path takes it (b -> a when reversed). */
        bool certified(const ompl::base::State *a, const ompl::base::State *b) const;

        ompl::base::SpaceInformationPtr si_;
        ConstraintModelPtr model_;
        unsigned int maxSteps_{1000};
        unsigned long steps_{0};
        bool reversed_{false};
    };

    /** \brief Shared pointer to a LocalConnector. */
    using LocalConnectorPtr = std::shared_ptr<LocalConnector>;
}  // namespace ompl_formation

#endif
