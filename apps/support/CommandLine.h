#ifndef OMPL_FORMATION_APPS_SUPPORT_COMMAND_LINE_
#define OMPL_FORMATION_APPS_SUPPORT_COMMAND_LINE_

#include <boost/program_options.hpp>

#include <functional>
#include <string>
#include <vector>

namespace ompl_formation::apps
{
    /** \brief The command-line conventions the project's programs share: Boost.Program_options with
        positional arguments (one problem or config file, or a list of them), `--help` printing the usage
        and the options, every parse error or missing argument reported as "PROGRAM: message" with exit
        code 2, and run(), the one mapping of a program's errors to its exit code. */
    class CommandLine
    {
      public:
        /** \brief For \a program (its name in messages) with \a usage (the first help lines, without the
            options) and one required positional argument called \a positionalName (e.g. "SCENARIO.yaml")
            stored into \a positional. */
        CommandLine(std::string program, std::string usage, std::string positionalName,
                    std::string &positional);

        /** \brief As above with any number, at least \a minimum, of positional arguments, stored in order
            into \a positionals. */
        CommandLine(std::string program, std::string usage, std::string positionalName,
                    std::vector<std::string> &positionals, std::size_t minimum = 1);

        /** \brief Parses \a argv against \a visible (the documented options) into \a vm. Returns -1 to go
            on, 0 after printing the help (`--help` must be among \a visible), or 2 after printing an
            error (a Boost.Program_options error or missing positional arguments). */
        int parse(int argc, char **argv, const boost::program_options::options_description &visible,
                  boost::program_options::variables_map &vm) const;

        /** \brief Prints "PROGRAM: \a message (see --help)" to stderr; returns 2, the exit code of bad input.
         */
        int usageError(const std::string &message) const;

        /** \brief Runs \a body, a program's run(), and returns its exit code; an exception that leaves it
            is printed as "PROGRAM: message" and mapped to an exit code: 2 (bad input) for a ScenarioError,
            a std::invalid_argument or a Boost.Program_options error, 1 for any other std::exception.
            Every program's main() is this call. */
        static int run(const std::string &program, const std::function<int()> &body);

      private:
        std::string program_, usage_, positionalName_;
        std::string *positional_{nullptr};
        std::vector<std::string> *positionals_{nullptr};
        std::size_t minimum_{1};
    };
}  // namespace ompl_formation::apps

#endif
