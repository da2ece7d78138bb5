#include "ompl_formation/planners/PolytopeProjection.h"

#include <Eigen/Cholesky>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace ompl_formation
{
    namespace
    {
        /** Smallest passive group whose minimizer is kept for reuse within a block. */
        constexpr std::size_t memoMinimum = 8;
        /** Fresh factors of more rows than this start from a sparse factorization. */
        constexpr std::size_t sparseStart = 32;
    }  // namespace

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

    void PolytopeProjection::Groups::number(const std::vector<bool> *members,
                                            std::vector<std::size_t> &groupOf,
                                            std::vector<std::size_t> &localOf,
                                            std::vector<std::vector<std::size_t>> &groupRows)
    {
        const std::size_t s = parent.size();
        groupOf.assign(s, s);
        localOf.assign(s, 0);
        groupRows.clear();
        for (std::size_t k = 0; k < s; ++k)
            if (members == nullptr || (*members)[k])
            {
                const std::size_t root = find(k);
                if (root == k)
                {
                    groupOf[k] = groupRows.size();
                    groupRows.emplace_back();
                }
                else
                    groupOf[k] = groupOf[root];  // root < k: numbered already
                localOf[k] = groupRows[groupOf[k]].size();
                groupRows[groupOf[k]].push_back(k);
            }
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
        // H_PP = A_P A_P^T per coordinate (memory: the products of passive rows that share a
        // coordinate); work proportional to the passive rows' entries, not the block's.
        const std::size_t s = block.rows.size();
        ++solves_;
        if (useSparse_)
        {
            if (sparse_.update(passive) && sparse_.solve(negatedC_, z))
                return;
            useSparse_ = false;  // not positive definite in rounding: the dense factor's floors
        }
        if (useFactor_ && solveFactored(block, passive, regularization, z))
            return;
        if (passiveColumns_.size() < block.coordinates)
            passiveColumns_.resize(block.coordinates);
        touched_.clear();
        groups_.reset(s);
        for (std::size_t k = 0; k < s; ++k)
            if (passive[k])
                for (std::size_t e = block.rowStart[k]; e < block.rowStart[k + 1]; ++e)
                {
                    auto &column = passiveColumns_[block.rowEntries[e].index];
                    if (column.empty())
                        touched_.push_back(block.rowEntries[e].index);
                    else
                        groups_.unite(column.front().index, k);
                    column.push_back({k, block.rowEntries[e].value});
                }
        groups_.number(&passive, groupOf_, localOf_, groupRows_);
        // A group whose rows did not change since an earlier solve of this block has the same
        // minimizer (A and c are fixed within a block): one change of the active set refactors only
        // the group it touched.
        if (memoEntries_ > 8 * s + 1024)
        {
            memo_.clear();  // bounded: linear in the block
            memoEntries_ = 0;
        }
        const std::size_t groupCount = groupRows_.size();
        cached_.assign(groupCount, nullptr);
        for (std::size_t g = 0; g < groupCount; ++g)
            if (groupRows_[g].size() >= memoMinimum)
            {
                const auto it = memo_.find(groupRows_[g]);
                if (it != memo_.end())
                    cached_[g] = &it->second;
            }
        triplets_.resize(groupCount);
        for (std::size_t g = 0; g < groupCount; ++g)
        {
            triplets_[g].clear();
            if (cached_[g] != nullptr)
                continue;
            for (std::size_t i = 0; i < groupRows_[g].size(); ++i)
                triplets_[g].emplace_back(static_cast<int>(i), static_cast<int>(i), regularization);
        }
        std::sort(touched_.begin(), touched_.end());  // per coordinate in increasing order
        for (const std::size_t col : touched_)
        {
            auto &column = passiveColumns_[col];
            const std::size_t g = groupOf_[column.front().index];
            auto &t = triplets_[g];
            if (cached_[g] != nullptr)
            {
                column.clear();
                continue;
            }
            for (const auto &ea : column)
                for (const auto &eb : column)
                    t.emplace_back(static_cast<int>(localOf_[ea.index]), static_cast<int>(localOf_[eb.index]),
                                   ea.value * eb.value);
            column.clear();
        }
        z.setZero(static_cast<Eigen::Index>(s));
        for (std::size_t g = 0; g < groupRows_.size(); ++g)
        {
            const auto &members = groupRows_[g];
            const Eigen::Index size = static_cast<Eigen::Index>(members.size());
            if (cached_[g] != nullptr)
            {
                for (Eigen::Index i = 0; i < size; ++i)
                    z[static_cast<Eigen::Index>(members[static_cast<std::size_t>(i)])] = (*cached_[g])[i];
                continue;
            }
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
            if (members.size() >= memoMinimum)
            {
                memoEntries_ += members.size();
                memo_.emplace(members, std::move(zg));
            }
        }
    }

    bool PolytopeProjection::solveFactored(const Block &block, const std::vector<bool> &passive,
                                           double regularization, Eigen::VectorXd &z)
    {
        constexpr std::size_t absent = std::numeric_limits<std::size_t>::max();
        const std::size_t s = block.rows.size();
        const std::size_t count = static_cast<std::size_t>(std::count(passive.begin(), passive.end(), true));
        if (count > factorLimit_)
        {
            useFactor_ = false;  // too large for a dense triangle: the grouped sparse solves from now on
            factor_.clear();
            return false;
        }
        if (positionOf_.size() != s)
            positionOf_.assign(s, absent);
        // Rows that left the passive set leave the factor, the last ones first (cheaper).
        for (std::size_t q = factorRows_.size(); q-- > 0;)
        {
            const std::size_t k = factorRows_[q];
            if (passive[k])
                continue;
            factor_.remove(q);
            factorRows_.erase(factorRows_.begin() + static_cast<std::ptrdiff_t>(q));
            positionOf_[k] = absent;
            for (std::size_t r = q; r < factorRows_.size(); ++r)
                positionOf_[factorRows_[r]] = r;
        }
        // Rows that entered are appended together: their products with the factor's rows and among
        // themselves go through the coordinates they share (the block's columns).
        const std::size_t kept = factorRows_.size();
        for (std::size_t k = 0; k < s; ++k)
            if (passive[k] && positionOf_[k] == absent)
            {
                positionOf_[k] = factorRows_.size();
                factorRows_.push_back(k);
            }
        const Eigen::Index fresh = static_cast<Eigen::Index>(factorRows_.size() - kept);
        if (fresh > 0)
        {
            cross_.setZero(static_cast<Eigen::Index>(kept), fresh);
            gram_.setZero(fresh, fresh);
            for (Eigen::Index j = 0; j < fresh; ++j)
            {
                const std::size_t k = factorRows_[kept + static_cast<std::size_t>(j)];
                gram_(j, j) = regularization;
                for (std::size_t e = block.rowStart[k]; e < block.rowStart[k + 1]; ++e)
                {
                    const GradientEntry &a = block.rowEntries[e];
                    for (std::size_t f = block.columnStart[a.index]; f < block.columnStart[a.index + 1]; ++f)
                    {
                        const std::size_t q = positionOf_[block.columnEntries[f].index];
                        if (q == absent)
                            continue;
                        const double v = a.value * block.columnEntries[f].value;
                        if (q < kept)
                            cross_(static_cast<Eigen::Index>(q), j) += v;
                        else
                            gram_(static_cast<Eigen::Index>(q - kept), j) += v;
                    }
                }
            }
            if (kept == 0 && fresh > static_cast<Eigen::Index>(sparseStart))
            {
                // A fresh factor of a large sparse G: a sparse factorization (fill-reducing order)
                // costs far less than the dense one; the order becomes the factor's.
                const Eigen::SparseMatrix<double> g = gram_.sparseView();
                const Eigen::SimplicialLLT<Eigen::SparseMatrix<double>> llt(g);
                if (llt.info() == Eigen::Success)
                {
                    const Eigen::SparseMatrix<double> l = llt.matrixL();
                    if ((l.diagonal().array().square() >= regularization).all())
                    {
                        const auto &order = llt.permutationP().indices();
                        const std::vector<std::size_t> rows(factorRows_);
                        for (std::size_t i = 0; i < rows.size(); ++i)
                            factorRows_[static_cast<std::size_t>(order[static_cast<Eigen::Index>(i)])] =
                                rows[i];
                        for (std::size_t q = 0; q < factorRows_.size(); ++q)
                            positionOf_[factorRows_[q]] = q;
                        factor_.assign(l);
                    }
                }
            }
            if (factor_.size() != factorRows_.size())
                factor_.append(cross_, gram_, regularization);
        }
        Eigen::VectorXd rhs(static_cast<Eigen::Index>(factorRows_.size())), zp;
        for (std::size_t q = 0; q < factorRows_.size(); ++q)
            rhs[static_cast<Eigen::Index>(q)] = -block.c[static_cast<Eigen::Index>(factorRows_[q])];
        factor_.solve(rhs, zp);
        z.setZero(static_cast<Eigen::Index>(s));
        for (std::size_t q = 0; q < factorRows_.size(); ++q)
            z[static_cast<Eigen::Index>(factorRows_[q])] = zp[static_cast<Eigen::Index>(q)];
        return true;
    }

    PolytopeProjection::PivotEnd PolytopeProjection::pivotBlocks(
        const Block &block, double regularization, double scale, Eigen::VectorXd &lambda,
        std::vector<bool> &passive, unsigned int &changes, const ompl::base::PlannerTerminationCondition *ptc)
    {
        // Block principal pivoting (Judice and Pires; Kim and Park for non-negative least squares)
        // on the complementarity conditions of the dual, G lambda + c = mu, lambda >= 0, mu >= 0,
        // lambda^T mu = 0 (G = A A^T + regularization I): from a guess F of the passive set,
        // lambda_F solves G_FF lambda_F = -c_F (0 elsewhere), mu = G lambda + c off F, and every
        // row on the wrong side (lambda_k <= 0 in F, mu_k below the active-set loop's -threshold off
        // F) changes sides at once, as long as their count falls; when it does not, the active-set
        // loop takes over from the warm start (which ends for any G; pivoting alone may cycle).
        const std::size_t m = block.rows.size();
        const double threshold = tolerance_ * scale;
        std::vector<bool> &side = trialPassive_;
        side = passive;
        std::size_t fewest = m + 1;
        bool restricted = false;
        for (unsigned int round = 0; round < pivotLimit_; ++round)
        {
            if (ptc != nullptr && (*ptc)())
                return PivotEnd::stopped;
            solvePassive(block, side, regularization, trialZ_);
            block.hessianTimes(trialZ_, trialU_, trialH_);
            wrong_.clear();
            for (std::size_t k = 0; k < m; ++k)
            {
                const Eigen::Index i = static_cast<Eigen::Index>(k);
                if (side[k] ? !(trialZ_[i] > 0.0) : trialH_[i] + block.c[i] < -threshold)
                    wrong_.push_back(k);
            }
            if (wrong_.empty())
            {
                passive = side;
                lambda = trialZ_;
                return PivotEnd::optimal;
            }
            if (wrong_.size() < fewest)
            {
                fewest = wrong_.size();
                bestSide_ = side;
                bestWrong_ = wrong_;
                bestGradient_ = trialH_ + block.c;
            }
            else if (restricted)
                break;
            else
            {
                // Back to the best guess, from now on entering only rows that share no coordinate
                // with another entering one, most violated first: rows of different spacecraft
                // cannot be dependent among themselves, and many entering at once in a crowd are.
                restricted = true;
                side = bestSide_;
                wrong_ = bestWrong_;
            }
            if (restricted)
            {
                blocked_.assign(block.coordinates, false);
                std::size_t kept = 0;
                for (const std::size_t k : wrong_)
                    if (side[k])
                        wrong_[kept++] = k;
                const std::size_t releasing = kept;
                for (const std::size_t k : bestWrong_)
                    if (!side[k])
                        wrong_[kept++] = k;
                wrong_.resize(kept);
                const auto gradient = [&](std::size_t k)
                { return bestGradient_[static_cast<Eigen::Index>(k)]; };
                std::sort(wrong_.begin() + static_cast<std::ptrdiff_t>(releasing), wrong_.end(),
                          [&](std::size_t a, std::size_t b)
                          { return gradient(a) < gradient(b) || (gradient(a) == gradient(b) && a < b); });
                kept = releasing;
                for (std::size_t i = releasing; i < wrong_.size(); ++i)
                {
                    const std::size_t k = wrong_[i];
                    bool free = true;
                    for (std::size_t e = block.rowStart[k]; e < block.rowStart[k + 1] && free; ++e)
                        free = !blocked_[block.rowEntries[e].index];
                    if (!free)
                        continue;
                    for (std::size_t e = block.rowStart[k]; e < block.rowStart[k + 1]; ++e)
                        blocked_[block.rowEntries[e].index] = true;
                    wrong_[kept++] = k;
                }
                wrong_.resize(kept);
            }
            for (const std::size_t k : wrong_)
                side[k] = !side[k];
            changes += static_cast<unsigned int>(wrong_.size());
        }
        return PivotEnd::unfinished;
    }

    unsigned int PolytopeProjection::solveBlock(const Block &block, double regularization, double scale,
                                                Eigen::VectorXd &lambda,
                                                const ompl::base::PlannerTerminationCondition *ptc)
    {
        const std::size_t m = block.rows.size();
        const bool batch = m > denseLimit_;
        memo_.clear();
        memoEntries_ = 0;
        // A crowd's passive set changes a row or a batch at a time: one factor updated in place.
        useFactor_ = batch && factorLimit_ > 0;
        useSparse_ = batch && sparseChanges_ > 0;
        if (useSparse_)
        {
            sparse_.reset({&block.rowStart, &block.rowEntries, &block.columnStart, &block.columnEntries},
                          regularization);
            sparse_.setChangeLimit(sparseChanges_);
            negatedC_ = -block.c;
        }
        factor_.clear();
        factorRows_.clear();
        positionOf_.assign(m, std::numeric_limits<std::size_t>::max());
        std::vector<bool> passive(m, false);
        for (std::size_t k = 0; k < m; ++k)
            passive[k] = lambda[static_cast<Eigen::Index>(k)] > 0.0;
        unsigned int changes = 0;
        // A crowd: block principal pivoting first, each solve changing the passive set by as many
        // rows as are on the wrong side; the active-set loop below then only confirms its answer
        // (one product, no solve), or finishes from the warm start where pivoting did not end.
        const PivotEnd pivot = batch && pivotLimit_ > 0
                                   ? pivotBlocks(block, regularization, scale, lambda, passive, changes, ptc)
                                   : PivotEnd::unfinished;
        if (pivot == PivotEnd::stopped)
            return changes;
        bool warm = pivot != PivotEnd::optimal && lambda.maxCoeff() > 0.0;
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
        solves_ = 0;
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
        groups_.number(nullptr, groupOf_, localOf_, groupRows_);
        blocks_.assign(groupRows_.size(), Block());
        for (std::size_t b = 0; b < groupRows_.size(); ++b)
            blocks_[b].rows.assign(groupRows_[b].begin(), groupRows_[b].end());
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
