#include "CommandLine.h"

#include "ompl_formation/common/ScenarioError.h"

#include <iostream>
#include <stdexcept>

namespace po = boost::program_options;

namespace ompl_formation::apps
{
    CommandLine::CommandLine(std::string program, std::string usage, std::string positionalName,
                             std::string &positional)
        : program_(std::move(program)),
          usage_(std::move(usage)),
          positionalName_(std::move(positionalName)),
          positional_(&positional)
    {
    }

    CommandLine::CommandLine(std::string program, std::string usage, std::string positionalName,
                             std::vector<std::string> &positionals, std::size_t minimum)
        : program_(std::move(program)),
          usage_(std::move(usage)),
          positionalName_(std::move(positionalName)),
          positionals_(&positionals),
          minimum_(minimum)
    {
    }

    int CommandLine::parse(int argc, char **argv, const po::options_description &visible,
                           po::variables_map &vm) const
    {
        po::options_description all;
        all.add(visible);
        po::positional_options_description positional;
        if (positionals_ != nullptr)
        {
            all.add_options()("positional-argument", po::value(positionals_));
            positional.add("positional-argument", -1);
        }
        else
        {
            all.add_options()("positional-argument", po::value(positional_));
            positional.add("positional-argument", 1);
        }
        try
        {
            po::store(po::command_line_parser(argc, argv).options(all).positional(positional).run(), vm);
            po::notify(vm);
        }
        catch (const po::error &e)
        {
            std::cerr << program_ << ": " << e.what() << "\n";
            return 2;
        }
        if (vm.count("help"))
        {
            std::cout << usage_ << "\n" << visible;
            return 0;
        }
        const bool missing = positionals_ != nullptr ? positionals_->size() < minimum_ : positional_->empty();
        if (missing)
        {
            std::cerr << program_ << ": missing " << positionalName_ << " (see --help)\n";
            return 2;
        }
        return -1;
    }

    int CommandLine::usageError(const std::string &message) const
    {
        std::cerr << program_ << ": " << message << " (see --help)\n";
        return 2;
    }

    int CommandLine::run(const std::string &program, const std::function<int()> &body)
    {
        try
        {
            return body();
        }
        catch (const ScenarioError &e)
        {
            std::cerr << program << ": " << e.what() << "\n";
            return 2;
        }
        catch (const std::invalid_argument &e)
        {
            std::cerr << program << ": " << e.what() << "\n";
            return 2;
        }
        catch (const po::error &e)
        {
            std::cerr << program << ": " << e.what() << "\n";
            return 2;
        }
        catch (const std::exception &e)
        {
            std::cerr << program << ": " << e.what() << "\n";
            return 1;
        }
    }
}  // namespace ompl_formation::apps
