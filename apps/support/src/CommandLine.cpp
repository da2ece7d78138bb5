#include "CommandLine.h"

#include <iostream>

namespace po = boost::program_options;

namespace ompl_formation::apps
{
    CommandLine::CommandLine(std::string program, std::string usage, std::string positionalName,
                             std::string &positional)
        : program_(std::move(program)),
          usage_(std::move(usage)),
          positionalName_(std::move(positionalName)),
          positional_(positional)
    {
    }

    int CommandLine::parse(int argc, char **argv, const po::options_description &visible,
                           po::variables_map &vm) const
    {
        po::options_description all;
        all.add(visible).add_options()("positional-argument", po::value(&positional_));
        po::positional_options_description positional;
        positional.add("positional-argument", 1);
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
        if (positional_.empty())
        {
            std::cerr << program_ << ": missing " << positionalName_ << " (see --help)\n";
            return 2;
        }
        return -1;
    }
}  // namespace ompl_formation::apps
