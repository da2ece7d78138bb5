#include "ompl_formation/spaces/FormationSetup.h"

#include <ompl/base/ScopedState.h>

namespace ob = ompl::base;

namespace ompl_formation
{
    namespace
    {
        FormationStateSpacePtr makeSpace(const Scenario &scenario)
        {
            ob::RealVectorBounds bounds(3);
            for (unsigned int k = 0; k < 3; ++k)
            {
                bounds.setLow(k, scenario.lowerBound[k]);
                bounds.setHigh(k, scenario.upperBound[k]);
            }
            auto space = std::make_shared<FormationStateSpace>(scenario.spacecraft.size(), bounds);
            if (scenario.planner.ka)
                space->setOrientationWeight(*scenario.planner.ka);
            return space;
        }
    }  // namespace

    FormationSetup::FormationSetup(const Scenario &scenario)
        : ConstrainedSetup(makeSpace(scenario)), scenario_(scenario)
    {
        formation_ = std::static_pointer_cast<FormationStateSpace>(getStateSpace());
        model_ = std::make_shared<FormationConstraintModel>(formation_, scenario_.buildConstraints());
        setConstraintModel(model_);
        ob::ScopedState<> start(formation_), goal(formation_);
        configuration(false, start.get());
        configuration(true, goal.get());
        setStartAndGoalStates(start, goal);
    }

    const FormationSetup *FormationSetup::of(const ConstrainedSetup &setup)
    {
        return dynamic_cast<const FormationSetup *>(&setup);
    }

    void FormationSetup::configuration(bool goal, ob::State *state) const
    {
        for (unsigned int i = 0; i < scenario_.spacecraft.size(); ++i)
        {
            const auto &s = scenario_.spacecraft[i];
            formation_->setPosition(state, i, goal ? s.goalPosition : s.startPosition);
            formation_->setAttitude(state, i, goal ? s.goalAttitude : s.startAttitude);
        }
    }

}  // namespace ompl_formation
