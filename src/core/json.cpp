#include "basso/core/json.hpp"

#include <cmath>
#include <cstdio>

namespace basso {

std::string json_number(double value, int significant)
{
    if (!std::isfinite(value))
        return "null";
    char text[48];
    std::snprintf(text, sizeof text, "%.*g", significant, value);
    return text;
}

std::string json_escape(const std::string& text)
{
    std::string out;
    for (const char ch : text) {
        const auto c = static_cast<unsigned char>(ch);
        if (c == '"' || c == '\\') {
            out += '\\';
            out += ch;
        } else if (c < 0x20) {
            char buffer[8];
            std::snprintf(buffer, sizeof buffer, "\\u%04x", c);
            out += buffer;
        } else {
            out += ch;
        }
    }
    return out;
}

} // namespace basso
