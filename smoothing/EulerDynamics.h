#ifndef OMPL_FORMATION_SMOOTHING_EULER_DYNAMICS_
#define OMPL_FORMATION_SMOOTHING_EULER_DYNAMICS_

#include "ompl_formation/smoothing/DynamicsModel.h"

namespace ompl_formation
{
    /** \brief The `euler` dynamics model: the seed's explicit-Euler approximation of Eq. 2.18,
        Eqs. 2.19-2.21 forward and 2.22-2.25 to rebuild (DiscreteDynamics), kept to reproduce the seed's
        numbers. Between two points positions move at the constant velocity of Eq. 2.19 and attitudes
        turn about a fixed axis (slerp): that motion is what the certified check proves for this model;
        it is not the motion the written inputs would produce. */
    class EulerDynamics : public DynamicsModel
    {
      public:
        std::string name() const override { return "euler"; }
        Scenario::Dynamics type() const override { return Scenario::Dynamics::Euler; }
        void step(const Eigen::Matrix3d &inertia, const SpacecraftSample &from, double timeStep,
                  SpacecraftSample &to) const override;
        void between(const Eigen::Matrix3d &inertia, const SpacecraftSample &from, const SpacecraftSample &to,
                     double timeStep, double s, Eigen::Vector3d &position,
                     Eigen::Quaterniond &attitude) const override;
        void motionBound(const Eigen::Matrix3d &inertia, const SpacecraftSample &from,
                         const SpacecraftSample &to, double timeStep, double s0, double s1,
                         double &translation, double &rotation) const override;
        void rebuild(Trajectory &trajectory) const override;
    };
}  // namespace ompl_formation

#endif
