#ifndef OMPL_FORMATION_SMOOTHING_SMOOTHING_OUTCOME_
#define OMPL_FORMATION_SMOOTHING_SMOOTHING_OUTCOME_

namespace ompl_formation
{
    /** \brief How a smoother's optimizer ended, whatever the solver (SmoothingResult::outcome; the
        solver's own words are in SmoothingResult::status). */
    enum class SmoothingOutcome
    {
        /** Its convergence test passed: Ipopt's Solve_Succeeded or Solved_To_Acceptable_Level, the sweeps'
            or SLP's relative improvement below tolerance, SLP's trust region below its minimum. */
        Converged,
        /** It stopped at its iteration (or sweep) limit. */
        IterationLimit,
        /** It stopped at its time limit. */
        TimeLimit,
        /** It stopped otherwise: infeasible, restoration or step failure, an LP without optimum. */
        Failed,
        /** It threw; the initial trajectory is returned. */
        Exception,
        /** No optimizer ran (formation-plan --smoother none). */
        NotRun
    };

    /** \brief The outcome's name as written in summary.json: "converged", "iteration_limit",
        "time_limit", "failed", "exception", "not_run". */
    const char *toString(SmoothingOutcome outcome);
}  // namespace ompl_formation

#endif
