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
                                       Eigen::VectorXd &dx, Multipliers &last,
                                       const ob::PlannerTerminationCondition &ptc)
    {
        const std::size_t n = model_->tangentDimension();
        // Scaled coordinates y = W dx turn the weighted distance into a Euclidean projection.
        Eigen::VectorXd box(n), y;
        for (std::size_t c = 0; c < n; ++c)
            box[c] = scale * (model_->isRotational(c) ? angularStep_ : step_);
        // Only the constraints a step within the box can bring below minMargin (the others stay
        // satisfied by any such step, so they cannot bind).
        model_->nearConstraints(x, box, minMargin, ConstraintLimit::Safe, near_);
        for (std::size_t c = 0; c < n; ++c)
            box[c] *= weights_[c];
        rows_.clear();
        for (const auto &e : near_)
            rows_.push_back(e.index);
        model_->gradientsOf(x, rows_, gradients_, offsets_);
        halfSpaces_.resize(rows_.size());
        for (std::size_t r = 0; r < rows_.size(); ++r)
        {
            // Merge repeated indices; a_k in scaled coordinates is grad / W.
            PolytopeProjection::HalfSpace &h = halfSpaces_[r];
            h.a.clear();
            for (std::size_t e = offsets_[r]; e < offsets_[r + 1]; ++e)
                dense_[gradients_[e].index] += gradients_[e].value;
            for (std::size_t e = offsets_[r]; e < offsets_[r + 1]; ++e)
            {
                const std::size_t c = gradients_[e].index;
                if (dense_[c] != 0.0)
                {
                    h.a.push_back({c, dense_[c] / weights_[c]});
                    dense_[c] = 0.0;
                }
            }
            // Linearized margin after the step >= buffer: a violated or touching constraint is pushed
            // to minMargin; the others keep a buffer below their margin, so that dx = 0 stays
            // feasible for them and the program is never empty because of them.
            const double margin = near_[r].margin, bound = near_[r].bound;
            const double buffer =
                margin < minMargin
                    ? minMargin
                    : std::min(std::isfinite(bound) ? bufferFraction * bound : 0.0, 0.5 * margin);
            h.b = buffer - margin;
        }
        // Warm start from the constraints active at the previous step (both row lists ascend).
        rowMultipliers_.setZero(static_cast<Eigen::Index>(rows_.size()));
        for (std::size_t r = 0, q = 0; r < rows_.size() && q < last.rows.size();)
        {
            if (last.rows[q] < rows_[r])
                ++q;
            else if (rows_[r] < last.rows[q])
                ++r;
            else
                rowMultipliers_[static_cast<Eigen::Index>(r++)] = last.values[static_cast<Eigen::Index>(q++)];
        }
        // Aim at most targetReach step boxes ahead along delta: projecting the far target itself would
        // bind linearizations far outside where they hold (and make most of them active).
        Eigen::VectorXd aim = weights_.cwiseProduct(delta);
        double reach = 1.0;
        for (std::size_t c = 0; c < n; ++c)
            if (std::abs(aim[c]) > targetReach * box[c])
                reach = std::min(reach, targetReach * box[c] / std::abs(aim[c]));
        aim *= reach;
        projection_.project(aim, halfSpaces_, y, &rowMultipliers_, &ptc);
        last.rows = rows_;
        last.values = rowMultipliers_;
        // Scale into the step box (in scaled coordinates): the segment from 0 stays feasible.
        double alpha = 1.0;
        for (std::size_t c = 0; c < n; ++c)
            if (std::abs(y[c]) > box[c])
                alpha = std::min(alpha, box[c] / std::abs(y[c]));
        dx = alpha * y.cwiseQuotient(weights_);
    }

    bool PotentialConnector::correct(ob::State *state, double scale,
                                     const ob::PlannerTerminationCondition &ptc)
    {
        const std::size_t n = model_->tangentDimension();
        const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
        Eigen::VectorXd dc(n);
        for (unsigned int iteration = 0; iteration < correctorIterations && !ptc; ++iteration)
        {
            if (model_->smallestMargin(state, ConstraintLimit::Safe) >= 0.0)
                return true;
            // The smallest move (in the weighted norm) that restores the linearized margins.
            solveStep(state, zero, scale, dc, correctorMultipliers_, ptc);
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
        predictorMultipliers_ = {};
        correctorMultipliers_ = {};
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
            for (double scale = 1.0; scale >= 0.25 && !accepted && !ptc; scale *= 0.5)
            {
                solveStep(current, delta, scale, dx, predictorMultipliers_, ptc);
                const bool arrives = (dx - delta).lpNorm<Eigen::Infinity>() <= 1e-12 * (1.0 + delta.norm());
                if (arrives)
                    si_->copyState(candidate, target);
                else
                {
                    model_->retract(current, dx, candidate);
                    // The linearization may leave the safe set on curved boundaries: pull back.
                    correct(candidate, scale, ptc);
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
