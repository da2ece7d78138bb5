#ifndef OMPL_FORMATION_PLANNERS_POLYTOPE_PROJECTION_
#define OMPL_FORMATION_PLANNERS_POLYTOPE_PROJECTION_

#include "ompl_formation/planners/GramCholesky.h"
#include "ompl_formation/planners/SparseGramFactor.h"
#include "ompl_formation/spaces/ConstraintModel.h"

#include <ompl/base/PlannerTerminationCondition.h>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <map>
#include <vector>

namespace ompl_formation
{
    /** \brief Euclidean projection of a point p onto the polytope {y : a_k^T y >= b_k}, the quadratic
        program at the heart of Potential-Extend (seed section 3.2.1) once its weighted distance is
        written in scaled coordinates.

        Solved exactly on its dual, min over lambda >= 0 of 1/2 lambda^T (A A^T) lambda +
        lambda^T (A p - b), by the active-set method of Lawson and Hanson for bound-constrained
        quadratic programs; then y = p + A^T lambda. The rows are sparse (a collision touches two
        spacecraft, a pointing constraint one or two) and A A^T is zero between rows that share no
        coordinate, so the program splits into independent blocks along the spacecraft that interact
        in this step, each solved on its own (issue 19). A A^T is never formed: its products go
        through A (stored by rows and by columns), and each passive-set solve forms A_P A_P^T for
        the passive rows only, again split into the groups that share coordinates (in a crowd most
        rows of a block are inactive, and the active ones fall into small groups). So memory is
        linear in the rows' entries plus the passive groups' products, whatever the number of rows
        (issue 18: 100,000 rows on the same few coordinates need no 100,000^2 matrix; their passive
        set, being independent, has at most as many rows as coordinates); a crowd's dense factor adds
        at most getFactorLimit()^2 doubles.

        A block of up to getDenseLimit() rows adds one constraint per change, the textbook method. A
        larger block (a crowd) first tries block principal pivoting from the warm start's passive
        set (up to getPivotLimit() solves, each exchanging every row on the wrong side of the
        complementarity conditions, while their count falls; then once more from the best guess
        with only entering rows that share no coordinate): its answer, when it ends optimal, is the
        active-set method's (the same conditions, the same tolerance), and is confirmed by the
        loop's own test. Otherwise the active-set loop starts from the warm start: it adds at once
        the most violated constraints that share no coordinate, drops those that could not move,
        and falls back to one at a time where that does not lower the dual objective; its passive
        set is kept in a SparseGramFactor, or in one GramCholesky factor updated in place per
        change (up to getFactorLimit() rows), beyond that its groups are factorized sparse (Eigen's
        SimplicialLDLT) at every change. The termination condition is polled before every
        change. */
    class PolytopeProjection
    {
      public:
        /** \brief A half-space a^T y >= b with sparse a. */
        struct HalfSpace
        {
            /** \brief Non-zero entries of a. */
            std::vector<GradientEntry> a;
            /** \brief Right-hand side b. */
            double b{0.0};
        };

        /** \brief Tolerance on the dual optimality conditions (default 1e-12, relative). */
        void setTolerance(double tolerance) { tolerance_ = tolerance; }
        /** \brief See setTolerance(). */
        double getTolerance() const { return tolerance_; }

        /** \brief Largest block solved one constraint at a time with dense factorizations (rows,
            default 96). */
        void setDenseLimit(unsigned int rows) { denseLimit_ = rows; }
        /** \brief See setDenseLimit(). */
        unsigned int getDenseLimit() const { return denseLimit_; }

        /** \brief Largest passive set of a block above the dense limit whose A_P A_P^T is kept as one
            GramCholesky factor updated in place per change (rows, default 2048: a 32 MB triangle);
            0 or a larger passive set: the grouped sparse factorizations. */
        void setFactorLimit(std::size_t rows) { factorLimit_ = rows; }
        /** \brief See setFactorLimit(). */
        std::size_t getFactorLimit() const { return factorLimit_; }

        /** \brief Changes of the passive set of a block above the dense limit kept in the Schur
            complement of a SparseGramFactor before it is refactorized (default 64); 0: no sparse
            factor, the dense GramCholesky of setFactorLimit() instead. */
        void setSparseChanges(std::size_t changes) { sparseChanges_ = changes; }
        /** \brief See setSparseChanges(). */
        std::size_t getSparseChanges() const { return sparseChanges_; }

        /** \brief Most rounds of block principal pivoting (each one passive-set solve, exchanging
            every row on the wrong side at once) on a block above the dense limit before its
            active-set loop takes over (default 30; 0: the active-set loop alone). */
        void setPivotLimit(unsigned int rounds) { pivotLimit_ = rounds; }
        /** \brief See setPivotLimit(). */
        unsigned int getPivotLimit() const { return pivotLimit_; }

        /** \brief Projects \a p onto the intersection of \a halfSpaces into \a y; returns the number of
            active-set changes. An empty intersection gives the least-squares compromise of the
            active rows; callers re-check what they use.

            \a multipliers, if given (one per half-space, >= 0), is the starting point of the dual and
            receives its solution: successive steps of a branch share most of their active
            constraints and nearly their multipliers, so a warm start saves most of the changes.

            \a ptc, if given, is polled before every change; once it is true the method stops with
            the multipliers reached (>= 0, not optimal), and \a y from them. */
        unsigned int project(const Eigen::VectorXd &p, const std::vector<HalfSpace> &halfSpaces,
                             Eigen::VectorXd &y, Eigen::VectorXd *multipliers = nullptr,
                             const ompl::base::PlannerTerminationCondition *ptc = nullptr);

        /** \brief Number of independent blocks of the last project(). */
        std::size_t getBlockCount() const { return blockCount_; }

        /** \brief Rows of the largest block of the last project(). */
        std::size_t getLargestBlock() const { return largestBlock_; }

        /** \brief Passive-set solves (minimizers of the dual on a subset of the rows) of the last
            project(): the cost that the active-set changes bring. */
        std::size_t getSolveCount() const { return solves_; }

        /** \brief Entries of the rows stored by the last project(): its memory is linear in them
            (A A^T is never formed; a passive set's A_P A_P^T is, group by group). */
        std::size_t getStoredEntries() const;

      private:
        /** \brief Union-find whose roots are the smallest members. */
        struct Groups
        {
            std::vector<std::size_t> parent;
            void reset(std::size_t n);
            std::size_t find(std::size_t k);
            void unite(std::size_t a, std::size_t b);
            /** \brief Numbers the groups of the \a members (all where nullptr) in the order of their
                smallest member: groupOf[k], localOf[k] (position in its group), groupRows[g]. */
            void number(const std::vector<bool> *members, std::vector<std::size_t> &groupOf,
                        std::vector<std::size_t> &localOf, std::vector<std::vector<std::size_t>> &groupRows);
        };

        /** \brief One block of rows that share coordinates only among themselves, in local indices:
            the rows of A (CSR) and its columns (CSC); A A^T is never formed. */
        struct Block
        {
            std::vector<Eigen::Index> rows;
            std::vector<std::size_t> rowStart, columnStart;
            std::vector<GradientEntry> rowEntries, columnEntries;
            std::size_t coordinates{0};
            Eigen::VectorXd c;
            /** \brief out = A A^T l through u = A^T l. */
            void hessianTimes(const Eigen::VectorXd &l, Eigen::VectorXd &u, Eigen::VectorXd &out) const;
        };

        /** \brief Lawson-Hanson on one block: min 1/2 l^T (A A^T + regularization) l + c^T l, l >= 0,
            from \a lambda. */
        unsigned int solveBlock(const Block &block, double regularization, double scale,
                                Eigen::VectorXd &lambda, const ompl::base::PlannerTerminationCondition *ptc);

        /** \brief How pivotBlocks() ended: lambda optimal (the minimizer on its passive set, no row
            to enter), stopped by the termination condition, or neither (the count of rows on the
            wrong side stopped falling, or the round limit). */
        enum class PivotEnd
        {
            optimal,
            stopped,
            unfinished
        };

        /** \brief Block principal pivoting on one block from the passive set \a passive (the warm
            start's): lambda and passive are written only when optimal. */
        PivotEnd pivotBlocks(const Block &block, double regularization, double scale, Eigen::VectorXd &lambda,
                             std::vector<bool> &passive, unsigned int &changes,
                             const ompl::base::PlannerTerminationCondition *ptc);

        /** \brief z = the minimizer on the \a passive rows (0 elsewhere), group by group of rows that
            share coordinates, each group's A_P A_P^T accumulated per coordinate. */
        void solvePassive(const Block &block, const std::vector<bool> &passive, double regularization,
                          Eigen::VectorXd &z);

        /** \brief solvePassive() through factor_, updated to the \a passive rows; false (and
            useFactor_ off for the rest of the block) when they exceed factorLimit_. */
        bool solveFactored(const Block &block, const std::vector<bool> &passive, double regularization,
                           Eigen::VectorXd &z);

        double tolerance_{1e-12};
        std::size_t factorLimit_{2048};
        std::size_t sparseChanges_{64};
        unsigned int pivotLimit_{30};
        /** \brief pivotBlocks()'s scratch: the guessed passive set, its minimizer, the products and
            the rows on the wrong side. */
        std::vector<bool> trialPassive_;
        Eigen::VectorXd trialZ_, trialU_, trialH_, bestGradient_;
        std::vector<std::size_t> wrong_, bestWrong_;
        std::vector<bool> blocked_, bestSide_;
        bool useFactor_{false}, useSparse_{false};
        SparseGramFactor sparse_;
        Eigen::VectorXd negatedC_;
        GramCholesky factor_;
        /** \brief The block's rows in factor_ in its order, and each row's position there (or none). */
        std::vector<std::size_t> factorRows_, positionOf_;
        Eigen::MatrixXd cross_, gram_;
        unsigned int denseLimit_{96};
        std::size_t blockCount_{0}, largestBlock_{0}, solves_{0};
        std::vector<Block> blocks_;
        Groups groups_;
        std::vector<std::size_t> groupOf_, localOf_, touched_;
        std::vector<std::vector<GradientEntry>> passiveColumns_;
        /** \brief Minimizers of the passive groups solved in this block, by their rows. */
        std::map<std::vector<std::size_t>, Eigen::VectorXd> memo_;
        std::size_t memoEntries_{0};
        std::vector<const Eigen::VectorXd *> cached_;
        std::vector<std::vector<std::size_t>> groupRows_;
        std::vector<std::vector<Eigen::Triplet<double>>> triplets_;
    };
}  // namespace ompl_formation

#endif
