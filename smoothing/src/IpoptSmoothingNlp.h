#ifndef OMPL_FORMATION_SMOOTHING_SRC_IPOPT_SMOOTHING_NLP_
#define OMPL_FORMATION_SMOOTHING_SRC_IPOPT_SMOOTHING_NLP_

#include "SmoothingProgram.h"

#include <IpTNLP.hpp>

namespace ompl_formation
{
    /** \brief The Ipopt adapter of a SmoothingProgram (private to IpoptSmoother): hands its layout,
        bounds, rows, derivatives and sparsity to Ipopt, warm-starts the multipliers, reports progress,
        and keeps the last point as a trajectory. */
    class IpoptSmoothingNlp : public Ipopt::TNLP
    {
      public:
        /** \brief Adapter of \a program (which must outlive it), reporting to \a progress. */
        IpoptSmoothingNlp(SmoothingProgram &program, SmootherProgress progress);

        /** \brief Start the multipliers from \a duals when Ipopt asks for them (warm_start_init_point
            yes). False, and nothing set, if they do not fit the program. */
        bool setWarmStart(SmoothingProgram::Duals duals);
        /** \brief The trajectory of the last point Ipopt reported (SmoothingProgram::trajectoryAt()). */
        const Trajectory &solution() const { return solution_; }
        /** \brief The multipliers of the last point Ipopt reported. */
        const SmoothingProgram::Duals &duals() const { return duals_; }
        /** \brief Ipopt's final status. */
        Ipopt::SolverReturn status() const { return status_; }
        /** \brief SmoothingProgram::onBox() of the last point. */
        bool boxActive() const { return boxActive_; }
        /** \brief Iterations seen by the intermediate callback. */
        int iterations() const { return iterations_; }

        bool get_nlp_info(Ipopt::Index &n, Ipopt::Index &m, Ipopt::Index &nnz_jac_g, Ipopt::Index &nnz_h_lag,
                          IndexStyleEnum &index_style) override;
        bool get_bounds_info(Ipopt::Index n, Ipopt::Number *x_l, Ipopt::Number *x_u, Ipopt::Index m,
                             Ipopt::Number *g_l, Ipopt::Number *g_u) override;
        bool get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number *x, bool init_z,
                                Ipopt::Number *z_L, Ipopt::Number *z_U, Ipopt::Index m, bool init_lambda,
                                Ipopt::Number *lambda) override;
        bool eval_f(Ipopt::Index n, const Ipopt::Number *x, bool new_x, Ipopt::Number &obj_value) override;
        bool eval_grad_f(Ipopt::Index n, const Ipopt::Number *x, bool new_x, Ipopt::Number *grad_f) override;
        bool eval_g(Ipopt::Index n, const Ipopt::Number *x, bool new_x, Ipopt::Index m,
                    Ipopt::Number *g) override;
        bool eval_jac_g(Ipopt::Index n, const Ipopt::Number *x, bool new_x, Ipopt::Index m,
                        Ipopt::Index nele_jac, Ipopt::Index *iRow, Ipopt::Index *jCol,
                        Ipopt::Number *values) override;
        bool eval_h(Ipopt::Index n, const Ipopt::Number *x, bool new_x, Ipopt::Number obj_factor,
                    Ipopt::Index m, const Ipopt::Number *lambda, bool new_lambda, Ipopt::Index nele_hess,
                    Ipopt::Index *iRow, Ipopt::Index *jCol, Ipopt::Number *values) override;
        bool intermediate_callback(Ipopt::AlgorithmMode mode, Ipopt::Index iter, Ipopt::Number obj_value,
                                   Ipopt::Number inf_pr, Ipopt::Number inf_du, Ipopt::Number mu,
                                   Ipopt::Number d_norm, Ipopt::Number regularization_size,
                                   Ipopt::Number alpha_du, Ipopt::Number alpha_pr, Ipopt::Index ls_trials,
                                   const Ipopt::IpoptData *ip_data,
                                   Ipopt::IpoptCalculatedQuantities *ip_cq) override;
        void finalize_solution(Ipopt::SolverReturn status, Ipopt::Index n, const Ipopt::Number *x,
                               const Ipopt::Number *z_L, const Ipopt::Number *z_U, Ipopt::Index m,
                               const Ipopt::Number *g, const Ipopt::Number *lambda, Ipopt::Number obj_value,
                               const Ipopt::IpoptData *ip_data,
                               Ipopt::IpoptCalculatedQuantities *ip_cq) override;

      private:
        /** Fills \a iRow, \a jCol from \a entries; false if their number is not \a count. */
        static bool structure(const std::vector<SmoothingProgram::Entry> &entries, Ipopt::Index count,
                              Ipopt::Index *iRow, Ipopt::Index *jCol);

        SmoothingProgram &program_;
        SmootherProgress progress_;
        Trajectory solution_;
        SmoothingProgram::Duals warm_, duals_;
        Ipopt::SolverReturn status_{Ipopt::UNASSIGNED};
        int iterations_{0};
        bool boxActive_{false};
    };
}  // namespace ompl_formation

#endif
