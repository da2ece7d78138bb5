#ifndef OMPL_FORMATION_COMMON_SCENARIO_ERROR_
#define OMPL_FORMATION_COMMON_SCENARIO_ERROR_

#include <stdexcept>
#include <string>

namespace ompl_formation
{
    /** \brief A problem file that cannot be used. what() reads "FILE:LINE: field 'F': message", naming
        what was expected; apps print it and exit with code 2. */
    class ScenarioError : public std::runtime_error
    {
      public:
        /** \brief Error in \a file at 1-based \a line (0 if unknown) about \a field. */
        ScenarioError(const std::string &file, int line, const std::string &field,
                      const std::string &message);

        /** \brief File the error is about. */
        const std::string &file() const { return file_; }
        /** \brief 1-based line, 0 if unknown. */
        int line() const { return line_; }
        /** \brief Dotted path of the field, e.g. "spacecraft[1].start.position". */
        const std::string &field() const { return field_; }

      private:
        std::string file_;
        int line_;
        std::string field_;
    };
}  // namespace ompl_formation

#endif
