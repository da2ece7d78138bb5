#include "ompl_formation/smoothing/Smoother.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <sstream>
#include <stdexcept>

namespace ompl_formation
{
    Smoother::Smoother(const FormationSetup &setup)
        : constraints_(setup.getConstraintModel()->getConstraints()),
          lower_(setup.getScenario().lowerBound),
          upper_(setup.getScenario().upperBound),
          numSpacecraft_(setup.getFormationSpace()->getNumSpacecraft()),
          verifier_(setup),
          scenario_(setup.getScenario())
    {
    }

    void Smoother::setMarginRetries(unsigned int retries)
    {
        marginRetries_ = retries;
    }

    void Smoother::setAcceptanceTolerance(double tolerance)
    {
        if (!(tolerance >= 0.0))
            throw std::invalid_argument("Smoother: the acceptance tolerance must be >= 0");
        tolerance_ = tolerance;
    }

    SmoothingResult Smoother::smooth(const Trajectory &initial)
    {
        if (initial.numSpacecraft() != numSpacecraft_)
            throw std::invalid_argument("Smoother::smooth: the trajectory has " +
                                        std::to_string(initial.numSpacecraft()) +
                                        " spacecraft, the problem " + std::to_string(numSpacecraft_));
        if (initial.numSteps() < 2)
            throw std::invalid_argument("Smoother::smooth: at least 2 steps are needed");
        const auto begin = std::chrono::steady_clock::now();
        SmoothingResult result;
        result.cost = cost_;
        result.initialVerification = verifier_.verify(initial);
        result.costBefore = SmoothingCost::evaluate(initial, cost_);
        result.costLowerBound = SmoothingCost::lowerBound(initial, cost_);

        // Optimize; if the result violates a constraint between the points (section 2.5), tighten the
        // safety margin and solve again, up to getMarginRetries() times.
        std::optional<Candidate> candidate;
        std::optional<TrajectoryVerification> check;
        std::string failure, retries;
        const std::vector<FormationConstraintPtr> original = constraints_;
        for (unsigned int attempt = 0;; ++attempt)
        {
            try
            {
                candidate = optimize(initial);
            }
            catch (const std::exception &e)
            {
                candidate.reset();
                failure = std::string("the optimizer failed: ") + e.what();
            }
            if (!candidate)
                break;
            check = verifier_.verify(candidate->trajectory);
            // A retry is for a converged optimum that leaves the safety margin between the points; an
            // optimizer stopped by its limits would only be stopped again.
            if (check->minMarginCertified >= 0.0 || attempt >= marginRetries_ || !candidate->converged())
                break;
            Scenario tightened = scenario_;
            tightened.safetyMargin = std::min(0.5, std::max(0.01, 2.0 * scenario_.safetyMargin) *
                                                       std::pow(2.0, static_cast<double>(attempt)));
            constraints_ = tightened.buildConstraints();
            std::ostringstream note;
            note << (retries.empty() ? "" : "; ") << "certified margin " << check->minMarginCertified
                 << " between points: re-solved with safety margin " << tightened.safetyMargin;
            retries += note.str();
        }
        constraints_ = original;

        const bool initialOk = result.initialVerification.ok(tolerance_);
        bool useCandidate = false;
        if (candidate)
        {
            result.status = candidate->status;
            result.outcome = candidate->outcome;
            result.iterations = candidate->iterations;
            const double cost = SmoothingCost::evaluate(candidate->trajectory, cost_);
            const bool ok = check->ok(tolerance_);
            // A small relative slack (1e-6): a converged interior-point method ends within its
            // tolerance of a start that was already optimal.
            const bool cheaper = cost <= result.costBefore * (1.0 + 1e-6) + 1e-12;
            std::ostringstream why;
            if (ok && (cheaper || !initialOk))
                useCandidate = true;
            else if (!ok && !initialOk)
            {
                useCandidate = check->minMarginCertified >= result.initialVerification.minMarginCertified;
                why << "neither the optimized nor the initial trajectory passes verification (min margin "
                    << check->minMarginCertified << " vs " << result.initialVerification.minMarginCertified
                    << "); returned the " << (useCandidate ? "optimized" : "initial") << " one";
            }
            else if (!ok)
                why << "the optimized trajectory fails verification (certified margin "
                    << check->minMarginCertified << ", dynamics residual " << check->maxDynamicsResidual
                    << ", boundary error " << check->maxBoundaryError << "); returned the initial trajectory";
            else
                why << "the optimized trajectory costs more (" << cost << " > " << result.costBefore
                    << "); returned the initial trajectory";
            if (useCandidate && why.str().empty() && !candidate->converged())
                why << "the optimizer stopped without converging (" << candidate->status
                    << "); its last iterate passes verification and costs no more: returned it";
            result.fallback = why.str();
            if (useCandidate)
                result.setReturned(std::move(candidate->trajectory), std::move(*check), tolerance_);
        }
        else
        {
            result.status = getName() + ": exception";
            result.outcome = SmoothingOutcome::Exception;
            result.fallback = failure + "; returned the initial trajectory";
        }
        if (!useCandidate)
            result.setReturned(initial, result.initialVerification, tolerance_);
        if (!retries.empty())
            result.fallback = retries + (result.fallback.empty() ? "" : "; ") + result.fallback;
        result.smoothingTimeS =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
        return result;
    }
}  // namespace ompl_formation
