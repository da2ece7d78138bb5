#include "IpoptSmoothingNlp.h"

#include "IpoptSession.h"

#include <algorithm>

namespace ompl_formation
{
    IpoptSmoothingNlp::IpoptSmoothingNlp(SmoothingProgram &program, SmootherProgress progress)
        : program_(program), progress_(std::move(progress))
    {
    }

    bool IpoptSmoothingNlp::setWarmStart(SmoothingProgram::Duals duals)
    {
        if (!program_.fits(duals))
            return false;
        warm_ = std::move(duals);
        return true;
    }

    bool IpoptSmoothingNlp::structure(const std::vector<SmoothingProgram::Entry> &entries, Ipopt::Index count,
                                      Ipopt::Index *iRow, Ipopt::Index *jCol)
    {
        if (static_cast<std::size_t>(count) != entries.size())
            return false;
        for (std::size_t e = 0; e < entries.size(); ++e)
        {
            iRow[e] = entries[e].row;
            jCol[e] = entries[e].col;
        }
        return true;
    }

    bool IpoptSmoothingNlp::get_nlp_info(Ipopt::Index &n, Ipopt::Index &m, Ipopt::Index &nnz_jac_g,
                                         Ipopt::Index &nnz_h_lag, IndexStyleEnum &index_style)
    {
        n = static_cast<Ipopt::Index>(program_.numVariables());
        m = static_cast<Ipopt::Index>(program_.numRows());
        nnz_jac_g = static_cast<Ipopt::Index>(program_.jacobianEntries().size());
        nnz_h_lag = static_cast<Ipopt::Index>(program_.hessianEntries().size());
        index_style = C_STYLE;
        return true;
    }

    bool IpoptSmoothingNlp::get_bounds_info(Ipopt::Index n, Ipopt::Number *x_l, Ipopt::Number *x_u,
                                            Ipopt::Index m, Ipopt::Number *g_l, Ipopt::Number *g_u)
    {
        if (static_cast<std::size_t>(n) != program_.numVariables() ||
            static_cast<std::size_t>(m) != program_.numRows())
            return false;
        program_.bounds(x_l, x_u, g_l, g_u);
        for (double *values : {x_l, x_u})
            std::transform(values, values + n, values, IpoptSession::bound);
        for (double *values : {g_l, g_u})
            std::transform(values, values + m, values, IpoptSession::bound);
        return true;
    }

    bool IpoptSmoothingNlp::get_starting_point(Ipopt::Index, bool init_x, Ipopt::Number *x, bool init_z,
                                               Ipopt::Number *z_L, Ipopt::Number *z_U, Ipopt::Index,
                                               bool init_lambda, Ipopt::Number *lambda)
    {
        if (!init_x || ((init_z || init_lambda) && !program_.writeMultipliers(warm_, z_L, z_U, lambda)))
            return false;
        // u = p - n strictly inside p, n >= 0: the interior-point method starts off the boundary.
        program_.startingPoint(x, 1e-4);
        return true;
    }

    bool IpoptSmoothingNlp::eval_f(Ipopt::Index, const Ipopt::Number *x, bool, Ipopt::Number &obj_value)
    {
        return program_.cost(x, obj_value);
    }

    bool IpoptSmoothingNlp::eval_grad_f(Ipopt::Index, const Ipopt::Number *x, bool, Ipopt::Number *grad_f)
    {
        program_.costGradient(x, grad_f);
        return true;
    }

    bool IpoptSmoothingNlp::eval_g(Ipopt::Index, const Ipopt::Number *x, bool, Ipopt::Index, Ipopt::Number *g)
    {
        return program_.rows(x, g);
    }

    bool IpoptSmoothingNlp::eval_jac_g(Ipopt::Index, const Ipopt::Number *x, bool, Ipopt::Index,
                                       Ipopt::Index nele_jac, Ipopt::Index *iRow, Ipopt::Index *jCol,
                                       Ipopt::Number *values)
    {
        if (values == nullptr)
            return structure(program_.jacobianEntries(), nele_jac, iRow, jCol);
        program_.jacobian(x, values);
        return true;
    }

    bool IpoptSmoothingNlp::eval_h(Ipopt::Index, const Ipopt::Number *x, bool, Ipopt::Number obj_factor,
                                   Ipopt::Index, const Ipopt::Number *lambda, bool, Ipopt::Index nele_hess,
                                   Ipopt::Index *iRow, Ipopt::Index *jCol, Ipopt::Number *values)
    {
        if (values == nullptr)
            return structure(program_.hessianEntries(), nele_hess, iRow, jCol);
        program_.hessian(x, obj_factor, lambda, values);
        return true;
    }

    bool IpoptSmoothingNlp::intermediate_callback(Ipopt::AlgorithmMode, Ipopt::Index iter,
                                                  Ipopt::Number obj_value, Ipopt::Number inf_pr,
                                                  Ipopt::Number, Ipopt::Number, Ipopt::Number, Ipopt::Number,
                                                  Ipopt::Number, Ipopt::Number, Ipopt::Index,
                                                  const Ipopt::IpoptData *,
                                                  Ipopt::IpoptCalculatedQuantities *)
    {
        iterations_ = iter;
        if (progress_)
            progress_(iter, obj_value, inf_pr);
        return true;
    }

    void IpoptSmoothingNlp::finalize_solution(Ipopt::SolverReturn status, Ipopt::Index,
                                              const Ipopt::Number *x, const Ipopt::Number *z_L,
                                              const Ipopt::Number *z_U, Ipopt::Index, const Ipopt::Number *,
                                              const Ipopt::Number *lambda, Ipopt::Number,
                                              const Ipopt::IpoptData *, Ipopt::IpoptCalculatedQuantities *)
    {
        status_ = status;
        if (x == nullptr)
            return;
        if (z_L != nullptr && z_U != nullptr && lambda != nullptr)
            duals_ = program_.multipliers(z_L, z_U, lambda);
        boxActive_ = program_.onBox(x);
        solution_ = program_.trajectoryAt(x);
    }
}  // namespace ompl_formation
