#include "ompl_formation/planners/PolytopeProjection.h"

#include <Eigen/Cholesky>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace ompl_formation
{
    void PolytopeProjection::Groups::reset(std::size_t n)
    {
        parent.resize(n);
        std::iota(parent.begin(), parent.end(), 0);
    }

    std::size_t PolytopeProjection::Groups::find(std::size_t k)
    {
        while (parent[k] != k)
            k = parent[k] = parent[parent[k]];
        return k;
    }

    void PolytopeProjection::Groups::unite(std::size_t a, std::size_t b)
    {
        a = find(a);
        b = find(b);
        if (a != b)
            parent[std::max(a, b)] = std::min(a, b);
    }

    void PolytopeProjection::Block::hessianTimes(const Eigen::VectorXd &l, Eigen::VectorXd &u,
                                                 Eigen::VectorXd &out) const
    {
        u.setZero(static_cast<Eigen::Index>(coordinates));
        for (std::size_t k = 0; k + 1 < rowStart.size(); ++k)
            if (l[static_cast<Eigen::Index>(k)] != 0.0)
                for (std::size_t e = rowStart[k]; e < rowStart[k + 1]; ++e)
                    u[static_cast<Eigen::Index>(rowEntries[e].index)] +=
                        l[static_cast<Eigen::Index>(k)] * rowEntries[e].value;
        out.resize(static_cast<Eigen::Index>(rows.size()));
        for (std::size_t k = 0; k + 1 < rowStart.size(); ++k)
        {
            double s = 0.0;
            for (std::size_t e = rowStart[k]; e < rowStart[k + 1]; ++e)
                s += rowEntries[e].value * u[static_cast<Eigen::Index>(rowEntries[e].index)];
            out[static_cast<Eigen::Index>(k)] = s;
        }
    }

    std::size_t PolytopeProjection::getStoredEntries() const
    {
        std::size_t entries = 0;
        for (const Block &b : blocks_)
            entries += b.rowEntries.size() + b.columnEntries.size();
        return entries;
    }

    void PolytopeProjection::solvePassive(const Block &block, const std::vector<bool> &passive,
                                          double regularization, Eigen::VectorXd &z)
    {
        // Group the passive rows through the coordinates they share, and accumulate each group's
        // H_PP = A_P A_P^T per coordinate (memory: the products of rows that share a coordinate).
        const std::size_t s = block.rows.size();
        groups_.reset(s);
        for (std::size_t col = 0; col < block.coordinates; ++col)
        {
            std::size_t first = s;
            for (std::size_t e = block.columnStart[col]; e < block.columnStart[col + 1]; ++e)
                if (passive[block.columnEntries[e].index])
                {
                    if (first == s)
                        first = block.columnEntries[e].index;
                    else
                        groups_.unite(first, block.columnEntries[e].index);
                }
        }
        groupOf_.assign(s, s);
        localOf_.assign(s, 0);
        groupRows_.clear();
        for (std::size_t k = 0; k < s; ++k)
            if (passive[k])
            {
                const std::size_t root = groups_.find(k);
                if (root == k)
                {
                    groupOf_[k] = groupRows_.size();
                    groupRows_.emplace_back();
                }
                else
                    groupOf_[k] = groupOf_[root];
                localOf_[k] = groupRows_[groupOf_[k]].size();
                groupRows_[groupOf_[k]].push_back(k);
            }
        triplets_.resize(groupRows_.size());
        for (std::size_t g = 0; g < groupRows_.size(); ++g)
        {
            triplets_[g].clear();
            for (std::size_t i = 0; i < groupRows_[g].size(); ++i)
                triplets_[g].emplace_back(static_cast<int>(i), static_cast<int>(i), regularization);
        }
        for (std::size_t col = 0; col < block.coordinates; ++col)
            for (std::size_t a = block.columnStart[col]; a < block.columnStart[col + 1]; ++a)
            {
                const GradientEntry &ea = block.columnEntries[a];
                if (!passive[ea.index])
                    continue;
                auto &t = triplets_[groupOf_[ea.index]];
                for (std::size_t b = block.columnStart[col]; b < block.columnStart[col + 1]; ++b)
                {
                    const GradientEntry &eb = block.columnEntries[b];
                    if (passive[eb.index])
                        t.emplace_back(static_cast<int>(localOf_[ea.index]),
                                       static_cast<int>(localOf_[eb.index]), ea.value * eb.value);
                }
            }
        z.setZero(static_cast<Eigen::Index>(s));
        for (std::size_t g = 0; g < groupRows_.size(); ++g)
        {
            const auto &members = groupRows_[g];
            const Eigen::Index size = static_cast<Eigen::Index>(members.size());
            Eigen::VectorXd cs(size), zg;
            for (Eigen::Index i = 0; i < size; ++i)
                cs[i] = -block.c[static_cast<Eigen::Index>(members[static_cast<std::size_t>(i)])];
            bool solved = false;
            if (size > static_cast<Eigen::Index>(denseLimit_))
            {
                Eigen::SparseMatrix<double> hs(size, size);
                hs.setFromTriplets(triplets_[g].begin(), triplets_[g].end());
                Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(hs);
                if (ldlt.info() == Eigen::Success)
                {
                    zg = ldlt.solve(cs);
                    solved = ldlt.info() == Eigen::Success && zg.allFinite();
                }
            }
            if (!solved)
            {
                Eigen::MatrixXd hs = Eigen::MatrixXd::Zero(size, size);
                for (const auto &t : triplets_[g])
                    hs(t.row(), t.col()) += t.value();
                zg = hs.ldlt().solve(cs);
            }
            for (Eigen::Index i = 0; i < size; ++i)
                z[static_cast<Eigen::Index>(members[static_cast<std::size_t>(i)])] = zg[i];
        }
    }

    unsigned int PolytopeProjection::solveBlock(const Block &block, double regularization, double scale,
                                                Eigen::VectorXd &lambda,
                                                const ompl::base::PlannerTerminationCondition *ptc)
    {
        const std::size_t m = block.rows.size();
        const bool batch = m > denseLimit_;
        std::vector<bool> passive(m, false);
        for (std::size_t k = 0; k < m; ++k)
            passive[k] = lambda[static_cast<Eigen::Index>(k)] > 0.0;
        bool warm = lambda.maxCoeff() > 0.0;
        unsigned int changes = 0;
        const unsigned int maxChanges = 10 * static_cast<unsigned int>(m) + 10;
        Eigen::VectorXd z, hl, u, w;
        std::vector<std::size_t> entering;
        std::vector<bool> blocked;
        const auto objective = [&](const Eigen::VectorXd &l)
        {
            block.hessianTimes(l, u, hl);
            return 0.5 * l.dot(hl) + block.c.dot(l) + 0.5 * regularization * l.squaredNorm();
        };
        // The inner loop of Lawson and Hanson: the unconstrained minimizer z on the passive set, or
        // the step toward it until the first multiplier reaches zero, which is then released. With
        // \a fresh (constraints just entered, multipliers at zero), those whose component of z is
        // not positive leave again before any step: they could not move.
        const auto settle = [&](bool fresh)
        {
            while (true)
            {
                if (std::none_of(passive.begin(), passive.end(), [](bool v) { return v; }))
                    return;
                solvePassive(block, passive, regularization, z);
                if (fresh)
                {
                    bool dropped = false;
                    for (const std::size_t k : entering)
                        if (passive[k] && z[static_cast<Eigen::Index>(k)] <= 0.0 &&
                            lambda[static_cast<Eigen::Index>(k)] == 0.0)
                        {
                            passive[k] = false;
                            dropped = true;
                        }
                    if (dropped)
                    {
                        if (++changes >= maxChanges)
                            return;
                        continue;  // again while some still cannot move
                    }
                    fresh = false;
                }
                double alpha = std::numeric_limits<double>::infinity();
                bool positive = true;
                for (std::size_t k = 0; k < m; ++k)
                    if (passive[k] && z[static_cast<Eigen::Index>(k)] <= 0.0)
                    {
                        positive = false;
                        const double l = lambda[static_cast<Eigen::Index>(k)];
                        alpha = std::min(alpha, l / (l - z[static_cast<Eigen::Index>(k)]));
                    }
                if (positive)
                {
                    for (std::size_t k = 0; k < m; ++k)
                        if (passive[k])
                            lambda[static_cast<Eigen::Index>(k)] = z[static_cast<Eigen::Index>(k)];
                    return;
                }
                for (std::size_t k = 0; k < m; ++k)
                {
                    if (!passive[k])
                        continue;
                    double &l = lambda[static_cast<Eigen::Index>(k)];
                    const double zk = z[static_cast<Eigen::Index>(k)];
                    l += alpha * (zk - l);
                    if (l <= 1e-300 || (zk <= 0.0 && l <= 1e-15 * scale))
                    {
                        l = 0.0;
                        passive[k] = false;
                    }
                }
                if (++changes >= maxChanges)
                    return;
            }
        };
        while (changes < maxChanges)
        {
            if (ptc != nullptr && (*ptc)())
                break;
            if (!warm)
            {
                // The gradient among the multipliers held at zero: the most negative enters.
                block.hessianTimes(lambda, u, hl);
                w = -(hl + block.c + regularization * lambda);
                std::size_t enter = m;
                double best = tolerance_ * scale;
                entering.clear();
                for (std::size_t k = 0; k < m; ++k)
                    if (!passive[k] && w[static_cast<Eigen::Index>(k)] > tolerance_ * scale)
                    {
                        entering.push_back(k);
                        if (w[static_cast<Eigen::Index>(k)] > best)
                        {
                            best = w[static_cast<Eigen::Index>(k)];
                            enter = k;
                        }
                    }
                if (enter == m)
                    break;
                if (batch && entering.size() > 1)
                {
                    // A crowd: many violated constraints at once, kept only if the dual objective
                    // drops; most violated first, none sharing a coordinate with one taken (rows of
                    // different spacecraft cannot be dependent among themselves).
                    std::sort(
                        entering.begin(), entering.end(),
                        [&](std::size_t a, std::size_t b)
                        {
                            return w[static_cast<Eigen::Index>(a)] > w[static_cast<Eigen::Index>(b)] ||
                                   (w[static_cast<Eigen::Index>(a)] == w[static_cast<Eigen::Index>(b)] &&
                                    a < b);
                        });
                    blocked.assign(block.coordinates, false);
                    std::size_t taken = 0;
                    for (const std::size_t k : entering)
                    {
                        bool free = true;
                        for (std::size_t e = block.rowStart[k]; e < block.rowStart[k + 1] && free; ++e)
                            free = !blocked[block.rowEntries[e].index];
                        if (!free)
                            continue;
                        entering[taken++] = k;
                        for (std::size_t e = block.rowStart[k]; e < block.rowStart[k + 1]; ++e)
                            blocked[block.rowEntries[e].index] = true;
                    }
                    entering.resize(taken);
                    const Eigen::VectorXd before = lambda;
                    const std::vector<bool> passiveBefore = passive;
                    const double f0 = objective(lambda);
                    for (const std::size_t k : entering)
                        passive[k] = true;
                    changes += static_cast<unsigned int>(entering.size());
                    settle(true);
                    if (objective(lambda) < f0 - 1e-15 * (1.0 + std::abs(f0)))
                        continue;
                    lambda = before;
                    passive = passiveBefore;
                }
                passive[enter] = true;
                ++changes;
            }
            warm = false;
            settle(false);
        }
        return changes;
    }

    unsigned int PolytopeProjection::project(const Eigen::VectorXd &p,
                                             const std::vector<HalfSpace> &halfSpaces, Eigen::VectorXd &y,
                                             Eigen::VectorXd *multipliers,
                                             const ompl::base::PlannerTerminationCondition *ptc)
    {
        const Eigen::Index n = p.size();
        const std::size_t m = halfSpaces.size();
        y = p;
        blockCount_ = largestBlock_ = 0;
        if (m == 0)
            return 0;
        // Rows that share a coordinate are in one block; A A^T is zero between blocks.
        std::vector<std::size_t> firstRow(static_cast<std::size_t>(n), m);
        groups_.reset(m);
        Eigen::VectorXd c(static_cast<Eigen::Index>(m));
        double maxDiagonal = 0.0;
        for (std::size_t k = 0; k < m; ++k)
        {
            double ap = 0.0, norm2 = 0.0;
            for (const auto &e : halfSpaces[k].a)
            {
                ap += e.value * p[static_cast<Eigen::Index>(e.index)];
                norm2 += e.value * e.value;
                if (firstRow[e.index] == m)
                    firstRow[e.index] = k;
                else
                    groups_.unite(firstRow[e.index], k);
            }
            c[static_cast<Eigen::Index>(k)] = ap - halfSpaces[k].b;
            maxDiagonal = std::max(maxDiagonal, norm2);
        }
        // The diagonal of A A^T, for the regularization of redundant rows.
        const double regularization = 1e-14 * (1.0 + maxDiagonal);
        const double scale = 1.0 + c.cwiseAbs().maxCoeff();
        std::vector<std::size_t> blockOf(m), localRow(m);
        blocks_.clear();
        for (std::size_t k = 0; k < m; ++k)
        {
            const std::size_t root = groups_.find(k);
            if (root == k)
            {
                blockOf[k] = blocks_.size();
                blocks_.emplace_back();
            }
            else
                blockOf[k] = blockOf[root];
            Block &b = blocks_[blockOf[k]];
            localRow[k] = b.rows.size();
            b.rows.push_back(static_cast<Eigen::Index>(k));
        }
        // Each block's rows (CSR) and columns (CSC) in local coordinates.
        constexpr std::size_t unassigned = std::numeric_limits<std::size_t>::max();
        std::vector<std::size_t> localCoordinate(static_cast<std::size_t>(n), unassigned);
        for (Block &b : blocks_)
        {
            b.rowStart.assign(1, 0);
            b.coordinates = 0;
            for (const Eigen::Index k : b.rows)
            {
                for (const auto &e : halfSpaces[static_cast<std::size_t>(k)].a)
                {
                    if (localCoordinate[e.index] == unassigned)
                        localCoordinate[e.index] = b.coordinates++;
                    b.rowEntries.push_back({localCoordinate[e.index], e.value});
                }
                b.rowStart.push_back(b.rowEntries.size());
            }
            b.columnStart.assign(b.coordinates + 1, 0);
            for (const auto &e : b.rowEntries)
                ++b.columnStart[e.index + 1];
            for (std::size_t col = 0; col < b.coordinates; ++col)
                b.columnStart[col + 1] += b.columnStart[col];
            b.columnEntries.resize(b.rowEntries.size());
            std::vector<std::size_t> fill(b.columnStart.begin(), b.columnStart.end() - 1);
            for (std::size_t r = 0; r + 1 < b.rowStart.size(); ++r)
                for (std::size_t e = b.rowStart[r]; e < b.rowStart[r + 1]; ++e)
                    b.columnEntries[fill[b.rowEntries[e].index]++] = {r, b.rowEntries[e].value};
            b.c.resize(static_cast<Eigen::Index>(b.rows.size()));
            for (std::size_t r = 0; r < b.rows.size(); ++r)
                b.c[static_cast<Eigen::Index>(r)] = c[b.rows[r]];
            largestBlock_ = std::max(largestBlock_, b.rows.size());
        }
        blockCount_ = blocks_.size();
        Eigen::VectorXd lambda = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(m));
        if (multipliers != nullptr && multipliers->size() == static_cast<Eigen::Index>(m))
            lambda = multipliers->cwiseMax(0.0);
        unsigned int changes = 0;
        for (const Block &b : blocks_)
        {
            Eigen::VectorXd lb(static_cast<Eigen::Index>(b.rows.size()));
            for (std::size_t r = 0; r < b.rows.size(); ++r)
                lb[static_cast<Eigen::Index>(r)] = lambda[b.rows[r]];
            changes += solveBlock(b, regularization, scale, lb, ptc);
            for (std::size_t r = 0; r < b.rows.size(); ++r)
                lambda[b.rows[r]] = lb[static_cast<Eigen::Index>(r)];
        }
        // y = p + A^T lambda.
        for (std::size_t k = 0; k < m; ++k)
            if (lambda[static_cast<Eigen::Index>(k)] != 0.0)
                for (const auto &e : halfSpaces[k].a)
                    y[static_cast<Eigen::Index>(e.index)] += lambda[static_cast<Eigen::Index>(k)] * e.value;
        if (multipliers != nullptr)
            *multipliers = lambda;
        return changes;
    }
}  // namespace ompl_formation
