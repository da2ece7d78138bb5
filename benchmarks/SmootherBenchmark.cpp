// smoother-benchmark: plans each scenario with ConnectorRRT (seeded), discretizes the path and smooths
// it with IpoptSmoother (each Hessian mode), SlpSmoother (the seed's SLP, GLPK) and OMPL's
// PathSimplifier (reduceVertices and shortcutPath, then time-parameterized the same way), for each cost;
// method "sweep" is IpoptSmoother with the seed's per-spacecraft decomposition; prints one Markdown table row
// per run. With --nodes, instead the seed's section 2.4 comparison: for each K, Ipopt from no initial guess
// (straight lines at the parabolic/constant profile: the analog of DIDO) against smoothing the plan,
// quadratic cost. Method "multistart": the best of 5 Ipopt runs from perturbed warm starts (seed --seed), the
// reference of the 2% goal. Usage: smoother-benchmark SCENARIO.yaml... [options]; --help lists
// the options (the shared CommandLine: exit code 2 on a bad command line).
#include "ompl_formation/planners/ConnectorRRT.h"
#include "ompl_formation/smoothing/IpoptSmoother.h"
#include "ompl_formation/smoothing/SlpSmoother.h"
#include "ompl_formation/smoothing/TimeParameterization.h"
#include "ompl_formation/spaces/FormationSetup.h"
#include "ompl_formation/spaces/ScenarioLoader.h"
#include "support/CommandLine.h"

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

    /** "NAME=VALUE" of option \a option split in two. \throws std::invalid_argument */
    std::pair<std::string, std::string> nameValue(const std::string &option, const std::string &text)
    {
        const auto eq = text.find('=');
        if (eq == std::string::npos || eq == 0)
            throw std::invalid_argument("--" + option + " expects NAME=VALUE, got '" + text + "'");
        return {text.substr(0, eq), text.substr(eq + 1)};
    }

    /** The comma-separated items of \a text. */
    std::vector<std::string> items(const std::string &text)
    {
        std::vector<std::string> out;
        std::stringstream list(text);
        for (std::string item; std::getline(list, item, ',');)
            out.push_back(item);
        return out;
    }

    /** Parses the command line into \a o: -1 to go on, else the exit code (0 after --help, 2 on errors). */
    int parse(int argc, char **argv, Options &o)
    {
        namespace po = boost::program_options;
        std::string cost = "both", hessian = "exact", methods = "ipopt,slp,simplifier", nodes, dynamics;
        std::vector<std::string> ipoptInt, ipoptNum, ipoptStr;
        po::options_description visible("Options");
        auto add = visible.add_options();
        add("help,h", "print this help and exit");
        add("plan-time", po::value(&o.planTime)->default_value(o.planTime), "ConnectorRRT's time limit, s");
        add("seed", po::value(&o.seed)->default_value(o.seed), "ompl::RNG seed (and of multistart)");
        add("runs", po::value(&o.runs)->default_value(o.runs), "planner runs per scenario (with --nodes)");
        add("cost", po::value(&cost)->default_value(cost), "l1|quadratic|both");
        add("hessian", po::value(&hessian)->default_value(hessian), "exact|lbfgs|both (Ipopt methods)");
        add("methods", po::value(&methods)->default_value(methods),
            "comma-separated: ipopt, joint, sweep, slp, simplifier, multistart");
        add("nodes", po::value(&nodes), "comma-separated K: the seed's section 2.4 comparison instead");
        add("trust-region", po::value(&o.trustRegion), "IpoptSmoother round trust region L, or inf");
        add("attitude-trust-region", po::value(&o.attitudeTrustRegion), "its attitude trust region Q");
        add("lazy-rows", "rounds without boxed rows (RoundOptions::boxed false)");
        add("cold", "IpoptSmoother without warm starts");
        add("unretained-heap", "IpoptSmoother::SolverOptions::retainHeap false");
        add("dynamics", po::value(&dynamics), "zoh|euler instead of each file's dynamics model");
        add("ipopt-int", po::value(&ipoptInt)->composing(), "Ipopt integer option NAME=VALUE (repeatable)");
        add("ipopt-num", po::value(&ipoptNum)->composing(), "Ipopt numeric option NAME=VALUE (repeatable)");
        add("ipopt-str", po::value(&ipoptStr)->composing(), "Ipopt string option NAME=VALUE (repeatable)");
        po::variables_map vm;
        const apps::CommandLine line("smoother-benchmark",
                                     "Usage: smoother-benchmark SCENARIO.yaml... [options]\n",
                                     "SCENARIO.yaml", o.scenarios);
        if (const int code = line.parse(argc, argv, visible, vm); code >= 0)
            return code;
        o.lazyRows = vm.count("lazy-rows") != 0;
        o.cold = vm.count("cold") != 0;
        o.unretainedHeap = vm.count("unretained-heap") != 0;
        if (!dynamics.empty())
        {
            if (dynamics != "zoh" && dynamics != "euler")
                return line.usageError("--dynamics expects zoh or euler, got '" + dynamics + "'");
            o.dynamics = dynamics == "zoh" ? Scenario::Dynamics::Zoh : Scenario::Dynamics::Euler;
        }
        if (cost != "both" && cost != "l1" && cost != "quadratic")
            return line.usageError("--cost expects l1, quadratic or both, got '" + cost + "'");
        o.costs = cost == "both" ? std::vector<CostType>{CostType::L1, CostType::Quadratic}
                                 : std::vector<CostType>{parseCostType(cost)};
        if (hessian != "exact" && hessian != "lbfgs" && hessian != "both")
            return line.usageError("--hessian expects exact, lbfgs or both, got '" + hessian + "'");
        o.exact = hessian == "both" ? std::vector<bool>{true, false} : std::vector<bool>{hessian == "exact"};
        o.methods = items(methods);
        for (const std::string &k : items(nodes))
        {
            if (k.empty() || k.find_first_not_of("0123456789") != std::string::npos)
                return line.usageError("--nodes expects comma-separated positive integers, got '" + nodes +
                                       "'");
            o.nodes.push_back(static_cast<unsigned int>(std::stoul(k)));
        }
        for (const std::string &v : ipoptInt)
        {
            const auto [name, value] = nameValue("ipopt-int", v);
            o.ipoptIntegers.emplace_back(name, std::stoi(value));
        }
        for (const std::string &v : ipoptNum)
        {
            const auto [name, value] = nameValue("ipopt-num", v);
            o.ipoptNumbers.emplace_back(name, std::stod(value));
        }
        for (const std::string &v : ipoptStr)
            o.ipoptStrings.push_back(nameValue("ipopt-str", v));
        return -1;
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
    /** The program: 0 after the tables, 2 on a bad command line (CommandLine::run() maps the errors). */
    int run(int argc, char **argv)
    {
        Options o;
        if (const int code = parse(argc, argv, o); code >= 0)
            return code;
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
                                solver.hessian = exact
                                                     ? IpoptSmoother::HessianApproximation::CentralDifferences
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
                                "| %s | %zu | %u | %s | %s | %.2f | %s | %d | %.6g | %.6g | %.4f | %.2f | %s "
                                "| "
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
}  // namespace

int main(int argc, char **argv)
{
    return apps::CommandLine::run("smoother-benchmark", [&] { return run(argc, argv); });
}
