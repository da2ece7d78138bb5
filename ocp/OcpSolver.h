#ifndef OMPL_FORMATION_OCP_OCP_SOLVER_
#define OMPL_FORMATION_OCP_OCP_SOLVER_

#include "ompl_formation/ocp/MultiPhaseProblem.h"
#include "ompl_formation/ocp/PathConstraintCheck.h"
#include "ompl_formation/ocp/PhaseTrajectory.h"

#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace ompl_formation
{
    namespace ocp
    {
        /** \brief Solves a MultiPhaseProblem: Hermite-Simpson transcription, Ipopt with the exact
            Hessian of the Lagrangian, then a check of the path constraints between nodes. Where an
            interval violates one by more than the tolerance, the next round either bisects that
            interval (the first Options::bisectionRounds rounds) or backs its three points off the
            violated bound by the violation found (later rounds), and re-solves from the previous
            solution. Back-off converges in few rounds where bisection alone would not: at input
            switches inside an interval the cubic state interpolant bulges past a bound by O(h^2).

            Multi-start (Options::MultiStart, default one start): start 0 solves from the problem's own
            guess, starts 1..N-1 from guesses perturbed by a seeded GuessPerturbation; the solved start
            of lowest cost is kept (ties, within a relative 1e-9, go to the earlier start; if none is
            solved, start 0). */
        class OcpSolver
        {
          public:
            /** \brief Multi-start settings (problem files: solver.multi_start; formation-ocp --starts,
                --seed). See GuessPerturbation for the law of the perturbation. */
            struct MultiStart
            {
                /** \brief Number of solves N >= 1 (default 1: the problem's guess only, no draw). */
                int starts{1};
                /** \brief Seed of the std::mt19937_64 the perturbations draw from (default 1). */
                std::uint64_t seed{1};
                /** \brief Standard deviation of each coordinate's offset of a moved guess waypoint (L;
                    default 3: the size of the seed's obstacle and sensing radii, 2-5 L, so that a start
                    can take the other side of an obstacle; 1 L changed no file's optimum, 6 L made some
                    starts fail). */
                double positionSigma{3.0};
                /** \brief Standard deviation of the log of each guessed duration's factor (default 0.3:
                    factors mostly within 0.55-1.8). */
                double durationSigma{0.3};
            };

            /** \brief Solver settings; the defaults are the ones the seed problems are run with. */
            struct Options
            {
                /** \brief Multi-start (default: one start). */
                MultiStart multiStart;
                /** \brief Ipopt tol and constr_viol_tol (default 1e-8). */
                double tolerance{1e-8};
                /** \brief Ipopt max_iter per solve (default 500). */
                int maxIterations{500};
                /** \brief Ipopt print_level (default 0: quiet; 5 is Ipopt's normal log). */
                int printLevel{0};
                /** \brief Use Ipopt's limited-memory quasi-Newton Hessian instead of the exact one
                    (default false: exact). */
                bool limitedMemoryHessian{false};
                /** \brief Sub-intervals per mesh interval for the between-node check (default 20). */
                int checkSubsamples{20};
                /** \brief Largest accepted between-node violation, units of the constraint (default 1e-6). */
                double checkTolerance{1e-6};
                /** \brief Rounds after the first solve (default 6; 0 = check only). */
                int maxRefinements{6};
                /** \brief How many of those bisect the violating intervals before backing off (default 1). */
                int bisectionRounds{1};
                /** \brief Back-off: a violating interval's points move away from the bound by
                    backOffFactor x violation + backOffTolerances x checkTolerance (defaults 2 and 5). */
                double backOffFactor{2.0};
                /** \brief See backOffFactor. */
                double backOffTolerances{5.0};
                /** \brief Margins (units of g) applied from the first round on both sides of the path
                    constraints with a given name (e.g. {"speed", 2e-3}) at every point: where a bound
                    is known to be active on long arcs, this removes most between-node violations up front
                    (default none). */
                std::vector<std::pair<std::string, double>> initialMargins;
                /** \brief Ipopt mu_strategy ("monotone" default, or "adaptive"). */
                std::string muStrategy{"monotone"};
                /** \brief Further Ipopt options (name, value), set last; a value that reads as an integer
                    or a number is passed as one. */
                std::vector<std::pair<std::string, std::string>> ipoptOptions;
                /** \brief Weight eps of the input regularization eps int ||u||^2 dt added to the NLP
                    objective (1/s^3 for the UAV; default 1e-4, 0 = none); the reported cost excludes it.
                    See HermiteSimpsonTranscription. */
                double inputRegularization{1e-4};
                /** \brief Inputs linear between nodes (midpoint input = mean of the node inputs; default
                    true). See HermiteSimpsonTranscription. */
                bool linearInputs{true};
                /** \brief Ipopt derivative_test ("none" default, "first-order", "second-order"); Ipopt
                    prints its findings at print_level >= 4. */
                std::string derivativeTest{"none"};
            };

            /** \brief One transcription and Ipopt solve. */
            struct Round
            {
                /** \brief Node count per phase. */
                std::vector<int> nodes;
                /** \brief NLP variables and rows. */
                int variables{0}, constraints{0};
                /** \brief Ipopt iterations. */
                int iterations{0};
                /** \brief Ipopt return status, e.g. "Solve_Succeeded". */
                std::string status;
                /** \brief Cost at the solution. */
                double cost{0.0};
                /** \brief Largest NLP constraint violation at the collocation points (Ipopt's, unscaled). */
                double nodeViolation{0.0};
                /** \brief Between-node check of this round. */
                PathConstraintCheck::Worst between;
                /** \brief Wall time of this round (s). */
                double seconds{0.0};
            };

            /** \brief Outcome of one start of the multi-start. */
            struct Start
            {
                /** \brief As Result::solved, for this start. */
                bool solved{false};
                /** \brief As Result::converged, for this start. */
                bool converged{false};
                /** \brief Cost of this start's last round (s for minimum time). */
                double cost{0.0};
                /** \brief Ipopt iterations of this start, all rounds. */
                int iterations{0};
                /** \brief Rounds of this start. */
                int rounds{0};
                /** \brief Wall and processor time of this start (s). */
                double seconds{0.0}, cpuSeconds{0.0};
                /** \brief Largest violation of this start's last round (units of g). */
                double maxViolation{0.0};
            };

            /** \brief Outcome of solve(): the kept start's solution; times and iterations are totals
                over all starts. */
            struct Result
            {
                /** \brief Ipopt converged (Solve_Succeeded or Solved_To_Acceptable_Level) and every path
                    constraint holds between nodes within Options::checkTolerance. */
                bool solved{false};
                /** \brief Ipopt converged on the last round (the between-node check may still fail). */
                bool converged{false};
                /** \brief Cost of the last round's solution (s for minimum time). */
                double cost{0.0};
                /** \brief Total wall time of all starts, transcription and checks included (s). */
                double seconds{0.0};
                /** \brief Processor time of the process over the same span (s; std::clock, so it is
                    comparable to seconds on a loaded machine only while the solve is single-threaded). */
                double cpuSeconds{0.0};
                /** \brief Ipopt iterations summed over rounds and starts. */
                int iterations{0};
                /** \brief Largest violation of the last round: max of the NLP rows at the points and the
                    between-node check. */
                double maxViolation{0.0};
                /** \brief Per-phase trajectories of the last round. */
                std::vector<PhaseTrajectory> trajectories;
                /** \brief Every round of the kept start, in order. */
                std::vector<Round> rounds;
                /** \brief The phases' guesses the kept start began from. */
                std::vector<PhaseGuess> guesses;
                /** \brief Every start, in order (one entry per Options::MultiStart::starts). */
                std::vector<Start> starts;
                /** \brief Index of the kept start in starts. */
                std::size_t kept{0};
            };

            /** \brief Solver with default Options. */
            OcpSolver();
            /** \brief Solver with \a options. */
            explicit OcpSolver(Options options);

            /** \brief Called with one line of progress per round (default: none). */
            void setProgress(std::function<void(const std::string &)> progress);

            /** \brief Solves \a problem from the phases' guesses and node counts (and, with several
                starts, from perturbed guesses); deterministic for given Options (seed included). */
            Result solve(const MultiPhaseProblem &problem) const;

            /** \brief The settings. */
            const Options &options() const { return options_; }

            /** \brief Whether Ipopt takes option \a name with \a value as Options::ipoptOptions passes
                it (an integer, a number or a string, whichever reads): problem files are checked with it
                when read, so that a bad option is named with its file and line before any solve. */
            static bool acceptsIpoptOption(const std::string &name, const std::string &value);

          private:
            // One start: solve and refinement rounds from \a problem's guesses; progress lines get \a prefix.
            Result solveFrom(const MultiPhaseProblem &problem, const std::string &prefix) const;

            Options options_;
            std::function<void(const std::string &)> progress_;
        };
    }  // namespace ocp
}  // namespace ompl_formation

#endif
