#include "ompl_formation/planners/ParamRange.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace ompl_formation
{
    namespace
    {
        std::vector<std::string> split(const std::string &text, char separator)
        {
            std::vector<std::string> parts;
            std::string part;
            std::istringstream in(text);
            while (std::getline(in, part, separator))
                parts.push_back(part);
            if (!text.empty() && text.back() == separator)
                parts.emplace_back();
            return parts;
        }

        std::string number(double v)
        {
            std::ostringstream s;
            s.precision(15);
            s << v;
            return s.str();
        }
    }  // namespace

    bool ParamRange::parseReal(const std::string &text, double &value)
    {
        if (text.empty() || std::isspace(static_cast<unsigned char>(text.front())) != 0)
            return false;
        char *end = nullptr;
        errno = 0;
        const double v = std::strtod(text.c_str(), &end);
        if (end != text.c_str() + text.size() || errno == ERANGE || !std::isfinite(v))
            return false;
        value = v;
        return true;
    }

    bool ParamRange::parseInteger(const std::string &text, long long &value)
    {
        const std::size_t first = !text.empty() && (text[0] == '-' || text[0] == '+') ? 1 : 0;
        if (text.size() == first || text.find_first_not_of("0123456789", first) != std::string::npos)
            return false;
        errno = 0;
        const long long v = std::strtoll(text.c_str(), nullptr, 10);
        if (errno == ERANGE)
            return false;
        value = v;
        return true;
    }

    ParamRange::ParamRange(const std::string &suggestion)
    {
        if (suggestion.find(':') != std::string::npos)
        {
            const auto parts = split(suggestion, ':');
            if (parts.size() != 2 && parts.size() != 3)
                return;
            if (!parseReal(parts.front(), lower_) || !parseReal(parts.back(), upper_) || lower_ > upper_)
                return;
            integral_ = true;
            for (const auto &p : parts)
                integral_ = integral_ && p.find_first_of(".eE") == std::string::npos;
            kind_ = Kind::interval;
        }
        else if (suggestion.find(',') != std::string::npos)
        {
            choices_ = split(suggestion, ',');
            kind_ = Kind::choice;
        }
    }

    std::string ParamRange::check(const std::string &value) const
    {
        const std::string got = ", got '" + value + "'";
        if (kind_ == Kind::interval)
        {
            const std::string interval = "[" + number(lower_) + ", " + number(upper_) + "]";
            double v = 0.0;
            if (integral_)
            {
                long long i = 0;
                if (!parseInteger(value, i))
                    return "expected an integer in " + interval + got;
                v = static_cast<double>(i);
            }
            else if (!parseReal(value, v))
                return "expected a number in " + interval + got;
            if (v < lower_ || v > upper_)
                return std::string("expected ") + (integral_ ? "an integer" : "a number") + " in " +
                       interval + got;
        }
        else if (kind_ == Kind::choice)
        {
            std::string all;
            for (const auto &c : choices_)
            {
                if (value == c)
                    return "";
                all += (all.empty() ? "" : ", ") + c;
            }
            if (choices_ == std::vector<std::string>{"0", "1"} && (value == "true" || value == "false"))
                return "";
            return "expected one of " + all + got;
        }
        return "";
    }
}  // namespace ompl_formation
