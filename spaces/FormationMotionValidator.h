#ifndef OMPL_FORMATION_SPACES_FORMATION_MOTION_VALIDATOR_
#define OMPL_FORMATION_SPACES_FORMATION_MOTION_VALIDATOR_

#include "ompl_formation/spaces/ConstraintModel.h"

#include <ompl/base/MotionValidator.h>
#include <ompl/base/PlannerTerminationCondition.h>

#include <atomic>

namespace ompl_formation
{
    /** \brief Certifies a whole direct motion (the space's interpolate(), seed Eq. 2.17), not only
        sampled states.

        From a bound L_k on |d g_k/dt| over the motion (ConstraintModel::rateBounds, the bounds are in
        docs/constraints.md) and the true margin g_k(t) at a checked point, g_k stays positive on
        [t, t + g_k(t)/L_k); the next point is the smallest such step over k. A checked point must keep
        at least half of each constraint's safety gap (true minus safe margin), which makes every step
        at least gap_k / (2 L_k) and the number of checks finite. So a motion accepted here satisfies
        every true constraint at every t in [0, 1]; the end state is also checked for validity (the
        safe margins). Where the rate bounds are huge (a line of sight through almost zero distance)
        the steps are tiny: a motion that needs more than getMaxChecks() points, or that is being
        checked when the termination condition set by setTerminationCondition() fires, is not certified
        (reported invalid from the last point reached: conservative). Thread-safe.

        Only the constraints ConstraintModel::motionConstraints() keeps for the motion are stepped
        through, with the largest safety gap as reach: those it leaves out provably keep a true
        margin above every floor and safe level on the whole motion (for collisions, the exact
        smallest distance of the two straight-line paths, found on a SpatialGrid), so the
        certificate is the same and a motion costs about N plus the close pairs per point. */
    class FormationMotionValidator : public ompl::base::MotionValidator
    {
      public:
        /** \brief Validator of \a model's constraints on the space of \a si. */
        FormationMotionValidator(const ompl::base::SpaceInformationPtr &si, ConstraintModelPtr model);

        bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2) const override;

        bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2,
                         std::pair<ompl::base::State *, double> &lastValid) const override;

        /** \brief Most points checked on one motion before it is declared not certified; default
            100000 (about 0.1 s for 16 spacecraft). */
        void setMaxChecks(unsigned long checks);
        /** \brief See setMaxChecks(). */
        unsigned long getMaxChecks() const { return maxChecks_; }

        /** \brief A termination condition polled every 256 points of a motion (nullptr: none, the
            default); while it is true motions are not certified. ConnectorRRT sets its own for the
            duration of solve() (OMPL's MotionValidator interface has no termination argument). The
            condition must outlive its use; pass nullptr to clear it. */
        void setTerminationCondition(const ompl::base::PlannerTerminationCondition *ptc) { ptc_ = ptc; }
        /** \brief See setTerminationCondition(). */
        const ompl::base::PlannerTerminationCondition *getTerminationCondition() const { return ptc_; }

        /** \brief Number of states evaluated by all checks so far (for profiling and benchmarks). */
        unsigned long getCheckedStateCount() const { return checkedStates_; }

        /** \brief Smallest true margin kept at checked points, in units of each constraint's safety
            gap; default 0.5. Constraints whose gap is zero use \a absoluteFloor instead. */
        static constexpr double gapFraction = 0.5;

        /** \brief Floor of the true margin at checked points where the safety gap is zero (default 1e-9). */
        static constexpr double absoluteFloor = 1e-9;

      private:
        /** \brief Certifies s1 -> s2; returns the parameter reached (1 when certified) and in
            \a lastGood the last checked parameter whose state keeps every safe margin. */
        double certify(const ompl::base::State *s1, const ompl::base::State *s2, ompl::base::State *work,
                       double *lastGood) const;

        ConstraintModelPtr model_;
        /** \brief Reach of the motion screen: the largest safety gap (+1e-12), at least absoluteFloor. */
        double screeningReach_{absoluteFloor};
        unsigned long maxChecks_{100000};
        std::atomic<const ompl::base::PlannerTerminationCondition *> ptc_{nullptr};
        mutable std::atomic<unsigned long> checkedStates_{0};
    };
}  // namespace ompl_formation

#endif
