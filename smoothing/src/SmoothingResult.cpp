#include "ompl_formation/smoothing/SmoothingResult.h"

namespace ompl_formation
{
    void SmoothingResult::setReturned(Trajectory returned, TrajectoryVerification check, double tolerance)
    {
        costAfter = SmoothingCost::evaluate(returned, cost);
        trajectory = std::move(returned);
        verification = std::move(check);
        minMarginFine = verification.minMarginFine;
        maxDynamicsResidual = verification.maxDynamicsResidual;
        feasible = verification.ok(tolerance);
    }
}  // namespace ompl_formation
