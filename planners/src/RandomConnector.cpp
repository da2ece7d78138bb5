#include "ompl_formation/planners/RandomConnector.h"

#include <algorithm>

namespace ob = ompl::base;

namespace ompl_formation
{
    RandomConnector::RandomConnector(ob::SpaceInformationPtr si, ConstraintModelPtr model)
        : LocalConnector(std::move(si), std::move(model))
    {
    }

    bool RandomConnector::connect(const ob::State *from, const ob::State *target,
                                  const ob::PlannerTerminationCondition &ptc,
                                  std::vector<ob::State *> &branch)
    {
        if (!sampler_)
            sampler_ = si_->allocStateSampler();
        const ob::State *current = from;
        std::vector<std::pair<double, ob::State *>> trials;
        for (unsigned int taken = 0; mayStep(taken, ptc); ++taken)
        {
            ++steps_;
            const double here = si_->distance(current, target);
            if (here <= radius_ && acceptable(current, target))
            {
                ob::State *last = si_->allocState();
                si_->copyState(last, target);
                branch.push_back(last);
                return true;
            }
            for (unsigned int t = 0; t < trials_; ++t)
            {
                ob::State *s = si_->allocState();
                double d = 0.0;
                for (unsigned int redraw = 0; redraw < maxRedraws; ++redraw)
                {
                    sampler_->sampleUniformNear(s, current, radius_);
                    d = si_->distance(s, target);
                    if (d <= here)
                        break;
                }
                if (d < here && si_->isValid(s))
                    trials.emplace_back(d, s);
                else
                    si_->freeState(s);
            }
            // Best first; the first whose motion is certified becomes x_best.
            std::sort(trials.begin(), trials.end(),
                      [](const auto &a, const auto &b) { return a.first < b.first; });
            ob::State *best = nullptr;
            for (auto &trial : trials)
                if (best == nullptr && certified(current, trial.second))
                    best = std::exchange(trial.second, nullptr);
            for (auto &trial : trials)
                if (trial.second != nullptr)
                    si_->freeState(trial.second);
            trials.clear();
            if (best == nullptr)
                return false;
            branch.push_back(best);
            current = best;
        }
        return false;
    }
}  // namespace ompl_formation
