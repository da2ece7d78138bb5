#ifndef OMPL_FORMATION_SMOOTHING_INTERIOR_POINT_QP_
#define OMPL_FORMATION_SMOOTHING_INTERIOR_POINT_QP_

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <memory>
#include <string>
#include <vector>

namespace ompl_formation
{
    /** \brief A sparse convex QP / LP solver: Mehrotra predictor-corrector primal-dual interior point
        (Nocedal & Wright, Numerical Optimization, 2nd ed., section 16.6; S. Wright, Primal-Dual
        Interior-Point Methods, 1997), for the banded subproblems of sequential convex smoothing
        (issue 15).

        Solves min 1/2 x'Px + q'x s.t. Ax = b, Gx + s = h, s >= 0 with multipliers y (equalities) and
        z >= 0 (inequalities). Each iteration factorizes the reduced, regularized, quasi-definite KKT
        matrix [P + G'WG + delta I, A'; A, -delta I], W = diag(z / s) (Vanderbei 1995; Friedlander &
        Orban 2012), by a sparse LDL' without pivoting (Eigen's SimplicialLDLT on the matrix assembled
        directly in a fill-reducing AMD order), and refines each solve against the unregularized matrix
        (a correction is kept only while it lowers the residual). The affine step sets the centering
        sigma = (mu_aff / mu)^3; the corrector adds the second-order term ds_aff * dz_aff; one step length
        for primal and dual, getSettings().stepFraction of the way to the boundary (capped at 1).

        Start (after CVXOPT's coneqp): x, y from the KKT system with W = I (the least-squares problem
        min 1/2 x'Px + q'x + 1/2 |Gx - h|^2 s.t. Ax = b), s = h - Gx shifted by 1 - min(s) when not
        strictly positive, and z = 1 (in the equilibrated problem, whose cost is of order 1).

        Scaling: getSettings().equilibrationIterations rounds of Ruiz equilibration of the symmetric KKT
        matrix [P A' G'; A 0 0; G 0 0] (columns and rows divided by the square root of their largest
        entry), then the cost scaled by 1 / max(mean column max-norm of P, |q|_inf), each factor clipped
        to [1e-4, 1e4]. Iterates live in the scaled problem; every test below is on the original one.

        Stopping (original units, max-norms): Solved when
        - |Ax - b| / (1 + max(|b|, |Ax|)) and |Gx + s - h| / (1 + max(|h|, |Gx|, |s|)) <= tolerance,
        - |Px + q + A'y + G'z| / (1 + max(|q|, |Px|, |A'y|, |G'z|)) <= tolerance,
        - s'z / (1 + |1/2 x'Px + q'x|) <= tolerance.
        Certificates, checked on the equilibrated problem while the corresponding residual is above the
        tolerance, with eps = getSettings().infeasibilityTolerance:
        - PrimalInfeasible (Farkas): the iterate (y, z), z > 0, has b'y + h'z = -t < 0 and
          |A'y + G'z| <= eps t;
        - DualInfeasible (an improving ray d, the last step alpha dx): q'd = -t < 0 and |Pd|, |Ad|,
          max(Gd, 0) <= eps t.
        Neither fires on a well-posed problem: if Ax0 = b, Gx0 <= h then t <= |x0|_1 |A'y + G'z|, so the
        first needs |x0|_1 > 1 / eps; if an optimum x* has multipliers y*, z* then t <= |x*|_1 |Pd| +
        |y*|_1 |Ad| + |z*|_1 max(Gd, 0), so the second needs |(x*, y*, z*)|_1 > 1 / eps (equilibrated
        units).
        Otherwise IterationLimit after maxIterations; NumericalFailure when the factorization fails (a
        zero pivot, or not n positive ones) even with the regularization raised to
        r = max(100 delta, 1e-13 max|K_ii|, 1e-12), 100 r and 10^4 r, or an iterate is not finite. Never
       throws on numerical trouble.

        With a stage map (Problem::stages) and Settings::kktSolver Automatic or StageRecursion the same
        regularized matrix is factorized instead by a block-tridiagonal recursion with dense blocks per
        stage (the Riccati recursion of Rao, Wright & Rawlings 1998 as a block LDL'; private
        StageKktSolver), the same retries of the regularization and the same refinement.

        The symbolic analysis (ordering, elimination tree, index maps) is cached in the object and
        reused by every solve() whose P, A, G (and stage map) have the same dimensions and sparsity
        patterns. Such a solve() allocates its copies of the problem and the Solution, and per iteration
        only the outer-index array Eigen's factorize() makes (measured: 25 allocations for 16 iterations
        at K = 100 of qp-solver-benchmark); Eigen's factorization work arrays go to the heap instead of
        the stack above 16384 KKT rows. */
    class InteriorPointQp
    {
      public:
        /** \brief A solver with the default Settings and no cached analysis. */
        InteriorPointQp();
        /** \brief Copies the settings only; the copy analyzes its first problem afresh. */
        InteriorPointQp(const InteriorPointQp &other);
        /** \brief See the copy constructor. */
        InteriorPointQp &operator=(const InteriorPointQp &other);
        /** \brief Moves settings and cached analysis. */
        InteriorPointQp(InteriorPointQp &&other) noexcept;
        /** \brief See the move constructor. */
        InteriorPointQp &operator=(InteriorPointQp &&other) noexcept;
        ~InteriorPointQp();

        /** \brief min 1/2 x'Px + q'x s.t. A x = b, G x <= h (n variables, p equalities, m inequalities).
            n is q.size(). */
        struct Problem
        {
            /** \brief n x n, symmetric with both triangles stored (checked); may be empty (0 x 0) or
                without entries for an LP. */
            Eigen::SparseMatrix<double> P;
            /** \brief Linear cost, n. */
            Eigen::VectorXd q;
            /** \brief p x n (may be 0 x 0 when p = 0). */
            Eigen::SparseMatrix<double> A;
            /** \brief p. */
            Eigen::VectorXd b;
            /** \brief m x n (may be 0 x 0 when m = 0). */
            Eigen::SparseMatrix<double> G;
            /** \brief m. */
            Eigen::VectorXd h;
            /** \brief Optional stage map: the stage (>= 0) of each of the n variables, for a
                stage-structured problem (every entry of P and every row of G within one stage, every row
                of A within stages k and k+1), which the stage recursion (Settings::kktSolver) solves in
                time linear in the number of stages. Empty (the default): no structure. */
            std::vector<int> stages;
        };

        /** \brief How the KKT system of each iteration is factorized. */
        enum class KktSolver
        {
            Automatic,      ///< StageRecursion when Problem::stages is given, SparseLdlt otherwise
            SparseLdlt,     ///< Eigen's SimplicialLDLT in an AMD order (ignores Problem::stages)
            StageRecursion  ///< the block-tridiagonal (Riccati) recursion; needs Problem::stages
        };

        /** \brief How solve() ended; see the class description for the tests. */
        enum class Status
        {
            Solved,            ///< residuals and gap within tolerance
            IterationLimit,    ///< maxIterations reached first
            PrimalInfeasible,  ///< a Farkas certificate (y, z) was found
            DualInfeasible,    ///< an improving ray was found (unbounded below)
            NumericalFailure   ///< factorization failed or a non-finite iterate
        };

        /** \brief Solver parameters. */
        struct Settings
        {
            /** \brief Relative primal residual, dual residual and gap at which to stop (see the class
                description); default 1e-8. */
            double tolerance{1e-8};
            /** \brief Maximum number of interior-point iterations (factorizations); default 60. */
            int maxIterations{60};
            /** \brief Static regularization delta of the KKT matrix (+delta on the x block, -delta on
                the y block), in the equilibrated problem; default 1e-9. */
            double regularization{1e-9};
            /** \brief Most iterative refinement steps per KKT solve against the unregularized matrix
                (the start and the corrector; the predictor is not refined); default 3. */
            int refinementSteps{3};
            /** \brief Fraction of the step to the boundary of s, z >= 0 that is taken, in (0, 1);
                default 0.99. */
            double stepFraction{0.99};
            /** \brief Rounds of Ruiz equilibration (0: none); default 10. */
            int equilibrationIterations{10};
            /** \brief Relative tolerance eps of the infeasibility certificates; default 1e-8. */
            double infeasibilityTolerance{1e-8};
            /** \brief The linear solver of the KKT systems; default SparseLdlt: on ScpSubproblem's
                programs and qp-solver-benchmark's problem, sparse within their stages, the stage
                recursion measured 3-6 times slower (docs/results.md, "The stage recursion against the sparse
                LDL'"). */
            KktSolver kktSolver{KktSolver::SparseLdlt};
        };

        /** \brief The result of solve(), in the original (unscaled) problem. */
        struct Solution
        {
            /** \brief How the solve ended. */
            Status status{Status::NumericalFailure};
            /** \brief Primal variables, n (the last iterate unless Solved). */
            Eigen::VectorXd x;
            /** \brief Equality multipliers, p (stationarity Px + q + A'y + G'z = 0). */
            Eigen::VectorXd y;
            /** \brief Inequality multipliers, m, > 0. */
            Eigen::VectorXd z;
            /** \brief Slacks h - Gx (up to the primal residual), m, > 0. */
            Eigen::VectorXd s;
            /** \brief Interior-point iterations done (factorizations of the Newton system). */
            int iterations{0};
            /** \brief max(|Ax - b|_inf, |Gx + s - h|_inf), absolute. */
            double primalResidual{0.0};
            /** \brief |Px + q + A'y + G'z|_inf, absolute. */
            double dualResidual{0.0};
            /** \brief s'z, absolute. */
            double gap{0.0};
            /** \brief 1/2 x'Px + q'x. */
            double objective{0.0};
        };

        /** \brief Replaces the settings. \throws std::invalid_argument on a non-positive tolerance,
            a negative iteration, refinement or equilibration count, a negative regularization or a
            step fraction outside (0, 1). */
        void setSettings(const Settings &settings);
        /** \brief See setSettings(). */
        const Settings &getSettings() const { return settings_; }

        /** \brief Solves \a problem. \throws std::invalid_argument when the dimensions are inconsistent,
            P is not symmetric or an entry is not finite (the message names the field), or the stage
            recursion is asked for without a stage map or with one the matrices do not follow. */
        Solution solve(const Problem &problem);

      private:
        /** \brief The sparsity structure the cached analysis belongs to. */
        struct Structure
        {
            int n{-1}, p{-1}, m{-1};
            bool staged{false};
            std::vector<int> pOuter, pInner, aOuter, aInner, gOuter, gInner, stages;
        };

        void checkAndScale(const Problem &problem);
        bool useStages(const Problem &problem) const;
        void equilibrate(int rounds);
        bool sameStructure() const;
        void analyze();
        bool factorize();
        void assemble();
        void solveKkt(const Eigen::VectorXd &rhs, Eigen::VectorXd &solution, int refinementSteps);
        void multiplyUnregularized(const Eigen::VectorXd &u, Eigen::VectorXd &result);
        void solveRegularized(const Eigen::VectorXd &rhs, Eigen::VectorXd &solution);
        void newtonStep(const Eigen::VectorXd &rsz, int refinementSteps);
        void computeResiduals();
        bool finite() const;
        Solution makeSolution(Status status, int iterations);

        Settings settings_;

        // The equilibrated problem (same patterns as the input) and its scaling: x = D xs,
        // y = EA ys / c, z = EG zs / c, s = ss / EG.
        Eigen::SparseMatrix<double> P_, A_, G_;
        Eigen::VectorXd q_, b_, h_, D_, ea_, eg_;
        double c_{1.0};
        double qNorm_{0.0}, bNorm_{0.0}, hNorm_{0.0};

        // Cached analysis: kkt_ (upper triangle, permuted order), perm_ (old index -> new), and the
        // value positions in kkt_ of the diagonal, of P's lower entries (-1 for upper ones), of A's
        // entries and of the G'WG terms (row g, G value positions e1, e2).
        Structure structure_;
        Eigen::SparseMatrix<double> kkt_;
        struct Factorization;  // Eigen's SimplicialLDLT (cannot be copied or moved) or the stage recursion
        std::unique_ptr<Factorization> factorization_;
        std::vector<int> perm_, diagPos_, pPos_, aPos_, gwgPos_, gwgRow_, gwgE1_, gwgE2_;
        Eigen::VectorXd regularizationSign_;  // +1 for x, -1 for y, permuted
        bool analyzed_{false};
        bool staged_{false};       // the stage recursion (in the problem's order: perm_ = identity)
        std::vector<int> stages_;  // the stage map of the problem being solved
        double delta_{0.0};

        // Iterates, residuals, directions and work vectors (scaled problem).
        Eigen::VectorXd x_, y_, z_, s_, dx_, dy_, dz_, ds_, dzAff_, dsAff_, w_;
        Eigen::VectorXd px_, ax_, gx_, aty_, gtz_, rd_, rp_, rg_, rsz_;
        Eigen::VectorXd rhs_, sol_, res_, corr_, trial_, permIn_, permOut_, workN_, workP_, workM_, workM2_,
            lastStep_;
    };

    /** \brief "solved", "iteration_limit", "primal_infeasible", "dual_infeasible" or "numerical_failure". */
    std::string statusName(InteriorPointQp::Status status);
}  // namespace ompl_formation

#endif
