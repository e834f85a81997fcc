#pragma once
/// Fonts for lettering: outlines from FreeType, shaping and kerning from
/// HarfBuzz, lookup by family name through fontconfig. Sizes in mm.
#include "basso/design/outline.hpp"

#include <memory>
#include <string>
#include <vector>

namespace basso::design {

/// One glyph of a shaped line, in the line's frame (mm): baseline along +x
/// from the line's start at x = 0, y up.
struct ShapedGlyph {
    unsigned glyph_id = 0;
    double pen_x = 0.0;   ///< where the glyph's advance starts (mm)
    double advance = 0.0; ///< shaped advance, kerning and letter spacing included (mm)
    Outline outline;      ///< relative to the pen point (pen_x, 0), mm
};

/// A shaped line of text.
struct ShapedText {
    std::vector<ShapedGlyph> glyphs;
    double advance = 0.0; ///< total advance (mm): pen_x + advance of the last glyph
};

class Font {
public:
    /// Opens a font: `name_or_file` is a path to an OpenType/TrueType file
    /// (it contains a '/' or ends in .otf/.ttf/.ttc) or a fontconfig name
    /// ("Nimbus Roman", "DejaVu Serif:bold"); a name must match an
    /// installed family. Throws InputError(source, "font", ...) when the
    /// file cannot be read or no family of that name is installed.
    Font(const std::string& name_or_file, const std::string& source = "font");
    ~Font();
    Font(Font&&) noexcept;
    Font& operator=(Font&&) noexcept;

    /// The file that was opened.
    const std::string& file() const noexcept;
    /// Family name as the file states it.
    const std::string& family() const noexcept;

    /// Shapes `text` (UTF-8) with HarfBuzz (kerning, ligatures) at the size
    /// where a capital letter (the height of 'H') is `cap_height_mm` tall;
    /// `letter_spacing_mm` is added to every advance but the last. Glyph
    /// outlines are flattened to within `tolerance_mm`. Throws InputError
    /// for a non-positive cap height or tolerance.
    ShapedText shape(const std::string& text, double cap_height_mm, double letter_spacing_mm,
                     double tolerance_mm) const;

private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

} // namespace basso::design
