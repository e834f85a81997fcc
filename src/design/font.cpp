// Font: FreeType for the outlines (unscaled font units, flattened in mm),
// HarfBuzz on the same file for shaping and kerning.
#include "basso/design/font.hpp"

#include "basso/core/error.hpp"
#include "font_lookup.hpp"

#include <ft2build.h>
#include FT_FREETYPE_H
#include FT_OUTLINE_H
#include <hb.h>

#include <cmath>
#include <fstream>

namespace basso::design {

struct Font::Impl {
    std::string file;
    std::string family;
    FT_Library library = nullptr;
    FT_Face face = nullptr;
    hb_font_t* hb_font = nullptr;
    double cap_units = 0.0; // height of 'H' in font units

    ~Impl()
    {
        if (hb_font)
            hb_font_destroy(hb_font);
        if (face)
            FT_Done_Face(face);
        if (library)
            FT_Done_FreeType(library);
    }
};

namespace {

/// Flattens FreeType's outline into mm contours.
struct Flattener {
    double scale;     // mm per font unit
    double tolerance; // mm
    double dx, dy;    // offset of the glyph (mm)
    Outline* out;
    Point2 last{};

    Point2 map(const FT_Vector* v) const
    {
        return {static_cast<double>(v->x) * scale + dx, static_cast<double>(v->y) * scale + dy};
    }
    void add(Point2 p)
    {
        out->contours.back().push_back(p);
        last = p;
    }
    int segments(double second_difference) const
    {
        return std::max(1, static_cast<int>(std::ceil(std::sqrt(second_difference / tolerance))));
    }
    void quadratic(Point2 c, Point2 e)
    {
        const Point2 s = last;
        const double d = std::hypot(s.x - 2 * c.x + e.x, s.y - 2 * c.y + e.y) / 4;
        const int n = segments(d);
        for (int i = 1; i <= n; ++i) {
            const double t = static_cast<double>(i) / n, u = 1 - t;
            add({u * u * s.x + 2 * u * t * c.x + t * t * e.x,
                 u * u * s.y + 2 * u * t * c.y + t * t * e.y});
        }
    }
    void cubic(Point2 c1, Point2 c2, Point2 e)
    {
        const Point2 s = last;
        const double m = std::max(std::hypot(s.x - 2 * c1.x + c2.x, s.y - 2 * c1.y + c2.y),
                                  std::hypot(c1.x - 2 * c2.x + e.x, c1.y - 2 * c2.y + e.y));
        const int n = segments(0.75 * m);
        for (int i = 1; i <= n; ++i) {
            const double t = static_cast<double>(i) / n, u = 1 - t;
            const double a = u * u * u, b = 3 * u * u * t, cc = 3 * u * t * t, d = t * t * t;
            add({a * s.x + b * c1.x + cc * c2.x + d * e.x,
                 a * s.y + b * c1.y + cc * c2.y + d * e.y});
        }
    }
};

int move_to(const FT_Vector* to, void* user)
{
    auto* f = static_cast<Flattener*>(user);
    f->out->contours.emplace_back();
    f->add(f->map(to));
    return 0;
}
int line_to(const FT_Vector* to, void* user)
{
    auto* f = static_cast<Flattener*>(user);
    f->add(f->map(to));
    return 0;
}
int conic_to(const FT_Vector* control, const FT_Vector* to, void* user)
{
    auto* f = static_cast<Flattener*>(user);
    f->quadratic(f->map(control), f->map(to));
    return 0;
}
int cubic_to(const FT_Vector* c1, const FT_Vector* c2, const FT_Vector* to, void* user)
{
    auto* f = static_cast<Flattener*>(user);
    f->cubic(f->map(c1), f->map(c2), f->map(to));
    return 0;
}

/// Drops the closing point that repeats the first, and empty contours.
void tidy(Outline& outline)
{
    std::vector<std::vector<Point2>> kept;
    for (auto& contour : outline.contours) {
        while (contour.size() > 1 && contour.back().x == contour.front().x &&
               contour.back().y == contour.front().y)
            contour.pop_back();
        if (contour.size() >= 3)
            kept.push_back(std::move(contour));
    }
    outline.contours = std::move(kept);
}

double cap_height_units(FT_Face face)
{
    const FT_UInt h = FT_Get_Char_Index(face, 'H');
    if (h != 0 && FT_Load_Glyph(face, h, FT_LOAD_NO_SCALE | FT_LOAD_NO_HINTING) == 0) {
        FT_BBox box;
        FT_Outline_Get_CBox(&face->glyph->outline, &box);
        if (box.yMax > 0)
            return static_cast<double>(box.yMax);
    }
    return 0.7 * face->units_per_EM;
}

} // namespace

Font::Font(const std::string& name_or_file, const std::string& source)
    : m_impl(std::make_unique<Impl>())
{
    Impl& m = *m_impl;
    m.file = detail::names_a_file(name_or_file) ? name_or_file
                                                : detail::find_font_file(name_or_file, source);
    if (!std::ifstream(m.file))
        throw InputError(source, "font", "cannot read font file '" + m.file + "'");
    if (FT_Init_FreeType(&m.library) != 0)
        throw InputError(source, "font", "FreeType could not be initialised");
    if (FT_New_Face(m.library, m.file.c_str(), 0, &m.face) != 0 || !FT_IS_SCALABLE(m.face))
        throw InputError(source, "font", "'" + m.file + "' is not a scalable font file");
    m.family = m.face->family_name ? m.face->family_name : "";
    hb_blob_t* blob = hb_blob_create_from_file(m.file.c_str());
    hb_face_t* hb_face = hb_face_create(blob, 0);
    hb_blob_destroy(blob);
    m.hb_font = hb_font_create(hb_face);
    hb_face_destroy(hb_face);
    if (hb_face_get_glyph_count(hb_font_get_face(m.hb_font)) == 0)
        throw InputError(source, "font",
                         "HarfBuzz cannot read '" + m.file + "' (use an OpenType file)");
    m.cap_units = cap_height_units(m.face);
}

Font::~Font() = default;
Font::Font(Font&&) noexcept = default;
Font& Font::operator=(Font&&) noexcept = default;

const std::string& Font::file() const noexcept
{
    return m_impl->file;
}
const std::string& Font::family() const noexcept
{
    return m_impl->family;
}

ShapedText Font::shape(const std::string& text, double cap_height_mm, double letter_spacing_mm,
                       double tolerance_mm) const
{
    if (!(cap_height_mm > 0) || !std::isfinite(cap_height_mm))
        throw InputError("font", "cap_height_mm", "must be > 0");
    if (!(tolerance_mm > 0))
        throw InputError("font", "tolerance", "must be > 0");
    const Impl& m = *m_impl;
    const double scale = cap_height_mm / m.cap_units;
    hb_buffer_t* buffer = hb_buffer_create();
    hb_buffer_add_utf8(buffer, text.c_str(), static_cast<int>(text.size()), 0, -1);
    hb_buffer_guess_segment_properties(buffer);
    hb_shape(m.hb_font, buffer, nullptr, 0);
    unsigned count = 0;
    const hb_glyph_info_t* info = hb_buffer_get_glyph_infos(buffer, &count);
    const hb_glyph_position_t* pos = hb_buffer_get_glyph_positions(buffer, &count);
    ShapedText shaped;
    FT_Outline_Funcs funcs{move_to, line_to, conic_to, cubic_to, 0, 0};
    double pen = 0.0;
    for (unsigned i = 0; i < count; ++i) {
        ShapedGlyph g;
        g.glyph_id = info[i].codepoint;
        g.pen_x = pen;
        g.advance = pos[i].x_advance * scale + (i + 1 < count ? letter_spacing_mm : 0.0);
        if (FT_Load_Glyph(m.face, g.glyph_id,
                          FT_LOAD_NO_SCALE | FT_LOAD_NO_HINTING | FT_LOAD_NO_BITMAP) == 0 &&
            m.face->glyph->format == FT_GLYPH_FORMAT_OUTLINE) {
            Flattener f{scale, tolerance_mm, pos[i].x_offset * scale, pos[i].y_offset * scale,
                        &g.outline};
            FT_Outline_Decompose(&m.face->glyph->outline, &funcs, &f);
            tidy(g.outline);
        }
        pen += g.advance;
        shaped.glyphs.push_back(std::move(g));
    }
    shaped.advance = pen;
    hb_buffer_destroy(buffer);
    return shaped;
}

} // namespace basso::design
