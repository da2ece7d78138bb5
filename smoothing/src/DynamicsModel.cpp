#include "ompl_formation/smoothing/DynamicsModel.h"

#include "ompl_formation/smoothing/EulerDynamics.h"
#include "ompl_formation/smoothing/ZohDynamics.h"

namespace ompl_formation
{
    std::shared_ptr<const DynamicsModel> DynamicsModel::create(Scenario::Dynamics type)
    {
        static const auto zoh = std::make_shared<const ZohDynamics>();
        static const auto euler = std::make_shared<const EulerDynamics>();
        if (type == Scenario::Dynamics::Euler)
            return euler;
        return zoh;
    }
}  // namespace ompl_formation
