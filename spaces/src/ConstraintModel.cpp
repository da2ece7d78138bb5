#include "ompl_formation/spaces/ConstraintModel.h"

#include <limits>

namespace ompl_formation
{
    bool ConstraintModel::isRotational(std::size_t) const
    {
        return false;
    }

    void ConstraintModel::stepBounds(const ompl::base::State *, const Eigen::Ref<const Eigen::VectorXd> &,
                                     Eigen::Ref<Eigen::VectorXd> out) const
    {
        out.setConstant(std::numeric_limits<double>::infinity());
    }

    void ConstraintModel::nearConstraints(const ompl::base::State *state,
                                          const Eigen::Ref<const Eigen::VectorXd> &box, double reach,
                                          ConstraintLimit limit, std::vector<NearConstraint> &out) const
    {
        out.clear();
        const std::size_t k = numConstraints();
        Eigen::VectorXd m(k), b(k);
        margins(state, limit, m);
        stepBounds(state, box, b);
        for (std::size_t j = 0; j < k; ++j)
            if (m[j] < b[j] + reach)
                out.push_back({j, m[j], b[j]});
    }

    void ConstraintModel::motionConstraints(const ompl::base::State *, const ompl::base::State *, double,
                                            ConstraintLimit, std::vector<std::size_t> &out) const
    {
        out.resize(numConstraints());
        for (std::size_t j = 0; j < out.size(); ++j)
            out[j] = j;
    }

    void ConstraintModel::marginsOf(const ompl::base::State *state, ConstraintLimit limit,
                                    const std::vector<std::size_t> &indices,
                                    Eigen::Ref<Eigen::VectorXd> out) const
    {
        Eigen::VectorXd all(numConstraints());
        margins(state, limit, all);
        for (std::size_t r = 0; r < indices.size(); ++r)
            out[static_cast<Eigen::Index>(r)] = all[static_cast<Eigen::Index>(indices[r])];
    }

    void ConstraintModel::rateBoundsOf(const ompl::base::State *from, const ompl::base::State *to,
                                       const std::vector<std::size_t> &indices,
                                       Eigen::Ref<Eigen::VectorXd> out) const
    {
        Eigen::VectorXd all(numConstraints());
        rateBounds(from, to, all);
        for (std::size_t r = 0; r < indices.size(); ++r)
            out[static_cast<Eigen::Index>(r)] = all[static_cast<Eigen::Index>(indices[r])];
    }

    void ConstraintModel::gradientsOf(const ompl::base::State *state, const std::vector<std::size_t> &indices,
                                      std::vector<GradientEntry> &entries,
                                      std::vector<std::size_t> &offsets) const
    {
        entries.clear();
        offsets.assign(1, 0);
        for (const std::size_t k : indices)
        {
            gradient(state, k, entries);
            offsets.push_back(entries.size());
        }
    }

    double ConstraintModel::smallestMargin(const ompl::base::State *state, ConstraintLimit limit,
                                           std::size_t *which) const
    {
        const std::size_t k = numConstraints();
        if (which != nullptr)
            *which = k;
        if (k == 0)
            return std::numeric_limits<double>::infinity();
        Eigen::VectorXd m(k);
        margins(state, limit, m);
        Eigen::Index arg = 0;
        const double smallest = m.minCoeff(&arg);
        if (which != nullptr)
            *which = static_cast<std::size_t>(arg);
        return smallest;
    }
}  // namespace ompl_formation
