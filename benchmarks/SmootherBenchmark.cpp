// smoother-benchmark: plans each scenario with ConnectorRRT (seeded), discretizes the path and smooths
// it with IpoptSmoother (each Hessian mode), SlpSmoother (the seed's SLP, GLPK) and OMPL's
// PathSimplifier (reduceVertices and shortcutPath, then time-parameterized the same way), for each cost;
// method "sweep" is IpoptSmoother with the seed's per-spacecraft decomposition; prints one Markdown table row
// per run. With --nodes, instead the seed's section 2.4 comparison: for each K, Ipopt from no initial guess
// (straight lines at the parabolic/constant profile: the analog of DIDO) against smoothing the plan,
// quadratic cost. Method "multistart": the best of 5 Ipopt runs from perturbed warm starts (seed --seed), the
// reference of the 2% goal. --cold: IpoptSmoother::setWarmStarts(false);
// --unretained-heap: IpoptSmoother::SolverOptions::retainHeap false; --dynamics zoh|euler: the dynamics model instead of
// the file's. Usage: smoother-benchmark
// [--plan-time S] [--seed N] [--cost l1|quadratic|both]
//                           [--hessian exact|lbfgs|both] [--methods
//                           ipopt,joint,sweep,slp,simplifier,multistart]
//                           [--trust-region L|inf [--lazy-rows]] [--attitude-trust-region Q] [--cold]
//                           [--unretained-heap] [--dynamics zoh|euler]
//                           [--nodes 8,15,20,30,40,50 [--runs N]] [--ipopt-int|--ipopt-num|--ipopt-str
//                           NAME=VALUE]... SCENARIO.yaml...
#include "ompl_formation/planners/ConnectorRRT.h"
#include "ompl_formation/smoothing/IpoptSmoother.h"
#include "ompl_formation/smoothing/SlpSmoother.h"
#include "ompl_formation/smoothing/TimeParameterization.h"
#include "ompl_formation/spaces/FormationSetup.h"
#include "ompl_formation/spaces/ScenarioLoader.h"

#include <ompl/base/ScopedState.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

using namespace ompl_formation;

namespace
{
    struct Options
    {
        double planTime{30.0};
        unsigned int runs{1};
        unsigned long seed{1};
        std::vector<CostType> costs{CostType::L1, CostType::Quadratic};
        std::vector<bool> exact{true};
        std::vector<std::string> methods{"ipopt", "slp", "simplifier"};
        std::vector<unsigned int> nodes;
        std::vector<std::pair<std::string, int>> ipoptIntegers;
        std::vector<std::pair<std::string, double>> ipoptNumbers;
        double trustRegion{-1.0}, attitudeTrustRegion{-1.0};
        bool lazyRows{false};
        bool cold{false};
        bool unretainedHeap{false};
        std::optional<Scenario::Dynamics> dynamics;
        std::vector<std::pair<std::string, std::string>> ipoptStrings;
        std::vector<std::string> scenarios;
    };

    /** The scenario of \a file with the dynamics model of --dynamics, if given. */
    Scenario load(const std::string &file, const Options &o)
    {
        Scenario scenario = ScenarioLoader::load(file);
        if (o.dynamics)
            scenario.dynamics = *o.dynamics;
        return scenario;
    }

    Options parse(int argc, char **argv)
    {
        Options o;
        for (int a = 1; a < argc; ++a)
        {
            const std::string arg = argv[a];
            const auto next = [&]() -> std::string
            {
                if (a + 1 >= argc)
                    throw std::invalid_argument(arg + " needs a value");
                return argv[++a];
            };
            if (arg == "--plan-time")
                o.planTime = std::stod(next());
            else if (arg == "--trust-region")
                o.trustRegion = std::stod(next());
            else if (arg == "--lazy-rows")
                o.lazyRows = true;
            else if (arg == "--cold")
                o.cold = true;
            else if (arg == "--unretained-heap")
                o.unretainedHeap = true;
            else if (arg == "--dynamics")
            {
                const std::string v = next();
                if (v != "zoh" && v != "euler")
                    throw std::invalid_argument("--dynamics expects zoh or euler");
                o.dynamics = v == "zoh" ? Scenario::Dynamics::Zoh : Scenario::Dynamics::Euler;
            }
            else if (arg == "--attitude-trust-region")
                o.attitudeTrustRegion = std::stod(next());
            else if (arg == "--runs")
                o.runs = static_cast<unsigned int>(std::stoul(next()));
            else if (arg == "--seed")
                o.seed = std::stoul(next());
            else if (arg == "--cost")
            {
                const std::string v = next();
                o.costs = v == "both" ? std::vector<CostType>{CostType::L1, CostType::Quadratic}
                                      : std::vector<CostType>{parseCostType(v)};
            }
            else if (arg == "--hessian")
            {
                const std::string v = next();
                if (v != "exact" && v != "lbfgs" && v != "both")
                    throw std::invalid_argument("--hessian expects exact, lbfgs or both");
                o.exact = v == "both" ? std::vector<bool>{true, false} : std::vector<bool>{v == "exact"};
            }
            else if (arg == "--ipopt-int" || arg == "--ipopt-num" || arg == "--ipopt-str")
            {
                const std::string v = next();
                const auto eq = v.find('=');
                if (eq == std::string::npos)
                    throw std::invalid_argument(arg + " expects NAME=VALUE");
                const std::string name = v.substr(0, eq), value = v.substr(eq + 1);
                if (arg == "--ipopt-int")
                    o.ipoptIntegers.emplace_back(name, std::stoi(value));
                else if (arg == "--ipopt-num")
                    o.ipoptNumbers.emplace_back(name, std::stod(value));
                else
                    o.ipoptStrings.emplace_back(name, value);
            }
            else if (arg == "--methods" || arg == "--nodes")
            {
                std::stringstream list(next());
                std::string item;
                if (arg == "--methods")
                    o.methods.clear();
                while (std::getline(list, item, ','))
                {
                    if (arg == "--methods")
                        o.methods.push_back(item);
                    else
                        o.nodes.push_back(static_cast<unsigned int>(std::stoul(item)));
                }
            }
            else if (!arg.empty() && arg[0] == '-')
                throw std::invalid_argument("unknown option " + arg);
            else
                o.scenarios.push_back(arg);
        }
        if (o.scenarios.empty())
            throw std::invalid_argument("no scenario given");
        return o;
    }

    bool plan(FormationSetup &setup, double seconds, ompl::geometric::PathGeometric &path, double &planTime)
    {
        setup.setPlanner(std::make_shared<ConnectorRRT>(setup.getSpaceInformation()));
        const bool solved = setup.solve(seconds) == ompl::base::PlannerStatus::EXACT_SOLUTION;
        planTime = setup.getLastPlanComputationTime();
        if (!solved || !setup.verifyPath(setup.getSolutionPath()).valid)
            return false;
        path = setup.getSolutionPath();
        return true;
    }

    /** A smoother that returns a fixed trajectory: PathSimplifier's result goes through the same
        verification and cost accounting as the optimizers' results. */
    class GivenTrajectory : public Smoother
    {
      public:
        GivenTrajectory(const FormationSetup &setup, Trajectory t, double seconds)
            : Smoother(setup), t_(std::move(t)), seconds_(seconds)
        {
        }
        std::string getName() const override { return "simplifier"; }

      protected:
        Candidate optimize(const Trajectory &) override
        {
            return {t_, "reduceVertices+shortcutPath " + std::to_string(seconds_) + " s", 0};
        }

      private:
        Trajectory t_;
        double seconds_;
    };

    SmoothingResult simplify(FormationSetup &setup, const ompl::geometric::PathGeometric &path,
                             const TimeParameterization &tp, CostType cost)
    {
        const auto begin = std::chrono::steady_clock::now();
        // Only the simplifier's steps that check every new motion with the space's (certified) motion
        // validator: simplifyMax also smooths with B-splines, whose result fails verifyPath on most
        // multi-spacecraft scenarios ("may slightly touch on an invalid region").
        ompl::geometric::PathGeometric simplified = path;
        ompl::geometric::PathSimplifier simplifier(setup.getSpaceInformation());
        for (int pass = 0; pass < 10; ++pass)
        {
            const bool reduced = simplifier.reduceVertices(simplified);
            if (!simplifier.shortcutPath(simplified) && !reduced)
                break;
        }
        const double seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
        TimeParameterization same = tp;
        // Same K as the plan's trajectory, so that the costs compare.
        same.setTotalTime(tp.numSteps(path) * tp.getTimeStep());
        GivenTrajectory given(setup, same.compute(simplified), seconds);
        given.setCostType(cost);
        SmoothingResult r = given.smooth(tp.compute(path));
        r.smoothingTimeS += seconds;
        return r;
    }

    /** Best of \a runs Ipopt smoothings from warm starts perturbed by N(0, sigma^2) per position
        coordinate and per quaternion component (sigma = 0.05 length units / 0.02), seeded by \a seed;
        only runs whose own result passes the check (no fallback) count; \a retainHeap as in
        IpoptSmoother::SolverOptions::retainHeap. */
    SmoothingResult multiStart(const FormationSetup &setup, const Trajectory &initial, CostType cost,
                               int runs, unsigned long seed, bool retainHeap)
    {
        ompl::RNG rng(seed);
        SmoothingResult best;
        best.costAfter = std::numeric_limits<double>::infinity();
        double seconds = 0.0;
        int successes = 0;
        for (int run = 0; run < runs; ++run)
        {
            Trajectory start = initial;
            for (unsigned int k = 2; k < start.numSteps(); ++k)
                for (unsigned int i = 0; i < start.numSpacecraft(); ++i)
                {
                    for (int c = 0; c < 3; ++c)
                        start.at(k, i).position(c) += rng.gaussian(0.0, 0.05);
                    for (int c = 0; c < 4; ++c)
                        start.at(k, i).attitude.coeffs()(c) += rng.gaussian(0.0, 0.02);
                }
            start.rebuild();
            IpoptSmoother smoother(setup);
            smoother.setCostType(cost);
            IpoptSmoother::SolverOptions solver = smoother.getSolverOptions();
            solver.retainHeap = retainHeap;
            smoother.setSolverOptions(solver);
            SmoothingResult r = smoother.smooth(start);
            seconds += r.smoothingTimeS;
            if (r.feasible && r.fallback.empty())
            {
                ++successes;
                if (r.costAfter < best.costAfter)
                    best = r;
            }
        }
        best.costBefore = SmoothingCost::evaluate(initial, cost);
        best.smoothingTimeS = seconds;
        best.status = "best of " + std::to_string(successes) + "/" + std::to_string(runs) +
                      " feasible (seed " + std::to_string(seed) + ")";
        if (successes == 0)
            best.fallback = "no run passed the check";
        return best;
    }

    /** Seed section 2.4 (Figs. 2.13-2.18): Ipopt from no initial guess (straight lines, deterministic:
        one run) vs smoothing the plans of o.runs planner runs (successive seeds from --seed), against
        K: success ratio, mean time (planning included for the plans) and mean cost of the successes. */
    int nodesComparison(const Options &o)
    {
        std::printf(
            "| scenario | K | start | success | mean cost of successes | mean s (plan included) |\n"
            "|---|---|---|---|---|---|\n");
        for (const std::string &file : o.scenarios)
        {
            const Scenario scenario = load(file, o);
            FormationSetup setup(scenario);
            std::vector<ompl::geometric::PathGeometric> plans;
            std::vector<double> planTimes;
            for (unsigned int run = 0; run < o.runs; ++run)
            {
                ompl::geometric::PathGeometric path(setup.getSpaceInformation());
                double planTime = 0.0;
                if (plan(setup, o.planTime, path, planTime))
                {
                    plans.push_back(path);
                    planTimes.push_back(planTime);
                }
            }
            ompl::geometric::PathGeometric straight(setup.getSpaceInformation());
            {
                ompl::base::ScopedState<> state(setup.getStateSpace());
                setup.configuration(false, state.get());
                straight.append(state.get());
                setup.configuration(true, state.get());
                straight.append(state.get());
            }
            for (const unsigned int k : o.nodes)
            {
                // The same horizon T for both starts: the first plan's step count times dt.
                TimeParameterization tp(setup.getFormationSpace());
                tp.configure(scenario);
                tp.setProfile(TimeParameterization::Profile::ParabolicSpeed);
                const double total = tp.numSteps(plans.empty() ? straight : plans.front()) * tp.getTimeStep();
                tp.setTimeStep(total / k);
                tp.setTotalTime(total);
                for (const bool fromPlan : {false, true})
                {
                    const std::size_t runs = fromPlan ? plans.size() : 1;
                    unsigned int successes = 0;
                    double seconds = 0.0, cost = 0.0;
                    for (std::size_t run = 0; run < runs; ++run)
                    {
                        IpoptSmoother smoother(setup);
                        smoother.setCostType(CostType::Quadratic);
                        IpoptSmoother::SolverOptions solver = smoother.getSolverOptions();
                        solver.timeLimit = 60.0;
                        solver.retainHeap = !o.unretainedHeap;
                        smoother.setSolverOptions(solver);
                        const SmoothingResult r =
                            smoother.smooth(tp.compute(fromPlan ? plans[run] : straight));
                        // Success: the optimizer's own trajectory passes the 10x check (no fallback).
                        const bool success = r.feasible && r.fallback.empty();
                        successes += success ? 1 : 0;
                        cost += success ? r.costAfter : 0.0;
                        seconds += r.smoothingTimeS + (fromPlan ? planTimes[run] : 0.0);
                    }
                    std::printf("| %s | %u | %s | %u/%zu | %s | %.3f |\n", scenario.name.c_str(), k,
                                fromPlan ? "plan" : "none (straight line)", successes, runs,
                                successes > 0 ? std::to_string(cost / successes).c_str() : "-",
                                runs > 0 ? seconds / static_cast<double>(runs) : 0.0);
                    std::fflush(stdout);
                }
            }
        }
        return 0;
    }
}  // namespace

int main(int argc, char **argv)
{
    Options o;
    try
    {
        o = parse(argc, argv);
    }
    catch (const std::exception &e)
    {
        std::cerr << "smoother-benchmark: " << e.what()
                  << "\nusage: smoother-benchmark [--plan-time S] [--seed N] [--cost l1|quadratic|both] "
                     "[--hessian exact|lbfgs|both] SCENARIO.yaml...\n";
        return 2;
    }
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    ompl::RNG::setSeed(o.seed);
    if (!o.nodes.empty())
        return nodesComparison(o);
    std::printf(
        "| scenario | N | K | cost | method | plan s | status | iter | before | after | after/bound | "
        "smooth s | feasible | min margin fine | fallback |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
    for (const std::string &file : o.scenarios)
    {
        try
        {
            const Scenario scenario = load(file, o);
            FormationSetup setup(scenario);
            ompl::geometric::PathGeometric path(setup.getSpaceInformation());
            double planTime = 0.0;
            if (!plan(setup, o.planTime, path, planTime))
            {
                std::printf("| %s | %zu | - | - | - | %.1f | no verified plan | | | | | | | | |\n",
                            scenario.name.c_str(), scenario.spacecraft.size(), planTime);
                std::fflush(stdout);
                continue;
            }
            for (const CostType cost : o.costs)
                for (const std::string &method : o.methods)
                    for (const bool exact : o.exact)
                    {
                        const bool ipopt = method == "ipopt" || method == "joint" || method == "sweep";
                        if (!ipopt && !exact)
                            continue;
                        TimeParameterization tp(setup.getFormationSpace());
                        tp.configure(scenario);
                        tp.setProfile(TimeParameterization::profileFor(cost));
                        const Trajectory initial = tp.compute(path);
                        SmoothingResult r;
                        std::string name = method;
                        if (method == "simplifier")
                            r = simplify(setup, path, tp, cost);
                        else if (method == "multistart")
                            r = multiStart(setup, initial, cost, 5, o.seed, !o.unretainedHeap);
                        else if (method == "slp")
                        {
                            SlpSmoother smoother(setup);
                            smoother.setCostType(cost);
                            r = smoother.smooth(initial);
                        }
                        else
                        {
                            IpoptSmoother smoother(setup);
                            smoother.setCostType(cost);
                            IpoptSmoother::SolverOptions solver = smoother.getSolverOptions();
                            solver.hessian = exact ? IpoptSmoother::HessianApproximation::CentralDifferences
                                                   : IpoptSmoother::HessianApproximation::LimitedMemory;
                            solver.warmStarts = !o.cold;
                            solver.retainHeap = !o.unretainedHeap;
                            smoother.setSolverOptions(solver);
                            IpoptSmoother::RoundOptions rounds = smoother.getRoundOptions();
                            if (o.trustRegion > 0.0)
                                rounds.trustRegion = o.trustRegion;
                            if (o.attitudeTrustRegion > 0.0)
                                rounds.attitudeTrustRegion = o.attitudeTrustRegion;
                            rounds.boxed = !o.lazyRows;
                            smoother.setRoundOptions(rounds);
                            if (method == "sweep")
                                smoother.setDecomposition(IpoptSmoother::Decomposition::PerSpacecraft);
                            else if (method == "joint")
                                smoother.setDecomposition(IpoptSmoother::Decomposition::Joint);
                            for (const auto &[option, value] : o.ipoptIntegers)
                                smoother.setIntegerOption(option, value);
                            for (const auto &[option, value] : o.ipoptNumbers)
                                smoother.setNumericOption(option, value);
                            for (const auto &[option, value] : o.ipoptStrings)
                                smoother.setStringOption(option, value);
                            name += exact ? " exact" : " lbfgs";
                            r = smoother.smooth(initial);
                        }
                        std::printf(
                            "| %s | %zu | %u | %s | %s | %.2f | %s | %d | %.6g | %.6g | %.4f | %.2f | %s | "
                            "%.4g | %s |\n",
                            scenario.name.c_str(), scenario.spacecraft.size(), initial.numSteps(),
                            costTypeName(cost).c_str(), name.c_str(), planTime, r.status.c_str(),
                            r.iterations, r.costBefore, r.costAfter, r.costAfter / r.costLowerBound,
                            r.smoothingTimeS, r.feasible ? "yes" : "NO", r.minMarginFine,
                            r.fallback.empty() ? "-" : r.fallback.c_str());
                        std::fflush(stdout);
                    }
        }
        catch (const std::exception &e)
        {
            std::printf("| %s | error: %s |\n", file.c_str(), e.what());
        }
    }
    return 0;
}
