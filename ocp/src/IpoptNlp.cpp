#include "IpoptNlp.h"

#include "IpoptSession.h"

#include <algorithm>
#include <cmath>

namespace ompl_formation
{
    namespace ocp
    {
        IpoptNlp::IpoptNlp(const HermiteSimpsonTranscription &transcription, const Point &start)
            : t_(transcription), start_(start)
        {
        }

        bool IpoptNlp::get_nlp_info(Ipopt::Index &n, Ipopt::Index &m, Ipopt::Index &nnz_jac_g,
                                    Ipopt::Index &nnz_h_lag, IndexStyleEnum &index_style)
        {
            n = t_.variableCount();
            m = t_.constraintCount();
            nnz_jac_g = static_cast<Ipopt::Index>(t_.jacobianRows().size());
            nnz_h_lag = static_cast<Ipopt::Index>(t_.hessianRows().size());
            index_style = C_STYLE;
            return true;
        }

        bool IpoptNlp::get_bounds_info(Ipopt::Index n, Ipopt::Number *x_l, Ipopt::Number *x_u, Ipopt::Index m,
                                       Ipopt::Number *g_l, Ipopt::Number *g_u)
        {
            Eigen::VectorXd xl, xu, gl, gu;
            t_.bounds(xl, xu, gl, gu);
            for (Ipopt::Index i = 0; i < n; ++i)
            {
                x_l[i] = IpoptSession::bound(xl[i]);
                x_u[i] = IpoptSession::bound(xu[i]);
            }
            for (Ipopt::Index i = 0; i < m; ++i)
            {
                g_l[i] = IpoptSession::bound(gl[i]);
                g_u[i] = IpoptSession::bound(gu[i]);
            }
            return true;
        }

        bool IpoptNlp::get_starting_point(Ipopt::Index n, bool, Ipopt::Number *x, bool init_z,
                                          Ipopt::Number *z_L, Ipopt::Number *z_U, Ipopt::Index m,
                                          bool init_lambda, Ipopt::Number *lambda)
        {
            if ((init_z && (start_.zLower.size() != n || start_.zUpper.size() != n)) ||
                (init_lambda && start_.lambda.size() != m))
                return false;
            std::copy(start_.x.data(), start_.x.data() + n, x);
            if (init_z)
            {
                std::copy(start_.zLower.data(), start_.zLower.data() + n, z_L);
                std::copy(start_.zUpper.data(), start_.zUpper.data() + n, z_U);
            }
            if (init_lambda)
                std::copy(start_.lambda.data(), start_.lambda.data() + m, lambda);
            return true;
        }

        bool IpoptNlp::eval_f(Ipopt::Index n, const Ipopt::Number *x, bool, Ipopt::Number &obj_value)
        {
            obj_value = t_.cost(Eigen::Map<const Eigen::VectorXd>(x, n));
            return true;
        }

        bool IpoptNlp::eval_grad_f(Ipopt::Index n, const Ipopt::Number *x, bool, Ipopt::Number *grad_f)
        {
            Eigen::Map<Eigen::VectorXd>(grad_f, n) = t_.costGradient(Eigen::Map<const Eigen::VectorXd>(x, n));
            return true;
        }

        bool IpoptNlp::eval_g(Ipopt::Index n, const Ipopt::Number *x, bool, Ipopt::Index m, Ipopt::Number *g)
        {
            Eigen::Map<Eigen::VectorXd>(g, m) = t_.constraints(Eigen::Map<const Eigen::VectorXd>(x, n));
            return true;
        }

        bool IpoptNlp::eval_jac_g(Ipopt::Index n, const Ipopt::Number *x, bool, Ipopt::Index,
                                  Ipopt::Index nele_jac, Ipopt::Index *iRow, Ipopt::Index *jCol,
                                  Ipopt::Number *values)
        {
            if (values == nullptr)
            {
                std::copy(t_.jacobianRows().begin(), t_.jacobianRows().end(), iRow);
                std::copy(t_.jacobianColumns().begin(), t_.jacobianColumns().end(), jCol);
                return nele_jac == static_cast<Ipopt::Index>(t_.jacobianRows().size());
            }
            t_.jacobianValues(Eigen::Map<const Eigen::VectorXd>(x, n), values);
            return true;
        }

        bool IpoptNlp::eval_h(Ipopt::Index n, const Ipopt::Number *x, bool, Ipopt::Number obj_factor,
                              Ipopt::Index m, const Ipopt::Number *lambda, bool, Ipopt::Index nele_hess,
                              Ipopt::Index *iRow, Ipopt::Index *jCol, Ipopt::Number *values)
        {
            if (values == nullptr)
            {
                std::copy(t_.hessianRows().begin(), t_.hessianRows().end(), iRow);
                std::copy(t_.hessianColumns().begin(), t_.hessianColumns().end(), jCol);
                return nele_hess == static_cast<Ipopt::Index>(t_.hessianRows().size());
            }
            t_.hessianValues(Eigen::Map<const Eigen::VectorXd>(x, n), obj_factor,
                             Eigen::Map<const Eigen::VectorXd>(lambda, m), values);
            return true;
        }

        void IpoptNlp::finalize_solution(Ipopt::SolverReturn status, Ipopt::Index n, const Ipopt::Number *x,
                                         const Ipopt::Number *z_L, const Ipopt::Number *z_U, Ipopt::Index m,
                                         const Ipopt::Number *, const Ipopt::Number *lambda, Ipopt::Number,
                                         const Ipopt::IpoptData *, Ipopt::IpoptCalculatedQuantities *)
        {
            solution_.x = Eigen::Map<const Eigen::VectorXd>(x, n);
            solution_.zLower = Eigen::Map<const Eigen::VectorXd>(z_L, n);
            solution_.zUpper = Eigen::Map<const Eigen::VectorXd>(z_U, n);
            solution_.lambda = Eigen::Map<const Eigen::VectorXd>(lambda, m);
            converged_ = status == Ipopt::SUCCESS || status == Ipopt::STOP_AT_ACCEPTABLE_POINT;
            status_ = IpoptSession::statusName(status);
        }
    }  // namespace ocp
}  // namespace ompl_formation
