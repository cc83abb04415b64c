#include "report/markup.h"

namespace shadecheck::report {

namespace {

// The length of the well-formed UTF-8 sequence (RFC 3629: no overlong forms, no
// surrogates, nothing past U+10FFFF) that starts text at i, and its code point; 0 when
// the bytes there are not one.
std::size_t utf8Sequence(std::string_view text, std::size_t i, char32_t& codePoint) {
    const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
    const unsigned char lead = byte(i);
    std::size_t length = 0;
    char32_t minimum = 0;
    if (lead < 0x80) {
        codePoint = lead;
        return 1;
    }
    if (lead >= 0xc2 && lead <= 0xdf) length = 2, minimum = 0x80, codePoint = lead & 0x1fu;
    else if (lead >= 0xe0 && lead <= 0xef) length = 3, minimum = 0x800, codePoint = lead & 0x0fu;
    else if (lead >= 0xf0 && lead <= 0xf4) length = 4, minimum = 0x10000, codePoint = lead & 0x07u;
    else return 0;
    if (i + length > text.size()) return 0;
    for (std::size_t k = 1; k < length; ++k) {
        if ((byte(i + k) & 0xc0u) != 0x80u) return 0;
        codePoint = (codePoint << 6) | (byte(i + k) & 0x3fu);
    }
    if (codePoint < minimum || codePoint > 0x10ffff || (codePoint >= 0xd800 && codePoint <= 0xdfff)) return 0;
    return length;
}

}  // namespace

std::string escapeMarkup(std::string_view text) {
    std::string out;
    out.reserve(text.size());
    for (std::size_t i = 0; i < text.size();) {
        const char c = text[i];
        char32_t codePoint = 0;
        const std::size_t length = utf8Sequence(text, i, codePoint);
        if (length == 0 || codePoint == 0xfffe || codePoint == 0xffff) {
            out += "\xef\xbf\xbd";  // U+FFFD: the document stays UTF-8, as its header says
            i += length == 0 ? 1 : length;
            continue;
        }
        if (length > 1) {
            out.append(text.substr(i, length));
            i += length;
            continue;
        }
        switch (c) {
        case '&': out += "&amp;"; break;
        case '<': out += "&lt;"; break;
        case '>': out += "&gt;"; break;
        case '"': out += "&quot;"; break;
        case '\'': out += "&apos;"; break;
        default:
            if (static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\n' && c != '\r') {
                out += '?';
            } else {
                out += c;
            }
        }
        ++i;
    }
    return out;
}

}  // namespace shadecheck::report
