#include "benchmark/BenchmarkConfig.h"

#include "ompl_formation/common/InputFile.h"
#include "ompl_formation/common/ScenarioError.h"
#include "ompl_formation/planners/PlannerRegistry.h"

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
                const std::string text = trim(raw);
                if (text.empty() || text[0] == '#' || text[0] == ';')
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
                if (!seen_.emplace(section_ + "." + key, number).second)
                    fail(section_ + "." + key,
                         "given twice (first on line " + std::to_string(seen_[section_ + "." + key]) + ")");
                if (section_ == "problem")
                    problem(key, value);
                else if (section_ == "benchmark")
                    benchmark(key, value);
                else
                    planner(key, value);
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

            void problem(const std::string &key, const std::string &value)
            {
                if (key == "scenario")
                {
                    if (value.empty())
                        fail("problem.scenario", "expected a file name");
                    fs::path p(value);
                    if (p.is_relative())
                        p = fs::path(origin_).parent_path() / p;
                    config_.scenario = p.lexically_normal().string();
                }
                else if (key == "name")
                    config_.name = value;
                else
                    fail("problem." + key, "unknown key; expected scenario or name");
            }

            double positive(const std::string &field, const std::string &value) const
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
                if (used == 0 || used != value.size() || !(v > 0.0))
                    fail(field, "expected a positive number, got '" + value + "'");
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
                    config_.timeLimit = positive(field, value);
                else if (key == "mem_limit")
                    config_.memLimit = positive(field, value);
                else if (key == "run_count")
                {
                    const unsigned long n = integer(field, value, 1);
                    if (n > std::numeric_limits<unsigned int>::max())
                        fail(field, "too many runs");
                    config_.runCount = static_cast<unsigned int>(n);
                }
                else if (key == "output")
                    config_.output = value;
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

            void planner(const std::string &key, const std::string &value)
            {
                const auto dot = key.find('.');
                if (dot == std::string::npos)
                {
                    const std::string type = value.empty() ? key : value;
                    if (!PlannerRegistry::standard().has(type))
                    {
                        std::string names;
                        for (const auto &n : PlannerRegistry::standard().names())
                            names += (names.empty() ? "" : ", ") + n;
                        fail("planner." + key, "unknown planner '" + type + "'; expected one of: " + names);
                    }
                    config_.planners.push_back(PlannerInstance{key, type, line_, {}, {}});
                    return;
                }
                const std::string instance = key.substr(0, dot), param = key.substr(dot + 1);
                for (auto &p : config_.planners)
                    if (p.name == instance)
                    {
                        if (param.empty())
                            fail("planner." + key, "expected INSTANCE.PARAM");
                        p.params[param] = value;
                        p.paramLines[param] = line_;
                        return;
                    }
                fail("planner." + key, "parameter of undeclared planner instance '" + instance +
                                           "'; declare it first with a line '" + instance + "='");
            }

            const std::string &origin_;
            BenchmarkConfig &config_;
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
        if (config.output.empty())
            config.output = config.name + ".log";
        return config;
    }
}  // namespace ompl_formation::apps
