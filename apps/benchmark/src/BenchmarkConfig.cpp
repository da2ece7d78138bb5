#include "benchmark/BenchmarkConfig.h"

#include "ompl_formation/common/InputFile.h"
#include "ompl_formation/common/ScenarioError.h"
#include "ompl_formation/planners/PlannerRegistry.h"

#include <cmath>
#include <filesystem>
#include <functional>
#include <limits>
#include <sstream>

namespace fs = std::filesystem;

namespace ompl_formation::apps
{
    namespace
    {
        std::string trim(const std::string &s)
        {
            const auto b = s.find_first_not_of(" \t\r");
            if (b == std::string::npos)
                return "";
            return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
        }

        /** Reads one [problem] / [benchmark] / [planner] file line by line, keeping line numbers for
            every error (Boost's ini parser loses them for semantic errors). */
        class Parser
        {
          public:
            Parser(const std::string &origin, BenchmarkConfig &config) : origin_(origin), config_(config) {}

            void line(int number, const std::string &raw)
            {
                line_ = number;
                // As in OMPL.app (Boost's config file parser): '#' starts a comment anywhere.
                std::string text = trim(raw.substr(0, raw.find('#')));
                if (text.empty() || text[0] == ';')
                    return;
                if (text.front() == '[')
                {
                    if (text.back() != ']')
                        fail("", "expected '[section]', got '" + text + "'");
                    section_ = trim(text.substr(1, text.size() - 2));
                    if (section_ != "problem" && section_ != "benchmark" && section_ != "planner")
                        fail("", "unknown section '[" + section_ +
                                     "]'; expected [problem], [benchmark] or [planner]");
                    return;
                }
                const auto eq = text.find('=');
                if (eq == std::string::npos || eq == 0)
                    fail("", "expected 'key = value' or '[section]', got '" + text + "'");
                const std::string key = trim(text.substr(0, eq)), value = trim(text.substr(eq + 1));
                if (section_.empty())
                    fail(key, "key outside a section; put it under [problem], [benchmark] or [planner]");
                if (section_ == "planner")
                    return planner(key, value);
                // [planner] may repeat keys (instances); the other sections may not.
                if (!seen_.emplace(section_ + "." + key, number).second)
                    fail(section_ + "." + key,
                         "given twice (first on line " + std::to_string(seen_[section_ + "." + key]) + ")");
                if (section_ == "problem")
                    problem(key, value);
                else
                    benchmark(key, value);
            }

            void finish()
            {
                line_ = 0;
                if (config_.scenario.empty())
                    fail("problem.scenario", "missing: the scenario file to benchmark on");
                if (config_.planners.empty())
                    fail("planner", "no planner: add e.g. 'connectorrrt=' under [planner]");
            }

          private:
            [[noreturn]] void fail(const std::string &field, const std::string &message) const
            {
                throw ScenarioError(origin_, line_, field, message);
            }

            /** The problem settings OMPL.app lets [problem] give and [planner] change per instance. */
            bool setting(const std::string &field, const std::string &key, const std::string &value,
                         PlannerInstance &target) const
            {
                if (key == "sampler")
                {
                    if (value != "uniform" && value != "gaussian" && value != "obstacle_based" &&
                        value != "max_clearance")
                        fail(field, "expected uniform, gaussian, obstacle_based or max_clearance, got '" +
                                        value + "'");
                    target.sampler = value;
                }
                else if (key == "objective")
                {
                    if (value != "length" && value != "max_min_clearance")
                        fail(field,
                             "expected length or max_min_clearance (mechanical_work needs a robot's "
                             "joints, which a formation has not), got '" +
                                 value + "'");
                    target.objective = value;
                }
                else if (key == "objective.threshold")
                    target.threshold = finite(field, value);
                else
                    return false;
                return true;
            }

            void problem(const std::string &key, const std::string &value)
            {
                if (key == "scenario")
                {
                    if (value.empty())
                        fail("problem.scenario", "expected a file name");
                    config_.scenario = resolved(value);
                }
                else if (key == "name")
                {
                    if (value.empty())
                        fail("problem.name", "expected a name");
                    config_.name = value;
                }
                else if (!setting("problem." + key, key, value, defaults_))
                    fail("problem." + key,
                         "unknown key; expected scenario, name, objective, objective.threshold or "
                         "sampler (the scenario file defines robot, world, start and goal)");
            }

            std::string resolved(const std::string &value) const
            {
                fs::path p(value);
                if (p.is_relative())
                    p = fs::path(origin_).parent_path() / p;
                return p.lexically_normal().string();
            }

            /** \a value as a finite number; \a expected says what else is asked of it, for the message. */
            double finite(const std::string &field, const std::string &value,
                          const std::string &expected = "a finite number") const
            {
                std::size_t used = 0;
                double v = 0.0;
                try
                {
                    v = std::stod(value, &used);
                }
                catch (const std::exception &)
                {
                    used = 0;
                }
                if (used == 0 || used != value.size() || !std::isfinite(v))
                    fail(field, "expected " + expected + ", got '" + value + "'");
                return v;
            }

            double positive(const std::string &field, const std::string &value, double max) const
            {
                std::ostringstream expected;
                expected << "a finite positive number";
                if (max < std::numeric_limits<double>::max())
                    expected << " of at most " << max;
                const double v = finite(field, value, expected.str());
                if (!(v > 0.0) || v > max)
                    fail(field, "expected " + expected.str() + ", got '" + value + "'");
                return v;
            }

            unsigned long integer(const std::string &field, const std::string &value, unsigned long min) const
            {
                std::size_t used = 0;
                unsigned long v = 0;
                try
                {
                    if (!value.empty() && value[0] != '-')
                        v = std::stoul(value, &used);
                }
                catch (const std::exception &)
                {
                    used = 0;
                }
                if (used == 0 || used != value.size() || v < min)
                    fail(field, "expected an integer >= " + std::to_string(min) + ", got '" + value + "'");
                return v;
            }

            void benchmark(const std::string &key, const std::string &value)
            {
                const std::string field = "benchmark." + key;
                if (key == "time_limit")
                    config_.timeLimit = positive(field, value, BenchmarkConfig::maxTimeLimit);
                else if (key == "mem_limit")
                    config_.memLimit = positive(field, value, std::numeric_limits<double>::max());
                else if (key == "run_count")
                {
                    const unsigned long n = integer(field, value, 1);
                    if (n > std::numeric_limits<unsigned int>::max())
                        fail(field, "too many runs");
                    config_.runCount = static_cast<unsigned int>(n);
                }
                else if (key == "output")
                {
                    if (value.empty())
                        fail(field, "expected a directory");
                    if (fs::path(value).extension() == ".log")
                        fail(field,
                             "expected a directory, as in OMPL.app (the log is DIRECTORY/<name>.log; "
                             "[problem] name sets <name>), got '" +
                                 value + "'");
                    config_.outputDirectory = resolved(value);
                    config_.outputLine = line_;
                }
                else if (key == "save_paths")
                {
                    if (value != "none" && value != "all" && value != "shortest")
                        fail(field, "expected none, all or shortest, got '" + value + "'");
                    config_.savePaths = value;
                }
                else if (key == "seed")
                    config_.seed = integer(field, value, 1);
                else
                    fail(
                        field,
                        "unknown key; expected time_limit, mem_limit, run_count, output, save_paths or seed");
            }

            /** The last instance declared under \a key, or null. */
            PlannerInstance *last(const std::string &key)
            {
                for (auto it = config_.planners.rbegin(); it != config_.planners.rend(); ++it)
                    if (it->name == key)
                        return &*it;
                return nullptr;
            }

            void planner(const std::string &key, const std::string &value)
            {
                const std::string field = "planner." + key;
                const auto dot = key.find('.');
                if (dot == std::string::npos)
                {
                    const auto &registry = PlannerRegistry::standard();
                    const std::string type = value.empty() ? key : value;
                    if (!registry.has(type))
                    {
                        std::string names;
                        for (const auto &n : registry.names())
                            names += (names.empty() ? "" : ", ") + n;
                        fail(field, "unknown planner '" + type + "'; expected one of (any case): " + names);
                    }
                    PlannerInstance instance = defaults_;
                    instance.name = key;
                    instance.type = registry.resolve(type);
                    instance.line = line_;
                    const PlannerInstance *before = last(key);
                    instance.copy = before == nullptr ? 1 : before->copy + 1;
                    config_.planners.push_back(std::move(instance));
                    return;
                }
                const std::string head = key.substr(0, dot), param = key.substr(dot + 1);
                if (param.empty())
                    fail(field, "expected INSTANCE.PARAM");
                if (head == "problem")
                {
                    // OMPL.app: problem settings between instances apply to the instance declared last.
                    if (config_.planners.empty())
                        fail(field,
                             "problem setting before any planner; put it under [problem] to apply it to "
                             "all");
                    if (!setting(field, param, value, config_.planners.back()))
                        fail(field,
                             "unknown problem setting; expected objective, objective.threshold or sampler");
                    return;
                }
                PlannerInstance *p = last(head);
                if (p == nullptr)
                    fail(field, "parameter of undeclared planner instance '" + head +
                                    "'; declare it first with a line '" + head + "='");
                if (const auto it = p->paramLines.find(param); it != p->paramLines.end())
                    fail(field,
                         "given twice for this instance (first on line " + std::to_string(it->second) + ")");
                p->paramLines[param] = line_;
                if (param == "name")
                {
                    if (value.empty())
                        fail(field, "expected the planner's name in the log");
                    p->logName = value;
                }
                else
                    p->params[param] = value;
            }

            const std::string &origin_;
            BenchmarkConfig &config_;
            PlannerInstance defaults_;
            std::string section_;
            std::map<std::string, int> seen_;
            int line_{0};
        };
    }  // namespace

    BenchmarkConfig BenchmarkConfig::load(const std::string &path)
    {
        return parse(InputFile::read(path), path);
    }

    BenchmarkConfig BenchmarkConfig::parse(const std::string &text, const std::string &origin)
    {
        BenchmarkConfig config;
        config.file = origin;
        config.name = fs::path(origin).stem().string();
        Parser parser(origin, config);
        std::istringstream in(text);
        std::string raw;
        for (int number = 1; std::getline(in, raw); ++number)
            parser.line(number, raw);
        parser.finish();
        if (config.outputDirectory.empty())
            config.outputDirectory = fs::path(origin).parent_path().lexically_normal().string();
        config.output =
            (fs::path(config.outputDirectory) / (config.name + ".log")).lexically_normal().string();
        return config;
    }
}  // namespace ompl_formation::apps
