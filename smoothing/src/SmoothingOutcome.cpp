#include "ompl_formation/smoothing/SmoothingOutcome.h"

namespace ompl_formation
{
    const char *toString(SmoothingOutcome outcome)
    {
        switch (outcome)
        {
            case SmoothingOutcome::Converged:
                return "converged";
            case SmoothingOutcome::IterationLimit:
                return "iteration_limit";
            case SmoothingOutcome::TimeLimit:
                return "time_limit";
            case SmoothingOutcome::Failed:
                return "failed";
            case SmoothingOutcome::Exception:
                return "exception";
            case SmoothingOutcome::NotRun:
                return "not_run";
        }
        return "unknown";
    }
}  // namespace ompl_formation
