#ifndef OMPL_FORMATION_SMOOTHING_ZOH_DYNAMICS_
#define OMPL_FORMATION_SMOOTHING_ZOH_DYNAMICS_

#include "ompl_formation/smoothing/DynamicsModel.h"
#include "ompl_formation/smoothing/HeldInputDynamics.h"

namespace ompl_formation
{
    /** \brief The `zoh` dynamics model (the default): seed Eq. 2.18 itself, the motion of Eqs. 2.6-2.8
        with the force and torque of each step held constant over it (HeldInputDynamics). A trajectory
        of this model is its first state and its inputs; its other states are their propagation. */
    class ZohDynamics : public DynamicsModel
    {
      public:
        /** \brief The model with the integrator \a integrator (default: 10 Runge-Kutta steps per step). */
        explicit ZohDynamics(HeldInputDynamics integrator = HeldInputDynamics());

        /** \brief The integrator used. */
        const HeldInputDynamics &integrator() const { return integrator_; }

        std::string name() const override { return "zoh"; }
        Scenario::Dynamics type() const override { return Scenario::Dynamics::Zoh; }
        void step(const Eigen::Matrix3d &inertia, const SpacecraftSample &from, double timeStep,
                  SpacecraftSample &to) const override;
        void between(const Eigen::Matrix3d &inertia, const SpacecraftSample &from, const SpacecraftSample &to,
                     double timeStep, double s, Eigen::Vector3d &position,
                     Eigen::Quaterniond &attitude) const override;
        void motionBound(const Eigen::Matrix3d &inertia, const SpacecraftSample &from,
                         const SpacecraftSample &to, double timeStep, double s0, double s1,
                         double &translation, double &rotation) const override;
        void rebuild(Trajectory &trajectory) const override;

        /** \brief Re-chooses the inputs of the last two steps of spacecraft \a i (K >= 2) so that the
            propagation ends at rest at \a goalPosition and \a goalAttitude, and re-propagates those
            steps: the force in closed form, the torque by Newton's method on the end attitude and rate
            (a few iterations from inputs that already nearly end there: an optimizer's defects, or the
            drift of held Euler torques). Returns the remaining end error, max of the position error,
            the eigen-axis angle (rad) and the end speed and rate. */
        double steerToRest(Trajectory &trajectory, unsigned int i, const Eigen::Vector3d &goalPosition,
                           const Eigen::Quaterniond &goalAttitude) const;

      private:
        HeldInputDynamics integrator_;
    };
}  // namespace ompl_formation

#endif
