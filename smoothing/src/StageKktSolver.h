#ifndef OMPL_FORMATION_SMOOTHING_SRC_STAGE_KKT_SOLVER_
#define OMPL_FORMATION_SMOOTHING_SRC_STAGE_KKT_SOLVER_

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <vector>

namespace ompl_formation
{
    /** \brief The regularized KKT system of InteriorPointQp for a stage-structured problem (private),
        factorized by a block-tridiagonal recursion with dense Eigen blocks (the structured factorization
        of Rao, Wright & Rawlings 1998 in the form of a block LDL'; issue 15, "Subproblems solved in time
        linear in K").

        The matrix is K = [H + delta I, A'; A, -delta I], H = P + G' diag(w) G, for variables grouped
        into stages 0..S-1 where every entry of P and every row of G stays in one stage and every row
        of A touches stages k-1 and k at most. Row r of A belongs to the highest stage it touches (a
        dynamics row x_{k+1} = A x_k + B u_k + c to stage k+1, where it has full rank in x_{k+1}). In
        the order [z_0, f_0, z_1, f_1, ...] (z_k the variables of stage k, f_k its rows) K is block
        tridiagonal: block k is D_k = [M_k, N_k'; N_k, -delta I - R_k] with M_k = H_k + delta I and
        N_k = A(f_k, z_k), and the only coupling to block k+1 is C_k = A(f_{k+1}, z_k). Its block LDL'
        is
            S_k = delta I + R_k + N_k M_k^{-1} N_k',  R_0 = 0,
            R_{k+1} = C_k Sigma_k C_k',  Sigma_k = (D_k^{-1})_zz = M_k^{-1} - M_k^{-1} N_k' S_k^{-1} N_k
       M_k^{-1}, two Cholesky factorizations per stage (M_k >= delta I, S_k >= delta I), so a success is the
        quasi-definite inertia (n positive, p negative pivots) that the generic sparse LDL' checks. The
        cost is O(S (nz + ne)^3) for nz variables and ne rows a stage; a solve is two sweeps of
        O(S (nz + ne)^2). Rows of A assigned this way keep S_k away from delta where rows fix the first
        stage (x_0 = given: full rank in x_0) and where the last stage holds both its dynamics rows and
        rows that fix it (x_K = given: R_K covers the dynamics rows); rank-deficient rows do give pivots
        of the order of delta, which the caller's refinement against the unregularized matrix corrects,
        as on the generic path. */
    class StageKktSolver
    {
      public:
        /** \brief Groups the variables by \a stages (n entries >= 0) and records the patterns of \a P
            (n x n, both triangles), \a A (p x n) and \a G (m x n), all compressed. \throws
           std::invalid_argument when an entry of P or a row of G spans two stages or a row of A spans stages
           other than k, k+1. */
        void analyze(const std::vector<int> &stages, const Eigen::SparseMatrix<double> &P,
                     const Eigen::SparseMatrix<double> &A, const Eigen::SparseMatrix<double> &G);

        /** \brief Copies the values of \a A (the analyzed pattern) into the blocks N_k and C_k. */
        void loadEqualities(const Eigen::SparseMatrix<double> &A);

        /** \brief Assembles H = P + G' diag(\a w) G per stage (analyzed patterns) and returns its largest
            |diagonal entry|. */
        double assemble(const Eigen::SparseMatrix<double> &P, const Eigen::SparseMatrix<double> &G,
                        const Eigen::VectorXd &w);

        /** \brief Factorizes the assembled matrix with regularization \a delta (>= 0); false when a
            pivot is not positive and finite (the inertia is not quasi-definite). */
        bool factorize(double delta);

        /** \brief Solves K solution = \a rhs (n + p entries: the variables, then the rows of A, in the
            problem's order) with the last factorization. */
        void solve(const Eigen::VectorXd &rhs, Eigen::VectorXd &solution);

        /** \brief The number of stages S of the analysis. */
        int numStages() const { return static_cast<int>(stages_.size()); }

      private:
        struct Stage
        {
            std::vector<int> variables, rows;  // problem indices of z_k and f_k, increasing
            Eigen::MatrixXd H, N, C;           // H lower triangle; N = A(f_k, z_k), C = A(f_{k+1}, z_k)
            Eigen::MatrixXd R, workS;          // R_k (lower triangle), S_k before its factorization
            Eigen::LLT<Eigen::MatrixXd> m, s;  // M_k = Lm Lm', S_k = Ls Ls'
            Eigen::MatrixXd V, U, Z;           // Lm^{-1} N', Lm^{-1} C', Ls^{-1} V'U
            Eigen::VectorXd a, beta, x, e;     // sweeps: Lm^{-1} (rhs of z_k), C x, and D_k^{-1}'s parts
        };

        /** (x, e) = D_k^{-1} (a, b) for \a stage, its a = Lm^{-1} a on entry, b = rhsE at its rows. */
        static void applyInverse(Stage &stage, const double *rhsE);

        std::vector<Stage> stages_;
        std::vector<int> stageOf_, localOf_, rowStage_, rowLocal_;
        // H's assembly: P's lower entries (value position, stage, local row, local column), and the
        // pairs a <= b of entries of one row of G (row, value positions, stage, local indices).
        std::vector<int> pEntry_, pStage_, pRow_, pColumn_;
        std::vector<int> gRow_, gE1_, gE2_, gStage_, gRowLocal_, gColumnLocal_;
    };
}  // namespace ompl_formation

#endif
