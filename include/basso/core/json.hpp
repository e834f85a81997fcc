#pragma once
/// The small pieces every JSON writer in basso needs (reports, bench lines):
/// numbers that are never NaN/Inf in the text, and escaped strings.
#include <string>

namespace basso {

/// `value` with `significant` digits (%g), "null" when it is not finite
/// (JSON has no NaN or infinity).
std::string json_number(double value, int significant = 9);

/// Escapes a string for a JSON string literal (without the quotes):
/// quote, backslash and control characters.
std::string json_escape(const std::string& text);

/// The string as a JSON string literal, quotes included.
inline std::string json_string(const std::string& text)
{
    return "\"" + json_escape(text) + "\"";
}

} // namespace basso
