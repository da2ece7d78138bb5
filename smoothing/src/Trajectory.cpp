#include "ompl_formation/smoothing/Trajectory.h"

#include "ompl_formation/spaces/FormationStateSpace.h"

#include <Eigen/Eigenvalues>

#include <cmath>
#include <stdexcept>
#include <string>

namespace ompl_formation
{
    Trajectory::Trajectory(unsigned int numSteps, double timeStep, std::vector<Eigen::Matrix3d> inertia,
                           DynamicsModelPtr model)
        : numSteps_(numSteps), timeStep_(timeStep), inertia_(std::move(inertia)), model_(std::move(model))
    {
        if (!model_)
            throw std::invalid_argument("Trajectory: a dynamics model is needed");
        if (numSteps_ < 1)
            throw std::invalid_argument("Trajectory: the number of steps must be at least 1");
        if (!(timeStep_ > 0.0) || !std::isfinite(timeStep_))
            throw std::invalid_argument("Trajectory: the time step must be positive and finite, got " +
                                        std::to_string(timeStep_));
        if (inertia_.empty())
            throw std::invalid_argument("Trajectory: at least one spacecraft is needed");
        for (std::size_t i = 0; i < inertia_.size(); ++i)
        {
            const Eigen::Matrix3d &j = inertia_[i];
            if (!j.allFinite() || (j - j.transpose()).norm() > 1e-9 * (1.0 + j.norm()) ||
                j.selfadjointView<Eigen::Lower>().eigenvalues().minCoeff() <= 0.0)
                throw std::invalid_argument("Trajectory: the inertia of spacecraft " + std::to_string(i) +
                                            " is not symmetric positive definite");
        }
        samples_.resize(static_cast<std::size_t>(numSteps_ + 1) * inertia_.size());
    }

    void Trajectory::rebuild()
    {
        model_->rebuild(*this);
    }

    void Trajectory::normalizeAttitudes(unsigned int i)
    {
        for (unsigned int k = 0; k <= numSteps_; ++k)
        {
            Eigen::Quaterniond &q = at(k, i).attitude;
            const double norm = q.norm();
            if (!(norm > 0.0) || !std::isfinite(norm))
                throw std::invalid_argument("Trajectory::rebuild: attitude of spacecraft " +
                                            std::to_string(i) + " at step " + std::to_string(k) +
                                            " is zero or not finite");
            q.coeffs() /= norm;
            if (k > 0 && q.coeffs().dot(at(k - 1, i).attitude.coeffs()) < 0.0)
                q.coeffs() = -q.coeffs();
        }
    }

    FormationSnapshot Trajectory::snapshot(unsigned int k) const
    {
        FormationSnapshot snap;
        snap.resize(numSpacecraft());
        for (unsigned int i = 0; i < numSpacecraft(); ++i)
            snap.set(i, at(k, i).position, at(k, i).attitude);
        return snap;
    }

    FormationSnapshot Trajectory::snapshot(unsigned int k, double s) const
    {
        if (k >= numSteps_)
            return snapshot(numSteps_);
        FormationSnapshot snap;
        snap.resize(numSpacecraft());
        for (unsigned int i = 0; i < numSpacecraft(); ++i)
        {
            Eigen::Vector3d r;
            Eigen::Quaterniond q;
            model_->between(inertia_[i], at(k, i), at(k + 1, i), timeStep_, s, r, q);
            snap.set(i, r, q);
        }
        return snap;
    }

    ompl::geometric::PathGeometric Trajectory::toPath(const ompl::base::SpaceInformationPtr &si) const
    {
        const auto *space = dynamic_cast<const FormationStateSpace *>(si->getStateSpace().get());
        if (space == nullptr || space->getNumSpacecraft() != numSpacecraft())
            throw std::invalid_argument("Trajectory::toPath: the space is not a FormationStateSpace of " +
                                        std::to_string(numSpacecraft()) + " spacecraft");
        ompl::geometric::PathGeometric path(si);
        ompl::base::State *state = si->allocState();
        for (unsigned int k = 0; k <= numSteps_; ++k)
        {
            for (unsigned int i = 0; i < numSpacecraft(); ++i)
            {
                space->setPosition(state, i, at(k, i).position);
                space->setAttitude(state, i, at(k, i).attitude);
            }
            path.append(state);
        }
        si->freeState(state);
        return path;
    }
}  // namespace ompl_formation
