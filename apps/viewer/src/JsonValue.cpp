#include "viewer/JsonValue.h"

#include <algorithm>
#include <optional>
#include <stdexcept>

namespace ompl_formation::apps
{
    /** Recursive descent over the text (RFC 8259), checking the grammar; scalars are kept as slices. */
    class JsonValue::Parser
    {
      public:
        /** \a pack: keep arrays of scalars as their text (packed JsonValue). */
        Parser(std::string_view text, const std::string &what, bool pack = true)
            : text_(text), what_(what), pack_(pack)
        {
        }

        JsonValue document()
        {
            JsonValue v = value(0);
            space();
            if (at_ != text_.size())
                fail("text after the value");
            return v;
        }

      private:
        [[noreturn]] void fail(const std::string &why) const
        {
            throw std::runtime_error(what_ + ": invalid JSON at byte " + std::to_string(at_) + ": " + why);
        }

        void space()
        {
            while (at_ < text_.size() &&
                   (text_[at_] == ' ' || text_[at_] == '\n' || text_[at_] == '\r' || text_[at_] == '\t'))
                ++at_;
        }

        char peek()
        {
            space();
            if (at_ >= text_.size())
                fail("unexpected end");
            return text_[at_];
        }

        void expect(char c)
        {
            if (peek() != c)
                fail(std::string("expected '") + c + "'");
            ++at_;
        }

        std::string_view stringText()
        {
            const std::size_t start = at_;
            expect('"');
            while (at_ < text_.size() && text_[at_] != '"')
            {
                if (static_cast<unsigned char>(text_[at_]) < 0x20)
                    fail("control character in a string");
                at_ += text_[at_] == '\\' ? 2 : 1;
            }
            if (at_ >= text_.size())
                fail("unterminated string");
            ++at_;
            return text_.substr(start, at_ - start);
        }

        /** A number, boolean or null at the cursor, stepped over; nullopt (cursor kept) if there is none. */
        std::optional<Type> scalar()
        {
            for (const std::string_view word : {"null", "true", "false"})
                if (text_.substr(at_, word.size()) == word)
                {
                    at_ += word.size();
                    return word == "null" ? Type::Null : Type::Boolean;
                }
            const std::size_t start = at_;
            while (at_ < text_.size() &&
                   std::string_view("+-0123456789.eE").find(text_[at_]) != std::string_view::npos)
                ++at_;
            return at_ > start ? std::optional<Type>(Type::Number) : std::nullopt;
        }

        /** The text of a non-empty array of scalars at the cursor, stepped over; nullopt (cursor kept)
            for any other value, which the general rule then parses (and reports, if it is wrong). */
        std::optional<std::string_view> scalarArray()
        {
            const std::size_t start = at_;
            for (++at_;;)
            {
                space();
                if (!scalar())
                    break;
                space();
                if (at_ < text_.size() && text_[at_] == ',')
                {
                    ++at_;
                    continue;
                }
                if (at_ < text_.size() && text_[at_] == ']')
                {
                    ++at_;
                    return text_.substr(start, at_ - start);
                }
                break;
            }
            at_ = start;
            return std::nullopt;
        }

        JsonValue value(int depth)
        {
            if (depth > 256)
                fail("nested too deeply");
            JsonValue v;
            const char c = peek();
            const std::size_t start = at_;
            if (c == '[' && pack_)
                if (const std::optional<std::string_view> text = scalarArray())
                {
                    v.type_ = Type::Array;
                    v.packed_ = true;
                    v.text_ = *text;
                    return v;
                }
            if (c == '{' || c == '[')
            {
                const bool object = c == '{';
                v.type_ = object ? Type::Object : Type::Array;
                ++at_;
                if (peek() == (object ? '}' : ']'))
                {
                    ++at_;
                    return v;
                }
                while (true)
                {
                    if (object)
                    {
                        peek();
                        const std::string_view key = stringText();
                        expect(':');
                        v.members_.emplace_back(key, value(depth + 1));
                    }
                    else
                        v.elements_.push_back(value(depth + 1));
                    const char next = peek();
                    if (next != ',' && next != (object ? '}' : ']'))
                        fail("expected ',' or a closing bracket");
                    ++at_;
                    if (next != ',')
                        return v;
                }
            }
            if (c == '"')
            {
                v.type_ = Type::String;
                v.text_ = stringText();
                return v;
            }
            const std::optional<Type> type = scalar();
            if (!type)
                fail("expected a value");
            v.type_ = *type;
            v.text_ = text_.substr(start, at_ - start);
            return v;
        }

        std::string_view text_;
        const std::string &what_;
        bool pack_;
        std::size_t at_{0};
    };

    JsonValue JsonValue::parse(std::string_view text, const std::string &what)
    {
        return Parser(text, what).document();
    }

    std::vector<JsonValue> &JsonValue::elements()
    {
        if (packed_)
        {
            // The text was checked when it was packed.
            elements_ = Parser(text_, "a packed array", false).document().elements_;
            packed_ = false;
            text_ = {};
        }
        return elements_;
    }

    const JsonValue *JsonValue::find(std::string_view key) const
    {
        for (const auto &[k, v] : members_)
            if (k.size() == key.size() + 2 && k.substr(1, key.size()) == key)
                return &v;
        return nullptr;
    }

    void JsonValue::erase(std::string_view key)
    {
        members_.erase(std::remove_if(members_.begin(), members_.end(),
                                      [key](const auto &m) {
                                          return m.first.size() == key.size() + 2 &&
                                                 m.first.substr(1, key.size()) == key;
                                      }),
                       members_.end());
    }

    std::string JsonValue::string() const
    {
        return type_ == Type::String ? std::string(text_.substr(1, text_.size() - 2)) : std::string();
    }

    void JsonValue::write(std::string &out) const
    {
        switch (type_)
        {
            case Type::Array:
                if (packed_)
                {
                    // Only numbers and literals inside: every blank is between tokens.
                    for (const char c : text_)
                        if (c != ' ' && c != '\n' && c != '\r' && c != '\t')
                            out += c;
                    break;
                }
                out += '[';
                for (std::size_t k = 0; k < elements_.size(); ++k)
                {
                    if (k > 0)
                        out += ',';
                    elements_[k].write(out);
                }
                out += ']';
                break;
            case Type::Object:
                out += '{';
                for (std::size_t k = 0; k < members_.size(); ++k)
                {
                    if (k > 0)
                        out += ',';
                    out += members_[k].first;
                    out += ':';
                    members_[k].second.write(out);
                }
                out += '}';
                break;
            default:
                out += text_;
        }
    }
}  // namespace ompl_formation::apps
