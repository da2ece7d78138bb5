// projection-solver-benchmark: the Potential-Extend step program (project a point onto a polytope,
// docs/connectors.md) solved by PolytopeProjection and by Ipopt, on random programs of the sizes a
// formation step has. Decides and documents the choice of solver (issue 3). Not a test: it times.
#include "ompl_formation/planners/PolytopeProjection.h"
#include "support/CommandLine.h"

#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>

#include <chrono>
#include <cstdio>
#include <random>
#include <sstream>

using namespace ompl_formation;

namespace
{
    /** min 1/2 |y - p|^2 s.t. A y >= b, dense, for Ipopt. */
    class ProjectionNlp : public Ipopt::TNLP
    {
      public:
        ProjectionNlp(const Eigen::VectorXd &p, const Eigen::MatrixXd &a, const Eigen::VectorXd &b)
            : p_(p), a_(a), b_(b), y_(p)
        {
        }
        bool get_nlp_info(Ipopt::Index &n, Ipopt::Index &m, Ipopt::Index &nnzJ, Ipopt::Index &nnzH,
                          IndexStyleEnum &style) override
        {
            n = static_cast<Ipopt::Index>(p_.size());
            m = static_cast<Ipopt::Index>(b_.size());
            nnzJ = n * m;
            nnzH = n;
            style = C_STYLE;
            return true;
        }
        bool get_bounds_info(Ipopt::Index n, Ipopt::Number *xl, Ipopt::Number *xu, Ipopt::Index m,
                             Ipopt::Number *gl, Ipopt::Number *gu) override
        {
            for (Ipopt::Index i = 0; i < n; ++i)
                xl[i] = -1e19, xu[i] = 1e19;
            for (Ipopt::Index k = 0; k < m; ++k)
                gl[k] = b_[k], gu[k] = 1e19;
            return true;
        }
        bool get_starting_point(Ipopt::Index n, bool, Ipopt::Number *x, bool, Ipopt::Number *,
                                Ipopt::Number *, Ipopt::Index, bool, Ipopt::Number *) override
        {
            for (Ipopt::Index i = 0; i < n; ++i)
                x[i] = 0.0;  // dx = 0 is feasible, as in the connector
            return true;
        }
        bool eval_f(Ipopt::Index n, const Ipopt::Number *x, bool, Ipopt::Number &f) override
        {
            f = 0.5 * (Eigen::Map<const Eigen::VectorXd>(x, n) - p_).squaredNorm();
            return true;
        }
        bool eval_grad_f(Ipopt::Index n, const Ipopt::Number *x, bool, Ipopt::Number *g) override
        {
            Eigen::Map<Eigen::VectorXd>(g, n) = Eigen::Map<const Eigen::VectorXd>(x, n) - p_;
            return true;
        }
        bool eval_g(Ipopt::Index n, const Ipopt::Number *x, bool, Ipopt::Index m, Ipopt::Number *g) override
        {
            Eigen::Map<Eigen::VectorXd>(g, m) = a_ * Eigen::Map<const Eigen::VectorXd>(x, n);
            return true;
        }
        bool eval_jac_g(Ipopt::Index n, const Ipopt::Number *, bool, Ipopt::Index m, Ipopt::Index,
                        Ipopt::Index *rows, Ipopt::Index *cols, Ipopt::Number *values) override
        {
            Ipopt::Index e = 0;
            for (Ipopt::Index k = 0; k < m; ++k)
                for (Ipopt::Index i = 0; i < n; ++i, ++e)
                    if (values == nullptr)
                        rows[e] = k, cols[e] = i;
                    else
                        values[e] = a_(k, i);
            return true;
        }
        bool eval_h(Ipopt::Index n, const Ipopt::Number *, bool, Ipopt::Number sigma, Ipopt::Index,
                    const Ipopt::Number *, bool, Ipopt::Index, Ipopt::Index *rows, Ipopt::Index *cols,
                    Ipopt::Number *values) override
        {
            for (Ipopt::Index i = 0; i < n; ++i)
                if (values == nullptr)
                    rows[i] = cols[i] = i;
                else
                    values[i] = sigma;
            return true;
        }
        void finalize_solution(Ipopt::SolverReturn, Ipopt::Index n, const Ipopt::Number *x,
                               const Ipopt::Number *, const Ipopt::Number *, Ipopt::Index,
                               const Ipopt::Number *, const Ipopt::Number *, Ipopt::Number,
                               const Ipopt::IpoptData *, Ipopt::IpoptCalculatedQuantities *) override
        {
            y_ = Eigen::Map<const Eigen::VectorXd>(x, n);
        }
        const Eigen::VectorXd &solution() const { return y_; }

      private:
        Eigen::VectorXd p_;
        Eigen::MatrixXd a_;
        Eigen::VectorXd b_, y_;
    };
    /** The tables (no arguments); errors that leave it are mapped by CommandLine::run(). */
    int run()
    {
        std::mt19937 rng(2005);
        std::normal_distribution<double> normal;
        std::printf(
            "| variables n | half-spaces m | PolytopeProjection (ms) | Ipopt (ms) | max difference of y |\n"
            "| --- | --- | --- | --- | --- |\n");
        for (const auto &[n, m] :
             std::vector<std::pair<int, int>>{{6, 2}, {24, 8}, {48, 16}, {96, 32}, {384, 128}})
        {
            const int trials = 20;
            double ours = 0.0, ipopt = 0.0, difference = 0.0;
            for (int t = 0; t < trials; ++t)
            {
                // Sparse rows like a formation's (two spacecraft blocks of 6), 0 feasible, p far outside.
                Eigen::MatrixXd a = Eigen::MatrixXd::Zero(m, n);
                std::vector<PolytopeProjection::HalfSpace> hs(m);
                Eigen::VectorXd b(m), p(n);
                for (int i = 0; i < n; ++i)
                    p[i] = normal(rng);
                for (int k = 0; k < m; ++k)
                {
                    const int blocks = n / 6;
                    for (int block : {static_cast<int>(rng() % blocks), static_cast<int>(rng() % blocks)})
                        for (int c = 0; c < 6; ++c)
                            a(k, 6 * block + c) += normal(rng);
                    for (int c = 0; c < n; ++c)
                        if (a(k, c) != 0.0)
                            hs[k].a.push_back({static_cast<std::size_t>(c), a(k, c)});
                    b[k] = hs[k].b = -0.1 * std::abs(normal(rng));
                }
                PolytopeProjection projection;
                Eigen::VectorXd y;
                auto start = std::chrono::steady_clock::now();
                projection.project(p, hs, y);
                ours += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                            .count();

                Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
                app->Options()->SetIntegerValue("print_level", 0);
                app->Options()->SetStringValue("sb", "yes");
                app->Options()->SetNumericValue("tol", 1e-10);
                app->Options()->SetStringValue("hessian_constant", "yes");
                app->Options()->SetStringValue("jac_c_constant", "yes");
                std::istringstream noOptionFile;  // never read ./ipopt.opt
                app->Initialize(noOptionFile);
                Ipopt::SmartPtr<ProjectionNlp> nlp = new ProjectionNlp(p, a, b);
                start = std::chrono::steady_clock::now();
                app->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(nlp));
                ipopt += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                             .count();
                difference = std::max(difference, (nlp->solution() - y).lpNorm<Eigen::Infinity>());
            }
            std::printf("| %d | %d | %.4f | %.3f | %.1e |\n", n, m, ours / trials, ipopt / trials,
                        difference);
        }
        return 0;
    }
}  // namespace

int main()
{
    return ompl_formation::apps::CommandLine::run("projection-solver-benchmark", [&] { return run(); });
}
