#include "ompl_formation/spaces/FormationMotionValidator.h"

#include <ompl/base/SpaceInformation.h>

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <vector>

namespace ob = ompl::base;

namespace ompl_formation
{
    FormationMotionValidator::FormationMotionValidator(const ob::SpaceInformationPtr &si,
                                                       ConstraintModelPtr model)
        : ob::MotionValidator(si), model_(std::move(model))
    {
        // Above every floor and every safe level of the certification (see certify()).
        screeningReach_ = absoluteFloor;
        for (std::size_t c = 0; c < model_->numConstraints(); ++c)
            screeningReach_ = std::max(screeningReach_, model_->safetyGap(c) + 1e-12);
    }

    void FormationMotionValidator::setMaxChecks(unsigned long checks)
    {
        if (checks == 0)
            throw std::invalid_argument("FormationMotionValidator: at least one check per motion is needed");
        maxChecks_ = checks;
    }

    double FormationMotionValidator::certify(const ob::State *s1, const ob::State *s2, ob::State *work,
                                             double *lastGood) const
    {
        *lastGood = 0.0;
        if (model_->numConstraints() == 0)
            return 1.0;
        // Only the constraints that can come within reach of their floor or safe level on this
        // motion are stepped through; the model proves that the others stay above reach on all of
        // [0, 1], so at every point they pass both tests below.
        thread_local std::vector<std::size_t> rows;
        model_->motionConstraints(s1, s2, screeningReach_, ConstraintLimit::True, rows);
        const Eigen::Index k = static_cast<Eigen::Index>(rows.size());
        if (k == 0)
            return 1.0;
        Eigen::VectorXd rates(k), margins(k), floors(k), safe(k);
        model_->rateBoundsOf(s1, s2, rows, rates);
        for (Eigen::Index c = 0; c < k; ++c)
        {
            const double gap = model_->safetyGap(rows[static_cast<std::size_t>(c)]);
            floors[c] = std::max(absoluteFloor, gapFraction * gap);
            safe[c] = gap + 1e-12;  // true margin at which the safe one is >= 0
        }
        const ob::StateSpacePtr &space = si_->getStateSpace();
        const ob::PlannerTerminationCondition *ptc = ptc_.load();
        double t = 0.0;
        const ob::State *current = s1;
        for (unsigned long checks = 1;; ++checks)
        {
            if (checks > maxChecks_ || (checks % 256 == 0 && ptc != nullptr && (*ptc)()))
                return t;
            model_->marginsOf(current, ConstraintLimit::True, rows, margins);
            ++checkedStates_;
            double step = std::numeric_limits<double>::infinity();
            bool keepsSafe = true;
            for (Eigen::Index c = 0; c < k; ++c)
            {
                if (margins[c] < floors[c])
                    return t;
                keepsSafe = keepsSafe && margins[c] >= safe[c];
                if (rates[c] > 0.0)
                    step = std::min(step, margins[c] / rates[c]);
            }
            // The bounds are convex, so a point between valid end points is inside them: a checked
            // point that keeps every safe margin is a valid state.
            if (keepsSafe)
                *lastGood = t;
            // A step below 1e-12 of the motion means an unbounded rate (e.g. a line of sight through
            // zero distance): nothing can be certified.
            if (!(step > 1e-12))
                return t;
            t += step;
            if (t >= 1.0)
                return 1.0;
            space->interpolate(s1, s2, t, work);
            current = work;
        }
    }

    bool FormationMotionValidator::checkMotion(const ob::State *s1, const ob::State *s2) const
    {
        if (!si_->isValid(s2))
        {
            ++invalid_;
            return false;
        }
        ob::State *work = si_->allocState();
        double lastGood = 0.0;
        const bool ok = certify(s1, s2, work, &lastGood) >= 1.0;
        si_->freeState(work);
        ok ? ++valid_ : ++invalid_;
        return ok;
    }

    bool FormationMotionValidator::checkMotion(const ob::State *s1, const ob::State *s2,
                                               std::pair<ob::State *, double> &lastValid) const
    {
        ob::State *work = si_->allocState();
        double lastGood = 0.0;
        bool ok = certify(s1, s2, work, &lastGood) >= 1.0;
        si_->freeState(work);
        if (ok && !si_->isValid(s2))
            ok = false;
        if (!ok)
        {
            // lastGood is the last checked point that kept every safe margin, a valid state.
            if (lastValid.first != nullptr)
                si_->getStateSpace()->interpolate(s1, s2, lastGood, lastValid.first);
            lastValid.second = lastGood;
        }
        ok ? ++valid_ : ++invalid_;
        return ok;
    }
}  // namespace ompl_formation
