#include "ompl_formation/planners/LocalConnector.h"

#include "ompl_formation/spaces/FormationMotionValidator.h"

#include <ompl/base/SpaceInformation.h>

namespace ompl_formation
{
    LocalConnector::LocalConnector(ompl::base::SpaceInformationPtr si, ConstraintModelPtr model)
        : si_(std::move(si)), model_(std::move(model))
    {
    }

    bool LocalConnector::acceptable(const ompl::base::State *a, const ompl::base::State *b) const
    {
        // FormationMotionValidator::checkMotion(s1, s2) checks s2 before the motion: forward, b need
        // not be checked twice (a swarm's validity check is a grid over every spacecraft). Reversed,
        // b is the start the validator assumes valid; other validators may not check s2 at all.
        if (!reversed_ &&
            dynamic_cast<const FormationMotionValidator *>(si_->getMotionValidator().get()) != nullptr)
            return certified(a, b);
        return si_->isValid(b) && certified(a, b);
    }

    bool LocalConnector::certified(const ompl::base::State *a, const ompl::base::State *b) const
    {
        return reversed_ ? si_->checkMotion(b, a) : si_->checkMotion(a, b);
    }
}  // namespace ompl_formation
