#include "ompl_formation/smoothing/IpoptSmoother.h"

#include "IpoptSession.h"
#include "IpoptSmoothingNlp.h"

#ifdef __GLIBC__
#include <malloc.h>
#endif

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <iterator>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <utility>

namespace ompl_formation
{
    namespace
    {
        /** The outcome of Ipopt's \a status. */
        SmoothingOutcome outcomeOf(Ipopt::ApplicationReturnStatus status)
        {
            switch (status)
            {
                case Ipopt::Solve_Succeeded:
                case Ipopt::Solved_To_Acceptable_Level:
                    return SmoothingOutcome::Converged;
                case Ipopt::Maximum_Iterations_Exceeded:
                    return SmoothingOutcome::IterationLimit;
                case Ipopt::Maximum_CpuTime_Exceeded:
                    return SmoothingOutcome::TimeLimit;
                default:
                    return SmoothingOutcome::Failed;
            }
        }

        /** See IpoptSmoother::SolverOptions::retainHeap: glibc keeps blocks up to 1 GiB in the heap and freed
            memory at its top, instead of mapping each large block anew. */
        void retainFreedHeap()
        {
#ifdef __GLIBC__
            constexpr int limit = 1 << 30;
            mallopt(M_MMAP_THRESHOLD, limit);
            mallopt(M_TRIM_THRESHOLD, limit);
#endif
        }

        /** \a progress with \a base added to its iteration count (none if \a progress is empty). */
        SmootherProgress offset(const SmootherProgress &progress, int base)
        {
            if (!progress)
                return nullptr;
            return [progress, base](int iteration, double cost, double infeasibility)
            { progress(base + iteration, cost, infeasibility); };
        }

        /** \throws std::invalid_argument naming \a field of \a options unless \a ok. */
        void require(bool ok, const char *options, const char *field, const char *expected)
        {
            if (!ok)
                throw std::invalid_argument(std::string("IpoptSmoother: ") + options + "::" + field +
                                            " must be " + expected);
        }
    }  // namespace

    IpoptSmoother::IpoptSmoother(const FormationSetup &setup) : Smoother(setup) {}

    void IpoptSmoother::SolverOptions::validate() const
    {
        require(maxIterations > 0, "SolverOptions", "maxIterations", "positive");
        require(tolerance > 0.0, "SolverOptions", "tolerance", "positive");
        require(acceptableIterations > 0, "SolverOptions", "acceptableIterations", "positive");
        require(timeLimit > 0.0, "SolverOptions", "timeLimit", "positive");
        require(printLevel >= 0 && printLevel <= 12, "SolverOptions", "printLevel", "in 0..12");
        require(hessianHistory > 0, "SolverOptions", "hessianHistory", "positive");
        require(mumpsPivotOrder >= -1 && mumpsPivotOrder <= 7, "SolverOptions", "mumpsPivotOrder",
                "in -1..7");
        require(mumpsMemPercent >= 0, "SolverOptions", "mumpsMemPercent", ">= 0");
    }

    void IpoptSmoother::RoundOptions::validate() const
    {
        require(trustRegion > 0.0, "RoundOptions", "trustRegion", "positive (infinity: no rounds)");
        require(attitudeTrustRegion > 0.0, "RoundOptions", "attitudeTrustRegion", "positive");
        require(maxRounds > 0, "RoundOptions", "maxRounds", "positive");
    }

    void IpoptSmoother::SweepOptions::validate() const
    {
        require(maxSweeps > 0, "SweepOptions", "maxSweeps", "positive");
        require(tolerance >= 0.0, "SweepOptions", "tolerance", ">= 0");
    }

    void IpoptSmoother::AutomaticOptions::validate() const
    {
        require(lazyTrustRegion > 0.0, "AutomaticOptions", "lazyTrustRegion", "positive");
    }

    unsigned int IpoptSmoother::AutomaticOptions::jointLimitFor(Scenario::Dynamics dynamics) const
    {
        return jointLimit > 0 ? jointLimit : dynamics == Scenario::Dynamics::Zoh ? 8 : 16;
    }

    unsigned int IpoptSmoother::AutomaticOptions::sweepRowLimitFor(Scenario::Dynamics dynamics) const
    {
        return sweepRowLimit > 0 ? sweepRowLimit : dynamics == Scenario::Dynamics::Zoh ? 16 : 0;
    }

    void IpoptSmoother::setSolverOptions(const SolverOptions &options)
    {
        options.validate();
        solver_ = options;
    }

    void IpoptSmoother::setRoundOptions(const RoundOptions &options)
    {
        options.validate();
        rounds_ = options;
    }

    void IpoptSmoother::setSweepOptions(const SweepOptions &options)
    {
        options.validate();
        sweeps_ = options;
    }

    void IpoptSmoother::setAutomaticOptions(const AutomaticOptions &options)
    {
        options.validate();
        automatic_ = options;
    }

    void IpoptSmoother::setStringOption(const std::string &name, const std::string &value)
    {
        stringOptions_.emplace_back(name, value);
    }

    void IpoptSmoother::setIntegerOption(const std::string &name, int value)
    {
        integerOptions_.emplace_back(name, value);
    }

    void IpoptSmoother::setNumericOption(const std::string &name, double value)
    {
        numericOptions_.emplace_back(name, value);
    }

    IpoptSmoother::Decomposition IpoptSmoother::decompositionFor(unsigned int numSpacecraft,
                                                                 Scenario::Dynamics dynamics) const
    {
        if (decomposition_ != Decomposition::Automatic)
            return decomposition_;
        return numSpacecraft <= automatic_.jointLimitFor(dynamics) ? Decomposition::Joint
                                                                   : Decomposition::PerSpacecraft;
    }

    /** The Ipopt application of one optimize() call, its clock, and how the NLPs it solves are built. */
    struct IpoptSmoother::Session
    {
        IpoptSession ipopt;
        std::chrono::steady_clock::time_point begin{std::chrono::steady_clock::now()};
        double timeLimit;
        const std::vector<FormationConstraintPtr> &constraints;
        Eigen::Vector3d lower, upper;
        CostType cost;
        /** setWarmStarts(): whether solve() uses the multipliers it is given. */
        bool warmStarts;
        /** Whether the last solution ended on its Scope's box. */
        bool boxActive{false};

        double elapsed() const
        {
            return std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
        }
        bool expired() const { return elapsed() >= timeLimit; }

        /** One NLP over the spacecraft of \a scope from \a from, within what is left of the time limit;
            its multipliers start from \a warm if that is given, fits (an earlier solution of an NLP over
            the same spacecraft) and warm starts are on, and end in \a duals if that is given (may be
            \a warm). If Ipopt fails, once more from \a retryFrom (default \a from) with Ipopt's own
            multiplier estimates, if that is another start or the first run was warm. */
        Candidate solve(const Trajectory &from, SmoothingProgram::Scope scope,
                        const SmootherProgress &progress, const SmoothingProgram::Duals *warm = nullptr,
                        SmoothingProgram::Duals *duals = nullptr, const Trajectory *retryFrom = nullptr)
        {
            if (!warmStarts || (warm != nullptr && warm->empty()))
                warm = nullptr;
            if (warm == nullptr && retryFrom == nullptr)
                return attempt(from, std::move(scope), progress, nullptr, duals);
            Candidate first = attempt(from, scope, progress, warm, duals);
            if (first.converged() || expired())
                return first;
            Candidate second = attempt(retryFrom != nullptr ? *retryFrom : from, std::move(scope),
                                       offset(progress, first.iterations), nullptr, duals);
            second.iterations += first.iterations;
            return second;
        }

        /** One Ipopt run of solve(). */
        Candidate attempt(const Trajectory &from, SmoothingProgram::Scope scope, SmootherProgress progress,
                          const SmoothingProgram::Duals *warm, SmoothingProgram::Duals *duals)
        {
            ipopt.set("max_cpu_time", std::max(1e-3, timeLimit - elapsed()));
            SmoothingProgram program(from, constraints, lower, upper, cost, std::move(scope));
            Ipopt::SmartPtr<IpoptSmoothingNlp> nlp = new IpoptSmoothingNlp(program, std::move(progress));
            const bool warmed = warm != nullptr && nlp->setWarmStart(*warm);
            ipopt.set("warm_start_init_point", std::string(warmed ? "yes" : "no"));
            const Ipopt::ApplicationReturnStatus status = ipopt.app().OptimizeTNLP(nlp);
            if (duals != nullptr)
                *duals = nlp->duals();
            boxActive = nlp->boxActive();
            return Candidate{nlp->solution(), "ipopt: " + IpoptSession::statusName(status), nlp->iterations(),
                             outcomeOf(status)};
        }
    };

    /** What the lazy rounds of one set of free spacecraft carry over: the rows kept (ordered) and the
        multipliers of the last solution. */
    struct IpoptSmoother::LazyState
    {
        std::vector<SmoothingProgram::PathRow> kept;
        SmoothingProgram::Duals duals;
    };

    Smoother::Candidate IpoptSmoother::optimize(const Trajectory &initial)
    {
        if (solver_.retainHeap)
            retainFreedHeap();
        Session session{IpoptSession("IpoptSmoother"),
                        std::chrono::steady_clock::now(),
                        solver_.timeLimit,
                        constraints(),
                        lowerBound(),
                        upperBound(),
                        getCostType(),
                        solver_.warmStarts};
        IpoptSession &ipopt = session.ipopt;
        ipopt.set("print_level", solver_.printLevel);
        ipopt.set(
            "hessian_approximation",
            std::string(solver_.hessian == HessianApproximation::CentralDifferences ? "exact"
                                                                                    : "limited-memory"));
        ipopt.set("limited_memory_max_history", solver_.hessianHistory);
        ipopt.set("max_iter", solver_.maxIterations);
        ipopt.set("tol", solver_.tolerance);
        ipopt.set("acceptable_iter", solver_.acceptableIterations);
        ipopt.set("mu_strategy", std::string("adaptive"));
        const bool zoh = initial.model().type() == Scenario::Dynamics::Zoh;
        ipopt.set("mumps_pivot_order", solver_.mumpsPivotOrder >= 0 ? solver_.mumpsPivotOrder : zoh ? 5 : 0);
        ipopt.set("mumps_mem_percent", solver_.mumpsMemPercent);
        for (const auto &[name, value] : stringOptions_)
            ipopt.set(name, value);
        for (const auto &[name, value] : integerOptions_)
            ipopt.set(name, value);
        for (const auto &[name, value] : numericOptions_)
            ipopt.set(name, value);
        ipopt.initialize();

        const unsigned int numSpacecraft = initial.numSpacecraft();
        std::vector<unsigned int> everyone(numSpacecraft);
        std::iota(everyone.begin(), everyone.end(), 0u);
        double region = rounds_.trustRegion;
        bool boxed = rounds_.boxed;
        // Automatic: lazy rows above the screening limit, except for sweeps up to the sweep row limit.
        const Scenario::Dynamics model = initial.model().type();
        const bool everyRowSweeps = decompositionFor(numSpacecraft, model) == Decomposition::PerSpacecraft &&
                                    numSpacecraft <= automatic_.sweepRowLimitFor(model);
        if (decomposition_ == Decomposition::Automatic && numSpacecraft > automatic_.screeningLimit &&
            !everyRowSweeps)
        {
            region = automatic_.lazyTrustRegion;
            boxed = false;
        }
        if (decompositionFor(numSpacecraft, initial.model().type()) == Decomposition::PerSpacecraft)
            return sweeps(session, initial, region);
        if (!std::isfinite(region))
            return session.solve(initial,
                                 SmoothingProgram::Scope::unscreened(everyone, initial, constraints()),
                                 getProgressCallback());
        if (boxed)
            return boxedRounds(session, initial, everyone);
        LazyState state;
        return lazyRounds(session, initial, everyone, region, getProgressCallback(), state);
    }

    Smoother::Candidate IpoptSmoother::rounds(
        Session &session, const Trajectory &from,
        const std::function<Candidate(const Candidate &current, int round)> &solveRound,
        const std::function<bool(const Trajectory &solution)> &final)
    {
        Candidate current{from, "", 0, SmoothingOutcome::IterationLimit};
        int count = 0;
        while (count < rounds_.maxRounds && !session.expired())
        {
            ++count;
            Candidate round = solveRound(current, count);
            current.iterations += round.iterations;
            current.status = round.status;
            if (!round.converged())
            {
                current.outcome = round.outcome;
                // Keep an unconverged round only if it is the first (smooth() checks it).
                if (count == 1)
                    current.trajectory = std::move(round.trajectory);
                break;
            }
            current.trajectory = std::move(round.trajectory);
            if (final(current.trajectory))
            {
                current.outcome = SmoothingOutcome::Converged;
                break;
            }
        }
        if (current.outcome == SmoothingOutcome::IterationLimit && session.expired())
            current.outcome = SmoothingOutcome::TimeLimit;
        current.status += " (" + std::to_string(count) + (count == 1 ? " round" : " rounds") + ")";
        return current;
    }

    Smoother::Candidate IpoptSmoother::boxedRounds(Session &session, const Trajectory &initial,
                                                   const std::vector<unsigned int> &free)
    {
        // Each round: the box around the last solution with the rows screened for it; a solution off
        // the box is a local optimum of the whole NLP.
        return rounds(
            session, initial,
            [&](const Candidate &current, int)
            {
                return session.solve(
                    current.trajectory,
                    SmoothingProgram::Scope::screened(current.trajectory, constraints(), free,
                                                      rounds_.trustRegion, rounds_.attitudeTrustRegion, 0.0),
                    offset(getProgressCallback(), current.iterations));
            },
            [&](const Trajectory &) { return !session.boxActive; });
    }

    Smoother::Candidate IpoptSmoother::lazyRounds(Session &session, const Trajectory &from,
                                                  const std::vector<unsigned int> &free, double region,
                                                  const SmootherProgress &progress, LazyState &state)
    {
        // Each round: the rows screened with the trust region around the last solution plus every row
        // an earlier round kept, no box; done when no row left out is violated at the points, which
        // makes the solution a KKT point of the NLP with every row.
        std::vector<SmoothingProgram::PathRow> &kept = state.kept;
        const SmoothingProgram::Scope all = SmoothingProgram::Scope::unscreened(free, from, constraints());
        return rounds(
            session, from,
            [&](const Candidate &current, int round)
            {
                SmoothingProgram::Scope scope = SmoothingProgram::Scope::screened(
                    current.trajectory, constraints(), free, region, rounds_.attitudeTrustRegion, 0.0);
                scope.positionBox = scope.quaternionBox = std::numeric_limits<double>::infinity();
                std::vector<SmoothingProgram::PathRow> merged;
                std::set_union(kept.begin(), kept.end(), scope.rows.begin(), scope.rows.end(),
                               std::back_inserter(merged));
                kept = merged;
                scope.rows = std::move(merged);
                // From round 2 on, warm from the last solution, which violates the rows just added; if
                // Ipopt does not recover from that (local infeasibility, seen in the per-spacecraft
                // NLPs), once more from the start, which meets every row. Round 1 starts there.
                return session.solve(current.trajectory, std::move(scope),
                                     offset(progress, current.iterations), &state.duals, &state.duals,
                                     round > 1 ? &from : nullptr);
            },
            [&](const Trajectory &solution)
            {
                // all.rows are ordered by step: one snapshot per step.
                FormationSnapshot snapshot;
                unsigned int step = 0;
                for (const SmoothingProgram::PathRow &row : all.rows)
                {
                    if (std::binary_search(kept.begin(), kept.end(), row))
                        continue;
                    if (row.step != step)
                        snapshot = solution.snapshot(step = row.step);
                    if (constraints()[row.constraint]->margin(snapshot, ConstraintLimit::Safe) < 0.0)
                        return false;
                }
                return true;
            });
    }

    Smoother::Candidate IpoptSmoother::sweeps(Session &session, const Trajectory &initial, double region)
    {
        // The seed's decomposition: spacecraft i moves, the others stay; a move is kept if it lowers the
        // cost and keeps i's constraints met between the points (the joint check runs in smooth()).
        const unsigned int numSpacecraft = initial.numSpacecraft(), numSteps = initial.numSteps();
        std::vector<TrajectoryVerifier> local;
        for (unsigned int i = 0; i < numSpacecraft; ++i)
        {
            std::vector<FormationConstraintPtr> involving;
            for (const unsigned int c : SmoothingProgram::involving({i}, constraints()))
                involving.push_back(constraints()[c]);
            local.emplace_back(std::move(involving), initial.snapshot(0), initial.snapshot(numSteps),
                               lowerBound(), upperBound());
            local.back().setSubSamples(getVerifier().getSubSamples());
        }
        // Per spacecraft, what its next sweep starts from: the rows it needed and its multipliers.
        std::vector<LazyState> states(numSpacecraft);
        Candidate current{initial, "", 0, SmoothingOutcome::IterationLimit};
        double cost = SmoothingCost::evaluate(initial, getCostType());
        int sweepCount = 0, solved = 0;
        bool timedOut = false;
        while (sweepCount < sweeps_.maxSweeps && !current.converged() && !timedOut)
        {
            const double before = cost;
            ++sweepCount;
            for (unsigned int i = 0; i < numSpacecraft && !timedOut; ++i)
            {
                LazyState &state = states[i];
                if (!solver_.warmStarts)
                    state.kept.clear();  // cold: no rows carried over either
                Candidate move = std::isfinite(region)
                                     ? lazyRounds(session, current.trajectory, {i}, region, nullptr, state)
                                     : session.solve(current.trajectory,
                                                     SmoothingProgram::Scope::unscreened(
                                                         {i}, current.trajectory, constraints()),
                                                     nullptr, &state.duals, &state.duals);
                current.iterations += move.iterations;
                timedOut = session.expired();
                const double moved = SmoothingCost::evaluate(move.trajectory, getCostType());
                if (moved < cost && local[i].verify(move.trajectory).minMarginCertified >= 0.0)
                {
                    current.trajectory = std::move(move.trajectory);
                    cost = moved;
                }
                else
                    state.duals = {};  // they belong to the move not taken
                if (getProgressCallback())
                    getProgressCallback()(solved, cost, 0.0);
                ++solved;
            }
            current.outcome = timedOut ? SmoothingOutcome::TimeLimit
                              : before - cost <= sweeps_.tolerance * before
                                  ? SmoothingOutcome::Converged
                                  : SmoothingOutcome::IterationLimit;
        }
        current.status = "ipopt: " + std::to_string(sweepCount) + " sweeps of " +
                         std::to_string(numSpacecraft) + " spacecraft" +
                         (std::isfinite(region) ? " (lazy rows), " : ", ") +
                         (current.converged() ? "converged"
                          : timedOut          ? "time limit"
                                              : "sweep limit");
        return current;
    }
}  // namespace ompl_formation
