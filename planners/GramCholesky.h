#ifndef OMPL_FORMATION_PLANNERS_GRAM_CHOLESKY_
#define OMPL_FORMATION_PLANNERS_GRAM_CHOLESKY_

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <cstddef>

namespace ompl_formation
{
    /** \brief The Cholesky factor L L^T = G of a symmetric positive definite matrix G that grows and
        shrinks by one row and column at a time, updated in place instead of refactorized: appending
        costs one triangular solve, O(p^2) for p rows, and removing row k restores the triangle with
        Givens rotations in O((p - k) p), against O(p^3) for a fresh factorization.

        PolytopeProjection keeps one for the passive set of a large block (A_P A_P^T plus its
        regularization), so that each change of the active set costs O(p^2) (issue 19: the crowd at
        the centre of the swarm swaps changes one group of some 500 passive rows again and again).
        Memory is the dense p x p triangle (capacity grows by doubling). A row whose pivot is not
        above \a floor (dependent on the others, up to rounding) gets \a floor as its squared pivot,
        the regularization's job in a fresh factorization. */
    class GramCholesky
    {
      public:
        /** \brief Empties the factor (capacity is kept). */
        void clear() { size_ = 0; }

        /** \brief Number of rows p of G. */
        std::size_t size() const { return size_; }

        /** \brief Appends row and column p: \a cross[i] = G(p, i) for i < p (size() entries), \a diagonal
            = G(p, p) (> 0). Pivots below \a floor (>= 0) are raised to it (see the class). */
        void append(const Eigen::Ref<const Eigen::VectorXd> &cross, double diagonal, double floor);

        /** \brief Appends b rows and columns at once (one blocked triangular solve instead of b):
            \a cross (size() x b) = G(old rows, new rows), \a gram (b x b, symmetric) = G(new rows,
            new rows). Pivots below \a floor are raised to it, as in the one-row append(). */
        void append(const Eigen::Ref<const Eigen::MatrixXd> &cross,
                    const Eigen::Ref<const Eigen::MatrixXd> &gram, double floor);

        /** \brief Replaces the factor by \a l (square, lower triangular, positive diagonal), e.g.
            a sparse factorization's L of a fresh G (cheaper than appending its rows when G is
            sparse). */
        void assign(const Eigen::SparseMatrix<double> &l);

        /** \brief Removes row and column \a k (< size()); the rows after it move up by one. */
        void remove(std::size_t k);

        /** \brief Solves G x = \a rhs (size() entries) into \a x. */
        void solve(const Eigen::Ref<const Eigen::VectorXd> &rhs, Eigen::VectorXd &x) const;

        /** \brief The factor L (size() x size(), lower triangular) as a dense matrix, for tests. */
        Eigen::MatrixXd factor() const;

      private:
        Eigen::MatrixXd l_;
        std::size_t size_{0};
        /** \brief Room for at least \a rows rows (capacity doubles, the triangle is kept). */
        void reserve(Eigen::Index rows);

        Eigen::VectorXd work_;
        Eigen::MatrixXd block_;
    };
}  // namespace ompl_formation

#endif
