#ifndef OMPL_FORMATION_SPACES_FORMATION_VALIDITY_CHECKER_
#define OMPL_FORMATION_SPACES_FORMATION_VALIDITY_CHECKER_

#include "ompl_formation/spaces/ConstraintModel.h"

#include <ompl/base/StateValidityChecker.h>

namespace ompl_formation
{
    /** \brief A state is valid iff it is within the space's bounds and every constraint of the model
        holds with the safety margin (safe margin >= 0, seed 2.2.2). clearance() is the smallest safe
        margin (lengths for collisions, cosine differences for pointing). Const and thread-safe.

        Works with any ConstraintModel, so the 2D examples of seed section 3.3 use it too. The margin
        is ConstraintModel::smallestMargin(), exact; FormationConstraintModel finds it without
        evaluating the far pairs (a check costs about N plus the close pairs). */
    class FormationValidityChecker : public ompl::base::StateValidityChecker
    {
      public:
        /** \brief Checker of \a model's constraints on the space of \a si. */
        FormationValidityChecker(const ompl::base::SpaceInformationPtr &si, ConstraintModelPtr model);

        bool isValid(const ompl::base::State *state) const override;

        bool isValid(const ompl::base::State *state, double &dist) const override;

        double clearance(const ompl::base::State *state) const override;

        /** \brief The constraints checked. */
        const ConstraintModelPtr &getModel() const { return model_; }

      private:
        ConstraintModelPtr model_;
    };
}  // namespace ompl_formation

#endif
