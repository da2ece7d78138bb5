#include "ompl_formation/smoothing/SlpSmoother.h"

#include "PositiveSetting.h"
#include "ProgramLp.h"

#include <glpk.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace ompl_formation
{
    namespace
    {
        /** \a value if it is positive. \throws std::invalid_argument otherwise. */
        double positive(double value, const char *what)
        {
            return positiveSetting(value, "SlpSmoother", what);
        }

        /** The constraints (pointers) of indices \a indices. */
        std::vector<const FormationConstraint *> pointers(const std::vector<FormationConstraintPtr> &all,
                                                          const std::vector<unsigned int> &indices)
        {
            std::vector<const FormationConstraint *> out;
            for (const unsigned int c : indices)
                out.push_back(all[c].get());
            return out;
        }

        /** Turn of each spacecraft and distance moved between points k and k+1. */
        void stepMotion(const Trajectory &t, unsigned int k, std::vector<double> &translation,
                        std::vector<double> &rotation)
        {
            const unsigned int n = t.numSpacecraft();
            translation.assign(n, 0.0);
            rotation.assign(n, 0.0);
            for (unsigned int i = 0; i < n; ++i)
            {
                translation[i] = (t.at(k + 1, i).position - t.at(k, i).position).norm();
                rotation[i] = t.at(k, i).attitude.angularDistance(t.at(k + 1, i).attitude);
            }
        }

        /** Smallest margin change of a constraint between the points and sub-samples: true when every
            \a constraints' true margin stays >= 0 at \a subSamples sub-samples of every step. Steps where
            the margin at point k exceeds the constraint's stepBound for the whole step are skipped. */
        bool betweenPointsOk(const Trajectory &t, const std::vector<const FormationConstraint *> &constraints,
                             unsigned int subSamples)
        {
            std::vector<double> translation, rotation;
            for (unsigned int k = 0; k < t.numSteps(); ++k)
            {
                const FormationSnapshot snap = t.snapshot(k);
                stepMotion(t, k, translation, rotation);
                for (const FormationConstraint *c : constraints)
                {
                    const double m = c->margin(snap, ConstraintLimit::True);
                    if (m < 0.0)
                        return false;
                    if (m > c->stepBound(snap, translation, rotation))
                        continue;
                    for (unsigned int j = 1; j <= subSamples; ++j)
                        if (c->margin(t.snapshot(k, static_cast<double>(j) / subSamples),
                                      ConstraintLimit::True) < 0.0)
                            return false;
                }
            }
            return true;
        }

        /** Safe margins at the free points of \a constraints, in order. */
        std::vector<double> pointMargins(const Trajectory &t,
                                         const std::vector<const FormationConstraint *> &cs)
        {
            std::vector<double> out;
            for (unsigned int k = SmoothingProgram::firstFreeStep(t); k < t.numSteps(); ++k)
            {
                const FormationSnapshot snap = t.snapshot(k);
                for (const FormationConstraint *c : cs)
                    out.push_back(c->margin(snap, ConstraintLimit::Safe));
            }
            return out;
        }
    }  // namespace

    SlpSmoother::SlpSmoother(const FormationSetup &setup) : Smoother(setup)
    {
        glp_term_out(GLP_OFF);
    }

    void SlpSmoother::setMaxIterations(int iterations)
    {
        maxIterations_ = static_cast<int>(positive(iterations, "the iteration limit"));
    }

    void SlpSmoother::setTrustRegion(double epsilon)
    {
        trustRegion_ = positive(epsilon, "the trust region");
    }

    void SlpSmoother::setAttitudeTrustRegion(double epsilon)
    {
        attitudeTrustRegion_ = positive(epsilon, "the attitude trust region");
    }

    void SlpSmoother::setMinTrustRegion(double fraction)
    {
        minTrustRegion_ = positive(fraction, "the minimum trust region");
    }

    void SlpSmoother::setTolerance(double tolerance)
    {
        tolerance_ = positive(tolerance, "the tolerance");
    }

    void SlpSmoother::setTimeLimit(double seconds)
    {
        timeLimit_ = positive(seconds, "the time limit");
    }

    Smoother::Candidate SlpSmoother::optimize(const Trajectory &initial)
    {
        const auto begin = std::chrono::steady_clock::now();
        const unsigned int n = initial.numSpacecraft();
        const CostType cost = getCostType();
        const unsigned int subSamples = getVerifier().getSubSamples();
        lpCount_ = 0;
        Trajectory x = initial;
        const unsigned int firstFree = SmoothingProgram::firstFreeStep(x);
        if (initial.model().type() == Scenario::Dynamics::Euler)
        {
            for (unsigned int i = 0; i < n; ++i)
            {
                // Rest at the start under the Euler map: r(1) = r(0), q(1) = q(0).
                x.at(1, i).position = x.at(0, i).position;
                x.at(1, i).attitude = x.at(0, i).attitude;
            }
            x.rebuild();
        }
        if (x.numSteps() < firstFree + 1)
            return {x, "slp: nothing to optimize", 0};

        // The groups of spacecraft solved together, each with its own trust region.
        std::vector<std::vector<unsigned int>> groups;
        if (decomposition_ == Decomposition::Joint)
        {
            groups.emplace_back();
            for (unsigned int i = 0; i < n; ++i)
                groups.back().push_back(i);
        }
        else
            for (unsigned int i = 0; i < n; ++i)
                groups.push_back({i});
        std::vector<double> epsP(groups.size(), trustRegion_), epsQ(groups.size(), attitudeTrustRegion_);
        std::vector<std::vector<const FormationConstraint *>> relevant;
        for (const auto &g : groups)
            relevant.push_back(pointers(constraints(), SmoothingProgram::involving(g, constraints())));

        // Fraction of a constraint's safety gap by which a repaired point may undercut the safe margin.
        constexpr double acceptedViolation = 0.5;
        double current = SmoothingCost::evaluate(x, cost);
        const auto elapsed = [&]
        { return std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count(); };
        const auto report = [&](int iteration)
        {
            if (!getProgressCallback())
                return;
            double worst = 0.0;
            for (const auto &c : constraints())
                for (unsigned int k = firstFree; k < x.numSteps(); ++k)
                    worst = std::max(worst, -c->margin(x.snapshot(k), ConstraintLimit::Safe));
            getProgressCallback()(iteration, current, worst);
        };
        report(0);
        std::string status = "slp: iteration limit";
        SmoothingOutcome outcome = SmoothingOutcome::IterationLimit;
        int iteration = 0;
        while (iteration < maxIterations_)
        {
            if (elapsed() > timeLimit_)
            {
                status = "slp: time limit";
                outcome = SmoothingOutcome::TimeLimit;
                break;
            }
            ++iteration;
            const double sweepStart = current;
            bool rejected = false;
            for (std::size_t g = 0; g < groups.size(); ++g)
            {
                const double floor = minTrustRegion_;
                if (epsP[g] < floor * trustRegion_ && epsQ[g] < floor * attitudeTrustRegion_)
                    continue;
                SmoothingProgram::Scope scope =
                    screening_ ? SmoothingProgram::Scope::screened(x, constraints(), groups[g], epsP[g],
                                                                   epsQ[g], 0.0)
                               : SmoothingProgram::Scope::unscreened(groups[g], x, constraints());
                scope.positionBox = epsP[g];
                scope.quaternionBox = epsQ[g];
                SmoothingProgram program(x, constraints(), lowerBound(), upperBound(), cost,
                                         std::move(scope));
                ProgramLp lp(program);
                ++lpCount_;
                bool accept = false;
                double used = 0.0, ratio = 0.0;
                if (lp.solve(method_))
                {
                    const double predicted = lp.predictedDecrease();
                    if (predicted > 1e-12 * std::max(1.0, current))
                    {
                        // Smoother-Step lines 3-6: x + dx, normalized and rebuilt (Euler) or propagated
                        // and steered to rest (zoh).
                        Trajectory trial = program.trajectoryAt(lp.point().data());
                        used = program.boxUse(lp.point().data());
                        const double trialCost = SmoothingCost::evaluate(trial, cost);
                        ratio = (current - trialCost) / predicted;
                        if (trialCost < current)
                        {
                            const std::vector<double> before = pointMargins(x, relevant[g]);
                            const std::vector<double> after = pointMargins(trial, relevant[g]);
                            bool pointsOk = true;
                            // The LP makes active constraints exactly 0 to first order; the repaired
                            // point may miss by second-order terms. Accept down to -acceptedViolation
                            // of the safety gap (the true margin stays positive), never worse below.
                            const std::size_t nc = relevant[g].size();
                            for (std::size_t j = 0; j < before.size() && pointsOk; ++j)
                            {
                                const double allowed = -acceptedViolation * relevant[g][j % nc]->safetyGap();
                                pointsOk = after[j] >= std::min(before[j], allowed) - 1e-12;
                            }
                            if (pointsOk && betweenPointsOk(trial, relevant[g], subSamples))
                            {
                                accept = true;
                                x = std::move(trial);
                                current = trialCost;
                            }
                        }
                    }
                    else
                        ratio = 1.0;  // converged for this group: no change, no rejection
                    if (predicted <= 1e-12 * std::max(1.0, current))
                        continue;
                }
                if (!adaptive_)
                    continue;
                if (!accept)
                {
                    rejected = true;
                    epsP[g] *= 0.5;
                    epsQ[g] *= 0.5;
                }
                else if (ratio > 0.75 && used > 0.99)
                {
                    epsP[g] = std::min(2.0 * epsP[g], 16.0 * trustRegion_);
                    epsQ[g] = std::min(2.0 * epsQ[g], 16.0 * attitudeTrustRegion_);
                }
                else if (ratio < 0.25)
                {
                    epsP[g] *= 0.5;
                    epsQ[g] *= 0.5;
                }
            }
            report(iteration);
            bool allSmall = true;
            for (std::size_t g = 0; g < groups.size(); ++g)
                allSmall = allSmall && epsP[g] < minTrustRegion_ * trustRegion_ &&
                           epsQ[g] < minTrustRegion_ * attitudeTrustRegion_;
            if (allSmall)
            {
                status = "slp: trust region below minimum";
                outcome = SmoothingOutcome::Converged;
                break;
            }
            if (!rejected && sweepStart - current <= tolerance_ * std::abs(sweepStart))
            {
                status = "slp: converged";
                outcome = SmoothingOutcome::Converged;
                break;
            }
        }
        return {x, status, iteration, outcome};
    }
}  // namespace ompl_formation
