#ifndef OMPL_FORMATION_COMMON_SRC_UTF8_
#define OMPL_FORMATION_COMMON_SRC_UTF8_

#include <cstddef>
#include <string>

namespace ompl_formation
{
    /** \brief UTF-8 checks shared by the readers (which refuse invalid text) and JsonWriter (which never
        writes it). Private to common/. */
    class Utf8
    {
      public:
        /** \brief Length in bytes (1-4) of the well-formed UTF-8 sequence starting at \a text[\a pos]
            (RFC 3629: no overlong forms, no surrogates, nothing above U+10FFFF), or 0 if there is none. */
        static std::size_t sequenceLength(const std::string &text, std::size_t pos);

        /** \brief Whether all of \a text is well-formed UTF-8. */
        static bool valid(const std::string &text);
    };
}  // namespace ompl_formation

#endif
