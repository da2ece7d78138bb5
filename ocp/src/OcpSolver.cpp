#include "ompl_formation/ocp/OcpSolver.h"

#include "IpoptNlp.h"
#include "IpoptSession.h"
#include "ompl_formation/ocp/GuessPerturbation.h"
#include "ompl_formation/ocp/HermiteSimpsonTranscription.h"

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <sstream>
#include <stdexcept>

namespace ompl_formation
{
    namespace ocp
    {
        namespace
        {
            using Clock = std::chrono::steady_clock;

            double secondsSince(Clock::time_point start)
            {
                return std::chrono::duration<double>(Clock::now() - start).count();
            }

            // Largest violation of the NLP's bounds and rows at x (unscaled).
            double nlpViolation(const HermiteSimpsonTranscription &t, const Eigen::VectorXd &x)
            {
                Eigen::VectorXd xl, xu, gl, gu;
                t.bounds(xl, xu, gl, gu);
                const Eigen::VectorXd g = t.constraints(x);
                const double rows = std::max((gl - g).maxCoeff(), (g - gu).maxCoeff());
                const double vars = std::max((xl - x).maxCoeff(), (x - xu).maxCoeff());
                return std::max({rows, vars, 0.0});
            }

            // Bisects every interval whose between-node violation exceeds the tolerance.
            std::vector<double> refine(const std::vector<double> &mesh, const PathConstraintCheck &check,
                                       std::size_t k, double tolerance)
            {
                std::vector<double> out;
                for (std::size_t i = 0; i + 1 < mesh.size(); ++i)
                {
                    out.push_back(mesh[i]);
                    if (check.intervalViolation(k, i) > tolerance)
                        out.push_back(0.5 * (mesh[i] + mesh[i + 1]));
                }
                out.push_back(1.0);
                return out;
            }

            // Adds each interval's violation of a path constraint, doubled, plus 5 tolerances to the
            // margins of its three points on the violated side. Doubling overshoots so that one or two
            // rounds suffice (the interpolant moves by about the margin); the cost of the extra margin
            // is second order.
            void backOff(const MultiPhaseProblem &problem, const std::vector<std::vector<double>> &meshes,
                         const PathConstraintCheck &check, const OcpSolver::Options &options,
                         HermiteSimpsonTranscription::Margins &margins)
            {
                const double tolerance = options.checkTolerance,
                             extra = options.backOffTolerances * options.checkTolerance;
                const auto &phases = problem.phases();
                if (margins.empty())
                    for (std::size_t k = 0; k < phases.size(); ++k)
                        margins.push_back(Eigen::MatrixXd::Zero(
                            2 * static_cast<Eigen::Index>(meshes[k].size()) - 1,
                            2 * static_cast<Eigen::Index>(phases[k].pathConstraints().size())));
                for (std::size_t k = 0; k < phases.size(); ++k)
                {
                    const int s = static_cast<int>(phases[k].pathConstraints().size());
                    for (int i = 0; i + 1 < static_cast<int>(meshes[k].size()); ++i)
                        for (int q = 0; q < s; ++q)
                        {
                            const double lo = check.lowerViolation(k, i, q),
                                         hi = check.upperViolation(k, i, q);
                            for (int j = 2 * i; j <= 2 * i + 2; ++j)
                            {
                                if (lo > tolerance)
                                    margins[k](j, q) += options.backOffFactor * lo + extra;
                                if (hi > tolerance)
                                    margins[k](j, s + q) += options.backOffFactor * hi + extra;
                            }
                        }
                }
            }

            std::string describe(const OcpSolver::Round &r, std::size_t round)
            {
                std::ostringstream s;
                s << "round " << round << ": nodes";
                for (std::size_t k = 0; k < r.nodes.size(); ++k)
                    s << (k == 0 ? " " : "/") << r.nodes[k];
                char buffer[256];
                std::snprintf(
                    buffer, sizeof buffer,
                    ", %d variables, %d rows; %s after %d iterations, cost %.6f, node violation %.2e, "
                    "between-node violation %.2e%s%s, %.3f s",
                    r.variables, r.constraints, r.status.c_str(), r.iterations, r.cost, r.nodeViolation,
                    r.between.violation, r.between.constraint.empty() ? "" : " (",
                    r.between.constraint.empty() ? "" : (r.between.constraint + ")").c_str(), r.seconds);
                s << buffer;
                return s.str();
            }
        }  // namespace

        OcpSolver::OcpSolver() : OcpSolver(Options()) {}

        OcpSolver::OcpSolver(Options options) : options_(std::move(options)) {}

        void OcpSolver::setProgress(std::function<void(const std::string &)> progress)
        {
            progress_ = std::move(progress);
        }

        bool OcpSolver::acceptsIpoptOption(const std::string &name, const std::string &value)
        {
            IpoptSession session("formation-ocp");
            session.app().Jnlst()->DeleteAllJournals();  // the check prints nothing ("not a valid option")
            try
            {
                session.setFromText(name, value);
                return true;
            }
            catch (const std::invalid_argument &)
            {
                return false;
            }
        }

        OcpSolver::Result OcpSolver::solve(const MultiPhaseProblem &problem) const
        {
            const Clock::time_point start = Clock::now();
            const std::clock_t cpuStart = std::clock();
            problem.validate();
            const MultiStart &multi = options_.multiStart;
            if (multi.starts < 1)
                throw std::invalid_argument("OcpSolver: multi-start needs at least one start");
            // Costs this close count as equal: starts that reach the same optimum differ by round-off
            // only, and the earlier one is kept.
            const double tie = 1e-9;
            GuessPerturbation perturbation(multi.seed, multi.positionSigma, multi.durationSigma);
            Result best;
            std::vector<Start> starts;
            int iterations = 0;
            for (int k = 0; k < multi.starts; ++k)
            {
                const std::string prefix = multi.starts > 1 ? "start " + std::to_string(k) + ", " : "";
                Result r =
                    k == 0 ? solveFrom(problem, prefix) : solveFrom(perturbation.next(problem), prefix);
                starts.push_back({r.solved, r.converged, r.cost, r.iterations,
                                  static_cast<int>(r.rounds.size()), r.seconds, r.cpuSeconds,
                                  r.maxViolation});
                iterations += r.iterations;
                if (k == 0 || (r.solved && (!best.solved ||
                                            r.cost < best.cost - tie * std::max(1.0, std::abs(best.cost)))))
                {
                    best = std::move(r);
                    best.kept = static_cast<std::size_t>(k);
                }
            }
            if (progress_ && multi.starts > 1)
            {
                char buffer[160];
                std::snprintf(
                    buffer, sizeof buffer, "multi-start (seed %llu): kept start %zu of %d, cost %.6f",
                    static_cast<unsigned long long>(multi.seed), best.kept, multi.starts, best.cost);
                progress_(buffer);
            }
            best.starts = std::move(starts);
            best.iterations = iterations;
            best.seconds = secondsSince(start);
            best.cpuSeconds = static_cast<double>(std::clock() - cpuStart) / CLOCKS_PER_SEC;
            return best;
        }

        OcpSolver::Result OcpSolver::solveFrom(const MultiPhaseProblem &problem,
                                               const std::string &prefix) const
        {
            const Clock::time_point start = Clock::now();
            const std::clock_t cpuStart = std::clock();
            const auto &phases = problem.phases();

            std::vector<std::vector<double>> meshes;
            HermiteSimpsonTranscription::Margins margins;
            std::vector<HermiteSimpsonTranscription::GuessFunction> guesses;
            std::vector<double> durations;
            for (const Phase &p : phases)
            {
                meshes.push_back(HermiteSimpsonTranscription::uniformMesh(p.nodes()));
                const int size = p.pointSize();
                guesses.emplace_back([&p, size](double tau) { return p.guess().at(tau, size); });
                durations.push_back(std::clamp(p.guess().duration(), p.durationLower(), p.durationUpper()));
            }

            const auto initialMargins = [&]()
            {
                margins.clear();
                if (options_.initialMargins.empty())
                    return;
                for (std::size_t k = 0; k < phases.size(); ++k)
                {
                    const auto &constraints = phases[k].pathConstraints();
                    const auto s = static_cast<Eigen::Index>(constraints.size());
                    margins.push_back(
                        Eigen::MatrixXd::Zero(2 * static_cast<Eigen::Index>(meshes[k].size()) - 1, 2 * s));
                    for (Eigen::Index q = 0; q < s; ++q)
                        for (const auto &[name, margin] : options_.initialMargins)
                            if (constraints[static_cast<std::size_t>(q)].name == name)
                            {
                                margins[k].col(q).setConstant(margin);
                                margins[k].col(s + q).setConstant(margin);
                            }
                }
            };
            initialMargins();

            Result result;
            for (const Phase &p : phases)
                result.guesses.push_back(p.guess());
            IpoptNlp::Point warm;  // previous primal-dual solution when the NLP's shape is unchanged
            for (int round = 0;; ++round)
            {
                const Clock::time_point roundStart = Clock::now();
                const HermiteSimpsonTranscription t(problem, meshes, options_.inputRegularization, margins,
                                                    options_.linearInputs);
                IpoptNlp::Point startPoint = warm;
                startPoint.x = t.initialPoint(guesses, durations);
                const bool warmStart = startPoint.lambda.size() == t.constraintCount();
                const Eigen::VectorXd &x0 = startPoint.x;

                IpoptSession ipopt("formation-ocp");
                ipopt.set("tol", options_.tolerance);
                ipopt.set("constr_viol_tol", options_.tolerance);
                ipopt.set("max_iter", options_.maxIterations);
                ipopt.set("print_level", options_.printLevel);
                ipopt.set("linear_solver", std::string("mumps"));
                ipopt.set("mu_strategy", options_.muStrategy);
                ipopt.set("hessian_approximation",
                          std::string(options_.limitedMemoryHessian ? "limited-memory" : "exact"));
                ipopt.set("derivative_test", options_.derivativeTest);
                if (options_.printLevel >= 5)
                    ipopt.set("print_timing_statistics", std::string("yes"));
                if (warmStart)
                {
                    // Same NLP with a few bounds moved: restart from the previous primal-dual point.
                    ipopt.set("warm_start_init_point", std::string("yes"));
                    ipopt.set("mu_init", 1e-6);
                    for (const char *option :
                         {"warm_start_bound_push", "warm_start_bound_frac", "warm_start_slack_bound_push",
                          "warm_start_slack_bound_frac", "warm_start_mult_bound_push"})
                        ipopt.set(option, 1e-6);
                }
                else if (round > 0)
                {
                    // The start is the previous solution interpolated: keep it close to the barrier's centre.
                    ipopt.set("mu_init", 1e-6);
                    ipopt.set("bound_push", 1e-8);
                    ipopt.set("bound_frac", 1e-8);
                }
                for (const auto &[name, value] : options_.ipoptOptions)
                    ipopt.setFromText(name, value);
                ipopt.initialize();

                Ipopt::SmartPtr<IpoptNlp> nlp = new IpoptNlp(t, startPoint);
                ipopt.app().OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(GetRawPtr(nlp)));

                Round r;
                for (const auto &mesh : meshes)
                    r.nodes.push_back(static_cast<int>(mesh.size()));
                r.variables = t.variableCount();
                r.constraints = t.constraintCount();
                r.status = nlp->status();
                if (IsValid(ipopt.app().Statistics()))
                    r.iterations = ipopt.app().Statistics()->IterationCount();
                const Eigen::VectorXd x = nlp->solution().x.size() == x0.size() ? nlp->solution().x : x0;
                r.cost = t.problemCost(x);
                r.nodeViolation = nlpViolation(t, x);
                std::vector<PhaseTrajectory> trajectories = t.trajectories(x);
                const PathConstraintCheck check(problem, trajectories, options_.checkSubsamples);
                r.between = check.worst();
                r.seconds = secondsSince(roundStart);

                result.iterations += r.iterations;
                result.converged = nlp->converged();
                result.cost = r.cost;
                result.maxViolation = std::max(r.nodeViolation, r.between.violation);
                result.solved = result.converged && r.between.violation <= options_.checkTolerance;
                result.rounds.push_back(r);
                result.trajectories = trajectories;
                if (progress_)
                    progress_(prefix + describe(r, static_cast<std::size_t>(round)));
                if (!result.converged || result.solved || round >= options_.maxRefinements)
                    break;

                if (round < options_.bisectionRounds)
                {
                    for (std::size_t k = 0; k < phases.size(); ++k)
                        meshes[k] = refine(meshes[k], check, k, options_.checkTolerance);
                    initialMargins();
                    warm = IpoptNlp::Point();
                }
                else
                {
                    backOff(problem, meshes, check, options_, margins);
                    warm = nlp->solution();
                }
                for (std::size_t k = 0; k < phases.size(); ++k)
                {
                    guesses[k] = [traj = trajectories[k]](double tau) { return traj.sample(tau); };
                    durations[k] = trajectories[k].duration();
                }
            }
            result.seconds = secondsSince(start);
            result.cpuSeconds = static_cast<double>(std::clock() - cpuStart) / CLOCKS_PER_SEC;
            return result;
        }
    }  // namespace ocp
}  // namespace ompl_formation
