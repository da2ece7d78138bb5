#include "ompl_formation/planners/DirectConnector.h"

namespace ob = ompl::base;

namespace ompl_formation
{
    DirectConnector::DirectConnector(ob::SpaceInformationPtr si, ConstraintModelPtr model, double range)
        : LocalConnector(std::move(si), std::move(model)), range_(range)
    {
    }

    bool DirectConnector::connect(const ob::State *from, const ob::State *target,
                                  const ob::PlannerTerminationCondition &ptc,
                                  std::vector<ob::State *> &branch)
    {
        const ob::State *current = from;
        for (unsigned int taken = 0; mayStep(taken, ptc); ++taken)
        {
            ++steps_;
            const double d = si_->distance(current, target);
            const bool last = d <= range_;
            ob::State *next = si_->allocState();
            if (last)
                si_->copyState(next, target);
            else
                si_->getStateSpace()->interpolate(current, target, range_ / d, next);
            // Reversed (a goal tree), the whole motion is checked the way a path runs; only when it is
            // blocked is the forward check needed, for the last valid configuration before the block.
            std::pair<ob::State *, double> lastValid(si_->allocState(), 0.0);
            const bool free =
                reversed_ ? si_->checkMotion(next, current) : si_->checkMotion(current, next, lastValid);
            if (free)
            {
                si_->freeState(lastValid.first);
                branch.push_back(next);
                if (last)
                    return true;
                current = next;
                continue;
            }
            if (reversed_ && si_->checkMotion(current, next, lastValid))
                lastValid.second = 0.0;  // free only forward: keep nothing of it
            si_->freeState(next);
            // The seed's Connect keeps the last valid configuration of the blocked motion.
            if (lastValid.second > 0.0 && (!reversed_ || certified(current, lastValid.first)))
                branch.push_back(lastValid.first);
            else
                si_->freeState(lastValid.first);
            return false;
        }
        return false;
    }
}  // namespace ompl_formation
