#ifndef OMPL_FORMATION_SMOOTHING_SMOOTHER_
#define OMPL_FORMATION_SMOOTHING_SMOOTHER_

#include "ompl_formation/smoothing/Decomposition.h"
#include "ompl_formation/smoothing/SmoothingResult.h"
#include "ompl_formation/smoothing/SpacecraftExchange.h"
#include "ompl_formation/smoothing/TrajectoryVerifier.h"
#include "ompl_formation/spaces/FormationSetup.h"

#include <functional>
#include <string>
#include <vector>

namespace ompl_formation
{
    /** \brief Called once per optimizer iteration with the iteration number, the cost of the iterate
        and its constraint violation (max norm). */
    using SmootherProgress = std::function<void(int iteration, double cost, double infeasibility)>;

    /** \brief The seed's smoother (section 2.2.2): improves the cost of a discrete trajectory while
        keeping it feasible. Subclasses optimize; this class checks what they return and never returns
        anything worse than the input: the optimizer's trajectory is kept only if it passes the
        TrajectoryVerifier (true constraints on sub-samples, dynamics, ends, bounds) and does not cost
        more than the initial one (to a relative 1e-6, the optimizer's tolerance); otherwise the initial
       trajectory is returned and the result says why (SmoothingResult::fallback). */
    class Smoother
    {
      public:
        /** \brief Smoother for the problem of \a setup (copied: the setup need not outlive it). */
        explicit Smoother(const FormationSetup &setup);
        virtual ~Smoother() = default;

        /** \brief Name for reports, e.g. "ipopt". */
        virtual std::string getName() const = 0;

        /** \brief Smooths \a initial (points k = 0..K of the problem's spacecraft; r(0), r(K), q(0),
            q(K) its ends; rest at the start is imposed by r(1) = r(0), q(1) = q(0)).
            \throws std::invalid_argument if \a initial has the wrong spacecraft count or K < 2. */
        SmoothingResult smooth(const Trajectory &initial);

        /** \brief How the problem is split over the spacecraft; each smoother's default is its own (a
            smoother that does not split ignores it). */
        virtual void setDecomposition(Decomposition) {}
        /** \brief The decomposition used for \a numSpacecraft spacecraft of trajectories of the model
            \a dynamics (Automatic resolved); Joint for a smoother that does not split. */
        virtual Decomposition decompositionFor(
            unsigned int /*numSpacecraft*/, Scenario::Dynamics /*dynamics*/ = Scenario::Dynamics::Zoh) const
        {
            return Decomposition::Joint;
        }

        /** \brief Cost minimized; default CostType::L1 (seed Eq. 2.30). */
        void setCostType(CostType cost) { cost_ = cost; }
        /** \brief See setCostType(). */
        CostType getCostType() const { return cost_; }

        /** \brief Progress callback (empty: none); default none. */
        void setProgressCallback(SmootherProgress progress) { progress_ = std::move(progress); }
        /** \brief See setProgressCallback(). */
        const SmootherProgress &getProgressCallback() const { return progress_; }

        /** \brief The default of setAcceptanceTolerance(): 1e-6 (a trajectory is the motion its inputs
            produce to integrator accuracy). */
        static constexpr double defaultAcceptanceTolerance = 1e-6;

        /** \brief Largest accepted dynamics residual, boundary error and bounds excursion; default
            defaultAcceptanceTolerance. */
        void setAcceptanceTolerance(double tolerance);
        /** \brief See setAcceptanceTolerance(). */
        double getAcceptanceTolerance() const { return tolerance_; }

        /** \brief How many times smooth() re-solves with a tightened safety margin when the optimizer
            converged to a trajectory whose certified margin between the points is negative (the seed's
            observation of section 2.5; an optimizer stopped by its iteration or time limit is not
            retried): attempt a uses the margin max(0.01, 2 s) 2^a (at most 0.5), s the scenario's;
            default 2. SmoothingResult::fallback records each retry. */
        void setMarginRetries(unsigned int retries);
        /** \brief See setMarginRetries(). */
        unsigned int getMarginRetries() const { return marginRetries_; }

        /** \brief Threads a smoother of per-spacecraft programs (ScpSmoother) solves them on; 0 (the
            default): one per core. A joint solver ignores it. */
        void setThreads(unsigned int threads) { threads_ = threads; }
        /** \brief See setThreads(). */
        unsigned int getThreads() const { return threads_; }

        /** \brief The processes a smoother of per-spacecraft programs (ScpSmoother) shares them with
            (SpacecraftExchange); default null: this process alone. A smoother that cannot share
            computes the whole result in every process, so that all of them still end with the same. */
        void setExchange(SpacecraftExchangePtr exchange) { exchange_ = std::move(exchange); }
        /** \brief See setExchange(). */
        const SpacecraftExchangePtr &getExchange() const { return exchange_; }

        /** \brief The verifier used (e.g. to change its sub-samples). */
        TrajectoryVerifier &getVerifier() { return verifier_; }

      protected:
        /** \brief What an optimizer produced. */
        struct Candidate
        {
            /** \brief Its trajectory, rebuilt (Trajectory::rebuild()). */
            Trajectory trajectory;
            /** \brief Its status text. */
            std::string status;
            /** \brief Iterations used. */
            int iterations{0};
            /** \brief How the optimizer ended; an accepted result that is not Converged is reported in
                SmoothingResult::fallback. */
            SmoothingOutcome outcome{SmoothingOutcome::Converged};

            /** \brief Whether the optimizer's convergence test passed. */
            bool converged() const { return outcome == SmoothingOutcome::Converged; }
        };

        /** \brief Runs the optimizer from \a initial (K >= 2, right spacecraft count). */
        virtual Candidate optimize(const Trajectory &initial) = 0;

        /** \brief The problem's constraints (with the tightened margin during a retry). */
        const std::vector<FormationConstraintPtr> &constraints() const { return constraints_; }
        /** \brief Workspace bounds. */
        const Eigen::Vector3d &lowerBound() const { return lower_; }
        /** \brief Workspace bounds. */
        const Eigen::Vector3d &upperBound() const { return upper_; }

      private:
        std::vector<FormationConstraintPtr> constraints_;
        Eigen::Vector3d lower_, upper_;
        unsigned int numSpacecraft_;
        TrajectoryVerifier verifier_;
        CostType cost_{CostType::L1};
        SmootherProgress progress_;
        double tolerance_{defaultAcceptanceTolerance};
        Scenario scenario_;
        unsigned int marginRetries_{2};
        unsigned int threads_{0};
        SpacecraftExchangePtr exchange_;
    };
}  // namespace ompl_formation

#endif
