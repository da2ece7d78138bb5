#include "ompl_formation/smoothing/PathSmoothing.h"

#include "ompl_formation/smoothing/SmoothingCost.h"
#include "ompl_formation/smoothing/TimeParameterization.h"
#include "ompl_formation/smoothing/TrajectoryVerifier.h"

#include <chrono>
#include <memory>
#include <sstream>
#include <stdexcept>

namespace ompl_formation
{
    const std::string PathSmoothing::none = "none";
    const std::string PathSmoothing::automatic = "auto";

    PathSmoothing::PathSmoothing(const FormationSetup &setup, Options options,
                                 const SmootherRegistry &registry)
        : setup_(setup), options_(std::move(options)), registry_(registry)
    {
        if (options_.smoother == automatic)
            options_.smoother = setup.getScenario().dynamics == Scenario::Dynamics::Zoh &&
                                        options_.decomposition == Decomposition::Automatic &&
                                        registry_.has("scp")
                                    ? "scp"
                                    : "ipopt";
        if (options_.smoother != none && !registry_.has(options_.smoother))
        {
            std::string known;
            for (const std::string &name : registry_.names())
                known += name + ", ";
            throw std::invalid_argument("unknown smoother '" + options_.smoother + "': expected one of " +
                                        known + none + ", " + automatic);
        }
    }

    void PathSmoothing::log(const std::string &line) const
    {
        if (log_)
            log_(line);
    }

    SmoothingResult PathSmoothing::smooth(const ompl::geometric::PathGeometric &path)
    {
        TimeParameterization parameterization(setup_.getFormationSpace());
        parameterization.configure(setup_.getScenario());
        parameterization.setProfile(TimeParameterization::profileFor(options_.cost));
        dynamics_ = parameterization.getDynamics()->name();
        // Without a smoother the plan itself is the answer, flown exactly on its certified motions; a
        // smoother starts from the parameterization of the whole path instead (one rest to rest).
        const bool onPath = options_.smoother == none;
        const Trajectory initial =
            onPath ? parameterization.computeOnPath(path) : parameterization.compute(path);
        std::ostringstream what;
        what << "time-parameterized the plan"
             << (onPath ? " on its direct motions (rest at every waypoint)" : "") << ": "
             << initial.numSteps() << " steps of " << initial.timeStep() << " s, " << dynamics_
             << " dynamics";
        log(what.str());

        SmoothingResult result;
        used_.reset();
        if (onPath)
        {
            const auto start = std::chrono::steady_clock::now();
            result.cost = options_.cost;
            result.costLowerBound = SmoothingCost::lowerBound(initial, options_.cost);
            result.initialVerification = TrajectoryVerifier(setup_).verify(initial);
            result.setReturned(initial, result.initialVerification, Smoother::defaultAcceptanceTolerance);
            result.costBefore = result.costAfter;  // the plan is both the start and the answer
            result.status = none;
            result.outcome = SmoothingOutcome::NotRun;
            result.smoothingTimeS =
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        }
        else
        {
            const std::unique_ptr<Smoother> smoother =
                registry_.allocate(options_.smoother, setup_, options_.ownsProcess);
            if (options_.decomposition != Decomposition::Automatic)
                smoother->setDecomposition(options_.decomposition);
            used_ = smoother->decompositionFor(initial.numSpacecraft(), initial.model().type());
            smoother->setCostType(options_.cost);
            smoother->setThreads(options_.threads);
            smoother->setExchange(options_.exchange);
            smoother->setProgressCallback(
                [this](int iteration, double cost, double infeasibility)
                {
                    if (iteration % 10 == 0)
                    {
                        std::ostringstream s;
                        s << "  " << options_.smoother << " iteration " << iteration << ": cost " << cost
                          << ", infeasibility " << infeasibility;
                        log(s.str());
                    }
                });
            log("smoothing with " + options_.smoother + " (" +
                (options_.cost == CostType::L1 ? "L1" : "quadratic") + " cost)");
            result = smoother->smooth(initial);
            if (!result.feasible)
                fallBackToPlan(path, parameterization, result);
        }
        std::ostringstream done;
        done << options_.smoother << ": cost " << result.costBefore << " -> " << result.costAfter
             << " (lower bound " << result.costLowerBound << ") in " << result.smoothingTimeS
             << " s; min margin at 10x " << result.minMarginFine << ", max dynamics residual "
             << result.maxDynamicsResidual << ", max boundary error " << result.verification.maxBoundaryError;
        log(done.str());
        if (!result.fallback.empty())
            log("fallback: " + result.fallback);
        result_ = result;
        return result;
    }

    void PathSmoothing::fallBackToPlan(const ompl::geometric::PathGeometric &path,
                                       const TimeParameterization &parameterization,
                                       SmoothingResult &result) const
    {
        // Neither the smoother's answer nor its start passes; the plan flown on its direct motions
        // (rest at every waypoint) is certified whenever the path is, so it is the answer then.
        Trajectory plan = parameterization.computeOnPath(path);
        TrajectoryVerification check = TrajectoryVerifier(setup_).verify(plan);
        if (!check.ok(Smoother::defaultAcceptanceTolerance))
            return;
        std::ostringstream why;
        why << (result.fallback.empty() ? "" : "; ") << "the plan on its direct motions (" << plan.numSteps()
            << " steps of " << plan.timeStep() << " s) passes verification: returned it";
        result.fallback += why.str();
        result.setReturned(std::move(plan), std::move(check), Smoother::defaultAcceptanceTolerance);
    }

    void PathSmoothing::summarize(JsonWriter &json) const
    {
        json.field("smoother", options_.smoother).field("cost", costTypeName(options_.cost));
        if (used_)
            json.field("decomposition", *used_ == Decomposition::Joint ? "joint" : "spacecraft");
        else
            json.null("decomposition");
        if (dynamics_.empty())
            json.null("dynamics");
        else
            json.field("dynamics", dynamics_);
        if (!result_)
        {
            json.null("smoothing_time_s").null("cost_before").null("cost_after").null("cost_lower_bound");
            json.null("min_margin_fine")
                .null("min_margin_certified")
                .null("max_dynamics_residual")
                .null("smoother_outcome")
                .null("smoother_status");
            return;
        }
        const SmoothingResult &r = *result_;
        json.field("smoothing_time_s", r.smoothingTimeS)
            .field("cost_before", r.costBefore)
            .field("cost_after", r.costAfter)
            .field("cost_lower_bound", r.costLowerBound)
            .field("min_margin_fine", r.minMarginFine)
            .field("min_margin_certified", r.verification.minMarginCertified)
            .field("max_dynamics_residual", r.maxDynamicsResidual)
            .field("smoother_outcome", toString(r.outcome))
            .field("smoother_status", r.status)
            .field("smoother_fallback", r.fallback)
            .field("smoothing_iterations", r.iterations)
            .field("trajectory_feasible", r.feasible)
            .field("num_steps", static_cast<int>(r.trajectory.numSteps()))
            .field("time_step_s", r.trajectory.timeStep());
    }
}  // namespace ompl_formation
