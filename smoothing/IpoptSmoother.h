#ifndef OMPL_FORMATION_SMOOTHING_IPOPT_SMOOTHER_
#define OMPL_FORMATION_SMOOTHING_IPOPT_SMOOTHER_

#include "ompl_formation/smoothing/Smoother.h"

#include <functional>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace ompl_formation
{
    /** \brief The smoother as one nonlinear program solved by Ipopt (instead of the seed's sequence of
        linear programs, section 2.2.2): the variables are r_i(k) and q_i(k) of every spacecraft at
        every point; velocities, rates and inputs are the functions of them given by Eqs. 2.22-2.25,
        so the discrete dynamics (Eqs. 2.19-2.21, Eq. 2.26) hold by construction. Constraints: the path
        constraints with the safety margin at every free point (Eq. 2.27), |q_i(k)|^2 = 1, workspace
        bounds; r(0) = r(1), q(0) = q(1) (rest start) and r(K), q(K) are fixed. The L1 cost is written
        exactly, without smoothing: every input component u is split as u = p - n, p, n >= 0, and the
        cost is dt sum (p + n) (the seed's LP form, Eqs. 2.32-2.34, bounds slack a >= |u|; the split
        needs one equality row per component instead of two inequality rows, a smaller KKT system).
       Derivatives: exact first derivatives (the constraints' Quaternion gradients); second derivatives
       by central differences of those (HessianApproximation::CentralDifferences, default) or Ipopt's
       limited-memory quasi-Newton approximation (setHessianApproximation()). The NLP is solved for all
       spacecraft at once (Decomposition::Joint) or, as the seed did, one spacecraft at a time with the others
       held fixed, swept until a sweep stops improving the cost (Decomposition::PerSpacecraft); either can
       keep only the rows that can become active (trust-region screening, lazily added rows). See
       docs/smoothing.md. */
    class IpoptSmoother : public Smoother
    {
      public:
        /** \brief How the NLP is split. */
        /** \brief See ompl_formation::Decomposition. */
        using Decomposition = ompl_formation::Decomposition;

        /** \brief Smoother for the problem of \a setup. */
        explicit IpoptSmoother(const FormationSetup &setup);

        std::string getName() const override { return "ipopt"; }

        /** \brief Ipopt max_iter; default 3000. */
        void setMaxIterations(int iterations);
        /** \brief See setMaxIterations(). */
        int getMaxIterations() const { return maxIterations_; }

        /** \brief Ipopt tol (relative convergence tolerance); default 1e-8 (1e-6, Ipopt's default, stops a
         * start that is already optimal up to 2e-6 above it, e.g. four_vehicles, and the result is rejected
         * for costing more). */
        void setTolerance(double tolerance);
        /** \brief See setTolerance(). */
        double getTolerance() const { return tolerance_; }

        /** \brief Ipopt acceptable_iter: Ipopt also stops (Solved_To_Acceptable_Level, a converged result)
            after this many consecutive iterates within its acceptable tolerances (acceptable_tol 1e-6 and
            the others at Ipopt's defaults); default 5 (Ipopt's 15). On star_rotation_16 (lazy rows) Ipopt
            reaches the optimum at iteration 12 and then stalls at the smallest barrier parameter, the dual
            infeasibility wandering between 1e-8 and 1e-3 (round-off of the ill-conditioned KKT system of the
            L1 split): 47 -> 17 iterations, 5.7 -> 2.0 s, the same cost 19.782. */
        void setAcceptableIterations(int iterations);
        /** \brief See setAcceptableIterations(). */
        int getAcceptableIterations() const { return acceptableIterations_; }

        /** \brief Joint, per-spacecraft or automatic; default Automatic, which takes, by the measurements
            of docs/smoothing.md (Results): up to getScreeningLimit() spacecraft (8) the joint NLP with every
            row (the fastest there); up to getJointLimit() (16 under EulerDynamics, 8 under ZohDynamics,
            whose joint NLP on crossing_16 did not converge in 120 s where its sweeps took 95 s; the
            sweeps keep every row up to getSweepRowLimit()) the joint NLP in rounds of lazily added
            rows screened with a trust region of getLazyTrustRegion() (against the joint NLP with every
            row: the same cost and 1.25-1.8x faster on star_rotation_16 and diagonal_to_star_16, 1.3x
            slower and 0.7% costlier on crossing_16); above, the seed's per-spacecraft sweeps, each
            spacecraft's NLP in rounds of lazily added rows screened the same way (from 32 on the joint NLP
            does not finish its first iterations in the time limit: its factorization grows like N^3).
            Joint uses getTrustRegion() and getBoxedRounds() as set, PerSpacecraft getTrustRegion(). */
        void setDecomposition(Decomposition decomposition) override { decomposition_ = decomposition; }
        /** \brief See setDecomposition(). */
        Decomposition getDecomposition() const { return decomposition_; }
        /** \brief The decomposition used for \a numSpacecraft spacecraft of trajectories of the dynamics
            model \a dynamics (Automatic resolved; Joint also stands for its lazy-row rounds). */
        Decomposition decompositionFor(unsigned int numSpacecraft,
                                       Scenario::Dynamics dynamics = Scenario::Dynamics::Zoh) const override;
        /** \brief Automatic only: the most spacecraft smoothed jointly with every row; default 8. */
        void setScreeningLimit(unsigned int spacecraft) { screeningLimit_ = spacecraft; }
        /** \brief See setScreeningLimit(). */
        unsigned int getScreeningLimit() const { return screeningLimit_; }
        /** \brief Automatic only: the most spacecraft whose sweeps keep every row (above, lazy rows);
            default 0, the model's: 16 under ZohDynamics, where every row won (crossing_16 converged in
            95 s to 29.14 against 47.6 at the 120 s limit with lazy rows; diagonal_to_star_16 14.4 s
            against 10.0 s and star_rotation_16 2.9 s against 1.7 s, the same costs), none under
            EulerDynamics. */
        void setSweepRowLimit(unsigned int spacecraft) { sweepRowLimit_ = spacecraft; }
        /** \brief The sweep row limit in force for the model \a dynamics (see setSweepRowLimit()). */
        unsigned int getSweepRowLimit(Scenario::Dynamics dynamics = Scenario::Dynamics::Zoh) const
        {
            return sweepRowLimit_ > 0 ? sweepRowLimit_ : dynamics == Scenario::Dynamics::Zoh ? 16 : 0;
        }
        /** \brief Automatic only: the trust region (length units) that screens the lazy rows; default 1. */
        void setLazyTrustRegion(double length);
        /** \brief See setLazyTrustRegion(). */
        double getLazyTrustRegion() const { return lazyTrustRegion_; }
        /** \brief Automatic only: the most spacecraft smoothed jointly (with lazy rows); default 0, the
            model's: 16 under EulerDynamics, 8 under ZohDynamics (see setDecomposition()). */
        void setJointLimit(unsigned int spacecraft) { jointLimit_ = spacecraft; }
        /** \brief The joint limit in force for trajectories of the model \a dynamics (see setJointLimit()).
         */
        unsigned int getJointLimit(Scenario::Dynamics dynamics = Scenario::Dynamics::Zoh) const
        {
            return jointLimit_ > 0 ? jointLimit_ : dynamics == Scenario::Dynamics::Zoh ? 8 : 16;
        }
        /** \brief Joint only: the trust region that makes constraint screening safe, length units
            (infinite: one NLP with every constraint at every point). Each round solves the NLP with every
            position coordinate within this of the round's start and every quaternion component within
            getAttitudeTrustRegion(), keeping only the constraints that can become active in that box
            (the constraints' stepBound()); a round whose solution stays off the box is a local optimum
            of the whole problem and ends the rounds, otherwise the next round starts from it.
            PerSpacecraft: a finite trust region screens each spacecraft's NLP, in rounds of lazily added
            rows (see setBoxedRounds(false)). Default infinite (every row: measured faster up to 8
            spacecraft, docs/smoothing.md). */
        void setTrustRegion(double length);
        /** \brief See setTrustRegion(). */
        double getTrustRegion() const { return trustRegion_; }
        /** \brief Joint only: the trust region of the quaternion components (dimensionless); default 0.2
            (turns up to 4 asin(0.2) = 46 deg). */
        void setAttitudeTrustRegion(double component);
        /** \brief See setAttitudeTrustRegion(). */
        double getAttitudeTrustRegion() const { return attitudeTrustRegion_; }
        /** \brief Joint only, with a finite trust region: whether each round bounds the variables by the
            trust region (true: every left-out constraint provably stays met, a round ends the rounds when
            its solution is off the box) or only uses it to choose the rows (false: no box; a round ends
            the rounds when no left-out row is violated at the points, otherwise those rows are added and
            the next round starts from its solution, or from the round's start, which meets every row, if
            Ipopt fails from the solution); default true. */
        void setBoxedRounds(bool boxed) { boxedRounds_ = boxed; }
        /** \brief See setBoxedRounds(). */
        bool getBoxedRounds() const { return boxedRounds_; }
        /** \brief Joint only: the most trust-region rounds; default 20. */
        void setMaxRounds(int rounds);
        /** \brief See setMaxRounds(). */
        int getMaxRounds() const { return maxRounds_; }
        /** \brief PerSpacecraft only: the most sweeps over the spacecraft; default 50. */
        void setMaxSweeps(int sweeps);
        /** \brief See setMaxSweeps(). */
        int getMaxSweeps() const { return maxSweeps_; }
        /** \brief PerSpacecraft only: stop when a sweep lowers the cost by less than this fraction of
            it (relative); default 1e-4. */
        void setSweepTolerance(double tolerance);
        /** \brief See setSweepTolerance(). */
        double getSweepTolerance() const { return sweepTolerance_; }
        /** \brief Whether an NLP of the lazy rounds or the sweeps starts from the multipliers of the last
            NLP over the same spacecraft (Ipopt's warm_start_init_point; rows the last NLP lacked start at
            0), and a sweep's lazy rows from the rows the spacecraft's last sweep kept; default true
            (diagonal_to_star_16's lazy sweeps: 1387 -> 802 iterations, same cost). */
        void setWarmStarts(bool warm) { warmStarts_ = warm; }
        /** \brief See setWarmStarts(). */
        bool getWarmStarts() const { return warmStarts_; }
        /** \brief Wall-clock limit of the whole optimization (all sweeps), s; passed to Ipopt as
            max_cpu_time for what is left; default 120. */
        void setTimeLimit(double seconds);
        /** \brief See setTimeLimit(). */
        double getTimeLimit() const { return timeLimit_; }

        /** \brief Ipopt print_level (0 silent .. 12); default 0. */
        void setPrintLevel(int level);
        /** \brief See setPrintLevel(). */
        int getPrintLevel() const { return printLevel_; }

        /** \brief Where the Hessian of the Lagrangian comes from. */
        enum class HessianApproximation
        {
            /** Central differences (step 1e-5) of the exact first derivatives, exact where the terms are
                quadratic; error O(1e-10) relative. */
            CentralDifferences,
            /** Ipopt's limited-memory quasi-Newton approximation (L-BFGS). */
            LimitedMemory
        };
        /** \brief The Hessian Ipopt gets; default CentralDifferences. L-BFGS converges far more slowly
            on these ill-conditioned problems (docs/smoothing.md, measurements). */
        void setHessianApproximation(HessianApproximation hessian) { hessian_ = hessian; }
        /** \brief See setHessianApproximation(). */
        HessianApproximation getHessianApproximation() const { return hessian_; }

        /** \brief Ipopt limited_memory_max_history (quasi-Newton only); default 20. */
        void setHessianHistory(int history);
        /** \brief See setHessianHistory(). */
        int getHessianHistory() const { return history_; }

        /** \brief Ipopt mumps_pivot_order (MUMPS ordering: 0 AMD, 2 AMF, 3 SCOTCH, 4 PORD, 5 METIS, 6 QAMD,
            7 automatic), or -1 (the default) for the ordering measured best for the trajectory's
            dynamics model: METIS (5) for ZohDynamics' multiple-shooting NLP, AMD (0) for EulerDynamics'
            (docs/smoothing.md, "Where the time goes"). */
        void setMumpsPivotOrder(int order);
        /** \brief See setMumpsPivotOrder(). */
        int getMumpsPivotOrder() const { return mumpsPivotOrder_; }

        /** \brief Ipopt mumps_mem_percent, the extra MUMPS workspace in percent; default 20 (Ipopt's
            default 1000 makes MUMPS allocate and zero a huge array at every factorization: about a third of
            the time on crossing_8, 52 s -> 27 s; Ipopt enlarges it by itself if it is too small). */
        void setMumpsMemPercent(int percent);
        /** \brief See setMumpsMemPercent(). */
        int getMumpsMemPercent() const { return mumpsMemPercent_; }

        /** \brief Whether smooth() makes glibc keep freed memory in the process heap (mallopt
            M_MMAP_THRESHOLD and M_TRIM_THRESHOLD 1 GiB, process-wide and from then on); default false: a
            library does not change its host's allocator unasked (formation-plan, which owns its process,
            opts in). MUMPS
            allocates its workspace anew at every factorization; with glibc's defaults a block over 32 MiB
            is mapped at malloc and unmapped at free, so each factorization faults its whole workspace in
            again (crossing_16, joint NLP with every row: 2.6 million page faults, 17 s of 81 s in the
            kernel; kept: 34 thousand, 55 s, peak memory 123 -> 151 MB). false leaves the allocator as it
            is. No effect without glibc. */
        void setRetainHeap(bool retain) { retainHeap_ = retain; }
        /** \brief See setRetainHeap(). */
        bool getRetainHeap() const { return retainHeap_; }

        /** \brief Any other Ipopt string option, applied after the ones above (e.g. "derivative_test"
            "first-order", "output_file" "ipopt.out"); default none. An option Ipopt rejects makes
            smooth() fall back to the initial trajectory (SmoothingResult::fallback says so). Options come
            only from these setters: an ipopt.opt in the working directory is not read. */
        void setStringOption(const std::string &name, const std::string &value);
        /** \brief Any other Ipopt integer option (e.g. "file_print_level" 5); see setStringOption(). */
        void setIntegerOption(const std::string &name, int value);
        /** \brief Any other Ipopt numeric option (e.g. "point_perturbation_radius" 0); see
            setStringOption(). */
        void setNumericOption(const std::string &name, double value);

      protected:
        Candidate optimize(const Trajectory &initial) override;

      private:
        /** The Ipopt application of one optimize() call (IpoptSmoother.cpp: keeps Ipopt out of here). */
        struct Session;
        /** Rounds from \a from, at most getMaxRounds(): \a solveRound solves round number \a round
            (from 1) from the last accepted one, until its solution is \a final or it does not converge. */
        Candidate rounds(Session &session, const Trajectory &from,
                         const std::function<Candidate(const Candidate &current, int round)> &solveRound,
                         const std::function<bool(const Trajectory &solution)> &final);
        /** Trust-region rounds over \a free (boxed rounds, see setBoxedRounds()). */
        Candidate boxedRounds(Session &session, const Trajectory &initial,
                              const std::vector<unsigned int> &free);
        /** Rows kept and multipliers of the lazy rounds of one set of free spacecraft (IpoptSmoother.cpp). */
        struct LazyState;
        /** Rounds of lazily added rows over \a free, screened with the trust region \a region, starting
            from and updating \a state (the sweeps carry it from one sweep to the next). */
        Candidate lazyRounds(Session &session, const Trajectory &from, const std::vector<unsigned int> &free,
                             double region, const SmootherProgress &progress, LazyState &state);
        /** The seed's sweeps, one NLP per spacecraft; lazy rows if \a region is finite. */
        Candidate sweeps(Session &session, const Trajectory &initial, double region);

        int maxIterations_{3000};
        Decomposition decomposition_{Decomposition::Automatic};
        unsigned int screeningLimit_{8};
        unsigned int jointLimit_{0};
        unsigned int sweepRowLimit_{0};
        double lazyTrustRegion_{1.0};
        int maxSweeps_{50};
        double trustRegion_{std::numeric_limits<double>::infinity()};
        double attitudeTrustRegion_{0.2};
        int maxRounds_{20};
        bool boxedRounds_{true};
        bool warmStarts_{true};
        double sweepTolerance_{1e-4};
        double tolerance_{1e-8};
        int acceptableIterations_{5};
        double timeLimit_{120.0};
        int printLevel_{0};
        int history_{20};
        HessianApproximation hessian_{HessianApproximation::CentralDifferences};
        int mumpsPivotOrder_{-1};
        int mumpsMemPercent_{20};
        bool retainHeap_{false};
        std::vector<std::pair<std::string, std::string>> stringOptions_;
        std::vector<std::pair<std::string, int>> integerOptions_;
        std::vector<std::pair<std::string, double>> numericOptions_;
    };
}  // namespace ompl_formation

#endif
