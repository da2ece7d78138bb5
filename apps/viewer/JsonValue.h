#ifndef OMPL_FORMATION_APPS_VIEWER_JSON_VALUE_
#define OMPL_FORMATION_APPS_VIEWER_JSON_VALUE_

#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace ompl_formation::apps
{
    /** \brief A parsed JSON document, for ViewerPage to read result files and write the parts the page
        needs. Scalars keep their source text (numbers are written back exactly as read), and so do arrays of
        scalars, so the parsed text must outlive the value. Objects keep their members' order. */
    class JsonValue
    {
      public:
        /** \brief What a value is. */
        enum class Type
        {
            Null,
            Boolean,
            Number,
            String,
            Array,
            Object
        };

        /** \brief Parses \a text, all of it. \throws std::runtime_error naming \a what (e.g. the file) and
           the byte offset of the first error. */
        static JsonValue parse(std::string_view text, const std::string &what);

        /** \brief The type. */
        Type type() const { return type_; }

        /** \brief The member \a key of an object, or nullptr (also if this is not an object). */
        const JsonValue *find(std::string_view key) const;
        /** \brief See find(). */
        JsonValue *find(std::string_view key)
        {
            return const_cast<JsonValue *>(static_cast<const JsonValue *>(this)->find(key));
        }

        /** \brief Removes the member \a key of an object, if there is one. */
        void erase(std::string_view key);

        /** \brief The elements of an array (empty otherwise). */
        std::vector<JsonValue> &elements();

        /** \brief The value of a string without escapes, or "" (strings with escapes are returned as written,
            without the quotes). */
        std::string string() const;

        /** \brief Appends the value as compact JSON text to \a out. */
        void write(std::string &out) const;

      private:
        class Parser;

        Type type_{Type::Null};
        // A scalar's source text (strings with their quotes), or a packed array's: one whose elements are
        // all numbers, booleans or nulls (most of a result file) is kept as its text until elements() asks.
        std::string_view text_;
        bool packed_{false};
        std::vector<JsonValue> elements_;
        std::vector<std::pair<std::string_view, JsonValue>> members_;  // keys with their quotes
    };
}  // namespace ompl_formation::apps

#endif
