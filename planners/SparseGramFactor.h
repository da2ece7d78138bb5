#ifndef OMPL_FORMATION_PLANNERS_SPARSE_GRAM_FACTOR_
#define OMPL_FORMATION_PLANNERS_SPARSE_GRAM_FACTOR_

#include "ompl_formation/spaces/ConstraintModel.h"

#include <Eigen/Core>
#include <Eigen/LU>
#include <Eigen/SparseCore>

#include <cstddef>
#include <memory>
#include <vector>

namespace ompl_formation
{
    /** \brief Solves G_PP z = r for a changing subset P of sparse rows, G = A A^T + eps I, without a
        dense p x p matrix: a sparse Cholesky factor (fill-reducing order) of a base set B, and the
        changes since (rows added to B, rows of B removed) in a small dense Schur complement, the
        block-LU update of active-set methods.

        With U the added rows and D the removed ones, the passive system is the bordered one
        [G_BB C; C^T F] [z_B; v] = [r_B; r_U; 0] with C = [G_BU, E_D] (E_D: the unit columns of D,
        whose multipliers in v force z_D = 0) and F = [G_UU 0; 0 0]; with W = L^-1 P C (L L^T =
        P G_BB P^T), v solves the c x c system (F - W^T W) v = [r_U; 0] - W^T L^-1 P r_B. A solve
        costs one sparse triangular solve and O(|B| c + c^3) (L^-1 P r_B is kept while the base and
        r are the same, as in an active-set method), a change one sparse triangular solve,
        against O(p^2) for a dense factor updated in place (GramCholesky): issue 19's crowd keeps
        800-1100 passive rows whose Gram matrix is sparse (a collision row touches two spacecraft).
        Beyond getChangeLimit() changes the base becomes the current set and is factorized again.
        The base's factor is CHOLMOD's (SuiteSparse; supernodal, BLAS for its dense blocks, where the
        fill warrants it): a crowd's Gram matrix has the fill of a three-dimensional mesh, whose
        separators a column-by-column factorization handles an entry at a time.

        Every solution is checked by its residual through A (O(entries of A_P)); a Schur complement
        that lost accuracy (rows nearly dependent on the base) is replaced by a fresh factor of the
        current set, so the answer is that of a sparse factorization of G_PP itself. */
    class SparseGramFactor
    {
      public:
        SparseGramFactor();
        ~SparseGramFactor();
        SparseGramFactor(const SparseGramFactor &) = delete;
        SparseGramFactor &operator=(const SparseGramFactor &) = delete;

        /** \brief The rows of A, by rows (CSR) and by columns (CSC), in the caller's storage, which
            must outlive the factor's use of it (until the next reset()). */
        struct Rows
        {
            /** \brief Row k's entries are rowEntries[rowStart[k] .. rowStart[k + 1] - 1]. */
            const std::vector<std::size_t> *rowStart{nullptr};
            /** \brief Entries of the rows (index: coordinate). */
            const std::vector<GradientEntry> *rowEntries{nullptr};
            /** \brief Column j's entries are columnEntries[columnStart[j] .. columnStart[j + 1] - 1]. */
            const std::vector<std::size_t> *columnStart{nullptr};
            /** \brief Entries of the columns (index: row). */
            const std::vector<GradientEntry> *columnEntries{nullptr};
        };

        /** \brief Starts over on \a rows with G = A A^T + \a regularization I (regularization > 0);
            no passive set, no factor. */
        void reset(const Rows &rows, double regularization);

        /** \brief Most changes kept in the Schur complement before the base is refactorized (default
            64; at least 1). */
        void setChangeLimit(std::size_t changes);
        /** \brief See setChangeLimit(). */
        std::size_t getChangeLimit() const { return changeLimit_; }

        /** \brief Brings the factor to the rows k with \a passive[k] (one entry per row of A); false
            if a fresh factorization failed (G_PP not numerically positive definite), the factor
            then being unusable until the next update(). */
        bool update(const std::vector<bool> &passive);

        /** \brief z (one entry per row of A, 0 off the passive set) solving G_PP z_P = \a rhs_P,
            where rhs has one entry per row of A (its entries off P are not read); false if the
            factor is unusable. */
        bool solve(const Eigen::VectorXd &rhs, Eigen::VectorXd &z);

        /** \brief Rows of the factorized base set. */
        std::size_t baseSize() const { return base_.size(); }

        /** \brief Changes held in the Schur complement. */
        std::size_t changeCount() const { return changes_.size(); }

        /** \brief Whether the base's factor is supernodal (CHOLMOD's choice, by the fill per entry of
            G_BB; false before the first factorization). */
        bool supernodal() const;

        /** \brief Fresh factorizations since reset(). */
        std::size_t factorizations() const { return factorizations_; }

        /** \brief Entries of the base's sparse factor L (for a supernodal factor, the stored
            entries of its dense supernode blocks). */
        std::size_t factorEntries() const;

      private:
        /** \brief One column of C: a row added to the base, or a base row removed. */
        struct Change
        {
            std::size_t row;
            bool added;
        };

        /** \brief Makes the current passive set the base and factorizes it; false on failure. */
        bool refactor();
        /** \brief Appends a change, its column of W and its row and column of S. */
        void addChange(std::size_t row, bool added);
        /** \brief Drops change \a i (the last one takes its place). */
        void dropChange(std::size_t i);
        /** \brief G(a, b) = a_a . a_b (+ regularization when a == b). */
        double gram(std::size_t a, std::size_t b);
        /** \brief y = L^-1 P y in place (base positions). */
        void forward(Eigen::VectorXd &y);
        /** \brief y = P^T L^-T y in place (base positions). */
        void backward(Eigen::VectorXd &y);
        /** \brief Largest |G_PP z_P - rhs_P| on the passive rows. */
        double residual(const Eigen::VectorXd &rhs, const Eigen::VectorXd &z);

        Rows rows_;
        double regularization_{0.0};
        std::size_t changeLimit_{64};
        std::size_t rowCount_{0}, coordinateCount_{0};
        bool valid_{false};
        std::size_t factorizations_{0};
        /** \brief The wanted passive set, the base's rows (ascending) and each row's base position. */
        std::vector<bool> passive_;
        std::vector<std::size_t> base_, basePosition_;
        /** \brief The passive rows (ascending), and the rows where the passive set and the base differ. */
        std::vector<std::size_t> passiveRows_, pending_;
        /** \brief Each row's position among changes_ (or none). */
        std::vector<std::size_t> changeOf_;
        std::vector<Change> changes_;
        /** \brief The base's factor P G_BB P^T = L L^T and CHOLMOD's workspace (in the source). */
        struct Cholmod;
        std::unique_ptr<Cholmod> cholmod_;
        /** \brief W (|B| x capacity, c columns used) and S = F - W^T W (c x c used). */
        Eigen::MatrixXd w_, s_;
        Eigen::PartialPivLU<Eigen::MatrixXd> lu_;
        bool luCurrent_{false};
        /** \brief The base's entries of the last solve's right-hand side and L^-1 P of them, valid
            until the base is refactorized. */
        Eigen::VectorXd baseRhs_, forwardRhs_;
        bool forwardCurrent_{false};
        /** \brief Scratch: a row scattered over the coordinates, vectors over the base, triplets. */
        Eigen::VectorXd scatter_, column_, y_, t_, v_, u_;
        std::vector<Eigen::Triplet<double>> triplets_;
    };
}  // namespace ompl_formation

#endif
