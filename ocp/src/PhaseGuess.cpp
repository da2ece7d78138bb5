#include "ompl_formation/ocp/PhaseGuess.h"

#include <algorithm>
#include <stdexcept>

namespace ompl_formation
{
    namespace ocp
    {
        PhaseGuess::PhaseGuess(double duration, std::vector<double> tau, Eigen::MatrixXd z)
            : duration_(duration), tau_(std::move(tau)), z_(std::move(z))
        {
            if (!(duration > 0.0))
                throw std::invalid_argument("PhaseGuess: duration must be > 0");
            if (static_cast<Eigen::Index>(tau_.size()) != z_.rows())
                throw std::invalid_argument("PhaseGuess: one tau per row of z expected");
            if (!std::is_sorted(tau_.begin(), tau_.end()))
                throw std::invalid_argument("PhaseGuess: tau must be increasing");
        }

        PhaseGuess PhaseGuess::fromPath(const Eigen::MatrixXd &waypoints, double duration)
        {
            const Eigen::Index count = waypoints.rows(), d = waypoints.cols();
            if (count < 1)
                throw std::invalid_argument("PhaseGuess::fromPath: at least one waypoint expected");
            std::vector<double> arc(static_cast<std::size_t>(count), 0.0);
            for (Eigen::Index i = 1; i < count; ++i)
                arc[i] = arc[i - 1] + (waypoints.row(i) - waypoints.row(i - 1)).norm();
            const double length = arc.back();
            const double speed = length / duration;

            // Two samples per segment (its start and end) so velocity is piecewise constant.
            std::vector<double> tau;
            Eigen::MatrixXd z = Eigen::MatrixXd::Zero(std::max<Eigen::Index>(2 * (count - 1), 1), 3 * d);
            if (count == 1 || length <= 0.0)
            {
                z.row(0).head(d) = waypoints.row(0);
                PhaseGuess guess(duration, {0.0}, z.topRows(1));
                guess.path_ = waypoints;
                return guess;
            }
            Eigen::Index row = 0;
            for (Eigen::Index i = 0; i + 1 < count; ++i)
            {
                const double segment = arc[i + 1] - arc[i];
                if (segment <= 0.0)
                    continue;
                const Eigen::RowVectorXd direction = (waypoints.row(i + 1) - waypoints.row(i)) / segment;
                for (Eigen::Index end = 0; end < 2; ++end)
                {
                    tau.push_back((end == 0 ? arc[i] : arc[i + 1]) / length);
                    z.row(row).head(d) = waypoints.row(i + end);
                    z.row(row).segment(d, d) = speed * direction;
                    ++row;
                }
            }
            PhaseGuess guess(duration, std::move(tau), z.topRows(row));
            guess.path_ = waypoints;
            return guess;
        }

        PhaseGuess PhaseGuess::withDuration(double duration) const
        {
            PhaseGuess guess(duration, tau_, z_);
            guess.path_ = path_;
            return guess;
        }

        Eigen::VectorXd PhaseGuess::at(double tau, int size) const
        {
            if (tau_.empty())
                return Eigen::VectorXd::Zero(size);
            if (tau <= tau_.front())
                return z_.row(0).transpose();
            if (tau >= tau_.back())
                return z_.row(z_.rows() - 1).transpose();
            const auto it = std::upper_bound(tau_.begin(), tau_.end(), tau);
            const std::size_t b = static_cast<std::size_t>(it - tau_.begin()), a = b - 1;
            const double span = tau_[b] - tau_[a];
            const double s = span > 0.0 ? (tau - tau_[a]) / span : 0.0;
            return ((1.0 - s) * z_.row(static_cast<Eigen::Index>(a)) +
                    s * z_.row(static_cast<Eigen::Index>(b)))
                .transpose();
        }
    }  // namespace ocp
}  // namespace ompl_formation
