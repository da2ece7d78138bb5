#include "ompl_formation/planners/GramCholesky.h"

#include <Eigen/Core>

#include <algorithm>
#include <cassert>
#include <cmath>

namespace ompl_formation
{
    void GramCholesky::append(const Eigen::Ref<const Eigen::VectorXd> &cross, double diagonal, double floor)
    {
        assert(static_cast<std::size_t>(cross.size()) == size_);
        const Eigen::Index p = static_cast<Eigen::Index>(size_);
        reserve(p + 1);
        // The new row w of L solves L w = cross; its pivot is what remains of the diagonal.
        work_ = cross;
        l_.topLeftCorner(p, p).triangularView<Eigen::Lower>().solveInPlace(work_);
        l_.block(p, 0, 1, p) = work_.transpose();
        l_.block(0, p, p, 1).setZero();
        const double rest = diagonal - work_.squaredNorm();
        l_(p, p) = std::sqrt(std::max(rest, floor));
        ++size_;
    }

    void GramCholesky::reserve(Eigen::Index rows)
    {
        if (l_.rows() >= rows)
            return;
        const Eigen::Index p = static_cast<Eigen::Index>(size_);
        const Eigen::Index capacity = std::max<Eigen::Index>({16, 2 * l_.rows(), rows});
        Eigen::MatrixXd grown(capacity, capacity);
        grown.topLeftCorner(p, p) = l_.topLeftCorner(p, p);
        l_.swap(grown);
    }

    void GramCholesky::append(const Eigen::Ref<const Eigen::MatrixXd> &cross,
                              const Eigen::Ref<const Eigen::MatrixXd> &gram, double floor)
    {
        assert(static_cast<std::size_t>(cross.rows()) == size_ && cross.cols() == gram.rows() &&
               gram.rows() == gram.cols());
        const Eigen::Index p = static_cast<Eigen::Index>(size_), b = gram.rows();
        if (b == 0)
            return;
        reserve(p + b);
        // [L 0; W^T S] with L W = cross and S S^T = gram - W^T W, the Schur complement.
        block_ = cross;
        if (p > 0)
            l_.topLeftCorner(p, p).triangularView<Eigen::Lower>().solveInPlace(block_);
        l_.block(p, 0, b, p) = block_.transpose();
        l_.block(0, p, p, b).setZero();
        auto s = l_.block(p, p, b, b);
        s = gram;
        if (p > 0)
            s.noalias() -= block_.transpose() * block_;
        // Column by column (left-looking), each pivot at least floor: dependent rows stay solvable.
        for (Eigen::Index j = 0; j < b; ++j)
        {
            if (j > 0)
            {
                s.block(j, j, b - j, 1).noalias() -=
                    s.block(j, 0, b - j, j) * s.block(j, 0, 1, j).transpose();
            }
            const double pivot = std::sqrt(std::max(s(j, j), floor));
            s(j, j) = pivot;
            s.block(j + 1, j, b - j - 1, 1) /= pivot;
            s.block(j, j + 1, 1, b - j - 1).setZero();
        }
        size_ += static_cast<std::size_t>(b);
    }

    void GramCholesky::assign(const Eigen::SparseMatrix<double> &l)
    {
        assert(l.rows() == l.cols());
        size_ = 0;
        reserve(l.rows());
        const Eigen::Index p = l.rows();
        auto dense = l_.topLeftCorner(p, p);
        dense.setZero();
        for (Eigen::Index c = 0; c < l.outerSize(); ++c)
            for (Eigen::SparseMatrix<double>::InnerIterator it(l, c); it; ++it)
                dense(it.row(), it.col()) = it.value();
        size_ = static_cast<std::size_t>(p);
    }

    void GramCholesky::remove(std::size_t k)
    {
        assert(k < size_);
        const Eigen::Index p = static_cast<Eigen::Index>(size_);
        const Eigen::Index kk = static_cast<Eigen::Index>(k);
        // Without row k, row i >= k (old row i + 1) reaches one column beyond the diagonal.
        // Column by column, so that the moves are contiguous (column-major storage).
        for (Eigen::Index c = 0; c < p; ++c)
            for (Eigen::Index i = std::max(kk, c - 1); i + 1 < p; ++i)
                l_(i, c) = l_(i + 1, c);
        // Rotate columns (j, j + 1) from the right to clear (j, j + 1); L L^T is unchanged.
        for (Eigen::Index j = kk; j + 1 < p; ++j)
        {
            const double a = l_(j, j), b = l_(j, j + 1);
            if (b == 0.0)
                continue;
            const double r = std::hypot(a, b), c = a / r, s = b / r;
            for (Eigen::Index i = j; i + 1 < p; ++i)
            {
                const double x = l_(i, j), y = l_(i, j + 1);
                l_(i, j) = c * x + s * y;
                l_(i, j + 1) = -s * x + c * y;
            }
        }
        --size_;
        // Keep the triangle: the column just dropped and the upper part of the last column are zero.
        const Eigen::Index q = static_cast<Eigen::Index>(size_);
        if (q > 0)
            l_.block(0, q, q, 1).setZero();
    }

    void GramCholesky::solve(const Eigen::Ref<const Eigen::VectorXd> &rhs, Eigen::VectorXd &x) const
    {
        assert(static_cast<std::size_t>(rhs.size()) == size_);
        const Eigen::Index p = static_cast<Eigen::Index>(size_);
        x = rhs;
        const auto l = l_.topLeftCorner(p, p);
        l.triangularView<Eigen::Lower>().solveInPlace(x);
        l.triangularView<Eigen::Lower>().transpose().solveInPlace(x);
    }

    Eigen::MatrixXd GramCholesky::factor() const
    {
        const Eigen::Index p = static_cast<Eigen::Index>(size_);
        return l_.topLeftCorner(p, p).triangularView<Eigen::Lower>();
    }
}  // namespace ompl_formation
