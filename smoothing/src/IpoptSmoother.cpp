#include "ompl_formation/smoothing/IpoptSmoother.h"

#include "SmootherNlp.h"

#include <IpIpoptApplication.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iterator>
#include <limits>
#include <stdexcept>

namespace ompl_formation
{
    namespace
    {
        std::string statusName(Ipopt::ApplicationReturnStatus status)
        {
            switch (status)
            {
                case Ipopt::Solve_Succeeded:
                    return "Solve_Succeeded";
                case Ipopt::Solved_To_Acceptable_Level:
                    return "Solved_To_Acceptable_Level";
                case Ipopt::Infeasible_Problem_Detected:
                    return "Infeasible_Problem_Detected";
                case Ipopt::Search_Direction_Becomes_Too_Small:
                    return "Search_Direction_Becomes_Too_Small";
                case Ipopt::Diverging_Iterates:
                    return "Diverging_Iterates";
                case Ipopt::User_Requested_Stop:
                    return "User_Requested_Stop";
                case Ipopt::Feasible_Point_Found:
                    return "Feasible_Point_Found";
                case Ipopt::Maximum_Iterations_Exceeded:
                    return "Maximum_Iterations_Exceeded";
                case Ipopt::Restoration_Failed:
                    return "Restoration_Failed";
                case Ipopt::Error_In_Step_Computation:
                    return "Error_In_Step_Computation";
                case Ipopt::Maximum_CpuTime_Exceeded:
                    return "Maximum_CpuTime_Exceeded";
                case Ipopt::Not_Enough_Degrees_Of_Freedom:
                    return "Not_Enough_Degrees_Of_Freedom";
                case Ipopt::Invalid_Problem_Definition:
                    return "Invalid_Problem_Definition";
                case Ipopt::Invalid_Option:
                    return "Invalid_Option";
                case Ipopt::Invalid_Number_Detected:
                    return "Invalid_Number_Detected";
                default:
                    return "Ipopt_Error_" + std::to_string(static_cast<int>(status));
            }
        }

        void requirePositive(double value, const char *what)
        {
            if (!(value > 0.0))
                throw std::invalid_argument(std::string("IpoptSmoother: ") + what + " must be positive");
        }
    }  // namespace

    IpoptSmoother::IpoptSmoother(const FormationSetup &setup) : Smoother(setup) {}

    void IpoptSmoother::setMaxIterations(int iterations)
    {
        requirePositive(iterations, "the iteration limit");
        maxIterations_ = iterations;
    }

    void IpoptSmoother::setTolerance(double tolerance)
    {
        requirePositive(tolerance, "the tolerance");
        tolerance_ = tolerance;
    }

    void IpoptSmoother::setTimeLimit(double seconds)
    {
        requirePositive(seconds, "the time limit");
        timeLimit_ = seconds;
    }

    void IpoptSmoother::setPrintLevel(int level)
    {
        if (level < 0 || level > 12)
            throw std::invalid_argument("IpoptSmoother: the print level must be in 0..12");
        printLevel_ = level;
    }

    void IpoptSmoother::setHessianHistory(int history)
    {
        requirePositive(history, "the Hessian history");
        history_ = history;
    }

    void IpoptSmoother::setMumpsPivotOrder(int order)
    {
        if (order < 0 || order > 7)
            throw std::invalid_argument("IpoptSmoother: the MUMPS pivot order must be in 0..7");
        mumpsPivotOrder_ = order;
    }

    void IpoptSmoother::setMumpsMemPercent(int percent)
    {
        if (percent < 0)
            throw std::invalid_argument("IpoptSmoother: the MUMPS memory percentage must be >= 0");
        mumpsMemPercent_ = percent;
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

    void IpoptSmoother::setMaxSweeps(int sweeps)
    {
        requirePositive(sweeps, "the sweep limit");
        maxSweeps_ = sweeps;
    }

    void IpoptSmoother::setTrustRegion(double length)
    {
        requirePositive(length, "the trust region");
        trustRegion_ = length;
    }

    void IpoptSmoother::setAttitudeTrustRegion(double component)
    {
        requirePositive(component, "the attitude trust region");
        attitudeTrustRegion_ = component;
    }

    void IpoptSmoother::setMaxRounds(int rounds)
    {
        requirePositive(rounds, "the round limit");
        maxRounds_ = rounds;
    }

    IpoptSmoother::Decomposition IpoptSmoother::decompositionFor(unsigned int numSpacecraft) const
    {
        if (decomposition_ != Decomposition::Automatic)
            return decomposition_;
        return numSpacecraft <= jointLimit_ ? Decomposition::Joint : Decomposition::PerSpacecraft;
    }

    void IpoptSmoother::setLazyTrustRegion(double length)
    {
        requirePositive(length, "the lazy trust region");
        lazyTrustRegion_ = length;
    }

    void IpoptSmoother::setSweepTolerance(double tolerance)
    {
        if (!(tolerance >= 0.0))
            throw std::invalid_argument("IpoptSmoother: the sweep tolerance must be >= 0");
        sweepTolerance_ = tolerance;
    }

    Smoother::Candidate IpoptSmoother::optimize(const Trajectory &initial)
    {
        const auto begin = std::chrono::steady_clock::now();
        const auto elapsed = [&begin]
        { return std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count(); };
        Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
        app->Options()->SetStringValue("sb", "yes");  // no banner
        app->Options()->SetIntegerValue("print_level", printLevel_);
        app->Options()->SetStringValue("hessian_approximation", exactHessian_ ? "exact" : "limited-memory");
        app->Options()->SetIntegerValue("limited_memory_max_history", history_);
        app->Options()->SetIntegerValue("max_iter", maxIterations_);
        app->Options()->SetNumericValue("tol", tolerance_);
        app->Options()->SetStringValue("mu_strategy", "adaptive");
        app->Options()->SetIntegerValue("mumps_pivot_order", mumpsPivotOrder_);
        app->Options()->SetIntegerValue("mumps_mem_percent", mumpsMemPercent_);
        const auto require = [](bool accepted, const std::string &name)
        {
            if (!accepted)
                throw std::runtime_error("Ipopt rejected the option " + name);
        };
        for (const auto &[name, value] : stringOptions_)
            require(app->Options()->SetStringValue(name, value), name + " = " + value);
        for (const auto &[name, value] : integerOptions_)
            require(app->Options()->SetIntegerValue(name, value), name + " = " + std::to_string(value));
        for (const auto &[name, value] : numericOptions_)
            require(app->Options()->SetNumericValue(name, value), name + " = " + std::to_string(value));
        if (app->Initialize() != Ipopt::Solve_Succeeded)
            throw std::runtime_error("IpoptSmoother: Ipopt failed to initialize");

        // One NLP over the spacecraft of scope, within what is left of the time limit.
        bool boxActive = false;
        const auto solve = [&](const Trajectory &from, SmootherNlp::Scope scope, SmootherProgress progress)
        {
            app->Options()->SetNumericValue("max_cpu_time", std::max(1e-3, timeLimit_ - elapsed()));
            Ipopt::SmartPtr<SmootherNlp> nlp =
                new SmootherNlp(from, constraints(), lowerBound(), upperBound(), getCostType(),
                                std::move(progress), std::move(scope));
            const Ipopt::ApplicationReturnStatus status = app->OptimizeTNLP(nlp);
            boxActive = nlp->boxActive();
            return Candidate{nlp->solution(), "ipopt: " + statusName(status), nlp->iterations(),
                             status == Ipopt::Solve_Succeeded || status == Ipopt::Solved_To_Acceptable_Level};
        };
        const unsigned int numSpacecraft = initial.numSpacecraft(), numSteps = initial.numSteps();
        const Decomposition decomposition = decompositionFor(numSpacecraft);
        double region = trustRegion_;
        bool boxed = boxedRounds_;
        if (decomposition_ == Decomposition::Automatic && numSpacecraft > screeningLimit_)
        {
            region = lazyTrustRegion_;
            boxed = false;
        }
        if (decomposition == Decomposition::Joint && !std::isfinite(region))
            return solve(initial, SmootherNlp::Scope::whole(numSpacecraft, numSteps, constraints()),
                         getProgressCallback());
        if (decomposition == Decomposition::Joint)
        {
            // Trust-region rounds with safe screening, or rounds of lazily added rows; iterations are
            // counted across rounds.
            Candidate current{initial, "", 0, false};
            int rounds = 0;
            std::vector<SmootherNlp::PathRow> kept;  // lazy rows: every row any round kept, ordered
            while (rounds < maxRounds_ && elapsed() < timeLimit_)
            {
                ++rounds;
                const int base = current.iterations;
                SmootherProgress progress;
                if (getProgressCallback())
                    progress = [&](int iteration, double cost, double infeasibility)
                    { getProgressCallback()(base + iteration, cost, infeasibility); };
                SmootherNlp::Scope scope = SmootherNlp::Scope::screened(current.trajectory, constraints(),
                                                                        region, attitudeTrustRegion_, 0.0);
                if (!boxed)
                {
                    scope.positionBox = scope.quaternionBox = std::numeric_limits<double>::infinity();
                    std::vector<SmootherNlp::PathRow> merged;
                    std::set_union(kept.begin(), kept.end(), scope.rows.begin(), scope.rows.end(),
                                   std::back_inserter(merged));
                    kept = merged;
                    scope.rows = std::move(merged);
                }
                Candidate round = solve(current.trajectory, std::move(scope), std::move(progress));
                current.iterations += round.iterations;
                current.status = round.status;
                if (!round.converged)
                {
                    // Keep an unconverged round only if it is the first (smooth() checks it).
                    if (rounds == 1)
                        current.trajectory = std::move(round.trajectory);
                    break;
                }
                current.trajectory = std::move(round.trajectory);
                bool done = !boxActive;
                if (!boxed)
                {
                    // Done when no row left out is violated at the points: a KKT point of the whole NLP.
                    done = true;
                    for (unsigned int k = 2; k < numSteps && done; ++k)
                    {
                        const FormationSnapshot snapshot = current.trajectory.snapshot(k);
                        for (unsigned int c = 0; c < constraints().size() && done; ++c)
                            done = std::binary_search(kept.begin(), kept.end(), SmootherNlp::PathRow{k, c}) ||
                                   constraints()[c]->margin(snapshot, ConstraintLimit::Safe) >= 0.0;
                    }
                }
                if (done)
                {
                    current.converged = true;
                    break;
                }
            }
            current.status += " (" + std::to_string(rounds) + (rounds == 1 ? " round" : " rounds") + ")";
            return current;
        }

        // The seed's decomposition: spacecraft i moves, the others stay; a move is kept if it lowers the
        // cost and keeps i's constraints met between the points (the joint check runs in smooth()).
        std::vector<TrajectoryVerifier> local;
        for (unsigned int i = 0; i < numSpacecraft; ++i)
        {
            std::vector<FormationConstraintPtr> involving;
            for (const unsigned int c : SmootherNlp::involving(i, constraints()))
                involving.push_back(constraints()[c]);
            local.emplace_back(std::move(involving), initial.snapshot(0), initial.snapshot(numSteps),
                               lowerBound(), upperBound());
            local.back().setSubSamples(getVerifier().getSubSamples());
        }
        Candidate current{initial, "", 0, false};
        double cost = SmoothingCost::evaluate(initial, getCostType());
        int sweeps = 0, solved = 0;
        bool timedOut = false;
        while (sweeps < maxSweeps_ && !current.converged && !timedOut)
        {
            const double before = cost;
            ++sweeps;
            for (unsigned int i = 0; i < numSpacecraft && !timedOut; ++i)
            {
                Candidate move = solve(current.trajectory,
                                       SmootherNlp::Scope::spacecraft(i, numSteps, constraints()), nullptr);
                current.iterations += move.iterations;
                timedOut = elapsed() >= timeLimit_;
                const double moved = SmoothingCost::evaluate(move.trajectory, getCostType());
                if (moved < cost && local[i].verify(move.trajectory).minMarginFine >= 0.0)
                {
                    current.trajectory = std::move(move.trajectory);
                    cost = moved;
                }
                if (getProgressCallback())
                    getProgressCallback()(solved, cost, 0.0);
                ++solved;
            }
            current.converged = !timedOut && before - cost <= sweepTolerance_ * before;
        }
        current.status = "ipopt: " + std::to_string(sweeps) + " sweeps of " + std::to_string(numSpacecraft) +
                         " spacecraft, " +
                         (current.converged ? "converged"
                          : timedOut        ? "time limit"
                                            : "sweep limit");
        return current;
    }
}  // namespace ompl_formation
