#ifndef OMPL_FORMATION_APPS_SUPPORT_COMMAND_LINE_
#define OMPL_FORMATION_APPS_SUPPORT_COMMAND_LINE_

#include <boost/program_options.hpp>

#include <string>

namespace ompl_formation::apps
{
    /** \brief The command-line conventions the project's programs share: Boost.Program_options with
        one positional argument (the problem or config file), `--help` printing the usage and the
        options, and every parse error or missing file reported as "PROGRAM: message" with exit code 2. */
    class CommandLine
    {
      public:
        /** \brief For \a program (its name in messages) with \a usage (the first help lines, without the
            options) and a required positional argument called \a positionalName (e.g. "SCENARIO.yaml")
            stored into \a positional. */
        CommandLine(std::string program, std::string usage, std::string positionalName,
                    std::string &positional);

        /** \brief Parses \a argv against \a visible (the documented options) into \a vm. Returns -1 to go
            on, 0 after printing the help (`--help` must be among \a visible), or 2 after printing an
            error (a Boost.Program_options error or a missing positional argument). */
        int parse(int argc, char **argv, const boost::program_options::options_description &visible,
                  boost::program_options::variables_map &vm) const;

      private:
        std::string program_, usage_, positionalName_;
        std::string &positional_;
    };
}  // namespace ompl_formation::apps

#endif
