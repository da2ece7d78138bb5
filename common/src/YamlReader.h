#ifndef OMPL_FORMATION_COMMON_SRC_YAML_READER_
#define OMPL_FORMATION_COMMON_SRC_YAML_READER_

#include "ompl_formation/common/ScenarioError.h"

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>

#include <set>
#include <string>
#include <vector>

namespace ompl_formation
{
    /** \brief Typed, located access to one YAML map node, turning every problem into a ScenarioError
        that names file, line and field. Private to the library: yaml-cpp stays out of public headers. */
    class YamlReader
    {
      public:
        /** \brief The one YAML document of \a text (from \a origin, for messages): a null node if the
            text holds none. \throws ScenarioError, with the line, on malformed YAML, a second document,
            a key that is not a scalar, a key given twice in one map, or aliases that expand to more
            nodes than the text holds characters (a "billion laughs"). */
        static YAML::Node parse(const std::string &text, const std::string &origin);

        /** \brief parse() of the file \a path, read by InputFile::read() (regular files of at most
            InputFile::maxBytes). \throws ScenarioError */
        static YAML::Node load(const std::string &path);

        /** \brief Runs \a read (reading a document of \a origin), turning yaml-cpp's own exceptions, which
            an unexpected node type can raise, into a ScenarioError with the line. */
        template <class Read>
        static auto guarded(const std::string &origin, Read read)
        {
            try
            {
                return read();
            }
            catch (const YAML::Exception &e)
            {
                throw ScenarioError(origin, e.mark.line + 1, "",
                                    std::string("unexpected YAML content: ") + e.msg);
            }
        }

        /** \brief Reader of map \a node, known as \a path (dotted) in file \a file. */
        YamlReader(YAML::Node node, std::string file, std::string path);

        /** \brief 1-based line of the node. */
        int line() const { return node_.Mark().line + 1; }
        /** \brief The node. */
        const YAML::Node &node() const { return node_; }
        /** \brief Whether key \a key is present. */
        bool has(const std::string &key) const;
        /** \brief Fails on any key not in \a allowed. */
        void allowOnly(const std::set<std::string> &allowed) const;
        /** \brief Child map reader of \a key (required). */
        YamlReader child(const std::string &key) const;
        /** \brief Elements of the list at \a key (required, non-empty if \a nonEmpty). */
        std::vector<YamlReader> list(const std::string &key, bool nonEmpty) const;
        /** \brief A string at \a key (required): UTF-8 without control characters other than newline and
            tab. */
        std::string text(const std::string &key) const;
        /** \brief A name at \a key (required): text() that is non-empty and holds no newline, tab, comma
            or double quote, so that it goes into CSV and JSON files as it is. */
        std::string name(const std::string &key) const;
        /** \brief A number at \a key (required), checked to be in [lo, hi]. */
        double number(const std::string &key, double lo, double hi, const std::string &expected) const;
        /** \brief A non-negative integer at \a key (required). */
        unsigned long count(const std::string &key) const;
        /** \brief An integer at \a key (required), checked to be in [lo, hi]; \a expected says what is
            accepted in the message (e.g. "an integer in [2, 10000]"). */
        long long integer(const std::string &key, long long lo, long long hi,
                          const std::string &expected) const;

        /** \brief Optional fields: the value at \a key read as by the required readers above, or
            \a fallback when the key is absent or null. */
        double number(const std::string &key, double fallback, double lo, double hi,
                      const std::string &expected) const;
        /** \brief See number(key, fallback, lo, hi, expected). */
        long long integer(const std::string &key, long long fallback, long long lo, long long hi,
                          const std::string &expected) const;
        /** \brief See number(key, fallback, lo, hi, expected). */
        std::string text(const std::string &key, const std::string &fallback) const;
        /** \brief A list of \a n numbers at \a key (required). */
        Eigen::VectorXd vector(const std::string &key, int n) const;
        /** \brief A non-zero 3-vector at \a key (required). */
        Eigen::Vector3d direction(const std::string &key) const;
        /** \brief Error about \a key (the node's own line when the key is absent). */
        [[noreturn]] void fail(const std::string &key, const std::string &message) const;
        /** \brief Dotted path of \a key below this node. */
        std::string field(const std::string &key) const;
        /** \brief Name of the file. */
        const std::string &file() const { return file_; }

      private:
        YAML::Node get(const std::string &key) const;

        YAML::Node node_;
        std::string file_, path_;
    };
}  // namespace ompl_formation

#endif
