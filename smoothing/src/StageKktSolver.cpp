#include "StageKktSolver.h"

#include "SparseRowIndex.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <stdexcept>
#include <string>

namespace ompl_formation
{
    namespace
    {
        /** \a triangular^{-1} \a rhs in place. Eigen's triangular solve takes the address of the first
            coefficient, which an empty right-hand side (a stage without rows of that kind) does not have. */
        template <typename Triangular, typename Rhs>
        void solveInPlace(const Triangular &triangular, Rhs &rhs)
        {
            if (rhs.size() > 0)
                triangular.solveInPlace(rhs);
        }

        /** \a target += \a alpha \a lhs \a rhs; nothing when a factor is empty (for the same reason). */
        template <typename Target, typename Lhs, typename Rhs>
        void addProduct(Target &target, const Lhs &lhs, const Rhs &rhs, double alpha)
        {
            if (lhs.size() > 0 && rhs.size() > 0)
                target.noalias() += alpha * (lhs * rhs);
        }

        /** The lower triangle of \a target += \a alpha \a u \a u'; nothing for an empty \a u. */
        template <typename U>
        void rankUpdate(Eigen::MatrixXd &target, const U &u, double alpha = 1.0)
        {
            if (u.size() > 0)
                target.selfadjointView<Eigen::Lower>().rankUpdate(u, alpha);
        }
    }  // namespace

    void StageKktSolver::analyze(const std::vector<int> &stages, const Eigen::SparseMatrix<double> &P,
                                 const Eigen::SparseMatrix<double> &A, const Eigen::SparseMatrix<double> &G)
    {
        const int n = static_cast<int>(stages.size()), p = static_cast<int>(A.rows()),
                  m = static_cast<int>(G.rows());
        assert(P.cols() == n && A.cols() == n && G.cols() == n);
        assert(P.isCompressed() && G.isCompressed());  // value positions index valuePtr()
        const int count = n == 0 ? 0 : *std::max_element(stages.begin(), stages.end()) + 1;
        stages_.assign(count, Stage());
        stageOf_ = stages;
        localOf_.resize(n);
        for (int j = 0; j < n; ++j)
        {
            assert(stages[j] >= 0);
            std::vector<int> &variables = stages_[stages[j]].variables;
            localOf_[j] = static_cast<int>(variables.size());
            variables.push_back(j);
        }

        // Rows of A: the highest stage they touch, and at most the one before besides.
        std::vector<int> lowest(p, count), highest(p, -1);
        for (int j = 0; j < n; ++j)
            for (Eigen::SparseMatrix<double>::InnerIterator it(A, j); it; ++it)
            {
                lowest[it.row()] = std::min(lowest[it.row()], stages[j]);
                highest[it.row()] = std::max(highest[it.row()], stages[j]);
            }
        rowStage_.resize(p);
        rowLocal_.resize(p);
        for (int r = 0; r < p; ++r)
        {
            if (highest[r] > lowest[r] + 1)
                throw std::invalid_argument("InteriorPointQp: Problem.stages: row " + std::to_string(r) +
                                            " of A must touch two consecutive stages at most, it spans " +
                                            std::to_string(lowest[r]) + " to " + std::to_string(highest[r]));
            rowStage_[r] = std::max(highest[r], 0);  // an empty row: any stage
            std::vector<int> &rows = stages_[rowStage_[r]].rows;
            rowLocal_[r] = static_cast<int>(rows.size());
            rows.push_back(r);
        }

        pEntry_.clear();
        pStage_.clear();
        pRow_.clear();
        pColumn_.clear();
        for (int j = 0; j < n; ++j)
            for (int e = P.outerIndexPtr()[j]; e < P.outerIndexPtr()[j + 1]; ++e)
            {
                const int i = P.innerIndexPtr()[e];
                if (stages[i] != stages[j])
                    throw std::invalid_argument(
                        "InteriorPointQp: Problem.stages: P must couple variables of "
                        "one stage only, entry (" +
                        std::to_string(i) + ", " + std::to_string(j) + ") does not");
                if (i < j)
                    continue;
                pEntry_.push_back(e);
                pStage_.push_back(stages[j]);
                pRow_.push_back(localOf_[i]);
                pColumn_.push_back(localOf_[j]);
            }

        // G by rows, then the pairs of entries of each row.
        const SparseRowIndex gRows(G);
        const std::vector<int> &rowStart = gRows.start, &rowEntry = gRows.entry, &rowColumn = gRows.column;
        for (std::vector<int> *v : {&gRow_, &gE1_, &gE2_, &gStage_, &gRowLocal_, &gColumnLocal_})
            v->clear();
        for (int g = 0; g < m; ++g)
            for (int a = rowStart[g]; a < rowStart[g + 1]; ++a)
            {
                if (stages[rowColumn[a]] != stages[rowColumn[rowStart[g]]])
                    throw std::invalid_argument("InteriorPointQp: Problem.stages: row " + std::to_string(g) +
                                                " of G must touch one stage only");
                for (int b = rowStart[g]; b < rowStart[g + 1]; ++b)
                {
                    // H's lower triangle: local row >= local column.
                    const int i = localOf_[rowColumn[a]], j = localOf_[rowColumn[b]];
                    if (i < j)
                        continue;
                    gRow_.push_back(g);
                    gE1_.push_back(rowEntry[a]);
                    gE2_.push_back(rowEntry[b]);
                    gStage_.push_back(stages[rowColumn[a]]);
                    gRowLocal_.push_back(i);
                    gColumnLocal_.push_back(j);
                }
            }

        for (int k = 0; k < count; ++k)
        {
            Stage &stage = stages_[k];
            const Eigen::Index nz = static_cast<Eigen::Index>(stage.variables.size()),
                               ne = static_cast<Eigen::Index>(stage.rows.size()),
                               nextNe =
                                   k + 1 < count ? static_cast<Eigen::Index>(stages_[k + 1].rows.size()) : 0;
            stage.H.setZero(nz, nz);
            stage.workS.setZero(ne, ne);
            stage.R.setZero(ne, ne);
            stage.N.setZero(ne, nz);
            stage.C.setZero(nextNe, nz);
            stage.V.setZero(nz, ne);
            stage.U.setZero(nz, nextNe);
            stage.Z.setZero(ne, nextNe);
            stage.a.setZero(nz);
            stage.beta.setZero(ne);
            stage.x.setZero(nz);
            stage.e.setZero(ne);
        }
    }

    void StageKktSolver::loadEqualities(const Eigen::SparseMatrix<double> &A)
    {
        for (Stage &stage : stages_)
        {
            stage.N.setZero();
            stage.C.setZero();
        }
        for (Eigen::Index j = 0; j < A.outerSize(); ++j)
            for (Eigen::SparseMatrix<double>::InnerIterator it(A, j); it; ++it)
            {
                const int stage = rowStage_[it.row()], row = rowLocal_[it.row()], column = localOf_[j];
                if (stageOf_[j] == stage)
                    stages_[stage].N(row, column) = it.value();
                else
                    stages_[stage - 1].C(row, column) = it.value();
            }
    }

    double StageKktSolver::assemble(const Eigen::SparseMatrix<double> &P,
                                    const Eigen::SparseMatrix<double> &G, const Eigen::VectorXd &w)
    {
        for (Stage &stage : stages_)
            stage.H.setZero();
        const double *pValue = P.valuePtr();
        for (std::size_t t = 0; t < pEntry_.size(); ++t)
            stages_[pStage_[t]].H(pRow_[t], pColumn_[t]) += pValue[pEntry_[t]];
        const double *gValue = G.valuePtr();
        for (std::size_t t = 0; t < gRow_.size(); ++t)
            stages_[gStage_[t]].H(gRowLocal_[t], gColumnLocal_[t]) +=
                w[gRow_[t]] * gValue[gE1_[t]] * gValue[gE2_[t]];
        double largest = 0.0;
        for (const Stage &stage : stages_)
            if (stage.H.size() > 0)
                largest = std::max(largest, stage.H.diagonal().cwiseAbs().maxCoeff());
        return largest;
    }

    bool StageKktSolver::factorize(double delta)
    {
        const auto positive = [](const Eigen::LLT<Eigen::MatrixXd> &llt)
        { return llt.info() == Eigen::Success && llt.matrixLLT().diagonal().allFinite(); };
        for (std::size_t k = 0; k < stages_.size(); ++k)
        {
            Stage &stage = stages_[k];
            // M_k = H_k + delta I (lower triangle).
            stage.m.compute(stage.H + delta * Eigen::MatrixXd::Identity(stage.H.rows(), stage.H.cols()));
            if (!positive(stage.m))
                return false;
            // S_k = delta I + R_k + V'V, V = Lm^{-1} N_k'.
            stage.V = stage.N.transpose();
            solveInPlace(stage.m.matrixL(), stage.V);
            stage.workS = stage.R;
            rankUpdate(stage.workS, stage.V.transpose());
            stage.workS.diagonal().array() += delta;
            stage.s.compute(stage.workS);
            if (!positive(stage.s))
                return false;
            if (k + 1 == stages_.size())
                break;
            // R_{k+1} = C_k Sigma_k C_k' = U'U - Z'Z, U = Lm^{-1} C_k', Z = Ls^{-1} V'U.
            Stage &next = stages_[k + 1];
            stage.U = stage.C.transpose();
            solveInPlace(stage.m.matrixL(), stage.U);
            stage.Z.setZero(stage.V.cols(), stage.U.cols());
            addProduct(stage.Z, stage.V.transpose(), stage.U, 1.0);
            solveInPlace(stage.s.matrixL(), stage.Z);
            next.R.setZero();
            rankUpdate(next.R, stage.U.transpose());
            rankUpdate(next.R, stage.Z.transpose(), -1.0);
        }
        return true;
    }

    void StageKktSolver::applyInverse(Stage &stage, const double *rhsE)
    {
        // D_k [x; e] = [a; b] with stage.a = Lm^{-1} a on entry: e = Ls^{-T} Ls^{-1} (V' Lm^{-1} a - b),
        // x = Lm^{-T} (Lm^{-1} a - V e).
        for (std::size_t i = 0; i < stage.rows.size(); ++i)
            stage.e[static_cast<Eigen::Index>(i)] = -rhsE[stage.rows[i]];
        addProduct(stage.e, stage.V.transpose(), stage.a, 1.0);
        solveInPlace(stage.s.matrixL(), stage.e);
        solveInPlace(stage.s.matrixU(), stage.e);
        stage.x = stage.a;
        addProduct(stage.x, stage.V, stage.e, -1.0);
        solveInPlace(stage.m.matrixU(), stage.x);
    }

    void StageKktSolver::solve(const Eigen::VectorXd &rhs, Eigen::VectorXd &solution)
    {
        // Forward: b_{k+1} -= C_k x_k with (x_k, e_k) = D_k^{-1} (a_k, b_k); the updated b_k are kept in
        // solution's row part, the a_k in the stages.
        const Eigen::Index n = static_cast<Eigen::Index>(stageOf_.size());
        const int count = numStages();
        for (Eigen::Index i = n; i < rhs.size(); ++i)
            solution[i] = rhs[i];
        double *rows = solution.data() + n;
        for (int k = 0; k < count; ++k)
        {
            Stage &stage = stages_[k];
            for (std::size_t i = 0; i < stage.variables.size(); ++i)
                stage.a[static_cast<Eigen::Index>(i)] = rhs[stage.variables[i]];
            solveInPlace(stage.m.matrixL(), stage.a);
            if (k + 1 == count)
                break;
            applyInverse(stage, rows);
            Stage &next = stages_[k + 1];
            stage.beta.setZero(stage.C.rows());  // the next stage's rows
            addProduct(stage.beta, stage.C, stage.x, 1.0);
            for (std::size_t i = 0; i < next.rows.size(); ++i)
                rows[next.rows[i]] -= stage.beta[static_cast<Eigen::Index>(i)];
        }
        // Backward: (x_k, e_k) = D_k^{-1} (a_k - C_k' e_{k+1}, b_k).
        for (int k = count - 1; k >= 0; --k)
        {
            Stage &stage = stages_[k];
            if (k + 1 < count && stage.C.rows() > 0)
            {
                for (std::size_t i = 0; i < stage.variables.size(); ++i)
                    stage.a[static_cast<Eigen::Index>(i)] = rhs[stage.variables[i]];
                addProduct(stage.a, stage.C.transpose(), stages_[k + 1].e, -1.0);
                solveInPlace(stage.m.matrixL(), stage.a);
            }
            applyInverse(stage, rows);
            for (std::size_t i = 0; i < stage.variables.size(); ++i)
                solution[stage.variables[i]] = stage.x[static_cast<Eigen::Index>(i)];
        }
        for (int k = 0; k < count; ++k)
        {
            const Stage &stage = stages_[k];
            for (std::size_t i = 0; i < stage.rows.size(); ++i)
                rows[stage.rows[i]] = stage.e[static_cast<Eigen::Index>(i)];
        }
    }
}  // namespace ompl_formation
