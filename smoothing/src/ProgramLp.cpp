#include "ProgramLp.h"

#include <glpk.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <utility>

namespace ompl_formation
{
    namespace
    {
        /** LP coefficients below this magnitude are left out (the LP's entries are 1e-4..10). Round-off
            of the quaternion algebra (torque Jacobian entries of 1e-18 where the exact value is 0) would
            make GLPK's geometric-mean scaling shrink rows and columns so far that its feasibility
            tolerance accepts violations of half the trust region: the "optimum" then cost more than
            the step d = 0 (star_rotation_8). */
        constexpr double droppedCoefficient = 1e-12;

        /** GLPK's type of the range [lo, hi] (either may be infinite). */
        int boundType(double lo, double hi)
        {
            const bool hasLo = std::isfinite(lo), hasHi = std::isfinite(hi);
            if (hasLo && hasHi)
                return lo < hi ? GLP_DB : GLP_FX;
            return hasLo ? GLP_LO : hasHi ? GLP_UP : GLP_FR;
        }
        double finiteOr0(double v)
        {
            return std::isfinite(v) ? v : 0.0;
        }
    }  // namespace

    /** The GLPK problem, deleted with the adapter. */
    struct ProgramLp::Problem
    {
        glp_prob *lp{glp_create_prob()};
        ~Problem() { glp_delete_prob(lp); }
    };

    ProgramLp::ProgramLp(SmoothingProgram &program) : program_(program), lp_(std::make_unique<Problem>())
    {
        const std::size_t n = program.numVariables(), m = program.numRows();
        start_.resize(n);
        program.startingPoint(start_.data(), 0.0);
        std::vector<double> xl(n), xu(n), gl(m), gu(m), g(m), gradient(n);
        program.bounds(xl.data(), xu.data(), gl.data(), gu.data());
        program.rows(start_.data(), g.data());
        program.costGradient(start_.data(), gradient.data());
        std::vector<double> values(program.jacobianEntries().size());
        program.jacobian(start_.data(), values.data());

        glp_prob *lp = lp_->lp;
        glp_set_obj_dir(lp, GLP_MIN);
        glp_add_cols(lp, static_cast<int>(n));
        for (std::size_t v = 0; v < n; ++v)
        {
            // d = 0 stays feasible where the start is outside a bound (a point outside the workspace).
            const double lo = std::min(xl[v] - start_[v], 0.0), hi = std::max(xu[v] - start_[v], 0.0);
            glp_set_col_bnds(lp, static_cast<int>(v + 1), boundType(lo, hi), finiteOr0(lo), finiteOr0(hi));
            glp_set_obj_coef(lp, static_cast<int>(v + 1), gradient[v]);
        }
        glp_add_rows(lp, static_cast<int>(m));
        const std::size_t pathBegin = program.numModelRows(), pathEnd = pathBegin + program.pathRows().size();
        for (std::size_t r = 0; r < m; ++r)
        {
            double lo = gl[r] - g[r];
            const double hi = gu[r] - g[r];
            if (r >= pathBegin && r < pathEnd)
                lo = std::min(lo, 0.0);  // Eq. 2.29; "not worse" where the margin is already negative
            glp_set_row_bnds(lp, static_cast<int>(r + 1), boundType(lo, hi), finiteOr0(lo), finiteOr0(hi));
        }
        // GLPK refuses duplicate (row, column) pairs: sum them.
        std::map<std::pair<int, int>, double> matrix;
        const std::vector<SmoothingProgram::Entry> &entries = program.jacobianEntries();
        for (std::size_t e = 0; e < entries.size(); ++e)
            matrix[{entries[e].row + 1, entries[e].col + 1}] += values[e];
        std::vector<int> ia{0}, ja{0};  // 1-based: element 0 unused
        std::vector<double> ar{0.0};
        for (const auto &[at, value] : matrix)
            if (std::abs(value) >= droppedCoefficient)
            {
                ia.push_back(at.first);
                ja.push_back(at.second);
                ar.push_back(value);
            }
        glp_load_matrix(lp, static_cast<int>(ar.size() - 1), ia.data(), ja.data(), ar.data());
    }

    ProgramLp::~ProgramLp() = default;

    bool ProgramLp::solve(SlpSmoother::LpMethod method)
    {
        glp_prob *lp = lp_->lp;
        glp_scale_prob(lp, GLP_SF_AUTO);
        const auto column = [&](std::size_t v)
        {
            return method == SlpSmoother::LpMethod::Simplex ? glp_get_col_prim(lp, static_cast<int>(v + 1))
                                                            : glp_ipt_col_prim(lp, static_cast<int>(v + 1));
        };
        if (method == SlpSmoother::LpMethod::Simplex)
        {
            glp_smcp parm;
            glp_init_smcp(&parm);
            parm.msg_lev = GLP_MSG_OFF;
            parm.meth = GLP_DUALP;  // dual simplex, falling back to the primal if it fails
            if (glp_simplex(lp, &parm) != 0 || glp_get_status(lp) != GLP_OPT)
                return false;
            objectiveValue_ = glp_get_obj_val(lp);
        }
        else
        {
            glp_iptcp parm;
            glp_init_iptcp(&parm);
            parm.msg_lev = GLP_MSG_OFF;
            if (glp_interior(lp, &parm) != 0 || glp_ipt_status(lp) != GLP_OPT)
                return false;
            objectiveValue_ = glp_ipt_obj_val(lp);
        }
        point_ = start_;
        for (std::size_t v = 0; v < point_.size(); ++v)
            point_[v] += column(v);
        return true;
    }
}  // namespace ompl_formation
