#ifndef OMPL_FORMATION_SMOOTHING_SRC_POSITIVE_SETTING_
#define OMPL_FORMATION_SMOOTHING_SRC_POSITIVE_SETTING_

#include <stdexcept>
#include <string>

namespace ompl_formation
{
    /** \brief \a value if it is positive (a setter's check). \throws std::invalid_argument naming
        \a owner and \a what otherwise, e.g. "SlpSmoother: the trust region must be positive". */
    inline double positiveSetting(double value, const char *owner, const char *what)
    {
        if (!(value > 0.0))
            throw std::invalid_argument(std::string(owner) + ": " + what + " must be positive");
        return value;
    }
}  // namespace ompl_formation

#endif
