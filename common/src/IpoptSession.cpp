#include "IpoptSession.h"

#include <cmath>
#include <cstdlib>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace ompl_formation
{
    IpoptSession::IpoptSession(std::string who) : app_(IpoptApplicationFactory()), who_(std::move(who))
    {
        app_->RethrowNonIpoptException(true);
        set("sb", std::string("yes"));  // no banner
    }

    void IpoptSession::initialize()
    {
        std::istringstream noOptionFile;  // never ./ipopt.opt
        if (app_->Initialize(noOptionFile) != Ipopt::Solve_Succeeded)
            throw std::runtime_error(who_ + ": Ipopt failed to initialize");
    }

    void IpoptSession::require(bool accepted, const std::string &name, const std::string &value) const
    {
        if (!accepted)
            throw std::invalid_argument(who_ + ": Ipopt rejects option " + name + " = " + value);
    }

    void IpoptSession::set(const std::string &name, const std::string &value)
    {
        require(options().SetStringValue(name, value), name, value);
    }

    void IpoptSession::set(const std::string &name, int value)
    {
        require(options().SetIntegerValue(name, value), name, std::to_string(value));
    }

    void IpoptSession::set(const std::string &name, double value)
    {
        std::ostringstream text;
        text << value;
        require(options().SetNumericValue(name, value), name, text.str());
    }

    void IpoptSession::setFromText(const std::string &name, const std::string &value)
    {
        char *end = nullptr;
        const long integer = std::strtol(value.c_str(), &end, 10);
        if (!value.empty() && *end == '\0')
        {
            // A whole number may name an integer or a numeric option.
            require(options().SetIntegerValue(name, static_cast<Ipopt::Index>(integer)) ||
                        options().SetNumericValue(name, static_cast<double>(integer)),
                    name, value);
            return;
        }
        const double number = std::strtod(value.c_str(), &end);
        if (!value.empty() && *end == '\0')
            require(options().SetNumericValue(name, number), name, value);
        else
            set(name, value);
    }

    double IpoptSession::bound(double b)
    {
        return std::isinf(b) ? std::copysign(2e19, b) : b;
    }

    std::string IpoptSession::statusName(Ipopt::ApplicationReturnStatus status)
    {
        switch (status)
        {
            case Ipopt::Solve_Succeeded:
                return "Solve_Succeeded";
            case Ipopt::Solved_To_Acceptable_Level:
                return "Solved_To_Acceptable_Level";
            case Ipopt::Infeasible_Problem_Detected:
                return "Infeasible_Problem_Detected";
            case Ipopt::Search_Direction_Becomes_Too_Small:
                return "Search_Direction_Becomes_Too_Small";
            case Ipopt::Diverging_Iterates:
                return "Diverging_Iterates";
            case Ipopt::User_Requested_Stop:
                return "User_Requested_Stop";
            case Ipopt::Feasible_Point_Found:
                return "Feasible_Point_Found";
            case Ipopt::Maximum_Iterations_Exceeded:
                return "Maximum_Iterations_Exceeded";
            case Ipopt::Restoration_Failed:
                return "Restoration_Failed";
            case Ipopt::Error_In_Step_Computation:
                return "Error_In_Step_Computation";
            case Ipopt::Maximum_CpuTime_Exceeded:
                return "Maximum_CpuTime_Exceeded";
            case Ipopt::Not_Enough_Degrees_Of_Freedom:
                return "Not_Enough_Degrees_Of_Freedom";
            case Ipopt::Invalid_Problem_Definition:
                return "Invalid_Problem_Definition";
            case Ipopt::Invalid_Option:
                return "Invalid_Option";
            case Ipopt::Invalid_Number_Detected:
                return "Invalid_Number_Detected";
            default:
                return "Ipopt_Error_" + std::to_string(static_cast<int>(status));
        }
    }

    std::string IpoptSession::statusName(Ipopt::SolverReturn status)
    {
        switch (status)
        {
            case Ipopt::SUCCESS:
                return statusName(Ipopt::Solve_Succeeded);
            case Ipopt::MAXITER_EXCEEDED:
                return statusName(Ipopt::Maximum_Iterations_Exceeded);
            case Ipopt::CPUTIME_EXCEEDED:
                return statusName(Ipopt::Maximum_CpuTime_Exceeded);
            case Ipopt::STOP_AT_TINY_STEP:
                return statusName(Ipopt::Search_Direction_Becomes_Too_Small);
            case Ipopt::STOP_AT_ACCEPTABLE_POINT:
                return statusName(Ipopt::Solved_To_Acceptable_Level);
            case Ipopt::LOCAL_INFEASIBILITY:
                return statusName(Ipopt::Infeasible_Problem_Detected);
            case Ipopt::USER_REQUESTED_STOP:
                return statusName(Ipopt::User_Requested_Stop);
            case Ipopt::DIVERGING_ITERATES:
                return statusName(Ipopt::Diverging_Iterates);
            case Ipopt::RESTORATION_FAILURE:
                return statusName(Ipopt::Restoration_Failed);
            case Ipopt::ERROR_IN_STEP_COMPUTATION:
                return statusName(Ipopt::Error_In_Step_Computation);
            case Ipopt::INVALID_NUMBER_DETECTED:
                return statusName(Ipopt::Invalid_Number_Detected);
            default:
                return "Internal_Error";
        }
    }
}  // namespace ompl_formation
