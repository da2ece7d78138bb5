#ifndef OMPL_FORMATION_COMMON_JSON_WRITER_
#define OMPL_FORMATION_COMMON_JSON_WRITER_

#include <Eigen/Core>

#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace ompl_formation
{
    /** \brief A small streaming JSON writer for result files: objects, arrays, strings, numbers
        (shortest round-trip form, non-finite numbers as null), booleans and null, indented. */
    class JsonWriter
    {
      public:
        /** \brief Writes to \a out, which must outlive the writer. */
        explicit JsonWriter(std::ostream &out);

        /** \brief Opens an object, as a value or (with \a key) as a member. */
        JsonWriter &beginObject(const std::string &key = "");
        /** \brief Closes the innermost object. */
        JsonWriter &endObject();
        /** \brief Opens an array, as a value or (with \a key) as a member. */
        JsonWriter &beginArray(const std::string &key = "");
        /** \brief Closes the innermost array. */
        JsonWriter &endArray();

        /** \brief Member \a key with a string value. */
        JsonWriter &field(const std::string &key, const std::string &value);
        /** \brief Member \a key with a string value. */
        JsonWriter &field(const std::string &key, const char *value);
        /** \brief Member \a key with a number. */
        JsonWriter &field(const std::string &key, double value);
        /** \brief Member \a key with an integer. */
        JsonWriter &field(const std::string &key, long long value);
        /** \brief Member \a key with an integer. */
        JsonWriter &field(const std::string &key, int value)
        {
            return field(key, static_cast<long long>(value));
        }
        /** \brief Member \a key with an integer. */
        JsonWriter &field(const std::string &key, unsigned long value)
        {
            return field(key, static_cast<long long>(value));
        }
        /** \brief Member \a key with a boolean. */
        JsonWriter &field(const std::string &key, bool value);
        /** \brief Member \a key with a number, or null when empty. */
        JsonWriter &field(const std::string &key, const std::optional<double> &value);
        /** \brief Member \a key with an array of numbers. */
        JsonWriter &field(const std::string &key, const Eigen::Ref<const Eigen::VectorXd> &values);
        /** \brief Member \a key with an array of strings. */
        JsonWriter &field(const std::string &key, const std::vector<std::string> &values);
        /** \brief Member \a key with null. */
        JsonWriter &null(const std::string &key);

        /** \brief An array element: number. */
        JsonWriter &value(double v);
        /** \brief An array element: string. */
        JsonWriter &value(const std::string &v);

        /** \brief JSON text of a number (shortest form that reads back exactly; null if not finite). */
        static std::string number(double v);
        /** \brief JSON text of a string, quoted and escaped. */
        static std::string quoted(const std::string &s);

      private:
        void prefix(const std::string &key);
        /** \brief Closes the innermost object or array with \a bracket. */
        JsonWriter &close(char bracket);

        std::ostream &out_;
        std::vector<bool> first_;
    };
}  // namespace ompl_formation

#endif
