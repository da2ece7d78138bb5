#include "ompl_formation/planners/PotentialConnector.h"

#include <cmath>

namespace ob = ompl::base;

namespace ompl_formation
{
    namespace
    {
        /** Fraction of the step bound kept as a buffer beyond the linearized constraint, against the
            constraints' curvature. */
        constexpr double bufferFraction = 0.05;
        /** Smallest relative progress of the weighted distance for a step to count as advancing. */
        constexpr double minProgress = 1e-9;
        /** How many step boxes ahead a step aims along the direction to the target. */
        constexpr double targetReach = 2.0;
        /** Margin the corrector restores violated constraints to. */
        constexpr double minMargin = 1e-6;
        /** Newton corrections of a step that left the safe set through curvature. */
        constexpr unsigned int correctorIterations = 3;
    }  // namespace

    PotentialConnector::PotentialConnector(ob::SpaceInformationPtr si, ConstraintModelPtr model)
        : LocalConnector(std::move(si), std::move(model))
    {
    }

    void PotentialConnector::solveStep(const ob::State *x, const Eigen::VectorXd &delta, double scale,
                                       Eigen::VectorXd &dx, Eigen::VectorXd &lastMultipliers)
    {
        const std::size_t n = model_->tangentDimension();
        const std::size_t k = model_->numConstraints();
        // Scaled coordinates y = W dx turn the weighted distance into a Euclidean projection.
        Eigen::VectorXd box(n), y;
        for (std::size_t c = 0; c < n; ++c)
            box[c] = scale * (model_->isRotational(c) ? angularStep_ : step_);
        Eigen::VectorXd margins(k), bounds(k);
        model_->margins(x, ConstraintLimit::Safe, margins);
        model_->stepBounds(x, box, bounds);
        for (std::size_t c = 0; c < n; ++c)
            box[c] *= weights_[c];
        halfSpaces_.clear();
        rows_.clear();
        for (std::size_t j = 0; j < k; ++j)
        {
            if (margins[j] >= bounds[j] + minMargin)
                continue;  // no step within the box can reach this constraint
            gradient_.clear();
            model_->gradient(x, j, gradient_);
            // Merge repeated indices; a_k in scaled coordinates is grad / W.
            for (const auto &e : gradient_)
                dense_[e.index] += e.value;
            PolytopeProjection::HalfSpace h;
            for (const auto &e : gradient_)
                if (dense_[e.index] != 0.0)
                {
                    h.a.push_back({e.index, dense_[e.index] / weights_[e.index]});
                    dense_[e.index] = 0.0;
                }
            // Linearized margin after the step >= buffer: a violated or touching constraint is pushed
            // to minMargin; the others keep a buffer below their margin, so that dx = 0 stays
            // feasible for them and the program is never empty because of them.
            const double buffer =
                margins[j] < minMargin
                    ? minMargin
                    : std::min(std::isfinite(bounds[j]) ? bufferFraction * bounds[j] : 0.0, 0.5 * margins[j]);
            h.b = buffer - margins[j];
            halfSpaces_.push_back(std::move(h));
            rows_.push_back(j);
        }
        // Warm start from the constraints active at the previous step.
        rowMultipliers_.resize(static_cast<Eigen::Index>(rows_.size()));
        for (std::size_t r = 0; r < rows_.size(); ++r)
            rowMultipliers_[r] = lastMultipliers[rows_[r]];
        // Aim at most targetReach step boxes ahead along delta: projecting the far target itself would
        // bind linearizations far outside where they hold (and make most of them active).
        Eigen::VectorXd aim = weights_.cwiseProduct(delta);
        double reach = 1.0;
        for (std::size_t c = 0; c < n; ++c)
            if (std::abs(aim[c]) > targetReach * box[c])
                reach = std::min(reach, targetReach * box[c] / std::abs(aim[c]));
        aim *= reach;
        projection_.project(aim, halfSpaces_, y, &rowMultipliers_);
        lastMultipliers.setZero();
        for (std::size_t r = 0; r < rows_.size(); ++r)
            lastMultipliers[rows_[r]] = rowMultipliers_[r];
        // Scale into the step box (in scaled coordinates): the segment from 0 stays feasible.
        double alpha = 1.0;
        for (std::size_t c = 0; c < n; ++c)
            if (std::abs(y[c]) > box[c])
                alpha = std::min(alpha, box[c] / std::abs(y[c]));
        dx = alpha * y.cwiseQuotient(weights_);
    }

    bool PotentialConnector::correct(ob::State *state, double scale)
    {
        const std::size_t n = model_->tangentDimension();
        const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
        Eigen::VectorXd dc(n);
        for (unsigned int iteration = 0; iteration < correctorIterations; ++iteration)
        {
            if (model_->smallestMargin(state, ConstraintLimit::Safe) >= 0.0)
                return true;
            // The smallest move (in the weighted norm) that restores the linearized margins.
            solveStep(state, zero, scale, dc, correctorMultipliers_);
            model_->retract(state, dc, state);
        }
        return model_->smallestMargin(state, ConstraintLimit::Safe) >= 0.0;
    }

    bool PotentialConnector::connect(const ob::State *from, const ob::State *target,
                                     const ob::PlannerTerminationCondition &ptc,
                                     std::vector<ob::State *> &branch)
    {
        const std::size_t n = model_->tangentDimension();
        weights_.resize(n);
        for (std::size_t c = 0; c < n; ++c)
            weights_[c] = model_->isRotational(c) ? std::max(angleWeight_, 1e-6) : 1.0;
        dense_.setZero(n);
        predictorMultipliers_.setZero(model_->numConstraints());
        correctorMultipliers_.setZero(model_->numConstraints());
        Eigen::VectorXd delta(n), dx(n), after(n);
        const ob::State *current = from;
        ob::State *candidate = si_->allocState();
        bool reached = false;
        for (unsigned int taken = 0; mayStep(taken, ptc); ++taken)
        {
            ++steps_;
            model_->localCoordinates(current, target, delta);
            const double before = weights_.cwiseProduct(delta).norm();
            bool accepted = false;
            for (double scale = 1.0; scale >= 0.25 && !accepted; scale *= 0.5)
            {
                solveStep(current, delta, scale, dx, predictorMultipliers_);
                const bool arrives = (dx - delta).lpNorm<Eigen::Infinity>() <= 1e-12 * (1.0 + delta.norm());
                if (arrives)
                    si_->copyState(candidate, target);
                else
                {
                    model_->retract(current, dx, candidate);
                    // The linearization may leave the safe set on curved boundaries: pull back.
                    correct(candidate, scale);
                }
                model_->localCoordinates(candidate, target, after);
                const double remaining = arrives ? 0.0 : weights_.cwiseProduct(after).norm();
                if (remaining > before * (1.0 - minProgress))
                    break;  // a local minimum of the distance on the constraints: cannot advance
                accepted = acceptable(current, candidate);
                reached = accepted && arrives;
            }
            if (!accepted)
                break;
            branch.push_back(candidate);
            current = candidate;
            candidate = si_->allocState();
            if (reached)
                break;
        }
        si_->freeState(candidate);
        return reached;
    }
}  // namespace ompl_formation
