#include "Utf8.h"

namespace ompl_formation
{
    std::size_t Utf8::sequenceLength(const std::string &text, std::size_t pos)
    {
        const auto byte = [&](std::size_t i) { return static_cast<unsigned char>(text[i]); };
        const unsigned char lead = byte(pos);
        if (lead < 0x80)
            return 1;
        std::size_t length = 0;
        unsigned char lo = 0x80, hi = 0xBF;  // the range of the second byte (RFC 3629, section 4)
        if (lead >= 0xC2 && lead <= 0xDF)
            length = 2;
        else if (lead >= 0xE0 && lead <= 0xEF)
        {
            length = 3;
            lo = lead == 0xE0 ? 0xA0 : 0x80;  // no overlong forms
            hi = lead == 0xED ? 0x9F : 0xBF;  // no surrogates
        }
        else if (lead >= 0xF0 && lead <= 0xF4)
        {
            length = 4;
            lo = lead == 0xF0 ? 0x90 : 0x80;
            hi = lead == 0xF4 ? 0x8F : 0xBF;  // nothing above U+10FFFF
        }
        else
            return 0;
        if (pos + length > text.size() || byte(pos + 1) < lo || byte(pos + 1) > hi)
            return 0;
        for (std::size_t i = 2; i < length; ++i)
            if (byte(pos + i) < 0x80 || byte(pos + i) > 0xBF)
                return 0;
        return length;
    }

    bool Utf8::valid(const std::string &text)
    {
        for (std::size_t pos = 0; pos < text.size();)
        {
            const std::size_t length = sequenceLength(text, pos);
            if (length == 0)
                return false;
            pos += length;
        }
        return true;
    }
}  // namespace ompl_formation
