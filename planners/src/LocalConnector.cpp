#include "ompl_formation/planners/LocalConnector.h"

namespace ompl_formation
{
    LocalConnector::LocalConnector(ompl::base::SpaceInformationPtr si, ConstraintModelPtr model)
        : si_(std::move(si)), model_(std::move(model))
    {
    }

    bool LocalConnector::acceptable(const ompl::base::State *a, const ompl::base::State *b) const
    {
        // checkMotion assumes a valid start and checks b itself (FormationMotionValidator does).
        return si_->isValid(b) && certified(a, b);
    }

    bool LocalConnector::certified(const ompl::base::State *a, const ompl::base::State *b) const
    {
        return reversed_ ? si_->checkMotion(b, a) : si_->checkMotion(a, b);
    }
}  // namespace ompl_formation
