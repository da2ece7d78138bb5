#ifndef OMPL_FORMATION_OCP_PHASE_GUESS_
#define OMPL_FORMATION_OCP_PHASE_GUESS_

#include <Eigen/Core>
#include <vector>

namespace ompl_formation
{
    namespace ocp
    {
        /** \brief Initial guess of one phase: a duration and samples z(tau) = [x; u] at increasing
            tau in [0, 1], linearly interpolated (held constant outside the samples).

            The seed uses the initial guess to fix the order of the phases and which constraints hold
            in each (sections 4.5 and 4.7); here that order is the order of the phases themselves, and
            the guess only seeds the NLP. A path of the 2D planner can be turned into one with
            fromPath(). */
        class PhaseGuess
        {
          public:
            /** \brief Empty guess: zero trajectory, duration 1 s. */
            PhaseGuess() = default;

            /** \brief \a duration in s (> 0), \a tau increasing in [0, 1], \a z one row per sample. */
            PhaseGuess(double duration, std::vector<double> tau, Eigen::MatrixXd z);

            /** \brief Guess for a double integrator of dimension \a d (z = [p; v; u]) along the polyline
                \a waypoints (one row per point, at least one) flown at constant speed in \a duration s:
                tau proportional to arc length, velocity along each segment, input zero. */
            static PhaseGuess fromPath(const Eigen::MatrixXd &waypoints, double duration);

            /** \brief Guessed duration T^k in s. */
            double duration() const { return duration_; }
            /** \brief True when no samples were given. */
            bool empty() const { return tau_.empty(); }
            /** \brief Interpolated z at \a tau, or zeros of size \a size when empty. */
            Eigen::VectorXd at(double tau, int size) const;
            /** \brief The same samples (and path) with duration \a duration in s (> 0). */
            PhaseGuess withDuration(double duration) const;
            /** \brief The polyline (one row per waypoint, L) of a guess made by fromPath(); empty (0 rows)
                for a guess made from samples. GuessPerturbation moves its points. */
            const Eigen::MatrixXd &path() const { return path_; }

          private:
            double duration_{1.0};
            std::vector<double> tau_;
            Eigen::MatrixXd z_;
            Eigen::MatrixXd path_;
        };
    }  // namespace ocp
}  // namespace ompl_formation

#endif
