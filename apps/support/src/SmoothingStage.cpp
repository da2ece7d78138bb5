#include "SmoothingStage.h"

#include "ompl_formation/smoothing/IpoptSmoother.h"
#include "ompl_formation/smoothing/ScpSmoother.h"
#include "ompl_formation/smoothing/SlpSmoother.h"
#include "ompl_formation/smoothing/TimeParameterization.h"
#include "ompl_formation/smoothing/TrajectoryVerifier.h"
#include "ompl_formation/smoothing/TrajectoryWriter.h"

#include <algorithm>
#include <chrono>
#include <memory>
#include <sstream>
#include <stdexcept>

namespace ompl_formation::apps
{
    namespace
    {
        /** Dynamics residual accepted for the unsmoothed plan, as the smoothers' default acceptance. */
        constexpr double dynamicsTolerance = 1e-6;

        /** Sets \a smoother's decomposition from \a choice ("joint", "spacecraft", or "" for its default)
            and writes back into \a choice the one it uses for \a initial (its size and dynamics model). */
        void chooseDecomposition(Smoother &smoother, std::string &choice, const Trajectory &initial)
        {
            if (!choice.empty())
                smoother.setDecomposition(choice == "spacecraft" ? Decomposition::PerSpacecraft
                                                                 : Decomposition::Joint);
            choice = smoother.decompositionFor(initial.numSpacecraft(), initial.model().type()) ==
                             Decomposition::Joint
                         ? "joint"
                         : "spacecraft";
        }
    }  // namespace

    SmoothingStage::SmoothingStage(std::string smoother, const std::string &cost, std::string decomposition)
        : smoother_(std::move(smoother)), decomposition_(std::move(decomposition))
    {
        if (!decomposition_.empty() && decomposition_ != "joint" && decomposition_ != "spacecraft")
            throw std::invalid_argument("--decomposition expects joint or spacecraft, got '" +
                                        decomposition_ + "'");
        if (smoother_ != "ipopt" && smoother_ != "slp" && smoother_ != "scp" && smoother_ != "none")
            throw std::invalid_argument("--smoother expects ipopt, slp, scp or none, got '" + smoother_ +
                                        "'");
        if (cost == "l1")
            cost_ = CostType::L1;
        else if (cost == "quadratic")
            cost_ = CostType::Quadratic;
        else
            throw std::invalid_argument("--cost expects l1 or quadratic, got '" + cost + "'");
    }

    bool SmoothingStage::run(const FormationSetup &setup, const ompl::geometric::PathGeometric &path,
                             const std::string &dir, const ProgressLog &log)
    {
        TimeParameterization parameterization(setup.getFormationSpace());
        parameterization.configure(setup.getScenario());
        parameterization.setProfile(TimeParameterization::profileFor(cost_));
        dynamics_ = parameterization.getDynamics()->name();
        // Without a smoother the plan itself is the answer, flown exactly on its certified motions; a
        // smoother starts from the parameterization of the whole path instead (one rest to rest).
        const bool onPath = smoother_ == "none";
        const Trajectory initial =
            onPath ? parameterization.computeOnPath(path) : parameterization.compute(path);
        std::ostringstream what;
        what << "time-parameterized the plan"
             << (onPath ? " on its direct motions (rest at every waypoint)" : "") << ": "
             << initial.numSteps() << " steps of " << initial.timeStep() << " s, " << dynamics_
             << " dynamics";
        log(what.str());
        SmoothingResult result;
        if (smoother_ == "none")
        {
            // No optimizer: the plan itself, checked like a smoothed trajectory.
            const auto start = std::chrono::steady_clock::now();
            TrajectoryVerifier verifier(setup);
            result.trajectory = initial;
            result.cost = cost_;
            result.costBefore = result.costAfter = SmoothingCost::evaluate(initial, cost_);
            result.costLowerBound = SmoothingCost::lowerBound(initial, cost_);
            result.verification = verifier.verify(initial);
            result.initialVerification = result.verification;
            result.feasible = result.verification.ok(dynamicsTolerance);
            result.minMarginFine = result.verification.minMarginFine;
            result.maxDynamicsResidual = result.verification.maxDynamicsResidual;
            result.status = "none";
            result.outcome = SmoothingOutcome::NotRun;
            result.smoothingTimeS =
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        }
        else
        {
            std::unique_ptr<Smoother> smoother;
            if (smoother_ == "slp")
                smoother = std::make_unique<SlpSmoother>(setup);
            else if (smoother_ == "scp")
                smoother = std::make_unique<ScpSmoother>(setup);
            else
            {
                auto ipopt = std::make_unique<IpoptSmoother>(setup);
                IpoptSmoother::SolverOptions solver = ipopt->getSolverOptions();
                solver.retainHeap = true;  // the program owns its process (SolverOptions::retainHeap)
                ipopt->setSolverOptions(solver);
                smoother = std::move(ipopt);
            }
            chooseDecomposition(*smoother, decomposition_, initial);
            smoother->setCostType(cost_);
            smoother->setProgressCallback(
                [this, &log](int iteration, double cost, double infeasibility)
                {
                    if (iteration % 10 == 0)
                    {
                        std::ostringstream s;
                        s << "  " << smoother_ << " iteration " << iteration << ": cost " << cost
                          << ", infeasibility " << infeasibility;
                        log(s.str());
                    }
                });
            log("smoothing with " + smoother_ + " (" +
                std::string(cost_ == CostType::L1 ? "L1" : "quadratic") + " cost)");
            result = smoother->smooth(initial);
        }
        std::ostringstream done;
        done << smoother_ << ": cost " << result.costBefore << " -> " << result.costAfter << " (lower bound "
             << result.costLowerBound << ") in " << result.smoothingTimeS << " s; min margin at 10x "
             << result.minMarginFine << ", max dynamics residual " << result.maxDynamicsResidual
             << ", max boundary error " << result.verification.maxBoundaryError;
        log(done.str());
        if (!result.fallback.empty())
            log("fallback: " + result.fallback);
        result_ = result;
        if (!result.feasible)
        {
            log("no trajectory passed the verification; no trajectory file is written");
            return false;
        }
        TrajectoryWriter(setup).write(dir, result.trajectory, &result, smoother_);
        return true;
    }

    void SmoothingStage::summarize(JsonWriter &json) const
    {
        json.field("smoother", smoother_).field("cost", cost_ == CostType::L1 ? "l1" : "quadratic");
        if (decomposition_.empty())
            json.null("decomposition");
        else
            json.field("decomposition", decomposition_);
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
}  // namespace ompl_formation::apps
