// formation-plan: plans a reconfiguration maneuver of a scenario file with an OMPL geometric planner,
// re-verifies the path with the certified motion validator and writes it with a summary.
// Exit codes: 0 solved and verified, 1 not solved within the limit (or the results could not be
// written), 2 bad input (nothing written).
#include "ompl_formation/common/AtomicFile.h"
#include "ompl_formation/common/JsonWriter.h"
#include "ompl_formation/planners/CountingStateSampler.h"
#include "ompl_formation/planners/PlannerRegistry.h"
#include "ompl_formation/smoothing/PathSmoothing.h"
#include "ompl_formation/smoothing/PathWriter.h"
#include "ompl_formation/smoothing/TrajectoryWriter.h"
#include "ompl_formation/spaces/FormationSetup.h"
#include "ompl_formation/spaces/ProblemFile.h"
#include "support/CommandLine.h"
#include "support/MpiSpacecraftExchange.h"
#include "support/OutputDirectory.h"
#include "support/ProgressLog.h"
#include "viewer/ViewerPage.h"

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>
#include <ompl/util/RandomNumbers.h>

#include <boost/program_options.hpp>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <optional>
#include <sstream>

namespace ob = ompl::base;
namespace og = ompl::geometric;
namespace po = boost::program_options;
using namespace ompl_formation;

namespace
{
    struct Options
    {
        std::string scenario, planner{"connectorrrt"}, out{"out"};
        PathSmoothing::Options smoothing;
        std::optional<double> timeLimit, range;
        std::optional<unsigned long> seed;
        std::vector<std::string> params;
        std::map<std::string, std::string> connectorParams;
        bool quiet{false}, plannerGiven{false};
    };

    /** Parses the command line; returns an exit code to stop with, or -1 to go on. */
    int parse(int argc, char **argv, Options &o)
    {
        po::options_description visible("Options");
        double timeLimit = 0.0, range = 0.0;
        long long threads = 0;
        std::string seed;
        std::string planners, smoothers, smoother = o.smoothing.smoother, cost = "l1", decomposition;
        for (const auto &n : PlannerRegistry::standard().names())
            planners += (planners.empty() ? "" : "|") + n;
        for (const auto &n : SmootherRegistry::standard().names())
            smoothers += n + "|";
        smoothers += PathSmoothing::none + "|" + PathSmoothing::automatic;
        const std::string plannerHelp = "geometric planner: " + planners;
        const std::string smootherHelp =
            smoothers +
            ": smooth the plan into a trajectory (formations; none writes the plan's own; auto: "
            "scp under zoh, ipopt under euler or with --decomposition)";
        auto add = visible.add_options();
        add("help,h", "print this help and exit");
        add("planner", po::value(&o.planner)->default_value(o.planner), plannerHelp.c_str());
        add("time-limit", po::value(&timeLimit),
            "planning time limit, s, in (0, 1e6] (default: the scenario's, else 30)");
        add("seed", po::value(&seed),
            "random seed, integer in [1, 4294967295] (default: the scenario's, else 1)");
        add("range", po::value(&range),
            "planner range, distance units, >= 0 (default: the scenario's, else OMPL's; 0: OMPL's)");
        add("param", po::value(&o.params)->composing(), "planner parameter NAME=VALUE (repeatable)");
        add("connector", po::value<std::string>(),
            "ConnectorRRT's connector: direct|potential|random (implies --planner connectorrrt)");
        add("step", po::value<std::string>(), "Potential-Extend step limit on lengths (ConnectorRRT)");
        add("angular-step", po::value<std::string>(),
            "Potential-Extend step limit on angles, rad (ConnectorRRT)");
        add("angle-weight", po::value<std::string>(), "Potential-Extend weight of angles (ConnectorRRT)");
        add("trials", po::value<std::string>(), "Random-Extend trials per step (ConnectorRRT)");
        add("radius", po::value<std::string>(), "Random-Extend neighbourhood radius (ConnectorRRT)");
        add("max-connector-steps", po::value<std::string>(), "Extend steps per Connect (ConnectorRRT)");
        add("smoother", po::value(&smoother)->default_value(smoother), smootherHelp.c_str());
        add("cost", po::value(&cost)->default_value(cost),
            "l1|quadratic: the smoother's cost (Eqs. 2.30, 2.35)");
        add("decomposition", po::value(&decomposition),
            "joint|spacecraft: one NLP/LP over all spacecraft, or the seed's one per spacecraft swept "
            "(default: ipopt joint up to 8 spacecraft and spacecraft above under zoh, joint up to 16 under "
            "euler; slp spacecraft)");
        add("threads", po::value(&threads),
            "threads of the per-spacecraft smoother (scp), 0..1024 (default 0: one per core)");
        add("out", po::value(&o.out)->default_value(o.out), "output directory");
        add("quiet,q", "print only errors");
        po::variables_map vm;
        const apps::CommandLine line("formation-plan", "Usage: formation-plan SCENARIO.yaml [options]\n",
                                     "SCENARIO.yaml", o.scenario);
        if (const int code = line.parse(argc, argv, visible, vm); code >= 0)
            return code;
        for (const char *name :
             {"connector", "step", "angular-step", "angle-weight", "trials", "radius", "max-connector-steps"})
            if (vm.count(name))
            {
                std::string param = name;
                std::replace(param.begin(), param.end(), '-', '_');
                o.connectorParams[param] = vm[name].as<std::string>();
            }
        o.plannerGiven = !vm["planner"].defaulted();
        if (!o.connectorParams.empty() && !o.plannerGiven)
            o.planner = "connectorrrt";
        const auto shown = [](double v)
        {
            std::ostringstream text;
            text << v;
            return text.str();
        };
        const auto bad = [&line](const std::string &message) { return line.usageError(message); };
        if (smoother != PathSmoothing::none && smoother != PathSmoothing::automatic &&
            !SmootherRegistry::standard().has(smoother))
            return bad("--smoother expects " + smoothers + ", got '" + smoother + "'");
        o.smoothing.smoother = smoother;
        if (cost != "l1" && cost != "quadratic")
            return bad("--cost expects l1 or quadratic, got '" + cost + "'");
        o.smoothing.cost = parseCostType(cost);
        if (!decomposition.empty() && decomposition != "joint" && decomposition != "spacecraft")
            return bad("--decomposition expects joint or spacecraft, got '" + decomposition + "'");
        o.smoothing.decomposition = decomposition.empty()      ? Decomposition::Automatic
                                    : decomposition == "joint" ? Decomposition::Joint
                                                               : Decomposition::PerSpacecraft;
        o.smoothing.ownsProcess = true;  // a program: SmootherRegistry::Factory
        if (threads < 0 || threads > 1024)
            return bad("--threads expects an integer in [0, 1024], got " + std::to_string(threads));
        o.smoothing.threads = static_cast<unsigned int>(threads);
        if (vm.count("time-limit"))
        {
            if (!(timeLimit > 0.0 && timeLimit <= Scenario::PlannerSettings::maxTimeLimit))
                return bad("--time-limit expects a time in (0, 1e6] s, got " + shown(timeLimit));
            o.timeLimit = timeLimit;
        }
        if (vm.count("range"))
        {
            if (!(range >= 0.0 && std::isfinite(range)))
                return bad("--range expects a finite distance >= 0, got " + shown(range));
            o.range = range;
        }
        if (vm.count("seed"))
        {
            // Digits only: Boost would wrap "-1" to 2^64 - 1.
            errno = 0;
            char *end = nullptr;
            const unsigned long long value = std::strtoull(seed.c_str(), &end, 10);
            if (seed.empty() || seed.find_first_not_of("0123456789") != std::string::npos || errno != 0 ||
                value < 1 || value > Scenario::PlannerSettings::maxSeed)
                return bad("--seed expects an integer in [1, 4294967295], got '" + seed + "'");
            o.seed = static_cast<unsigned long>(value);
        }
        o.quiet = vm.count("quiet") != 0;
        return -1;
    }

    /** Every file a run may leave in --out: an earlier run's that this one does not write are removed. */
    const std::vector<std::string> resultFiles{"path.csv",        "path.json",    "trajectory.csv",
                                               "trajectory.json", "summary.json", "view.html"};

    std::map<std::string, std::string> plannerParams(const Options &o)
    {
        std::map<std::string, std::string> params;
        for (const auto &p : o.params)
        {
            const auto eq = p.find('=');
            if (eq == std::string::npos || eq == 0)
                throw std::invalid_argument("--param expects NAME=VALUE, got '" + p + "'");
            params[p.substr(0, eq)] = p.substr(eq + 1);
        }
        if (o.range)
            params["range"] = JsonWriter::number(*o.range);  // exact: to_string keeps 6 decimals
        params.insert(o.connectorParams.begin(), o.connectorParams.end());
        return params;
    }

    /** The program (exit codes above) in a job of the processes of \a exchange (null: alone): every
        process plans and smooths, sharing the per-spacecraft programs; rank 0 alone writes and logs. */
    int plan(int argc, char **argv, const std::shared_ptr<apps::MpiSpacecraftExchange> &exchange)
    {
        Options o;
        if (const int code = parse(argc, argv, o); code >= 0)
            return code;
        const bool writer = exchange == nullptr || exchange->rank() == 0;
        o.smoothing.exchange = exchange;
        apps::ProgressLog log(o.quiet || !writer);
        ompl::msg::setLogLevel(ompl::msg::LOG_WARN);

        // Problems are read before anything draws random numbers, so that the seed applies to all.
        const ProblemFile problem = ProblemFile::load(o.scenario);
        const Scenario::PlannerSettings &settings = problem.plannerSettings();
        const std::string description =
            problem.plane()
                ? "a point among " + std::to_string(problem.plane()->ellipses.size()) + " ellipses"
                : std::to_string(problem.formation()->spacecraft.size()) + " spacecraft";
        const unsigned long seed = o.seed.value_or(settings.seed.value_or(1));
        ompl::RNG::setSeed(seed);
        const std::unique_ptr<ConstrainedSetup> owned = problem.makeSetup();
        ConstrainedSetup &setup = *owned;
        const FormationSetup *formation = FormationSetup::of(setup);
        std::optional<PathSmoothing> smoothing;
        if (formation != nullptr)
        {
            smoothing.emplace(*formation, o.smoothing);
            smoothing->setLog(std::cref(log));
        }
        // Both sources are checked where they are read: the command line in parse(), the file by its loader.
        const double timeLimit = o.timeLimit.value_or(settings.timeLimit.value_or(30.0));

        const CountingStateSampler::Counts samples = CountingStateSampler::install(setup);
        {
            std::ostringstream s;
            s << "loaded " << setup.getProblemName() << ": " << description << ", "
              << setup.getModel()->numConstraints() << " constraints, seed " << seed;
            log(s.str());
        }
        try
        {
            const auto params = plannerParams(o);
            const auto planner =
                PlannerRegistry::standard().allocate(o.planner, setup.getSpaceInformation(), params);
            // The file's range and step apply where the planner has them and the command line is silent.
            for (const auto &[name, value] : problem.plannerDefaults(planner->params()))
                if (params.count(name) == 0)
                    planner->params().setParam(name, value);
            setup.setPlanner(planner);
            setup.setup();
        }
        catch (const ompl::Exception &e)
        {
            throw std::invalid_argument(e.what());  // an unknown planner or parameter: bad input
        }
        // Locked and proved writable before planning; the run's files are staged and appear together.
        // Rank 0 alone writes: the other processes of a job only help it smooth.
        std::optional<apps::OutputDirectory> out;
        try
        {
            if (writer)
                out.emplace(o.out, "formation-plan", resultFiles, "summary.json");
        }
        catch (const std::runtime_error &e)
        {
            throw std::invalid_argument(e.what());  // an unusable --out: bad input, before any work
        }
        const std::string staging = writer ? out->staging() : std::string();
        if (exchange != nullptr)
            log("smoothing shared by " + std::to_string(exchange->size()) + " processes (MPI)");

        log("planning with " + setup.getPlanner()->getName() + ", time limit " +
            JsonWriter::number(timeLimit) + " s");
        const ob::PlannerStatus status = setup.solve(ob::timedPlannerTerminationCondition(timeLimit));
        const double planningTime = setup.getLastPlanComputationTime();
        const bool exact = status == ob::PlannerStatus::EXACT_SOLUTION;
        log(std::string("planner returned ") + status.asString() + " after " +
            JsonWriter::number(planningTime) + " s");

        PathVerification verification;
        std::optional<og::PathGeometric> path;
        if (exact)
        {
            path = setup.getSolutionPath();
            verification = setup.verifyPath(*path);
            log(verification.valid ? "path re-verified: every waypoint valid, every motion certified"
                                   : "path verification FAILED: " + verification.message);
        }
        // The path's own outcome, kept apart from the smoothing's: a verified path is written and summarized
        // as such even when no trajectory passes its check.
        const bool pathVerified = exact && verification.valid;
        bool solved = pathVerified;
        bool trajectoryWritten = false;
        if (pathVerified && smoothing)
        {
            try
            {
                // A smoother never hands back a trajectory that fails its check; if none passes, the
                // maneuver is not solved and no trajectory is written.
                const SmoothingResult result = smoothing->smooth(*path);
                if (result.feasible && writer)
                {
                    TrajectoryWriter(*formation)
                        .write(staging, result.trajectory, &result, smoothing->getSmoother());
                    trajectoryWritten = true;
                }
                else if (!result.feasible)
                    log("no trajectory passed the verification; no trajectory file is written");
                solved = result.feasible;
            }
            catch (const std::exception &e)
            {
                if (exchange != nullptr)
                    throw;  // the other processes may wait for this one: plan() ends them all
                std::cerr << "formation-plan: smoothing failed: " << e.what() << "\n";
                solved = false;
            }
        }
        if (!writer)
            return solved ? 0 : 1;

        if (pathVerified)
            PathWriter::write(setup, *path, staging);
        const auto writeSummary = [&](const std::vector<std::string> &listed)
        {
            AtomicFile file(staging + "/summary.json");
            JsonWriter json(file.stream());
            json.beginObject()
                .field("scenario", setup.getProblemName())
                .field("scenario_file", o.scenario)
                .field("kind", formation ? "formation" : "plane")
                .field("planner", setup.getPlanner()->getName())
                .field("seed", seed)
                .field("time_limit_s", timeLimit)
                .field("num_spacecraft",
                       formation ? static_cast<int>(formation->getScenario().spacecraft.size()) : 0)
                .field("num_dimensions", static_cast<int>(setup.getStateSpace()->getDimension()))
                .field("num_constraints", static_cast<int>(setup.getModel()->numConstraints()))
                .field("status", status.asString())
                .field("solved", solved)
                .field("planning_time_s", planningTime)
                .field("processes", exchange != nullptr ? static_cast<int>(exchange->size()) : 1);
            const auto progress = setup.getPlanner()->getPlannerProgressProperties();
            if (const auto it = progress.find("iterations INTEGER"); it != progress.end())
                json.field("iterations", std::stoll(it->second()));
            else if (const auto iterations = CountingStateSampler::iterationsOf(o.planner, samples))
                json.field("iterations", static_cast<long long>(*iterations));
            else
                json.null("iterations");
            if (pathVerified)
                json.field("path_length", path->length())
                    .field("min_margin", verification.minMargin)
                    .field("num_waypoints", static_cast<int>(path->getStateCount()))
                    .field("verified", true);
            else
                json.null("path_length")
                    .null("min_margin")
                    .field("num_waypoints", 0)
                    .field("verified", false);
            if (exact && !verification.valid)
                json.field("verification_error", verification.message);
            if (smoothing)
                smoothing->summarize(json);
            else
                json.field("smoother", PathSmoothing::none).null("dynamics");
            json.field("files", listed);
            json.endObject();
            file.commit();
        };
        std::vector<std::string> files = out->stagedFiles();  // this run's, as summary.json lists them
        if (pathVerified)
            files.push_back("view.html");
        files.push_back("summary.json");  // last, as it is committed
        writeSummary(files);
        // The 3D viewer of the files above, staged with them (it reads them from the staging directory);
        // a failure is reported and leaves it out, the run's outcome stands.
        if (pathVerified)
            try
            {
                for (const std::string &note : apps::ViewerPage().write(staging))
                    log("viewer: " + note);
            }
            catch (const std::exception &e)
            {
                std::cerr << "formation-plan: " << o.out << "/view.html not written: " << e.what() << "\n";
                files.erase(std::find(files.begin(), files.end(), "view.html"));
                writeSummary(files);
            }
        out->commit();

        std::string line = (solved ? "wrote " : "not solved; wrote ") + o.out + "/{";
        for (std::size_t i = 0; i < files.size(); ++i)
            line += (i > 0 ? "," : "") + files[i];
        line += "}";
        if (pathVerified && smoothing && !trajectoryWritten)
            line += "; no trajectory file was written (no trajectory passed the verification)";
        log(line);
        return solved ? 0 : 1;
    }
}  // namespace

int main(int argc, char **argv)
{
    return apps::CommandLine::run("formation-plan",
                                  [&]
                                  {
                                      // Before the command line: MPI_Init may take its own arguments out.
                                      const auto exchange = apps::MpiSpacecraftExchange::join(argc, argv);
                                      if (exchange == nullptr)  // join() makes none for a single process
                                          return plan(argc, argv, exchange);
                                      try
                                      {
                                          return plan(argc, argv, exchange);
                                      }
                                      catch (const std::exception &e)
                                      {
                                          exchange->abortAll(
                                              std::string("formation-plan: ") + e.what(),
                                              dynamic_cast<const std::invalid_argument *>(&e) ? 2 : 1);
                                      }
                                  });
}
