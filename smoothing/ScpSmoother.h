#ifndef OMPL_FORMATION_SMOOTHING_SCP_SMOOTHER_
#define OMPL_FORMATION_SMOOTHING_SCP_SMOOTHER_

#include "ompl_formation/smoothing/Smoother.h"

namespace ompl_formation
{
    /** \brief Sequential convex programming with one convex program per spacecraft, all spacecraft
        updated at once (issue 15; the seed's SLP of section 2.2.2 generalized, decoupled as in Morgan,
        Chung & Hadaegh, JGCD 2014): its work grows about linearly in the number of spacecraft and of
        steps. For the `zoh` dynamics model only.

        One iteration, about the current trajectory (the motion of its inputs):
        - Per spacecraft, a QP (L1 cost: an LP) over its own motion, the others held: translation
          exact, rotation linearized (private ScpSubproblem), in a trust region per spacecraft.
        - Collisions: per pair and step, the half-space eta . (r_i - r_j) >= R (R the safe radius,
          eta the unit vector between the pair at its closest approach in the step) on the three
          control points of the step's parabola (r(k), r(k) + v(k) dt / 2, r(k+1)); the parabola lies
          in their hull, so every instant of the step keeps the pair R apart. The row is split at the
          pair's middle: each spacecraft keeps its own side, so any mix of moved and unmoved
          spacecraft stays collision-free and all can move at once. Where the current trajectory does
          not meet a row (a middle control point inside R), the row asks only not to get worse.
        - Pointing and other constraints: linearized at the points (safe limit, >= 0, or not worse
          where negative); a row of two spacecraft is split into two halves, each a spacecraft's own.
        - Clusters (getClusterSize() > 1): split rows have a non-cooperative fixed point (each
          spacecraft optimal with the others held and the plane at the pair's middle, so a pair cannot
          agree to share a clearance). The tightest pairs (least collision gap over the safe radius;
          the two spacecraft of a pointing row, first on odd iterations and last on even ones) are
          merged into clusters of at most getClusterSize() spacecraft, and a cluster solves one joint
          program: its own pairs get the unsplit rows eta . (P_i - P_j) >= R, its pointing rows are
          linearized in both spacecraft at once; rows to spacecraft outside it stay split. A cluster
          is kept or undone whole (its cost is the sum of its members'), since only its joint rows
          keep its own pairs apart.
        - Only rows that can become active inside the trust regions are written (screening).
        - The QPs are solved on getThreads() threads (InteriorPointQp), each spacecraft's inputs
          propagated under the held-input dynamics and steered to rest at its goal. With an exchange
          (getExchange(), issue 15's decomposition across processes) each process solves the programs
          of the spacecraft (clusters) it owns and the moves are shared once per iteration; the result
          is the same for any number of processes.
        - A spacecraft's (cluster's) move is kept if its cost fell and every constraint it takes part
          in is proven over the whole continuous motion (TrajectoryVerifier::certifiedMargins(), the workspace
          exactly); otherwise it is undone and its trust region halved. A kept move that used its
          trust region doubles it.
        It stops when an iteration undid no move and improved (or predicted to improve) the cost by
        less than getTolerance() (relative), every trust region is below getMinTrustRegion() times its initial
       value, or at the iteration or time limit (getTimeLimit(), checked before an iteration and again
        after its solves: moves that would still be certified past the limit are dropped, and the last
        accepted trajectory is returned). */
    class ScpSmoother : public Smoother
    {
      public:
        /** \brief Smoother for the problem of \a setup. */
        explicit ScpSmoother(const FormationSetup &setup);

        std::string getName() const override { return "scp"; }

        /** \brief Iteration limit; default 300. */
        void setMaxIterations(int iterations);
        /** \brief See setMaxIterations(). */
        int getMaxIterations() const { return maxIterations_; }

        /** \brief Initial position trust region per axis, length units; default 4 (translation is
            exact in the programs, so the region mainly bounds the screening and the linearized
            relative pointing; measured in docs/smoothing.md). */
        void setTrustRegion(double epsilon);
        /** \brief See setTrustRegion(). */
        double getTrustRegion() const { return trustRegion_; }

        /** \brief Initial attitude trust region per axis of the rotation vector, rad; default 0.3. */
        void setAttitudeTrustRegion(double epsilon);
        /** \brief See setAttitudeTrustRegion(). */
        double getAttitudeTrustRegion() const { return attitudeTrustRegion_; }

        /** \brief A spacecraft whose trust regions fall below this fraction of their initial values
            stops moving; default 1e-3. */
        void setMinTrustRegion(double fraction);
        /** \brief See setMinTrustRegion(). */
        double getMinTrustRegion() const { return minTrustRegion_; }

        /** \brief Convergence tolerance: it stops after an iteration that undid no move and in which
            either no spacecraft's program predicted an improvement above this fraction of the mean
            spacecraft cost or the total cost fell by less than this fraction; default 1e-4. */
        void setTolerance(double tolerance);
        /** \brief See setTolerance(). */
        double getTolerance() const { return tolerance_; }

        /** \brief Wall-clock limit, s; default 120. */
        void setTimeLimit(double seconds);
        /** \brief See setTimeLimit(). */
        double getTimeLimit() const { return timeLimit_; }

        /** \brief Most spacecraft in one cluster, one joint program for the tightest pairs (1: every
            spacecraft alone, every pair's rows split, as before clusters); default 2 (measured in
            docs/smoothing.md: larger clusters cost more time than they save fuel).
            \throws std::invalid_argument on 0. */
        void setClusterSize(unsigned int size);
        /** \brief See setClusterSize(). */
        unsigned int getClusterSize() const { return clusterSize_; }

        /** \brief Per spacecraft (the only decomposition). */
        Decomposition decompositionFor(unsigned int,
                                       Scenario::Dynamics = Scenario::Dynamics::Zoh) const override
        {
            return Decomposition::PerSpacecraft;
        }

        /** \brief Convex programs solved by the last smooth(). */
        unsigned int getQpCount() const { return qpCount_; }
        /** \brief Those of them the solver did not solve (the spacecraft then did not move). */
        unsigned int getQpFailures() const { return qpFailures_; }

      protected:
        Candidate optimize(const Trajectory &initial) override;

      private:
        int maxIterations_{300};
        double trustRegion_{4.0};
        double attitudeTrustRegion_{0.3};
        double minTrustRegion_{1e-3};
        double tolerance_{1e-4};
        double timeLimit_{120.0};
        unsigned int clusterSize_{2};
        unsigned int qpCount_{0}, qpFailures_{0};
    };
}  // namespace ompl_formation

#endif
