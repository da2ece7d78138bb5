#ifndef OMPL_FORMATION_SPACES_FORMATION_SETUP_
#define OMPL_FORMATION_SPACES_FORMATION_SETUP_

#include "ompl_formation/spaces/ConstrainedSetup.h"
#include "ompl_formation/spaces/FormationConstraintModel.h"
#include "ompl_formation/spaces/FormationStateSpace.h"
#include "ompl_formation/spaces/Scenario.h"

#include <memory>

namespace ompl_formation
{
    /** \brief An og::SimpleSetup for a Scenario: the FormationStateSpace with the scenario's bounds
        and Ka, the FormationValidityChecker and FormationMotionValidator of its constraints, and its
        start and goal, ready for any OMPL geometric planner. */
    class FormationSetup : public ConstrainedSetup
    {
      public:
        /** \brief Builds the problem of \a scenario. */
        explicit FormationSetup(const Scenario &scenario);

        /** \brief The formation space. */
        const FormationStateSpacePtr &getFormationSpace() const { return formation_; }

        /** \brief The constraints as a model. */
        const std::shared_ptr<const FormationConstraintModel> &getConstraintModel() const { return model_; }

        /** \brief The scenario it was built from. */
        const Scenario &getScenario() const { return scenario_; }

        const std::string &getProblemName() const override { return scenario_.name; }

        /** \brief \a setup as a FormationSetup, or nullptr if it is another kind of problem (a
            PlaneSetup): the one type test of the programs and writers that take either kind. */
        static const FormationSetup *of(const ConstrainedSetup &setup);

        /** \brief Writes the scenario's start (\a goal false) or goal configuration into \a state. */
        void configuration(bool goal, ompl::base::State *state) const;

      private:
        Scenario scenario_;
        FormationStateSpacePtr formation_;
        std::shared_ptr<const FormationConstraintModel> model_;
    };
}  // namespace ompl_formation

#endif
