// connector-benchmark: success rate, median iterations and median planning time of ConnectorRRT with
// each connector and of OMPL's stock RRTConnect, per scenario, over many seeds (seed Tables 3.1, 3.2).
// Not a test: it measures time. Writes a Markdown table (atomically) with the machine, the commit and
// the command line.
#include "ompl_formation/planners/ConnectorRRT.h"
#include "ompl_formation/planners/CountingStateSampler.h"
#include "ompl_formation/common/AtomicFile.h"
#include "ompl_formation/spaces/ProblemFile.h"

#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <boost/program_options.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

namespace ob = ompl::base;
namespace po = boost::program_options;
using namespace ompl_formation;

namespace
{
    struct Run
    {
        bool solved{false};
        double seconds{0.0}, verifySeconds{0.0};
        unsigned long iterations{0};
    };

    struct Cell
    {
        std::vector<Run> runs;
        bool gaveUp{false};
    };

    /** One planning run; "rrtconnect" is OMPL's stock planner, anything else a ConnectorRRT connector. */
    Run plan(const std::string &path, const std::string &planner, unsigned long seed, double timeLimit)
    {
        const ProblemFile file = ProblemFile::load(path);
        ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(seed));
        const auto setup = file.makeSetup();
        const auto samples = CountingStateSampler::install(setup->getStateSpace());
        std::shared_ptr<ConnectorRRT> ours;
        if (planner == "rrtconnect")
            setup->setPlanner(std::make_shared<ompl::geometric::RRTConnect>(setup->getSpaceInformation()));
        else
        {
            ours = std::make_shared<ConnectorRRT>(setup->getSpaceInformation());
            ours->setConnector(planner);
            ours->params().setParams(file.plannerDefaults(ours->params()));  // e.g. step 0.01, seed 3.3
            setup->setPlanner(ours);
        }
        setup->setup();
        Run run;
        const auto start = std::chrono::steady_clock::now();
        const bool exact = setup->solve(timeLimit) == ob::PlannerStatus::EXACT_SOLUTION;
        const auto solvedAt = std::chrono::steady_clock::now();
        // Every returned path is re-verified with the certified motion validator, timed apart.
        run.solved = exact && setup->verifyPath(setup->getSolutionPath()).valid;
        run.seconds = std::chrono::duration<double>(solvedAt - start).count();
        run.verifySeconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - solvedAt).count();
        run.iterations = ours ? ours->getIterations() : samples->load();
        return run;
    }

    double median(std::vector<double> v)
    {
        if (v.empty())
            return std::numeric_limits<double>::quiet_NaN();
        std::sort(v.begin(), v.end());
        const std::size_t n = v.size();
        return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
    }

    std::string shell(const std::string &command)
    {
        std::string out;
        if (FILE *pipe = popen(command.c_str(), "r"))
        {
            char buffer[256];
            while (fgets(buffer, sizeof buffer, pipe) != nullptr)
                out += buffer;
            pclose(pipe);
        }
        while (!out.empty() && (out.back() == '\n' || out.back() == ' '))
            out.pop_back();
        return out;
    }

    std::string format(double v, const char *fmt)
    {
        if (std::isnan(v))
            return "–";
        char buffer[64];
        std::snprintf(buffer, sizeof buffer, fmt, v);
        return buffer;
    }
}  // namespace

int main(int argc, char **argv)
{
    unsigned int runs = 20, giveUp = 2;
    double timeLimit = 60.0;
    std::string out, scenarioList, plannerList = "potential,random,direct,rrtconnect";
    po::options_description options("Options");
    options.add_options()("help,h", "print this help")("runs", po::value(&runs)->default_value(runs),
                                                       "seeds per scenario and planner (1..runs)")(
        "time-limit", po::value(&timeLimit)->default_value(timeLimit), "time limit per run, s")(
        "give-up-after", po::value(&giveUp)->default_value(giveUp),
        "stop a planner on a scenario after this many failures with no success (0 = never)")(
        "planners", po::value(&plannerList)->default_value(plannerList),
        "comma-separated: potential,random,direct,rrtconnect")(
        "scenarios", po::value(&scenarioList),
        "comma-separated scenario names (default: every file in scenarios/)")(
        "out", po::value(&out), "Markdown file to write (default: stdout only)");
    po::variables_map vm;
    try
    {
        po::store(po::parse_command_line(argc, argv, options), vm);
        po::notify(vm);
    }
    catch (const po::error &e)
    {
        std::cerr << "connector-benchmark: " << e.what() << "\n";
        return 2;
    }
    if (vm.count("help"))
    {
        std::cout << "Usage: connector-benchmark [options]\n" << options;
        return 0;
    }
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    const std::string root = FORMATION_SOURCE_DIR;
    // Read before the runs, so that the report names the code that ran.
    const std::string commit =
        shell("git -C " + root + " rev-parse --short HEAD") +
        (shell("git -C " + root + " status --porcelain --untracked-files=no").empty() ? "" : " (modified)");
    std::vector<std::string> scenarios, planners;
    const auto split = [](const std::string &s, std::vector<std::string> &to)
    {
        std::stringstream in(s);
        std::string item;
        while (std::getline(in, item, ','))
            if (!item.empty())
                to.push_back(item);
    };
    split(plannerList, planners);
    if (vm.count("scenarios"))
        split(scenarioList, scenarios);
    else
    {
        for (const auto &e : std::filesystem::directory_iterator(root + "/scenarios"))
            if (e.path().extension() == ".yaml")
                scenarios.push_back(e.path().stem().string());
        std::sort(scenarios.begin(), scenarios.end());
    }

    std::ostringstream table;
    table << "| scenario | planner | solved | median iterations | median planning time (s) | median "
             "re-verification "
             "(s) | speed-up over RRTConnect |\n"
          << "| --- | --- | --- | --- | --- | --- | --- |\n";
    for (const auto &name : scenarios)
    {
        const std::string path = root + "/scenarios/" + name + ".yaml";
        std::map<std::string, Cell> cells;
        for (const auto &planner : planners)
        {
            Cell &cell = cells[planner];
            unsigned int failures = 0;
            for (unsigned long seed = 1; seed <= runs; ++seed)
            {
                const Run r = plan(path, planner, seed, timeLimit);
                cell.runs.push_back(r);
                failures += r.solved ? 0 : 1;
                std::fprintf(stderr, "%-22s %-10s seed %2lu: %s %.4f s, %lu iterations\n", name.c_str(),
                             planner.c_str(), seed, r.solved ? "solved" : "FAILED", r.seconds, r.iterations);
                if (giveUp > 0 && failures >= giveUp && failures == cell.runs.size())
                {
                    cell.gaveUp = true;
                    break;
                }
            }
        }
        enum Measure
        {
            Iterations,
            Planning,
            Verification
        };
        const auto medians = [](const Cell &c, Measure what)
        {
            std::vector<double> v;
            for (const Run &r : c.runs)
                if (r.solved)
                    v.push_back(what == Planning       ? r.seconds
                                : what == Verification ? r.verifySeconds
                                                       : double(r.iterations));
            return median(v);
        };
        const double reference = cells.count("rrtconnect") ? medians(cells["rrtconnect"], Planning)
                                                           : std::numeric_limits<double>::quiet_NaN();
        for (const auto &planner : planners)
        {
            const Cell &c = cells[planner];
            const long solved =
                std::count_if(c.runs.begin(), c.runs.end(), [](const Run &r) { return r.solved; });
            table << "| " << name << " | " << (planner == "rrtconnect" ? "RRTConnect (OMPL)" : planner)
                  << " | " << solved << "/" << c.runs.size() << (c.gaveUp ? " (gave up)" : "") << " | "
                  << format(medians(c, Iterations), "%.0f") << " | " << format(medians(c, Planning), "%.4f")
                  << " | " << format(medians(c, Verification), "%.4f") << " | "
                  << (planner == "rrtconnect" ? "" : format(reference / medians(c, Planning), "%.0fx"))
                  << " |\n";
        }
    }
    std::ostringstream report;
    report << "Machine: " << shell("lscpu | sed -n 's/^Model name: *//p'") << ", " << shell("nproc")
           << " cores, one planning thread. Commit: " << commit << ". Command: `connector-benchmark";
    for (int i = 1; i < argc; ++i)
        report << " " << argv[i];
    report << "`. Time limit " << timeLimit << " s per run, seeds 1.." << runs
           << "; a planner that failed its first " << giveUp
           << " runs on a scenario was not run further there (\"gave up\"). The certified "
              "re-verification of the path is timed apart; medians over solved runs; speed-up = RRTConnect's "
              "median "
              "planning time over this planner's.\n\n"
           << table.str();
    std::cout << report.str();
    if (!out.empty())
    {
        AtomicFile file(out);
        file.stream() << report.str();
        file.commit();
    }
    return 0;
}
