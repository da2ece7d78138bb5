#ifndef OMPL_FORMATION_SMOOTHING_TRAJECTORY_
#define OMPL_FORMATION_SMOOTHING_TRAJECTORY_

#include "ompl_formation/smoothing/DynamicsModel.h"
#include "ompl_formation/spaces/FormationSnapshot.h"

#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/PathGeometric.h>

#include <Eigen/Geometry>

#include <vector>

namespace ompl_formation
{
    /** \brief The state and inputs of one spacecraft at one time step (seed section 2.1). */
    struct SpacecraftSample
    {
        /** \brief Position r (length units, inertial frame). */
        Eigen::Vector3d position{Eigen::Vector3d::Zero()};
        /** \brief Velocity r-dot (length units / s). */
        Eigen::Vector3d velocity{Eigen::Vector3d::Zero()};
        /** \brief Attitude q, unit, body to inertial (Eq. 2.12). */
        Eigen::Quaterniond attitude{Eigen::Quaterniond::Identity()};
        /** \brief Body angular rate w (rad/s, body frame). */
        Eigen::Vector3d rate{Eigen::Vector3d::Zero()};
        /** \brief Force T per unit mass (length units / s^2, Eq. 2.6), applied over [k dt, (k+1) dt). */
        Eigen::Vector3d force{Eigen::Vector3d::Zero()};
        /** \brief Torque M (Eq. 2.8, body frame), applied over [k dt, (k+1) dt). */
        Eigen::Vector3d torque{Eigen::Vector3d::Zero()};
    };

    /** \brief A discrete rest-to-rest formation trajectory, seed section 2.2.2: points
        x(k) = x(k dt), k = 0..K, of every spacecraft, moving between its points by its DynamicsModel.

        What the free data are depends on the model (rebuild()):
        - ZohDynamics: the first state and the inputs of steps 0..K-1; rebuild() propagates the states
          (seed Eq. 2.18, inputs held over each step), so the trajectory is the motion its inputs produce.
        - EulerDynamics: the positions and attitudes; rebuild() derives the rest as the seed's
          Smoother-Step does (lines 4-6): normalize q, then velocities and forces by Eqs. 2.22-2.23, body
          rates and torques by Eqs. 2.25 and 2.24. Rest at both ends: r-dot(0) = 0 and w(0) = 0 follow
          from r(1) = r(0) and q(1) = q(0) (the caller's job), r-dot(K) = w(K) = 0 are imposed, and the
          inputs of step K are zero, so Eqs. 2.19-2.20 hold exactly for k = 0..K-1 and Eq. 2.21 up to the
          normalization of q. */
    class Trajectory
    {
      public:
        /** \brief An empty trajectory (no spacecraft, no steps). */
        Trajectory() = default;

        /** \brief \a numSteps K >= 1 steps of \a timeStep dt > 0 s for spacecraft of the given inertia
            matrices (one per spacecraft, symmetric positive definite), all at the origin at rest, moving
            by \a model. \throws std::invalid_argument on bad sizes or values or a null model. */
        Trajectory(unsigned int numSteps, double timeStep, std::vector<Eigen::Matrix3d> inertia,
                   DynamicsModelPtr model);

        /** \brief The dynamics model of the motion between the points. */
        const DynamicsModel &model() const { return *model_; }
        /** \brief See model(). */
        const DynamicsModelPtr &modelPtr() const { return model_; }

        /** \brief Number of spacecraft N. */
        unsigned int numSpacecraft() const { return static_cast<unsigned int>(inertia_.size()); }
        /** \brief Number of steps K: the trajectory has K + 1 points, k = 0..K. */
        unsigned int numSteps() const { return numSteps_; }
        /** \brief Time step dt, s. */
        double timeStep() const { return timeStep_; }
        /** \brief Duration K dt, s. */
        double duration() const { return numSteps_ * timeStep_; }
        /** \brief Inertia matrix J of spacecraft \a i (Eq. 2.8). */
        const Eigen::Matrix3d &inertia(unsigned int i) const { return inertia_[i]; }

        /** \brief Sample of spacecraft \a i at point \a k (0..K). */
        const SpacecraftSample &at(unsigned int k, unsigned int i) const { return samples_[index(k, i)]; }
        /** \brief Mutable sample; call rebuild() after changing positions or attitudes. */
        SpacecraftSample &at(unsigned int k, unsigned int i) { return samples_[index(k, i)]; }

        /** \brief Makes the trajectory consistent with its model from the model's free data
            (DynamicsModel::rebuild()). \throws std::invalid_argument if an attitude is zero or not
            finite. */
        void rebuild();

        /** \brief Normalizes every attitude of spacecraft \a i and flips signs so that consecutive
            attitudes have q(k) . q(k+1) >= 0 (same rotations, continuous quaternions).
            \throws std::invalid_argument if an attitude is zero or not finite. */
        void normalizeAttitudes(unsigned int i);

        /** \brief The configuration at point \a k. */
        FormationSnapshot snapshot(unsigned int k) const;

        /** \brief The configuration at time (k + s) dt, s in [0, 1], between points k and k+1 (k < K),
            on the model's motion (DynamicsModel::between()). */
        FormationSnapshot snapshot(unsigned int k, double s) const;

        /** \brief The K + 1 configurations as an OMPL path of \a si, whose state space must be a
            FormationStateSpace of numSpacecraft() spacecraft. \throws std::invalid_argument if not. */
        ompl::geometric::PathGeometric toPath(const ompl::base::SpaceInformationPtr &si) const;

      private:
        std::size_t index(unsigned int k, unsigned int i) const
        {
            return static_cast<std::size_t>(k) * inertia_.size() + i;
        }

        unsigned int numSteps_{0};
        double timeStep_{1.0};
        std::vector<Eigen::Matrix3d> inertia_;
        std::vector<SpacecraftSample> samples_;
        DynamicsModelPtr model_;
    };
}  // namespace ompl_formation

#endif
