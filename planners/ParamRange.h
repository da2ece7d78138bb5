#ifndef OMPL_FORMATION_PLANNERS_PARAM_RANGE_
#define OMPL_FORMATION_PLANNERS_PARAM_RANGE_

#include <string>
#include <vector>

namespace ompl_formation
{
    /** \brief The values an OMPL planner parameter accepts, read from its range suggestion
        (ompl::base::GenericParam::getRangeSuggestion()): "LO:STEP:HI" or "LO:HI" is a closed interval
        of reals, or of integers when no bound is written with a '.' or an exponent; "A,B,C" is a list
        of choices ("0,1" also takes "true" and "false"); anything else (or nothing) is not checked.

        PlannerRegistry checks every value against it before the planner's ParamSet converts it, so
        that `range = -1`, `trials = 1e3` or `range = abc` are refused with the parameter's name
        instead of being wrapped, truncated or reported as OMPL's "Failed converting string". */
    class ParamRange
    {
      public:
        /** \brief The range of \a suggestion (see the class). */
        explicit ParamRange(const std::string &suggestion);

        /** \brief "" if \a value is accepted, otherwise what was expected, e.g. "expected a number in
            [0, 10000], got '-1'". */
        std::string check(const std::string &value) const;

        /** \brief Whether the suggestion is an interval (LO:STEP:HI or LO:HI). */
        bool isInterval() const { return kind_ == Kind::interval; }
        /** \brief Whether the suggestion is a list of choices. */
        bool isChoice() const { return kind_ == Kind::choice; }
        /** \brief Whether the interval holds only integers. */
        bool isIntegral() const { return integral_; }
        /** \brief Lower bound of the interval. */
        double lower() const { return lower_; }
        /** \brief Upper bound of the interval. */
        double upper() const { return upper_; }
        /** \brief The choices of a list. */
        const std::vector<std::string> &choices() const { return choices_; }

        /** \brief Parses the whole of \a text as a finite real; false if it is not one. */
        static bool parseReal(const std::string &text, double &value);
        /** \brief Parses the whole of \a text as a decimal integer (optional sign, digits only); false
            if it is not one or does not fit a long long. */
        static bool parseInteger(const std::string &text, long long &value);

      private:
        enum class Kind
        {
            unchecked,
            interval,
            choice
        };
        Kind kind_{Kind::unchecked};
        bool integral_{false};
        double lower_{0.0}, upper_{0.0};
        std::vector<std::string> choices_;
    };
}  // namespace ompl_formation

#endif
