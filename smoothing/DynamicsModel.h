#ifndef OMPL_FORMATION_SMOOTHING_DYNAMICS_MODEL_
#define OMPL_FORMATION_SMOOTHING_DYNAMICS_MODEL_

#include "ompl_formation/spaces/Scenario.h"

#include <Eigen/Geometry>

#include <memory>
#include <string>

namespace ompl_formation
{
    struct SpacecraftSample;
    class Trajectory;

    /** \brief How a spacecraft moves over one time step of a Trajectory (seed Eq. 2.18), given its state
        and its inputs at the start of the step: the `dynamics` key of a scenario. Two models implement
        it: ZohDynamics (the exact motion under inputs held over the step, the default) and
        EulerDynamics (the seed's Eqs. 2.19-2.25). Everything that propagates, samples between points,
        bounds the motion between points or rebuilds a trajectory goes through this interface. */
    class DynamicsModel
    {
      public:
        virtual ~DynamicsModel() = default;

        /** \brief "zoh" or "euler", as in scenario files and outputs. */
        virtual std::string name() const = 0;

        /** \brief The scenario's value of the model. */
        virtual Scenario::Dynamics type() const = 0;

        /** \brief The state at the next point from \a from (state and the inputs held over the step) for
            a body of inertia \a inertia; writes position, velocity, attitude and rate of \a to. */
        virtual void step(const Eigen::Matrix3d &inertia, const SpacecraftSample &from, double timeStep,
                          SpacecraftSample &to) const = 0;

        /** \brief Position and attitude at fraction \a s in [0, 1] of a step from \a from to \a to (the
            next point) of \a timeStep s. */
        virtual void between(const Eigen::Matrix3d &inertia, const SpacecraftSample &from,
                             const SpacecraftSample &to, double timeStep, double s, Eigen::Vector3d &position,
                             Eigen::Quaterniond &attitude) const = 0;

        /** \brief Proven bounds of the motion over the fractions [s0, s1] of a step: at every instant
            of it the position is within \a translation (length) and the attitude within \a rotation
            (rad, eigen-axis angle) of the configuration at (s0 + s1) / 2. */
        virtual void motionBound(const Eigen::Matrix3d &inertia, const SpacecraftSample &from,
                                 const SpacecraftSample &to, double timeStep, double s0, double s1,
                                 double &translation, double &rotation) const = 0;

        /** \brief Makes \a trajectory consistent with the model from its free data: EulerDynamics derives
            velocities, rates and inputs from the positions and attitudes (the seed's Smoother-Step
            lines 4-6); ZohDynamics propagates the states from point 0 under the inputs. */
        virtual void rebuild(Trajectory &trajectory) const = 0;

        /** \brief The model of \a type (shared, stateless). */
        static std::shared_ptr<const DynamicsModel> create(Scenario::Dynamics type);
    };

    /** \brief Shared pointer to a DynamicsModel. */
    using DynamicsModelPtr = std::shared_ptr<const DynamicsModel>;
}  // namespace ompl_formation

#endif
