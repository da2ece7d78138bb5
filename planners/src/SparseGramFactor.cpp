#include "ompl_formation/planners/SparseGramFactor.h"

#include <cholmod.h>
#include <dlfcn.h>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace ompl_formation
{
    namespace
    {
        constexpr std::size_t absent = std::numeric_limits<std::size_t>::max();
        /** Largest relative backward error |G_PP z - r| / (|r| + max diag(G_PP) |z|) (infinity
            norms) a solve may have; a backward-stable factorization stays near 1e-16 times the
            rows' fill, the Schur complement only loses it through cancellation. */
        constexpr double backwardTolerance = 1e-10;

        /** Serial OpenMP while alive: CHOLMOD opens a team of 4 threads for each large supernode's
            copy loops, whose start and wake-ups cost more than these loops (a 2-core machine spent
            a fifth of a 1000-spacecraft plan in them). The process's previous setting comes back
            (the project runs no other OpenMP code). The runtime is the one CHOLMOD loaded, found
            by name; without one (CHOLMOD built serial) there is nothing to turn off. */
        class SerialOpenMp
        {
          public:
            SerialOpenMp()
            {
                if (runtime().get != nullptr && runtime().set != nullptr)
                {
                    levels_ = runtime().get();
                    runtime().set(0);
                }
            }
            ~SerialOpenMp()
            {
                if (levels_ >= 0)
                    runtime().set(levels_);
            }
            SerialOpenMp(const SerialOpenMp &) = delete;
            SerialOpenMp &operator=(const SerialOpenMp &) = delete;

          private:
            struct Runtime
            {
                int (*get)();
                void (*set)(int);
            };
            static const Runtime &runtime()
            {
                static const Runtime r{
                    reinterpret_cast<int (*)()>(dlsym(RTLD_DEFAULT, "omp_get_max_active_levels")),
                    reinterpret_cast<void (*)(int)>(dlsym(RTLD_DEFAULT, "omp_set_max_active_levels"))};
                return r;
            }
            int levels_{-1};
        };
    }  // namespace

    /** CHOLMOD's state: its common block, the base's factor, and the dense workspaces that
        cholmod_solve2 reuses from one triangular solve to the next. */
    struct SparseGramFactor::Cholmod
    {
        cholmod_common common;
        cholmod_factor *factor{nullptr};
        cholmod_dense *first{nullptr}, *second{nullptr}, *y{nullptr}, *e{nullptr};

        Cholmod()
        {
            cholmod_start(&common);
            common.print = 0;     // a failed factorization is reported by the return value
            common.final_ll = 1;  // L L^T also for a simplicial factor: W = L^-1 P C needs it
        }
        ~Cholmod()
        {
            cholmod_free_factor(&factor, &common);
            for (cholmod_dense **d : {&first, &second, &y, &e})
                cholmod_free_dense(d, &common);
            cholmod_finish(&common);
        }
        Cholmod(const Cholmod &) = delete;
        Cholmod &operator=(const Cholmod &) = delete;

        /** v = B A v for two of CHOLMOD's systems A = \a one, B = \a two (CHOLMOD_P, CHOLMOD_L, ...). */
        void apply(int one, int two, Eigen::VectorXd &v)
        {
            cholmod_dense b{};
            b.nrow = b.d = b.nzmax = static_cast<std::size_t>(v.size());
            b.ncol = 1;
            b.x = v.data();
            b.xtype = CHOLMOD_REAL;
            b.dtype = CHOLMOD_DOUBLE;
            const SerialOpenMp serial;
            cholmod_solve2(one, factor, &b, nullptr, &first, nullptr, &y, &e, &common);
            cholmod_solve2(two, factor, first, nullptr, &second, nullptr, &y, &e, &common);
            std::copy_n(static_cast<const double *>(second->x), v.size(), v.data());
        }
    };

    SparseGramFactor::SparseGramFactor() : cholmod_(std::make_unique<Cholmod>()) {}

    SparseGramFactor::~SparseGramFactor() = default;

    void SparseGramFactor::reset(const Rows &rows, double regularization)
    {
        if (rows.rowStart == nullptr || rows.rowEntries == nullptr || rows.columnStart == nullptr ||
            rows.columnEntries == nullptr || rows.rowStart->empty() || rows.columnStart->empty())
            throw std::invalid_argument("SparseGramFactor: the rows need their CSR and CSC storage");
        if (!(regularization > 0.0))
            throw std::invalid_argument("SparseGramFactor: the regularization must be > 0");
        rows_ = rows;
        regularization_ = regularization;
        rowCount_ = rows.rowStart->size() - 1;
        coordinateCount_ = rows.columnStart->size() - 1;
        passive_.assign(rowCount_, false);
        base_.clear();
        basePosition_.assign(rowCount_, absent);
        changeOf_.assign(rowCount_, absent);
        changes_.clear();
        scatter_.setZero(static_cast<Eigen::Index>(coordinateCount_));
        u_.setZero(static_cast<Eigen::Index>(coordinateCount_));
        valid_ = false;
        luCurrent_ = false;
        forwardCurrent_ = false;
        factorizations_ = 0;
    }

    void SparseGramFactor::setChangeLimit(std::size_t changes)
    {
        if (changes == 0)
            throw std::invalid_argument("SparseGramFactor: the change limit must be at least 1");
        changeLimit_ = changes;
    }

    std::size_t SparseGramFactor::factorEntries() const
    {
        if (!valid_ || base_.empty())
            return 0;
        const cholmod_factor *l = cholmod_->factor;
        if (l->is_super)
            return l->xsize;
        return static_cast<std::size_t>(static_cast<const int *>(l->p)[l->n]);
    }

    bool SparseGramFactor::supernodal() const
    {
        return valid_ && cholmod_->factor != nullptr && cholmod_->factor->is_super != 0;
    }

    bool SparseGramFactor::update(const std::vector<bool> &passive)
    {
        assert(passive.size() == rowCount_);
        passive_ = passive;
        passiveRows_.clear();
        pending_.clear();
        for (std::size_t k = 0; k < rowCount_; ++k)
        {
            if (passive_[k])
                passiveRows_.push_back(k);
            if (passive_[k] != (basePosition_[k] != absent))
                pending_.push_back(k);  // differs from the base: a change, held already or new
        }
        if (!valid_)
            return refactor();
        // Changes that are undone leave the complement; the new ones join it unless too many.
        for (std::size_t i = changes_.size(); i-- > 0;)
            if (changes_[i].added != passive_[changes_[i].row])
                dropChange(i);
        if (pending_.size() > changeLimit_)
            return refactor();
        for (const std::size_t k : pending_)
            if (changeOf_[k] == absent)
                addChange(k, passive_[k]);
        return true;
    }

    bool SparseGramFactor::refactor()
    {
        for (const std::size_t k : base_)
            basePosition_[k] = absent;
        for (const Change &ch : changes_)
            changeOf_[ch.row] = absent;
        changes_.clear();
        base_ = passiveRows_;
        for (std::size_t i = 0; i < base_.size(); ++i)
            basePosition_[base_[i]] = i;
        luCurrent_ = false;
        forwardCurrent_ = false;
        valid_ = false;
        ++factorizations_;
        const Eigen::Index nb = static_cast<Eigen::Index>(base_.size());
        w_.resize(nb, static_cast<Eigen::Index>(changeLimit_));
        s_.resize(static_cast<Eigen::Index>(changeLimit_), static_cast<Eigen::Index>(changeLimit_));
        if (nb == 0)
        {
            valid_ = true;
            return true;
        }
        // The lower triangle of G_BB, coordinate by coordinate: the products of the base rows that
        // share it (a crowd's column holds a few rows, so this is linear in the base's entries).
        triplets_.clear();
        for (Eigen::Index i = 0; i < nb; ++i)
            triplets_.emplace_back(static_cast<int>(i), static_cast<int>(i), regularization_);
        const auto &cs = *rows_.columnStart;
        const auto &ce = *rows_.columnEntries;
        for (std::size_t j = 0; j < coordinateCount_; ++j)
            for (std::size_t e = cs[j]; e < cs[j + 1]; ++e)
            {
                const std::size_t a = basePosition_[ce[e].index];
                if (a == absent)
                    continue;
                for (std::size_t f = cs[j]; f <= e; ++f)
                {
                    const std::size_t b = basePosition_[ce[f].index];
                    if (b != absent)
                        triplets_.emplace_back(static_cast<int>(std::max(a, b)),
                                               static_cast<int>(std::min(a, b)), ce[e].value * ce[f].value);
                }
            }
        Eigen::SparseMatrix<double> g(nb, nb);
        g.setFromTriplets(triplets_.begin(), triplets_.end());
        // CHOLMOD's view of the lower triangle (compressed, sorted columns) as a symmetric matrix.
        cholmod_sparse a{};
        a.nrow = a.ncol = static_cast<std::size_t>(nb);
        a.nzmax = static_cast<std::size_t>(g.nonZeros());
        a.p = g.outerIndexPtr();
        a.i = g.innerIndexPtr();
        a.x = g.valuePtr();
        a.stype = -1;
        a.itype = CHOLMOD_INT;
        a.xtype = CHOLMOD_REAL;
        a.dtype = CHOLMOD_DOUBLE;
        a.sorted = 1;
        a.packed = 1;
        Cholmod &c = *cholmod_;
        const SerialOpenMp serial;
        cholmod_free_factor(&c.factor, &c.common);
        c.factor = cholmod_analyze(&a, &c.common);
        valid_ = c.factor != nullptr && cholmod_factorize(&a, c.factor, &c.common) != 0 &&
                 c.common.status == CHOLMOD_OK && c.factor->minor == c.factor->n;
        return valid_;
    }

    void SparseGramFactor::forward(Eigen::VectorXd &y)
    {
        cholmod_->apply(CHOLMOD_P, CHOLMOD_L, y);
    }

    void SparseGramFactor::backward(Eigen::VectorXd &y)
    {
        cholmod_->apply(CHOLMOD_Lt, CHOLMOD_Pt, y);
    }

    void SparseGramFactor::addChange(std::size_t row, bool added)
    {
        assert(changes_.size() < changeLimit_);
        const Eigen::Index i = static_cast<Eigen::Index>(changes_.size());
        const Eigen::Index nb = static_cast<Eigen::Index>(base_.size());
        const auto &rs = *rows_.rowStart;
        const auto &re = *rows_.rowEntries;
        const auto &cs = *rows_.columnStart;
        const auto &ce = *rows_.columnEntries;
        // C's column: G_B,row = A_B a_row for an added row, the unit column of a removed one.
        column_.setZero(nb);
        if (added)
        {
            for (std::size_t e = rs[row]; e < rs[row + 1]; ++e)
                for (std::size_t f = cs[re[e].index]; f < cs[re[e].index + 1]; ++f)
                {
                    const std::size_t q = basePosition_[ce[f].index];
                    if (q != absent)
                        column_[static_cast<Eigen::Index>(q)] += re[e].value * ce[f].value;
                }
        }
        else
            column_[static_cast<Eigen::Index>(basePosition_[row])] = 1.0;
        if (nb > 0)
            forward(column_);
        w_.col(i) = column_;
        // S = F - W^T W with F = G_UU among added rows (zero elsewhere).
        if (added)
            for (std::size_t e = rs[row]; e < rs[row + 1]; ++e)
                scatter_[static_cast<Eigen::Index>(re[e].index)] += re[e].value;
        for (Eigen::Index j = 0; j <= i; ++j)
        {
            double f = 0.0;
            const bool otherAdded = j < i ? changes_[static_cast<std::size_t>(j)].added : added;
            if (added && otherAdded)
            {
                const std::size_t other = j < i ? changes_[static_cast<std::size_t>(j)].row : row;
                for (std::size_t e = rs[other]; e < rs[other + 1]; ++e)
                    f += re[e].value * scatter_[static_cast<Eigen::Index>(re[e].index)];
                if (j == i)
                    f += regularization_;
            }
            const double v = f - (nb > 0 ? w_.col(j).dot(w_.col(i)) : 0.0);
            s_(i, j) = v;
            s_(j, i) = v;
        }
        if (added)
            for (std::size_t e = rs[row]; e < rs[row + 1]; ++e)
                scatter_[static_cast<Eigen::Index>(re[e].index)] = 0.0;
        changeOf_[row] = static_cast<std::size_t>(i);
        changes_.push_back({row, added});
        luCurrent_ = false;
    }

    void SparseGramFactor::dropChange(std::size_t i)
    {
        const std::size_t last = changes_.size() - 1;
        changeOf_[changes_[i].row] = absent;
        if (i != last)
        {
            const Eigen::Index a = static_cast<Eigen::Index>(i), b = static_cast<Eigen::Index>(last);
            w_.col(a) = w_.col(b);
            for (Eigen::Index j = 0; j < b; ++j)
                if (j != a)
                {
                    s_(a, j) = s_(b, j);
                    s_(j, a) = s_(b, j);
                }
            s_(a, a) = s_(b, b);
            changes_[i] = changes_[last];
            changeOf_[changes_[i].row] = i;
        }
        changes_.pop_back();
        luCurrent_ = false;
    }

    double SparseGramFactor::residual(const Eigen::VectorXd &rhs, const Eigen::VectorXd &z)
    {
        const auto &rs = *rows_.rowStart;
        const auto &re = *rows_.rowEntries;
        for (const std::size_t k : passiveRows_)
            if (z[static_cast<Eigen::Index>(k)] != 0.0)
                for (std::size_t e = rs[k]; e < rs[k + 1]; ++e)
                    u_[static_cast<Eigen::Index>(re[e].index)] +=
                        z[static_cast<Eigen::Index>(k)] * re[e].value;
        double worst = 0.0, rhsNorm = 0.0, zNorm = 0.0, diagonal = regularization_;
        for (const std::size_t k : passiveRows_)
        {
            double gz = regularization_ * z[static_cast<Eigen::Index>(k)], d = regularization_;
            for (std::size_t e = rs[k]; e < rs[k + 1]; ++e)
            {
                gz += re[e].value * u_[static_cast<Eigen::Index>(re[e].index)];
                d += re[e].value * re[e].value;
            }
            worst = std::max(worst, std::abs(gz - rhs[static_cast<Eigen::Index>(k)]));
            rhsNorm = std::max(rhsNorm, std::abs(rhs[static_cast<Eigen::Index>(k)]));
            zNorm = std::max(zNorm, std::abs(z[static_cast<Eigen::Index>(k)]));
            diagonal = std::max(diagonal, d);
        }
        for (const std::size_t k : passiveRows_)
            for (std::size_t e = rs[k]; e < rs[k + 1]; ++e)
                u_[static_cast<Eigen::Index>(re[e].index)] = 0.0;
        const double scale = rhsNorm + diagonal * zNorm;
        return scale > 0.0 ? worst / scale : worst;
    }

    bool SparseGramFactor::solve(const Eigen::VectorXd &rhs, Eigen::VectorXd &z)
    {
        assert(static_cast<std::size_t>(rhs.size()) == rowCount_);
        if (!valid_)
            return false;
        const Eigen::Index nb = static_cast<Eigen::Index>(base_.size());
        const Eigen::Index c = static_cast<Eigen::Index>(changes_.size());
        // L^-1 P rhs_B: the same while the base and rhs are (an active-set method solves with one
        // right-hand side on every passive set), so kept from the last solve on this base.
        bool same = forwardCurrent_;
        for (Eigen::Index i = 0; i < nb && same; ++i)
            same = baseRhs_[i] == rhs[static_cast<Eigen::Index>(base_[static_cast<std::size_t>(i)])];
        if (!same)
        {
            baseRhs_.resize(nb);
            for (Eigen::Index i = 0; i < nb; ++i)
                baseRhs_[i] = rhs[static_cast<Eigen::Index>(base_[static_cast<std::size_t>(i)])];
            forwardRhs_ = baseRhs_;
            if (nb > 0)
                forward(forwardRhs_);
            forwardCurrent_ = true;
        }
        y_ = forwardRhs_;
        if (c > 0)
        {
            t_.resize(c);
            for (Eigen::Index i = 0; i < c; ++i)
            {
                const Change &ch = changes_[static_cast<std::size_t>(i)];
                t_[i] = ch.added ? rhs[static_cast<Eigen::Index>(ch.row)] : 0.0;
            }
            if (nb > 0)
                t_.noalias() -= w_.leftCols(c).transpose() * y_;
            if (!luCurrent_)
            {
                lu_.compute(s_.topLeftCorner(c, c));
                luCurrent_ = true;
            }
            v_ = lu_.solve(t_);
            if (nb > 0)
                y_.noalias() -= w_.leftCols(c) * v_;
        }
        z.setZero(static_cast<Eigen::Index>(rowCount_));
        if (nb > 0)
        {
            backward(y_);
            for (Eigen::Index i = 0; i < nb; ++i)
                z[static_cast<Eigen::Index>(base_[static_cast<std::size_t>(i)])] = y_[i];
        }
        for (Eigen::Index i = 0; i < c; ++i)
        {
            const Change &ch = changes_[static_cast<std::size_t>(i)];
            z[static_cast<Eigen::Index>(ch.row)] = ch.added ? v_[i] : 0.0;
        }
        if (z.allFinite() && residual(rhs, z) <= backwardTolerance)
            return true;
        // The complement lost accuracy: a fresh factor of the current set, once.
        if (c > 0 && refactor())
            return solve(rhs, z);
        return false;
    }
}  // namespace ompl_formation
