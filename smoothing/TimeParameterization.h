#ifndef OMPL_FORMATION_SMOOTHING_TIME_PARAMETERIZATION_
#define OMPL_FORMATION_SMOOTHING_TIME_PARAMETERIZATION_

#include "ompl_formation/smoothing/SmoothingCost.h"
#include "ompl_formation/smoothing/Trajectory.h"
#include "ompl_formation/spaces/FormationStateSpace.h"
#include "ompl_formation/spaces/Scenario.h"

#include <ompl/geometric/PathGeometric.h>

#include <optional>
#include <vector>

namespace ompl_formation
{
    /** \brief Discretizes a planned path (rest nodes joined by the direct motions of Eq. 2.17) into a
        Trajectory, the seed's "discretize s" of Find-Reconfiguration (section 2.2.2).

        Every point lies on the path: point k is the configuration at path fraction f(k) of the path
        length (the space's distance, summed over the motions), so the geometric path, and with it its
        validity, is kept; only the timing is chosen. f(0) = f(1) = 0 (rest start, r(1) = r(0)),
        f(K) = 1, and in between the speed along the path follows the profile:
        - ConstantSpeed: f(k) = (k - 1) / (K - 1), the L1 optimum of a straight line (one push at the
          start, one at the end);
        - ParabolicSpeed: speed proportional to k (K - k), the quadratic-cost optimum of a straight line.
        Velocities, rates and inputs then follow from Eqs. 2.22-2.25 (Trajectory::rebuild()).

        Number of steps K = ceil(T / dt) (seed 2.2.2) when the total time T is set; otherwise the
        default rule: K = max(minSteps, ceil(L / (v dt))), L the largest distance any single
        spacecraft covers along the path (||dr|| + Ka angle per motion, the space's metric), v the
        nominal speed (default 1 distance unit/s, minSteps default 10); dt defaults to 1 s. */
    class TimeParameterization
    {
      public:
        /** \brief Speed profile along the path. */
        enum class Profile
        {
            ConstantSpeed,  ///< L1-optimal on a straight line
            ParabolicSpeed  ///< quadratic-optimal on a straight line
        };

        /** \brief The profile that is optimal on a straight line for \a cost. */
        static Profile profileFor(CostType cost)
        {
            return cost == CostType::L1 ? Profile::ConstantSpeed : Profile::ParabolicSpeed;
        }

        /** \brief Discretizes paths of \a space; identity inertia for every spacecraft, dt = 1 s, no
            total time (default rule), ParabolicSpeed. */
        explicit TimeParameterization(FormationStateSpacePtr space);

        /** \brief Takes T, dt (when given) and the inertia matrices from \a scenario. */
        void configure(const Scenario &scenario);

        /** \brief Time step dt, s (> 0); default 1. */
        void setTimeStep(double dt);
        /** \brief See setTimeStep(). */
        double getTimeStep() const { return timeStep_; }

        /** \brief Total time T, s (> 0), or empty for the default rule; default empty. */
        void setTotalTime(std::optional<double> total);
        /** \brief See setTotalTime(). */
        const std::optional<double> &getTotalTime() const { return totalTime_; }

        /** \brief Nominal speed v of the default rule, distance units (the space's metric) per s; default 1.
         */
        void setNominalSpeed(double speed);
        /** \brief See setNominalSpeed(). */
        double getNominalSpeed() const { return nominalSpeed_; }

        /** \brief Smallest K of the default rule (>= 2); default 10. */
        void setMinSteps(unsigned int steps);
        /** \brief See setMinSteps(). */
        unsigned int getMinSteps() const { return minSteps_; }

        /** \brief Speed profile; default ParabolicSpeed. */
        void setProfile(Profile profile) { profile_ = profile; }
        /** \brief See setProfile(). */
        Profile getProfile() const { return profile_; }

        /** \brief Inertia matrix of each spacecraft (one per spacecraft); default identity. */
        void setInertia(std::vector<Eigen::Matrix3d> inertia);
        /** \brief See setInertia(). */
        const std::vector<Eigen::Matrix3d> &getInertia() const { return inertia_; }

        /** \brief Dynamics model of the trajectories compute() returns; default ZohDynamics (configure()
            takes the scenario's). \throws std::invalid_argument on a null model. */
        void setDynamics(DynamicsModelPtr model);
        /** \brief See setDynamics(). */
        const DynamicsModelPtr &getDynamics() const { return model_; }

        /** \brief K for \a path (at least 2). */
        unsigned int numSteps(const ompl::geometric::PathGeometric &path) const;

        /** \brief Path fraction f(k) of point \a k of \a steps K for the current profile. */
        double fraction(unsigned int k, unsigned int steps) const;

        /** \brief The trajectory along \a path (at least one state, of this space): point k is the
            path's configuration at fraction(k). With EulerDynamics that is the trajectory; with
            ZohDynamics its inputs (the Euler inputs of those points, Eqs. 2.22-2.25) are propagated
            from the start (Eq. 2.18): positions then follow the quadratic spline whose control points
            are those configurations, and attitudes drift from the path by the Euler map's error, so
            it is a starting point for a smoother, not a certified plan (computeOnPath() is the plan).
            \throws std::invalid_argument on an empty path or a T shorter than 2 dt. */
        Trajectory compute(const ompl::geometric::PathGeometric &path) const;

        /** \brief The plan itself, timed, exactly on the certified path: what `formation-plan --smoother
            none` writes.

            Every waypoint of \a path is a point of the trajectory where the formation is at rest, and
            each direct motion between waypoints w-1 and w (Eq. 2.17) is flown rest to rest with one
            fraction profile f(t) shared by all spacecraft: r_i(t) = r_i(w-1) + f(t) (r_i(w) - r_i(w-1)),
            q_i(t) = slerp(q_i(w-1), q_i(w), f(t)), so the path's certified motions are kept, timing
            aside. A motion takes K_m = max(2, ceil(L_m / (v dt))) steps of the time step dt, L_m the
            largest length ||dr|| + Ka angle of a single spacecraft in it and v the nominal speed; the
            duration is set by v, not by the total time (which is ignored here) nor by getMinSteps().
            Zero-length motions (identical consecutive waypoints) are skipped; a path without motion
            gives 2 steps at rest at its first state.

            The profile is getProfile()'s, with f piecewise quadratic (second derivative a_j held over
            step j, sum a_j = 0): ConstantSpeed pushes in the first step and stops in the last
            (a_0 = -a_{K_m-1}), ParabolicSpeed has a_j proportional to K_m - 1 - 2 j; a is scaled so
            that f = 1 at the end under held-input propagation.
            - ZohDynamics: the free data are set (first state at rest, force T_i = a_j dr_i, torque
              M_i = J (a_j theta_i u_i) + w_mid x (J w_mid), theta_i u_i the body-frame eigen-axis turn of
              the motion and w_mid = f-dot(middle of step j) theta_i u_i) and propagated. For a spherical
              inertia w x J w = 0 and the propagation is on the path up to the integrator's accuracy
              (about 1e-12); for another inertia the gyroscopic term is only held at its mid-step value,
              so the propagation leaves the path slightly and the certified check (TrajectoryVerifier)
              decides whether it is still valid.
            - EulerDynamics: the points are the path's configurations at the fractions f(j), and each
              motion starts with one extra step holding its first waypoint so that the Euler velocity
              (a forward difference) is zero there; the model's motion between points (straight line,
              slerp) stays on the path exactly.
            \throws std::invalid_argument on an empty path. */
        Trajectory computeOnPath(const ompl::geometric::PathGeometric &path) const;

      private:
        /** The rest-to-rest profile of one motion of \a steps K steps: held second derivatives a_j
            (1/s^2, j < K), fractions f_j and speeds f-dot_j (1/s) at the points (j = 0..K, f_K = 1). */
        struct RestToRest
        {
            std::vector<double> acceleration, fraction, speed;
        };

        /** The profile of getProfile() over \a steps >= 2 steps, scaled so that f_K = 1. */
        RestToRest restToRest(unsigned int steps) const;

        /** Length ||dr|| + Ka angle of spacecraft \a i's direct motion from \a a to \a b (the space's
            metric for one spacecraft). */
        double motionLength(const ompl::base::State *a, const ompl::base::State *b, unsigned int i) const;

        /** ceil(\a length / (v dt)), at most 1e6 (no minimum). */
        unsigned int stepsForLength(double length) const;

        FormationStateSpacePtr space_;
        double timeStep_{1.0};
        std::optional<double> totalTime_;
        double nominalSpeed_{1.0};
        unsigned int minSteps_{10};
        Profile profile_{Profile::ParabolicSpeed};
        std::vector<Eigen::Matrix3d> inertia_;
        DynamicsModelPtr model_{DynamicsModel::create(Scenario::Dynamics::Zoh)};
    };
}  // namespace ompl_formation

#endif
