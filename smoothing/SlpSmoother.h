#ifndef OMPL_FORMATION_SMOOTHING_SLP_SMOOTHER_
#define OMPL_FORMATION_SMOOTHING_SLP_SMOOTHER_

#include "ompl_formation/smoothing/Smoother.h"

namespace ompl_formation
{
    /** \brief The seed's own smoother (section 2.2.2, Smoother and Smoother-Step): sequential linear
        programming, solved with GLPK as in the seed, on either dynamics model.

        One Smoother-Step linearizes, about the current trajectory, the same smoothing program that
        IpoptSmoother solves (its variable layout per model, dynamics rows, path rows and cost; private
        SmoothingProgram, GLPK adapter ProgramLp), per spacecraft with the others held fixed (the seed's
        decomposition, default) or for all spacecraft jointly, and solves the LP min grad f . dx
        - under EulerDynamics over perturbations of r(k), q(k) at the free points k = 2..K-1: the inputs
          are the functions of r and q of Eqs. 2.22-2.25, linearized (Eq. 2.28), and |q|^2 = 1 to first
          order;
        - under ZohDynamics (Eq. 2.18) over r, q, r-dot, w (and M) at k = 1..K-1: the multiple-shooting
          defects of the held-input step, linearized;
        subject to the linearized path constraints with the safety margin (Eq. 2.29): g + grad g . dx >= 0
        (>= "not worse" where the margin is already negative); the L1 bounds as u = p - n with p, n >= 0
        (Eqs. 2.30-2.34; the LP's objective is then the cost after the step; with CostType::Quadratic it
        is the linearized cost); the workspace; and the trust region |dr|_inf <= epsilon,
        |dq|_inf <= epsilon_q (getTrustRegion(), getAttitudeTrustRegion()). Then the repair of
        Smoother-Step lines 4-6: x <- x + dx, and (Euler) q normalized and velocities, rates, forces
        and torques rebuilt (Eqs. 2.22-2.25), or (zoh) the inputs propagated and the last two steps
        re-chosen to end at rest at the goal, so the trajectory is exactly the motion of its inputs.

        A step is kept only if it lowers the cost, keeps every safe margin at the points (no worse where
        negative) and every true margin between the points (getVerifier().getSubSamples() sub-samples
        per step, screened with the constraints' stepBound(); the returned trajectory is certified by
        Smoother). With the adaptive trust region (default; the seed used a fixed epsilon) a rejected
        step halves epsilon and a good full-length one doubles it (up to 16 times the initial value).
        Smoother repeats Smoother-Step until a sweep improves the cost by less than getTolerance()
        (relative) without a rejected step, every epsilon is below getMinTrustRegion() times its initial
        value, or the iteration or time limit is reached. Constraint rows whose safe margin cannot reach
        0 within the trust region (margin > stepBound) are left out of the LP (setScreening()). */
    class SlpSmoother : public Smoother
    {
      public:
        /** \brief How the LPs are split. */
        /** \brief See ompl_formation::Decomposition; Automatic is the seed's PerSpacecraft. */
        using Decomposition = ompl_formation::Decomposition;

        /** \brief GLPK's algorithm. */
        enum class LpMethod
        {
            Simplex,       ///< glp_simplex, dual simplex falling back to the primal (GLP_DUALP), presolve off
            InteriorPoint  ///< glp_interior, the seed's choice (section 2.3)
        };

        /** \brief Smoother for the problem of \a setup. */
        explicit SlpSmoother(const FormationSetup &setup);

        std::string getName() const override { return "slp"; }

        /** \brief Maximum number of Smoother-Steps (sweeps over the spacecraft; the seed's M); default 200.
         */
        void setMaxIterations(int iterations);
        /** \brief See setMaxIterations(). */
        int getMaxIterations() const { return maxIterations_; }

        /** \brief Initial trust region epsilon for position perturbations, length units; default 0.5. */
        void setTrustRegion(double epsilon);
        /** \brief See setTrustRegion(). */
        double getTrustRegion() const { return trustRegion_; }

        /** \brief Initial trust region for quaternion components (dimensionless); default 0.05 (about
            6 deg of turn). */
        void setAttitudeTrustRegion(double epsilon);
        /** \brief See setAttitudeTrustRegion(). */
        double getAttitudeTrustRegion() const { return attitudeTrustRegion_; }

        /** \brief Adapt epsilon (true) or keep the seed's fixed epsilon (false); default true. */
        void setAdaptiveTrustRegion(bool adaptive) { adaptive_ = adaptive; }
        /** \brief See setAdaptiveTrustRegion(). */
        bool getAdaptiveTrustRegion() const { return adaptive_; }

        /** \brief Stop when every epsilon is below this fraction of its initial value; default 1e-3. */
        void setMinTrustRegion(double fraction);
        /** \brief See setMinTrustRegion(). */
        double getMinTrustRegion() const { return minTrustRegion_; }

        /** \brief Relative cost improvement per sweep below which it stops; default 1e-6. */
        void setTolerance(double tolerance);
        /** \brief See setTolerance(). */
        double getTolerance() const { return tolerance_; }

        /** \brief Wall-clock limit, s; default 120. */
        void setTimeLimit(double seconds);
        /** \brief See setTimeLimit(). */
        double getTimeLimit() const { return timeLimit_; }

        /** \brief Per-spacecraft (seed) or joint LPs; default PerSpacecraft. */
        void setDecomposition(Decomposition decomposition) override { decomposition_ = decomposition; }
        /** \brief See setDecomposition(). */
        Decomposition getDecomposition() const { return decomposition_; }
        /** \brief Joint if set so, else the seed's PerSpacecraft (whatever the size and model). */
        Decomposition decompositionFor(unsigned int,
                                       Scenario::Dynamics = Scenario::Dynamics::Zoh) const override
        {
            return decomposition_ == Decomposition::Joint ? Decomposition::Joint
                                                          : Decomposition::PerSpacecraft;
        }

        /** \brief GLPK algorithm; default Simplex (measured faster and more robust than glp_interior on
            these degenerate LPs, docs/smoothing.md). */
        void setLpMethod(LpMethod method) { method_ = method; }
        /** \brief See setLpMethod(). */
        LpMethod getLpMethod() const { return method_; }

        /** \brief Leave out constraint rows that cannot become active within the trust region; default
            true. */
        void setScreening(bool screening) { screening_ = screening; }
        /** \brief See setScreening(). */
        bool getScreening() const { return screening_; }

        /** \brief LPs solved by the last smooth() (statistics). */
        unsigned int getLpCount() const { return lpCount_; }

      protected:
        Candidate optimize(const Trajectory &initial) override;

      private:
        int maxIterations_{200};
        double trustRegion_{0.5};
        double attitudeTrustRegion_{0.05};
        bool adaptive_{true};
        double minTrustRegion_{1e-3};
        double tolerance_{1e-6};
        double timeLimit_{120.0};
        Decomposition decomposition_{Decomposition::PerSpacecraft};
        LpMethod method_{LpMethod::Simplex};
        bool screening_{true};
        unsigned int lpCount_{0};
    };
}  // namespace ompl_formation

#endif
