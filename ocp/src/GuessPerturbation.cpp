#include "ompl_formation/ocp/GuessPerturbation.h"

#include <cmath>
#include <stdexcept>

namespace ompl_formation
{
    namespace ocp
    {
        GuessPerturbation::GuessPerturbation(std::uint64_t seed, double positionSigma, double durationSigma)
            : rng_(seed), positionSigma_(positionSigma), durationSigma_(durationSigma)
        {
            if (!(positionSigma >= 0.0) || !std::isfinite(positionSigma) || !(durationSigma >= 0.0) ||
                !std::isfinite(durationSigma))
                throw std::invalid_argument("GuessPerturbation: sigmas must be finite and >= 0");
        }

        MultiPhaseProblem GuessPerturbation::next(const MultiPhaseProblem &problem)
        {
            MultiPhaseProblem out = problem;
            std::normal_distribution<double> normal(0.0, 1.0);
            const std::size_t count = problem.phases().size();
            Eigen::RowVectorXd carried;  // offset of the previous phase's last waypoint
            for (std::size_t k = 0; k < count; ++k)
            {
                const PhaseGuess &guess = problem.phases()[k].guess();
                Eigen::MatrixXd path = guess.path();
                const Eigen::Index points = path.rows();
                for (Eigen::Index i = 0; i < points; ++i)
                {
                    if (k + 1 == count && i + 1 == points)
                        continue;  // the problem's end stays
                    if (i == 0)
                    {
                        // The problem's start stays; a phase boundary moves with the previous phase's end.
                        if (k > 0 && carried.size() == path.cols())
                            path.row(0) += carried;
                        continue;
                    }
                    Eigen::RowVectorXd offset(path.cols());
                    for (Eigen::Index c = 0; c < path.cols(); ++c)
                        offset[c] = positionSigma_ * normal(rng_);
                    path.row(i) += offset;
                    if (i + 1 == points)
                        carried = offset;
                }
                if (points == 0)
                    carried.resize(0);
                const double duration = guess.duration() * std::exp(durationSigma_ * normal(rng_));
                if (points > 0)
                    out.phase(k).setGuess(PhaseGuess::fromPath(path, duration));
                else
                    out.phase(k).setGuess(guess.withDuration(duration));
            }
            return out;
        }
    }  // namespace ocp
}  // namespace ompl_formation
