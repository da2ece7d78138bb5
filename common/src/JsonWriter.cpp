#include "ompl_formation/common/JsonWriter.h"

#include "Utf8.h"

#include <cassert>
#include <charconv>
#include <cmath>
#include <cstdio>

namespace ompl_formation
{
    JsonWriter::JsonWriter(std::ostream &out) : out_(out) {}

    std::string JsonWriter::number(double v)
    {
        if (!std::isfinite(v))
            return "null";
        // std::to_chars without a format is the shortest text that reads back exactly (C++17,
        // [charconv.to.chars]); a third of a large run's CPU went into printf and strtod before.
        char buffer[32];
        const auto [end, error] = std::to_chars(buffer, buffer + sizeof buffer, v);
        assert(error == std::errc());
        return std::string(buffer, end);
    }

    std::string JsonWriter::quoted(const std::string &s)
    {
        std::string q = "\"";
        for (std::size_t pos = 0; pos < s.size();)
        {
            const std::size_t length = Utf8::sequenceLength(s, pos);
            if (length == 0)
            {
                // Not UTF-8 (a file name, a name from a file read elsewhere): the replacement
                // character keeps the document valid JSON (RFC 8259, section 8.1).
                q += "\\ufffd";
                ++pos;
                continue;
            }
            const char c = s[pos];
            if (length > 1)
                q.append(s, pos, length);
            else if (c == '"')
                q += "\\\"";
            else if (c == '\\')
                q += "\\\\";
            else if (c == '\n')
                q += "\\n";
            else if (c == '\t')
                q += "\\t";
            else if (static_cast<unsigned char>(c) < 0x20)
            {
                char buffer[8];
                std::snprintf(buffer, sizeof buffer, "\\u%04x", static_cast<unsigned>(c));
                q += buffer;
            }
            else
                q += c;
            pos += length;
        }
        return q + "\"";
    }

    void JsonWriter::prefix(const std::string &key)
    {
        if (!first_.empty())
        {
            if (!first_.back())
                out_ << ",";
            first_.back() = false;
            out_ << "\n" << std::string(2 * first_.size(), ' ');
        }
        if (!key.empty())
            out_ << quoted(key) << ": ";
    }

    JsonWriter &JsonWriter::beginObject(const std::string &key)
    {
        prefix(key);
        out_ << "{";
        first_.push_back(true);
        return *this;
    }

    JsonWriter &JsonWriter::endObject()
    {
        return close('}');
    }

    JsonWriter &JsonWriter::close(char bracket)
    {
        assert(!first_.empty());
        const bool empty = first_.back();
        first_.pop_back();
        if (!empty)
            out_ << "\n" << std::string(2 * first_.size(), ' ');
        out_ << bracket;
        if (first_.empty())
            out_ << "\n";
        return *this;
    }

    JsonWriter &JsonWriter::beginArray(const std::string &key)
    {
        prefix(key);
        out_ << "[";
        first_.push_back(true);
        return *this;
    }

    JsonWriter &JsonWriter::endArray()
    {
        return close(']');
    }

    JsonWriter &JsonWriter::field(const std::string &key, const std::string &v)
    {
        prefix(key);
        out_ << quoted(v);
        return *this;
    }

    JsonWriter &JsonWriter::field(const std::string &key, const char *v)
    {
        return field(key, std::string(v));
    }

    JsonWriter &JsonWriter::field(const std::string &key, double v)
    {
        prefix(key);
        out_ << number(v);
        return *this;
    }

    JsonWriter &JsonWriter::field(const std::string &key, long long v)
    {
        prefix(key);
        out_ << v;
        return *this;
    }

    JsonWriter &JsonWriter::field(const std::string &key, bool v)
    {
        prefix(key);
        out_ << (v ? "true" : "false");
        return *this;
    }

    JsonWriter &JsonWriter::field(const std::string &key, const std::optional<double> &v)
    {
        return v ? field(key, *v) : null(key);
    }

    JsonWriter &JsonWriter::field(const std::string &key, const Eigen::Ref<const Eigen::VectorXd> &values)
    {
        prefix(key);
        out_ << "[";
        for (Eigen::Index i = 0; i < values.size(); ++i)
            out_ << (i ? ", " : "") << number(values[i]);
        out_ << "]";
        return *this;
    }

    JsonWriter &JsonWriter::field(const std::string &key, const std::vector<std::string> &values)
    {
        prefix(key);
        out_ << "[";
        for (std::size_t i = 0; i < values.size(); ++i)
            out_ << (i ? ", " : "") << quoted(values[i]);
        out_ << "]";
        return *this;
    }

    JsonWriter &JsonWriter::null(const std::string &key)
    {
        prefix(key);
        out_ << "null";
        return *this;
    }

    JsonWriter &JsonWriter::value(double v)
    {
        prefix("");
        out_ << number(v);
        return *this;
    }

    JsonWriter &JsonWriter::value(const std::string &v)
    {
        prefix("");
        out_ << quoted(v);
        return *this;
    }
}  // namespace ompl_formation
