// fontconfig: the family must really be installed (fontconfig itself always
// answers with some fallback font, which would silently change the legend).
#include "font_lookup.hpp"

#include "basso/core/error.hpp"

#include <fontconfig/fontconfig.h>

#include <algorithm>
#include <cctype>
#include <memory>

namespace basso::design::detail {

namespace {

std::string lower(std::string s)
{
    std::transform(s.begin(), s.end(), s.begin(),
                   [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
    return s;
}

bool ends_with(const std::string& s, const std::string& tail)
{
    return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

/// HarfBuzz reads OpenType and TrueType files, not Type 1.
bool shapeable_file(const std::string& file)
{
    const std::string f = lower(file);
    return ends_with(f, ".otf") || ends_with(f, ".ttf") || ends_with(f, ".ttc");
}

bool has_family(FcPattern* font, const std::string& family)
{
    FcChar8* value = nullptr;
    for (int i = 0; FcPatternGetString(font, FC_FAMILY, i, &value) == FcResultMatch; ++i)
        if (lower(reinterpret_cast<const char*>(value)) == family)
            return true;
    return false;
}

struct PatternDeleter {
    void operator()(FcPattern* p) const { FcPatternDestroy(p); }
};
struct FontSetDeleter {
    void operator()(FcFontSet* s) const { FcFontSetDestroy(s); }
};

} // namespace

bool names_a_file(const std::string& name_or_file)
{
    return name_or_file.find('/') != std::string::npos || shapeable_file(name_or_file) ||
           ends_with(lower(name_or_file), ".pfb") || ends_with(lower(name_or_file), ".t1");
}

std::string find_font_file(const std::string& name, const std::string& source)
{
    if (!FcInit())
        throw InputError(source, "font", "fontconfig could not be initialised");
    std::unique_ptr<FcPattern, PatternDeleter> pattern(
        FcNameParse(reinterpret_cast<const FcChar8*>(name.c_str())));
    FcChar8* requested = nullptr;
    if (!pattern || FcPatternGetString(pattern.get(), FC_FAMILY, 0, &requested) != FcResultMatch)
        throw InputError(source, "font", "'" + name + "' is not a font name");
    const std::string family = lower(reinterpret_cast<const char*>(requested));
    FcConfigSubstitute(nullptr, pattern.get(), FcMatchPattern);
    FcDefaultSubstitute(pattern.get());
    FcResult result = FcResultNoMatch;
    std::unique_ptr<FcFontSet, FontSetDeleter> fonts(
        FcFontSort(nullptr, pattern.get(), FcFalse, nullptr, &result));
    for (int i = 0; fonts && i < fonts->nfont; ++i) {
        FcPattern* font = fonts->fonts[i];
        FcChar8* file = nullptr;
        if (!has_family(font, family) ||
            FcPatternGetString(font, FC_FILE, 0, &file) != FcResultMatch)
            continue;
        const std::string path = reinterpret_cast<const char*>(file);
        if (shapeable_file(path))
            return path;
    }
    throw InputError(source, "font",
                     "no installed OpenType/TrueType font of family '" + name +
                         "' (fc-list lists the installed ones)");
}

} // namespace basso::design::detail
