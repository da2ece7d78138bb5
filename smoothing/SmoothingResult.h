#ifndef OMPL_FORMATION_SMOOTHING_SMOOTHING_RESULT_
#define OMPL_FORMATION_SMOOTHING_SMOOTHING_RESULT_

#include "ompl_formation/smoothing/SmoothingCost.h"
#include "ompl_formation/smoothing/SmoothingOutcome.h"
#include "ompl_formation/smoothing/Trajectory.h"
#include "ompl_formation/smoothing/TrajectoryVerifier.h"

#include <string>

namespace ompl_formation
{
    /** \brief What a Smoother returns. */
    struct SmoothingResult
    {
        /** \brief The trajectory to fly: the optimizer's, or the initial one when the optimizer's was
            rejected (see fallback). Always consistent with Eqs. 2.22-2.25 (Trajectory::rebuild()). */
        Trajectory trajectory;
        /** \brief How the optimizer ended (test this, not status). */
        SmoothingOutcome outcome{SmoothingOutcome::NotRun};
        /** \brief The optimizer's own words, for people, e.g. "ipopt: Solve_Succeeded". */
        std::string status;
        /** \brief Cost minimized. */
        CostType cost{CostType::L1};
        /** \brief Cost of the initial trajectory. */
        double costBefore{0.0};
        /** \brief Cost of the returned trajectory. */
        double costAfter{0.0};
        /** \brief SmoothingCost::lowerBound() of the problem (same K, dt, ends). */
        double costLowerBound{0.0};
        /** \brief Wall-clock time of smooth(), s. */
        double smoothingTimeS{0.0};
        /** \brief Optimizer iterations. */
        int iterations{0};
        /** \brief verification.minMarginFine of the returned trajectory (a sample). */
        double minMarginFine{0.0};
        /** \brief verification.maxDynamicsResidual of the returned trajectory. */
        double maxDynamicsResidual{0.0};
        /** \brief Full check of the returned trajectory. */
        TrajectoryVerification verification;
        /** \brief Full check of the initial trajectory. */
        TrajectoryVerification initialVerification;
        /** \brief True when the returned trajectory passes the verification (TrajectoryVerification::ok). */
        bool feasible{false};
        /** \brief "" when the optimizer's trajectory is returned; otherwise why, and what was returned. */
        std::string fallback;

        /** \brief Makes \a returned, checked by \a check, the returned trajectory: sets trajectory,
            verification, costAfter (under cost), minMarginFine, maxDynamicsResidual and feasible (the check
            passed within \a tolerance, TrajectoryVerification::ok). */
        void setReturned(Trajectory returned, TrajectoryVerification check, double tolerance);
    };
}  // namespace ompl_formation

#endif
