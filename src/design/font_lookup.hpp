#pragma once
// fontconfig lookup (private to design): a family name to a font file.
#include <string>

namespace basso::design::detail {

/// True if `name_or_file` names a file rather than a fontconfig family.
bool names_a_file(const std::string& name_or_file);

/// The OpenType/TrueType file of the installed family `name` (fontconfig
/// syntax, "Family:style=Bold"). Throws InputError(source, "font", ...) if
/// no installed family has that name.
std::string find_font_file(const std::string& name, const std::string& source);

} // namespace basso::design::detail
