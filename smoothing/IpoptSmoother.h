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
        linear programs, section 2.2.2): the smoothing program (private SmoothingProgram) of the
        trajectory's dynamics model. Under ZohDynamics (seed Eq. 2.18) direct multiple shooting: states
        and inputs per point, the held-input step's defects as rows; under EulerDynamics the variables
        are r_i(k) and q_i(k) and the inputs the functions of them of Eqs. 2.22-2.25, so Eqs. 2.19-2.21
        hold by construction. Constraints: the path constraints with the safety margin at every free
        point (Eq. 2.27), the workspace, rest at both ends. The L1 cost is written exactly: every input
        component u is split as u = p - n, p, n >= 0, and the cost is dt sum (p + n) (the seed's LP form,
        Eqs. 2.32-2.34). Derivatives: exact first derivatives; second derivatives per
        SolverOptions::hessian. The NLP is solved for all spacecraft at once (Decomposition::Joint, in
        trust-region rounds if RoundOptions say so) or, as the seed did, one spacecraft at a time with
        the others held fixed, swept until a sweep stops improving the cost
        (Decomposition::PerSpacecraft, SweepOptions); Decomposition::Automatic chooses by the number of
        spacecraft (AutomaticOptions). The measurements behind every default are in docs/smoothing.md
        ("IpoptSmoother's options"). */
    class IpoptSmoother : public Smoother
    {
      public:
        /** \brief See ompl_formation::Decomposition. */
        using Decomposition = ompl_formation::Decomposition;

        /** \brief Where the Hessian of the Lagrangian comes from. */
        enum class HessianApproximation
        {
            /** Central differences (step 1e-5) of the exact first derivatives, exact where the terms are
                quadratic; error O(1e-10) relative. */
            CentralDifferences,
            /** Ipopt's limited-memory quasi-Newton approximation (L-BFGS). */
            LimitedMemory
        };

        /** \brief What every Ipopt solve of one smooth() uses. */
        struct SolverOptions
        {
            /** \brief Ipopt max_iter per NLP; default 3000. */
            int maxIterations{3000};
            /** \brief Ipopt tol (relative convergence tolerance); default 1e-8. */
            double tolerance{1e-8};
            /** \brief Ipopt acceptable_iter (a converged result after this many acceptable iterates in a
                row); default 5. */
            int acceptableIterations{5};
            /** \brief Wall-clock limit of the whole optimization (all rounds and sweeps), s; passed to
                Ipopt as max_cpu_time for what is left; default 120. */
            double timeLimit{120.0};
            /** \brief Ipopt print_level, 0 (silent) .. 12; default 0. */
            int printLevel{0};
            /** \brief The Hessian Ipopt gets; default CentralDifferences. */
            HessianApproximation hessian{HessianApproximation::CentralDifferences};
            /** \brief Ipopt limited_memory_max_history (LimitedMemory only); default 20. */
            int hessianHistory{20};
            /** \brief Ipopt mumps_pivot_order 0..7 (0 AMD, 5 METIS, ...), or -1 (default) for the
                model's: METIS for ZohDynamics, AMD for EulerDynamics. */
            int mumpsPivotOrder{-1};
            /** \brief Ipopt mumps_mem_percent (extra MUMPS workspace, %); default 20 (Ipopt's 1000). */
            int mumpsMemPercent{20};
            /** \brief Whether an NLP of the lazy rounds or the sweeps starts from the multipliers (and a
                sweep from the rows) of the last NLP over the same spacecraft; default true. */
            bool warmStarts{true};
            /** \brief Whether smooth() makes glibc keep freed memory in the heap (mallopt
                M_MMAP_THRESHOLD and M_TRIM_THRESHOLD 1 GiB, process-wide and from then on), so that
                MUMPS's workspace is not faulted in anew at every factorization; default false: a
                library does not change its host's allocator unasked (formation-plan opts in). No
                effect without glibc. */
            bool retainHeap{false};

            /** \brief \throws std::invalid_argument naming the field that is out of range. */
            void validate() const;
        };

        /** \brief Decomposition::Joint: trust-region rounds (none by default). */
        struct RoundOptions
        {
            /** \brief The trust region, length units; infinite (default): one NLP with every row. Finite:
                each round solves the NLP with every position coordinate within this of the round's start
                and every quaternion component within attitudeTrustRegion, keeping only the rows that can
                become active there (the constraints' stepBound()). PerSpacecraft: a finite value screens
                each spacecraft's NLP, in rounds of lazily added rows. */
            double trustRegion{std::numeric_limits<double>::infinity()};
            /** \brief The quaternion components' trust region (dimensionless); default 0.2 (turns up to
                4 asin(0.2) = 46 deg). */
            double attitudeTrustRegion{0.2};
            /** \brief With a finite trust region: whether each round bounds the variables by it (true,
                default: a round whose solution is off the box ends the rounds) or only chooses the rows
                with it (false: a round ends the rounds when no left-out row is violated at the points;
                otherwise those rows are added and the next round starts from its solution). */
            bool boxed{true};
            /** \brief The most rounds; default 20. */
            int maxRounds{20};

            /** \brief \throws std::invalid_argument naming the field that is out of range. */
            void validate() const;
        };

        /** \brief Decomposition::PerSpacecraft: the seed's sweeps. */
        struct SweepOptions
        {
            /** \brief The most sweeps over the spacecraft; default 50. */
            int maxSweeps{50};
            /** \brief Stop when a sweep lowers the cost by less than this fraction of it; default 1e-4. */
            double tolerance{1e-4};

            /** \brief \throws std::invalid_argument naming the field that is out of range. */
            void validate() const;
        };

        /** \brief Decomposition::Automatic: up to screeningLimit spacecraft the joint NLP with every row;
            up to the joint limit the joint NLP in rounds of lazily added rows screened with
            lazyTrustRegion; above, the seed's sweeps, with every row up to the sweep row limit and
            lazy rows above. */
        struct AutomaticOptions
        {
            /** \brief The most spacecraft smoothed jointly with every row; default 8. */
            unsigned int screeningLimit{8};
            /** \brief The most spacecraft smoothed jointly (with lazy rows); 0 (default): the model's,
                16 under EulerDynamics, 8 under ZohDynamics. */
            unsigned int jointLimit{0};
            /** \brief The most spacecraft whose sweeps keep every row; 0 (default): the model's, 16 under
                ZohDynamics, none under EulerDynamics. */
            unsigned int sweepRowLimit{0};
            /** \brief The trust region (length units) that screens the lazy rows; default 1. */
            double lazyTrustRegion{1.0};

            /** \brief The joint limit in force for the model \a dynamics. */
            unsigned int jointLimitFor(Scenario::Dynamics dynamics) const;
            /** \brief The sweep row limit in force for the model \a dynamics. */
            unsigned int sweepRowLimitFor(Scenario::Dynamics dynamics) const;
            /** \brief \throws std::invalid_argument naming the field that is out of range. */
            void validate() const;
        };

        /** \brief Smoother for the problem of \a setup. */
        explicit IpoptSmoother(const FormationSetup &setup);

        std::string getName() const override { return "ipopt"; }

        /** \brief Joint, per-spacecraft or automatic; default Automatic. */
        void setDecomposition(Decomposition decomposition) override { decomposition_ = decomposition; }
        /** \brief See setDecomposition(). */
        Decomposition getDecomposition() const { return decomposition_; }
        /** \brief The decomposition used for \a numSpacecraft spacecraft of trajectories of the dynamics
            model \a dynamics (Automatic resolved; Joint also stands for its lazy-row rounds). */
        Decomposition decompositionFor(unsigned int numSpacecraft,
                                       Scenario::Dynamics dynamics = Scenario::Dynamics::Zoh) const override;

        /** \brief Sets what every solve uses. \throws std::invalid_argument (SolverOptions::validate()). */
        void setSolverOptions(const SolverOptions &options);
        /** \brief See setSolverOptions(). */
        const SolverOptions &getSolverOptions() const { return solver_; }
        /** \brief Sets the joint NLP's rounds. \throws std::invalid_argument (RoundOptions::validate()). */
        void setRoundOptions(const RoundOptions &options);
        /** \brief See setRoundOptions(). */
        const RoundOptions &getRoundOptions() const { return rounds_; }
        /** \brief Sets the sweeps. \throws std::invalid_argument (SweepOptions::validate()). */
        void setSweepOptions(const SweepOptions &options);
        /** \brief See setSweepOptions(). */
        const SweepOptions &getSweepOptions() const { return sweeps_; }
        /** \brief Sets Automatic's choices. \throws std::invalid_argument (AutomaticOptions::validate()). */
        void setAutomaticOptions(const AutomaticOptions &options);
        /** \brief See setAutomaticOptions(). */
        const AutomaticOptions &getAutomaticOptions() const { return automatic_; }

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
        /** Rounds from \a from, at most RoundOptions::maxRounds: \a solveRound solves round number \a round
            (from 1) from the last accepted one, until its solution is \a final or it does not converge. */
        Candidate rounds(Session &session, const Trajectory &from,
                         const std::function<Candidate(const Candidate &current, int round)> &solveRound,
                         const std::function<bool(const Trajectory &solution)> &final);
        /** Trust-region rounds over \a free (RoundOptions::boxed). */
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

        Decomposition decomposition_{Decomposition::Automatic};
        SolverOptions solver_;
        RoundOptions rounds_;
        SweepOptions sweeps_;
        AutomaticOptions automatic_;
        std::vector<std::pair<std::string, std::string>> stringOptions_;
        std::vector<std::pair<std::string, int>> integerOptions_;
        std::vector<std::pair<std::string, double>> numericOptions_;
    };
}  // namespace ompl_formation

#endif
