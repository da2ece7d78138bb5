#include "ompl_formation/smoothing/InteriorPointQp.h"

#include "SparseRowIndex.h"
#include "StageKktSolver.h"

#include <Eigen/OrderingMethods>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

namespace ompl_formation
{
    namespace
    {
        using SparseMatrix = Eigen::SparseMatrix<double>;

        template <typename Expression>
        double infNorm(const Eigen::MatrixBase<Expression> &v)
        {
            return v.size() == 0 ? 0.0 : v.template lpNorm<Eigen::Infinity>();
        }

        /** y += M x, on raw arrays (no temporaries). */
        void multiplyAdd(const SparseMatrix &matrix, const double *x, double *y)
        {
            const int *outer = matrix.outerIndexPtr();
            const int *inner = matrix.innerIndexPtr();
            const double *value = matrix.valuePtr();
            for (Eigen::Index j = 0; j < matrix.outerSize(); ++j)
            {
                const double xj = x[j];
                for (int e = outer[j]; e < outer[j + 1]; ++e)
                    y[inner[e]] += value[e] * xj;
            }
        }

        /** y += M' x. */
        void multiplyTransposedAdd(const SparseMatrix &matrix, const double *x, double *y)
        {
            const int *outer = matrix.outerIndexPtr();
            const int *inner = matrix.innerIndexPtr();
            const double *value = matrix.valuePtr();
            for (Eigen::Index j = 0; j < matrix.outerSize(); ++j)
            {
                double sum = 0.0;
                for (int e = outer[j]; e < outer[j + 1]; ++e)
                    sum += value[e] * x[inner[e]];
                y[j] += sum;
            }
        }

        void multiply(const SparseMatrix &matrix, const Eigen::VectorXd &x, Eigen::VectorXd &y)
        {
            y.setZero();
            multiplyAdd(matrix, x.data(), y.data());
        }

        void multiplyTransposed(const SparseMatrix &matrix, const Eigen::VectorXd &x, Eigen::VectorXd &y)
        {
            y.setZero();
            multiplyTransposedAdd(matrix, x.data(), y.data());
        }

        /** The largest alpha with v + alpha dv >= 0 (infinity when dv >= 0). */
        double stepToBoundary(const Eigen::VectorXd &v, const Eigen::VectorXd &dv)
        {
            double alpha = std::numeric_limits<double>::infinity();
            for (Eigen::Index i = 0; i < v.size(); ++i)
                if (dv[i] < 0.0)
                    alpha = std::min(alpha, -v[i] / dv[i]);
            return alpha;
        }

        /** A Ruiz factor 1 / sqrt(norm), 1 for an empty row or column, clipped to [1e-4, 1e4]. */
        double ruizFactor(double norm)
        {
            return norm <= 1e-8 ? 1.0 : std::clamp(1.0 / std::sqrt(norm), 1e-4, 1e4);
        }

        /** Scales M(i, j) by rows[i] cols[j]. */
        void scaleMatrix(SparseMatrix &matrix, const Eigen::VectorXd &rows, const Eigen::VectorXd &cols)
        {
            for (Eigen::Index j = 0; j < matrix.outerSize(); ++j)
                for (SparseMatrix::InnerIterator it(matrix, j); it; ++it)
                    it.valueRef() *= rows[it.row()] * cols[j];
        }

        /** Per column and per row, the largest |entry| seen so far. */
        void maxAbs(const SparseMatrix &matrix, Eigen::VectorXd &rows, Eigen::VectorXd &cols)
        {
            for (Eigen::Index j = 0; j < matrix.outerSize(); ++j)
                for (SparseMatrix::InnerIterator it(matrix, j); it; ++it)
                {
                    const double a = std::abs(it.value());
                    cols[j] = std::max(cols[j], a);
                    rows[it.row()] = std::max(rows[it.row()], a);
                }
        }

        /** Copies \a input into \a output as a compressed rows x cols matrix (a 0 x 0 input is zero). */
        void copyMatrix(const SparseMatrix &input, Eigen::Index rows, Eigen::Index cols, const char *field,
                        SparseMatrix &output)
        {
            const bool empty = input.rows() == 0 && input.cols() == 0;
            if (!empty && (input.rows() != rows || input.cols() != cols))
                throw std::invalid_argument("InteriorPointQp: Problem." + std::string(field) + " must be " +
                                            std::to_string(rows) + " x " + std::to_string(cols) + ", got " +
                                            std::to_string(input.rows()) + " x " +
                                            std::to_string(input.cols()));
            if (empty)
            {
                output.resize(rows, cols);
                output.setZero();
            }
            else
                output = input;
            output.makeCompressed();
            for (Eigen::Index e = 0; e < output.nonZeros(); ++e)
                if (!std::isfinite(output.valuePtr()[e]))
                    throw std::invalid_argument("InteriorPointQp: Problem." + std::string(field) +
                                                " must have finite entries");
        }

        void checkFinite(const Eigen::VectorXd &v, const char *field)
        {
            if (!v.allFinite())
                throw std::invalid_argument("InteriorPointQp: Problem." + std::string(field) +
                                            " must have finite entries");
        }

        std::vector<int> copyIndices(const int *begin, Eigen::Index size)
        {
            return std::vector<int>(begin, begin + size);
        }
    }  // namespace

    struct InteriorPointQp::Factorization
    {
        // Natural ordering: kkt_ is assembled already permuted, so factorize() reads it in place.
        Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Upper, Eigen::NaturalOrdering<int>> ldlt;
        StageKktSolver stages;
    };

    InteriorPointQp::InteriorPointQp() : factorization_(std::make_unique<Factorization>()) {}

    InteriorPointQp::InteriorPointQp(const InteriorPointQp &other) : InteriorPointQp()
    {
        settings_ = other.settings_;
    }

    InteriorPointQp &InteriorPointQp::operator=(const InteriorPointQp &other)
    {
        if (this != &other)
        {
            settings_ = other.settings_;
            analyzed_ = false;
        }
        return *this;
    }

    InteriorPointQp::InteriorPointQp(InteriorPointQp &&other) noexcept = default;
    InteriorPointQp &InteriorPointQp::operator=(InteriorPointQp &&other) noexcept = default;
    InteriorPointQp::~InteriorPointQp() = default;

    void InteriorPointQp::setSettings(const Settings &settings)
    {
        if (!(settings.tolerance > 0.0) || !(settings.infeasibilityTolerance > 0.0))
            throw std::invalid_argument("InteriorPointQp: tolerances must be > 0");
        if (settings.maxIterations < 0 || settings.refinementSteps < 0 ||
            settings.equilibrationIterations < 0)
            throw std::invalid_argument(
                "InteriorPointQp: iteration, refinement and equilibration counts "
                "must be >= 0");
        if (!(settings.regularization >= 0.0) || !std::isfinite(settings.regularization))
            throw std::invalid_argument("InteriorPointQp: regularization must be finite and >= 0");
        if (!(settings.stepFraction > 0.0 && settings.stepFraction < 1.0))
            throw std::invalid_argument("InteriorPointQp: stepFraction must be in (0, 1)");
        settings_ = settings;
    }

    void InteriorPointQp::checkAndScale(const Problem &problem)
    {
        const Eigen::Index n = problem.q.size(), p = problem.b.size(), m = problem.h.size();
        if (n == 0)
            throw std::invalid_argument("InteriorPointQp: Problem.q must have at least one entry (n > 0)");
        checkFinite(problem.q, "q");
        checkFinite(problem.b, "b");
        checkFinite(problem.h, "h");
        copyMatrix(problem.P, n, n, "P", P_);
        copyMatrix(problem.A, p, n, "A", A_);
        copyMatrix(problem.G, m, n, "G", G_);
        if (P_.nonZeros() > 0)
        {
            const SparseMatrix transposed = P_.transpose();
            const SparseMatrix difference = P_ - transposed;
            const double asymmetry =
                infNorm(Eigen::VectorXd::Map(difference.valuePtr(), difference.nonZeros()));
            const double scale = infNorm(Eigen::VectorXd::Map(P_.valuePtr(), P_.nonZeros()));
            if (asymmetry > 1e-12 * scale)
                throw std::invalid_argument(
                    "InteriorPointQp: Problem.P must be symmetric with both triangles "
                    "stored");
        }
        if (!problem.stages.empty() && static_cast<Eigen::Index>(problem.stages.size()) != n)
            throw std::invalid_argument(
                "InteriorPointQp: Problem.stages must be empty or have n = " + std::to_string(n) +
                " entries, got " + std::to_string(problem.stages.size()));
        if (std::any_of(problem.stages.begin(), problem.stages.end(), [](int stage) { return stage < 0; }))
            throw std::invalid_argument("InteriorPointQp: Problem.stages must be >= 0");
        if (settings_.kktSolver == KktSolver::StageRecursion && problem.stages.empty())
            throw std::invalid_argument(
                "InteriorPointQp: Settings.kktSolver StageRecursion needs Problem.stages");
        staged_ = useStages(problem);
        if (staged_)
            stages_ = problem.stages;
        else
            stages_.clear();
        q_ = problem.q;
        b_ = problem.b;
        h_ = problem.h;
        qNorm_ = infNorm(q_);
        bNorm_ = infNorm(b_);
        hNorm_ = infNorm(h_);
        D_.setOnes(n);
        ea_.setOnes(p);
        eg_.setOnes(m);
        c_ = 1.0;
        equilibrate(settings_.equilibrationIterations);
    }

    bool InteriorPointQp::useStages(const Problem &problem) const
    {
        return settings_.kktSolver != KktSolver::SparseLdlt && !problem.stages.empty();
    }

    void InteriorPointQp::equilibrate(int rounds)
    {
        if (rounds == 0)
            return;
        const Eigen::Index n = q_.size();
        Eigen::VectorXd cols(n), rowsA(b_.size()), rowsG(h_.size()), unused(n);
        for (int round = 0; round < rounds; ++round)
        {
            // The KKT matrix is symmetric: column j of the x block sees P, A and G; row r of A (G) is
            // also column n + r.
            cols.setZero();
            rowsA.setZero();
            rowsG.setZero();
            unused.setZero();
            maxAbs(P_, unused, cols);
            maxAbs(A_, rowsA, cols);
            maxAbs(G_, rowsG, cols);
            cols = cols.unaryExpr(&ruizFactor);
            rowsA = rowsA.unaryExpr(&ruizFactor);
            rowsG = rowsG.unaryExpr(&ruizFactor);
            scaleMatrix(P_, cols, cols);
            scaleMatrix(A_, rowsA, cols);
            scaleMatrix(G_, rowsG, cols);
            q_.array() *= cols.array();
            b_.array() *= rowsA.array();
            h_.array() *= rowsG.array();
            D_.array() *= cols.array();
            ea_.array() *= rowsA.array();
            eg_.array() *= rowsG.array();
        }
        cols.setZero();
        unused.setZero();
        maxAbs(P_, unused, cols);
        const double size = std::max(cols.mean(), infNorm(q_));
        c_ = size <= 1e-8 ? 1.0 : std::clamp(1.0 / size, 1e-4, 1e4);
        P_ *= c_;
        q_ *= c_;
    }

    bool InteriorPointQp::sameStructure() const
    {
        const Structure &s = structure_;
        auto same = [](const std::vector<int> &cached, const SparseMatrix &matrix)
        {
            return cached.size() == static_cast<std::size_t>(matrix.nonZeros()) &&
                   std::equal(cached.begin(), cached.end(), matrix.innerIndexPtr());
        };
        auto sameOuter = [](const std::vector<int> &cached, const SparseMatrix &matrix)
        {
            return cached.size() == static_cast<std::size_t>(matrix.outerSize() + 1) &&
                   std::equal(cached.begin(), cached.end(), matrix.outerIndexPtr());
        };
        return s.n == q_.size() && s.p == b_.size() && s.m == h_.size() && s.staged == staged_ &&
               s.stages == stages_ && sameOuter(s.pOuter, P_) && same(s.pInner, P_) &&
               sameOuter(s.aOuter, A_) && same(s.aInner, A_) && sameOuter(s.gOuter, G_) && same(s.gInner, G_);
    }

    void InteriorPointQp::analyze()
    {
        const int n = static_cast<int>(q_.size()), p = static_cast<int>(b_.size()),
                  m = static_cast<int>(h_.size());
        const int size = n + p;
        structure_.n = n;
        structure_.p = p;
        structure_.m = m;
        structure_.pOuter = copyIndices(P_.outerIndexPtr(), P_.outerSize() + 1);
        structure_.pInner = copyIndices(P_.innerIndexPtr(), P_.nonZeros());
        structure_.aOuter = copyIndices(A_.outerIndexPtr(), A_.outerSize() + 1);
        structure_.aInner = copyIndices(A_.innerIndexPtr(), A_.nonZeros());
        structure_.gOuter = copyIndices(G_.outerIndexPtr(), G_.outerSize() + 1);
        structure_.gInner = copyIndices(G_.innerIndexPtr(), G_.nonZeros());
        structure_.staged = staged_;
        structure_.stages = stages_;
        if (staged_)
        {
            // The recursion works in the problem's order.
            analyzed_ = false;
            structure_.n = -1;  // until the analysis succeeds (it throws on a map the matrices break)
            factorization_->stages.analyze(stages_, P_, A_, G_);
            structure_.n = n;
            perm_.resize(size);
            for (int i = 0; i < size; ++i)
                perm_[i] = i;
            analyzed_ = true;
            return;
        }

        // G by rows: for row g, the value positions of its entries and their columns.
        const SparseRowIndex gRows(G_);
        const std::vector<int> &rowStart = gRows.start, &rowEntry = gRows.entry, &rowColumn = gRows.column;

        // The lower triangle of the pattern in the original order, then a fill-reducing order of it.
        using Triplet = Eigen::Triplet<double, int>;
        std::vector<std::pair<int, int>> entries;  // (row, column), row >= column
        entries.reserve(size + P_.nonZeros() + A_.nonZeros());
        for (int i = 0; i < size; ++i)
            entries.emplace_back(i, i);
        for (int j = 0; j < n; ++j)
            for (int e = P_.outerIndexPtr()[j]; e < P_.outerIndexPtr()[j + 1]; ++e)
                if (P_.innerIndexPtr()[e] > j)
                    entries.emplace_back(P_.innerIndexPtr()[e], j);
        for (int j = 0; j < n; ++j)
            for (int e = A_.outerIndexPtr()[j]; e < A_.outerIndexPtr()[j + 1]; ++e)
                entries.emplace_back(n + A_.innerIndexPtr()[e], j);
        for (int g = 0; g < m; ++g)
            for (int a = rowStart[g]; a < rowStart[g + 1]; ++a)
                for (int b = a + 1; b < rowStart[g + 1]; ++b)
                    entries.emplace_back(std::max(rowColumn[a], rowColumn[b]),
                                         std::min(rowColumn[a], rowColumn[b]));
        std::vector<Triplet> triplets;
        triplets.reserve(entries.size());
        for (const auto &[row, column] : entries)
            triplets.emplace_back(row, column, 1.0);
        SparseMatrix pattern(size, size);
        pattern.setFromTriplets(triplets.begin(), triplets.end());
        Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> inverse;
        Eigen::AMDOrdering<int> ordering;
        ordering(pattern, inverse);
        perm_.assign(size, 0);
        for (int k = 0; k < size; ++k)
            perm_[inverse.indices()[k]] = k;  // the ordering eliminates old index indices()[k] k-th
        regularizationSign_.resize(size);
        for (int i = 0; i < size; ++i)
            regularizationSign_[perm_[i]] = i < n ? 1.0 : -1.0;

        // The upper triangle in the new order, assembled in place each iteration.
        triplets.clear();
        for (const auto &[row, column] : entries)
        {
            const int a = perm_[row], b = perm_[column];
            triplets.emplace_back(std::min(a, b), std::max(a, b), 0.0);
        }
        kkt_.resize(size, size);
        kkt_.setFromTriplets(triplets.begin(), triplets.end());
        kkt_.makeCompressed();
        auto position = [this](int i, int j)
        {
            const int row = std::min(perm_[i], perm_[j]), column = std::max(perm_[i], perm_[j]);
            const int *begin = kkt_.innerIndexPtr() + kkt_.outerIndexPtr()[column];
            const int *end = kkt_.innerIndexPtr() + kkt_.outerIndexPtr()[column + 1];
            const int *found = std::lower_bound(begin, end, row);
            assert(found != end && *found == row);
            return static_cast<int>(found - kkt_.innerIndexPtr());
        };
        diagPos_.resize(size);
        for (int i = 0; i < size; ++i)
            diagPos_[i] = position(i, i);
        pPos_.assign(P_.nonZeros(), -1);
        for (int j = 0; j < n; ++j)
            for (int e = P_.outerIndexPtr()[j]; e < P_.outerIndexPtr()[j + 1]; ++e)
                if (P_.innerIndexPtr()[e] >= j)
                    pPos_[e] = position(P_.innerIndexPtr()[e], j);
        aPos_.resize(A_.nonZeros());
        for (int j = 0; j < n; ++j)
            for (int e = A_.outerIndexPtr()[j]; e < A_.outerIndexPtr()[j + 1]; ++e)
                aPos_[e] = position(n + A_.innerIndexPtr()[e], j);
        gwgPos_.clear();
        gwgRow_.clear();
        gwgE1_.clear();
        gwgE2_.clear();
        for (int g = 0; g < m; ++g)
            for (int a = rowStart[g]; a < rowStart[g + 1]; ++a)
                for (int b = a; b < rowStart[g + 1]; ++b)
                {
                    gwgPos_.push_back(position(rowColumn[a], rowColumn[b]));
                    gwgRow_.push_back(g);
                    gwgE1_.push_back(rowEntry[a]);
                    gwgE2_.push_back(rowEntry[b]);
                }
        factorization_->ldlt.analyzePattern(kkt_);
        analyzed_ = true;
    }

    void InteriorPointQp::assemble()
    {
        double *value = kkt_.valuePtr();
        std::fill(value, value + kkt_.nonZeros(), 0.0);
        for (std::size_t e = 0; e < pPos_.size(); ++e)
            if (pPos_[e] >= 0)
                value[pPos_[e]] += P_.valuePtr()[e];
        for (std::size_t e = 0; e < aPos_.size(); ++e)
            value[aPos_[e]] += A_.valuePtr()[e];
        const double *g = G_.valuePtr();
        for (std::size_t t = 0; t < gwgPos_.size(); ++t)
            value[gwgPos_[t]] += w_[gwgRow_[t]] * g[gwgE1_[t]] * g[gwgE2_[t]];
    }

    bool InteriorPointQp::factorize()
    {
        // A quasi-definite matrix has an LDL' with n positive and p negative pivots in any order, but
        // in floating point a pivot below eps times the largest diagonal entry (the L1 epigraph rows
        // u - t <= 0, -u - t <= 0 with one of them active make a 2 x 2 block of weights 1e9 whose Schur
        // complement is ~1e-16) comes out zero or of the wrong sign: retry with regularizations
        // relative to that entry.
        const int n = static_cast<int>(q_.size());
        const double base = settings_.regularization;
        double largest = 0.0;
        if (staged_)
            largest = factorization_->stages.assemble(P_, G_, w_);
        else
        {
            assemble();
            for (int position : diagPos_)
                largest = std::max(largest, std::abs(kkt_.valuePtr()[position]));
        }
        const double retry = std::max({100.0 * base, 1e-13 * largest, 1e-12});
        double applied = 0.0;
        for (double delta : {base, retry, 100.0 * retry, 1e4 * retry})
        {
            if (staged_)
            {
                // Two Cholesky factorizations a stage: a success is the quasi-definite inertia.
                delta_ = delta;
                if (factorization_->stages.factorize(delta))
                    return true;
                continue;
            }
            for (std::size_t i = 0; i < diagPos_.size(); ++i)
                kkt_.valuePtr()[diagPos_[i]] += static_cast<int>(i) < n ? delta - applied : applied - delta;
            applied = delta_ = delta;
            factorization_->ldlt.factorize(kkt_);
            if (factorization_->ldlt.info() != Eigen::Success)
            {
                continue;
            }
            const Eigen::VectorXd &d = factorization_->ldlt.vectorD();
            int positive = 0;
            bool finite = true;
            for (Eigen::Index k = 0; k < d.size(); ++k)
            {
                finite = finite && std::isfinite(d[k]) && d[k] != 0.0;
                positive += d[k] > 0.0 ? 1 : 0;
            }
            if (finite && positive == n)
                return true;
        }
        return false;
    }

    void InteriorPointQp::solveRegularized(const Eigen::VectorXd &rhs, Eigen::VectorXd &solution)
    {
        if (staged_)
            factorization_->stages.solve(rhs, solution);
        else
            solution = factorization_->ldlt.solve(rhs);
    }

    void InteriorPointQp::multiplyUnregularized(const Eigen::VectorXd &u, Eigen::VectorXd &result)
    {
        if (staged_)
        {
            // [P + G'WG, A'; A, 0] u from the sparse matrices (perm_ is the identity).
            const Eigen::Index n = q_.size();
            result.setZero();
            multiplyAdd(P_, u.data(), result.data());
            multiplyTransposedAdd(A_, u.data() + n, result.data());
            workM2_.setZero();
            multiplyAdd(G_, u.data(), workM2_.data());
            workM2_.array() *= w_.array();
            multiplyTransposedAdd(G_, workM2_.data(), result.data());
            multiplyAdd(A_, u.data(), result.data() + n);
            return;
        }
        // kkt_ holds the upper triangle of K + delta_ diag(I, -I) in the permuted order.
        const int *outer = kkt_.outerIndexPtr();
        const int *inner = kkt_.innerIndexPtr();
        const double *value = kkt_.valuePtr();
        result = -delta_ * regularizationSign_.cwiseProduct(u);
        for (Eigen::Index j = 0; j < kkt_.outerSize(); ++j)
        {
            const double uj = u[j];
            double sum = 0.0;
            for (int e = outer[j]; e < outer[j + 1]; ++e)
            {
                const int i = inner[e];
                result[i] += value[e] * uj;
                if (i != j)
                    sum += value[e] * u[i];
            }
            result[j] += sum;
        }
    }

    void InteriorPointQp::solveKkt(const Eigen::VectorXd &rhs, Eigen::VectorXd &solution, int refinementSteps)
    {
        // Everything in the permuted order; refinement against the unregularized matrix.
        const Eigen::Index size = rhs.size();
        for (Eigen::Index i = 0; i < size; ++i)
            permIn_[perm_[i]] = rhs[i];
        solveRegularized(permIn_, permOut_);
        if (refinementSteps > 0)
        {
            multiplyUnregularized(permOut_, res_);
            res_ = permIn_ - res_;
            double residual = infNorm(res_);
            // Refine until the residual is at rounding level or stops halving (each step costs a solve).
            const double floor = 1e-12 * (1.0 + infNorm(permIn_));
            for (int step = 0; step < refinementSteps && residual > floor; ++step)
            {
                solveRegularized(res_, trial_);
                trial_ += permOut_;
                multiplyUnregularized(trial_, corr_);
                corr_ = permIn_ - corr_;
                const double trialResidual = infNorm(corr_);
                if (!(trialResidual < residual))
                    break;  // the unregularized matrix may be singular: keep the best solution
                permOut_.swap(trial_);
                res_.swap(corr_);
                const bool stalled = trialResidual > 0.5 * residual;
                residual = trialResidual;
                if (stalled)
                    break;
            }
        }
        for (Eigen::Index i = 0; i < size; ++i)
            solution[i] = permOut_[perm_[i]];
    }

    void InteriorPointQp::newtonStep(const Eigen::VectorXd &rsz, int refinementSteps)
    {
        // Eliminating ds = -(rsz + s dz) / z and dz = W (G dx + rg - rsz / z) from the Newton system
        // P dx + A'dy + G'dz = -rd, A dx = -rp, G dx + ds = -rg, Z ds + S dz = -rsz.
        const Eigen::Index n = q_.size();
        workM_ = w_.cwiseProduct(rg_) - rsz.cwiseQuotient(s_);
        multiplyTransposed(G_, workM_, workN_);
        rhs_.head(n) = -rd_ - workN_;
        rhs_.tail(b_.size()) = -rp_;
        solveKkt(rhs_, sol_, refinementSteps);
        dx_ = sol_.head(n);
        dy_ = sol_.tail(b_.size());
        multiply(G_, dx_, dz_);
        dz_ = w_.cwiseProduct(dz_) + workM_;
        ds_ = -(rsz + s_.cwiseProduct(dz_)).cwiseQuotient(z_);
    }

    void InteriorPointQp::computeResiduals()
    {
        multiply(P_, x_, px_);
        multiply(A_, x_, ax_);
        multiply(G_, x_, gx_);
        multiplyTransposed(A_, y_, aty_);
        multiplyTransposed(G_, z_, gtz_);
        rd_ = px_ + q_ + aty_ + gtz_;
        rp_ = ax_ - b_;
        rg_ = gx_ + s_ - h_;
    }

    bool InteriorPointQp::finite() const
    {
        return x_.allFinite() && y_.allFinite() && z_.allFinite() && s_.allFinite() && rd_.allFinite() &&
               rp_.allFinite() && rg_.allFinite();
    }

    InteriorPointQp::Solution InteriorPointQp::makeSolution(Status status, int iterations)
    {
        Solution solution;
        solution.status = status;
        solution.iterations = iterations;
        solution.x = D_.cwiseProduct(x_);
        solution.y = ea_.cwiseProduct(y_) / c_;
        solution.z = eg_.cwiseProduct(z_) / c_;
        solution.s = s_.cwiseQuotient(eg_);
        solution.primalResidual = std::max(infNorm(rp_.cwiseQuotient(ea_)), infNorm(rg_.cwiseQuotient(eg_)));
        solution.dualResidual = infNorm(rd_.cwiseQuotient(D_)) / c_;
        solution.gap = s_.dot(z_) / c_;
        solution.objective = (0.5 * x_.dot(px_) + q_.dot(x_)) / c_;
        return solution;
    }

    InteriorPointQp::Solution InteriorPointQp::solve(const Problem &problem)
    {
        checkAndScale(problem);
        if (!factorization_)  // moved from
        {
            factorization_ = std::make_unique<Factorization>();
            analyzed_ = false;
        }
        if (!analyzed_ || !sameStructure())
            analyze();
        if (staged_)
            factorization_->stages.loadEqualities(A_);
        const Eigen::Index n = q_.size(), p = b_.size(), m = h_.size(), size = n + p;
        for (Eigen::VectorXd *v : {&x_, &dx_, &px_, &aty_, &gtz_, &rd_, &workN_, &lastStep_})
            v->setZero(n);
        for (Eigen::VectorXd *v : {&y_, &dy_, &ax_, &rp_, &workP_})
            v->setZero(p);
        for (Eigen::VectorXd *v :
             {&z_, &s_, &dz_, &ds_, &dzAff_, &dsAff_, &w_, &gx_, &rg_, &rsz_, &workM_, &workM2_})
            v->setZero(m);
        for (Eigen::VectorXd *v : {&rhs_, &sol_, &res_, &corr_, &trial_, &permIn_, &permOut_})
            v->setZero(size);

        // Start: the KKT system with W = I, i.e. min 1/2 x'Px + q'x + 1/2 |Gx - h|^2 s.t. Ax = b.
        w_.setOnes();
        if (!factorize())
        {
            computeResiduals();
            return makeSolution(Status::NumericalFailure, 0);
        }
        multiplyTransposed(G_, h_, workN_);
        rhs_.head(n) = workN_ - q_;
        rhs_.tail(p) = b_;
        solveKkt(rhs_, sol_, settings_.refinementSteps);
        x_ = sol_.head(n);
        y_ = sol_.tail(p);
        if (m > 0)
        {
            multiply(G_, x_, gx_);
            s_ = h_ - gx_;
            z_ = -s_;
            // z = 1 rather than coneqp's shifted Gx - h: rows far from binding (large s) would
            // otherwise start with z ~ s, and the equilibrated cost is of order 1 (fewer iterations
            // on qp-solver-benchmark's problems, 16-20 instead of 16-23).
            const double minS = s_.minCoeff();
            if (minS <= 0.0)
                s_.array() += 1.0 - minS;
            z_.setOnes();
        }

        const double tolerance = settings_.tolerance, eps = settings_.infeasibilityTolerance;
        for (int iteration = 0;; ++iteration)
        {
            computeResiduals();
            if (!finite())
                return makeSolution(Status::NumericalFailure, iteration);
            // The tests of the class description, in the original units.
            const double cInv = 1.0 / c_;
            const double primalEq =
                infNorm(rp_.cwiseQuotient(ea_)) / (1.0 + std::max(bNorm_, infNorm(ax_.cwiseQuotient(ea_))));
            const double primalIn =
                infNorm(rg_.cwiseQuotient(eg_)) /
                (1.0 + std::max({hNorm_, infNorm(gx_.cwiseQuotient(eg_)), infNorm(s_.cwiseQuotient(eg_))}));
            const double primal = std::max(primalEq, primalIn);
            const double dual = cInv * infNorm(rd_.cwiseQuotient(D_)) /
                                (1.0 + std::max({qNorm_, cInv * infNorm(px_.cwiseQuotient(D_)),
                                                 cInv * infNorm(aty_.cwiseQuotient(D_)),
                                                 cInv * infNorm(gtz_.cwiseQuotient(D_))}));
            const double objective = cInv * (0.5 * x_.dot(px_) + q_.dot(x_));
            const double gap = cInv * s_.dot(z_) / (1.0 + std::abs(objective));
            if (primal <= tolerance && dual <= tolerance && gap <= tolerance)
                return makeSolution(Status::Solved, iteration);
            if (iteration > 0 && primal > tolerance)
            {
                const double t = -(b_.dot(y_) + h_.dot(z_));
                if (t > 0.0 && infNorm(aty_ + gtz_) <= eps * t)
                    return makeSolution(Status::PrimalInfeasible, iteration);
            }
            if (iteration > 0 && dual > tolerance)
            {
                const double t = -q_.dot(lastStep_);
                if (t > 0.0)
                {
                    multiply(P_, lastStep_, workN_);
                    multiply(A_, lastStep_, workP_);
                    multiply(G_, lastStep_, workM2_);
                    const double rise = m == 0 ? 0.0 : std::max(0.0, workM2_.maxCoeff());
                    if (infNorm(workN_) <= eps * t && infNorm(workP_) <= eps * t && rise <= eps * t)
                        return makeSolution(Status::DualInfeasible, iteration);
                }
            }
            if (iteration >= settings_.maxIterations)
                return makeSolution(Status::IterationLimit, iteration);

            w_ = z_.cwiseQuotient(s_);
            if (!factorize())
                return makeSolution(Status::NumericalFailure, iteration);
            double alpha = 1.0;
            if (m == 0)
                newtonStep(rsz_, settings_.refinementSteps);
            else
            {
                // Predictor (affine scaling), then Mehrotra's centering and second-order corrector.
                rsz_ = s_.cwiseProduct(z_);
                newtonStep(rsz_, 0);  // only sigma and the corrector term use it: no refinement
                const double alphaAff = std::min({1.0, stepToBoundary(s_, ds_), stepToBoundary(z_, dz_)});
                const double mu = s_.dot(z_) / static_cast<double>(m);
                const double muAff = (s_ + alphaAff * ds_).dot(z_ + alphaAff * dz_) / static_cast<double>(m);
                const double sigma = std::clamp(std::pow(muAff / mu, 3), 0.0, 1.0);
                dsAff_ = ds_;
                dzAff_ = dz_;
                rsz_ = s_.cwiseProduct(z_) + dsAff_.cwiseProduct(dzAff_);
                rsz_.array() -= sigma * mu;
                newtonStep(rsz_, settings_.refinementSteps);
                alpha = std::min(
                    1.0, settings_.stepFraction * std::min(stepToBoundary(s_, ds_), stepToBoundary(z_, dz_)));
            }
            if (!dx_.allFinite() || !dy_.allFinite() || !dz_.allFinite() || !ds_.allFinite())
                return makeSolution(Status::NumericalFailure, iteration + 1);
            x_ += alpha * dx_;
            y_ += alpha * dy_;
            z_ += alpha * dz_;
            s_ += alpha * ds_;
            lastStep_ = alpha * dx_;
        }
    }

    std::string statusName(InteriorPointQp::Status status)
    {
        switch (status)
        {
            case InteriorPointQp::Status::Solved:
                return "solved";
            case InteriorPointQp::Status::IterationLimit:
                return "iteration_limit";
            case InteriorPointQp::Status::PrimalInfeasible:
                return "primal_infeasible";
            case InteriorPointQp::Status::DualInfeasible:
                return "dual_infeasible";
            case InteriorPointQp::Status::NumericalFailure:
                return "numerical_failure";
        }
        return "unknown";
    }
}  // namespace ompl_formation
