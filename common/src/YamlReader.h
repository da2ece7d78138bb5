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
        /** \brief A string at \a key (required). */
        std::string text(const std::string &key) const;
        /** \brief A number at \a key (required), checked to be in [lo, hi]. */
        double number(const std::string &key, double lo, double hi, const std::string &expected) const;
        /** \brief A non-negative integer at \a key (required). */
        unsigned long count(const std::string &key) const;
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
