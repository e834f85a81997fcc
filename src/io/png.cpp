#include "basso/io/png.hpp"

#include "basso/core/error.hpp"
#include "io_util.hpp"
#include "png_write.hpp"

#include <png.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

namespace basso::io {

namespace fs = std::filesystem;

namespace {

// libpng reports errors by longjmp. Everything a longjmp can cross is plain
// data: the functions that call setjmp hold no object with a destructor, and
// the C++ owners (buffers, the cleanup guard) live in their callers' frames.

/// Plain data shared with libpng's callbacks.
struct PngState {
    png_structp png = nullptr;
    png_infop info = nullptr;
    std::FILE* file = nullptr;
    char message[256] = {};
};

void on_png_error(png_structp png, png_const_charp message)
{
    auto* state = static_cast<PngState*>(png_get_error_ptr(png));
    std::snprintf(state->message, sizeof state->message, "%s", message ? message : "error");
    png_longjmp(png, 1);
}

void on_png_warning(png_structp, png_const_charp) {}

/// The image as libpng hands it to us after the transforms.
struct PngLayout {
    png_uint_32 width = 0;
    png_uint_32 height = 0;
    int channels = 0;  // 1 grey, 2 grey+alpha, 3 RGB, 4 RGBA
    int bit_depth = 0; // 8 or 16
    double file_bytes_per_pixel = 1.0;
    std::size_t row_bytes = 0;
};

bool read_png_header(PngState& state, PngLayout& layout)
{
    if (setjmp(png_jmpbuf(state.png)))
        return false;
    png_init_io(state.png, state.file);
    png_set_user_limits(state.png, max_grid_side, max_grid_side);
    png_read_info(state.png, state.info);
    const int file_depth = png_get_bit_depth(state.png, state.info);
    const int file_channels = png_get_channels(state.png, state.info);
    layout.file_bytes_per_pixel = file_depth * file_channels / 8.0;
    // Palette -> RGB, grey below 8 bits -> 8 bits, tRNS -> an alpha channel.
    png_set_expand(state.png);
    png_set_interlace_handling(state.png);
    png_read_update_info(state.png, state.info);
    layout.width = png_get_image_width(state.png, state.info);
    layout.height = png_get_image_height(state.png, state.info);
    layout.channels = png_get_channels(state.png, state.info);
    layout.bit_depth = png_get_bit_depth(state.png, state.info);
    layout.row_bytes = png_get_rowbytes(state.png, state.info);
    return true;
}

bool read_png_pixels(PngState& state, png_bytepp rows)
{
    if (setjmp(png_jmpbuf(state.png)))
        return false;
    png_read_image(state.png, rows);
    png_read_end(state.png, nullptr);
    return true;
}

/// Owns the libpng structures and the FILE; lives outside any setjmp frame.
class ReadGuard {
public:
    explicit ReadGuard(PngState& state) : m_state(state) {}
    ~ReadGuard()
    {
        png_destroy_read_struct(m_state.png ? &m_state.png : nullptr,
                                m_state.info ? &m_state.info : nullptr, nullptr);
        if (m_state.file)
            std::fclose(m_state.file);
    }
    ReadGuard(const ReadGuard&) = delete;
    ReadGuard& operator=(const ReadGuard&) = delete;

private:
    PngState& m_state;
};

void open_png(PngState& state, const fs::path& path)
{
    state.file = std::fopen(path.c_str(), "rb");
    if (!state.file)
        throw InputError(path.string(), std::string("cannot open: ") + std::strerror(errno));
    unsigned char signature[8] = {};
    if (std::fread(signature, 1, 8, state.file) != 8 || png_sig_cmp(signature, 0, 8) != 0)
        throw InputError(path.string(), "not a PNG file (bad signature)");
    std::rewind(state.file);
    state.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &state, on_png_error, on_png_warning);
    if (state.png)
        state.info = png_create_info_struct(state.png);
    if (!state.png || !state.info)
        throw InputError(path.string(), "out of memory starting libpng");
}

unsigned sample(const png_byte* row, int index, int bit_depth)
{
    if (bit_depth == 16)
        return (unsigned(row[2 * index]) << 8) | row[2 * index + 1];
    return row[index];
}

/// Grey level (mean of R, G, B for colour) and alpha of every pixel.
void decode_rows(const std::vector<png_byte>& image, const PngLayout& layout, HeightField& field)
{
    const int channels = layout.channels;
    const bool has_alpha = channels == 2 || channels == 4;
    const int colours = has_alpha ? channels - 1 : channels;
    for (int r = 0; r < field.rows(); ++r) {
        const png_byte* row = image.data() + static_cast<std::size_t>(r) * layout.row_bytes;
        for (int c = 0; c < field.cols(); ++c) {
            const int first = c * channels;
            unsigned sum = 0;
            for (int k = 0; k < colours; ++k)
                sum += sample(row, first + k, layout.bit_depth);
            field.at(r, c) = colours == 1 ? float(sum) : float(sum) / float(colours);
            if (has_alpha && sample(row, first + colours, layout.bit_depth) == 0)
                field.set_foreground(r, c, false);
        }
    }
}

} // namespace

HeightField read_png(const fs::path& path, std::optional<float> background)
{
    const std::uintmax_t file_size = detail::input_file_size(path);
    PngState state;
    ReadGuard guard(state);
    open_png(state, path);
    PngLayout layout;
    if (!read_png_header(state, layout))
        throw InputError(path.string(), std::string("bad PNG header: ") + state.message);
    detail::check_claimed_size(layout.height, layout.width, layout.file_bytes_per_pixel, file_size,
                               path);
    if (layout.bit_depth != 8 && layout.bit_depth != 16)
        throw InputError(path.string(),
                         "unsupported PNG bit depth " + std::to_string(layout.bit_depth));

    std::vector<png_byte> image(static_cast<std::size_t>(layout.height) * layout.row_bytes);
    std::vector<png_bytep> rows(layout.height);
    for (png_uint_32 r = 0; r < layout.height; ++r)
        rows[r] = image.data() + static_cast<std::size_t>(r) * layout.row_bytes;
    if (!read_png_pixels(state, rows.data()))
        throw InputError(path.string(), std::string("damaged PNG data: ") + state.message);

    HeightField field(static_cast<int>(layout.height), static_cast<int>(layout.width));
    decode_rows(image, layout, field);
    detail::apply_background(field, background.value_or(0.0f));
    return field;
}

// ---------------------------------------------------------------- writing

void write_png(const fs::path& path, const HeightField& field, int bits, double lo, double hi)
{
    detail::require_nonempty(field, path);
    if (bits != 8 && bits != 16)
        throw InputError(path.string(),
                         "PNG depth must be 8 or 16 bits, not " + std::to_string(bits));
    if (!std::isfinite(lo) || !std::isfinite(hi) || !(hi > lo))
        throw InputError(path.string(), "PNG height range must be finite with hi > lo, not " +
                                            std::to_string(lo) + " .. " + std::to_string(hi));
    const double top = bits == 16 ? 65535.0 : 255.0;
    const double scale = top / (hi - lo);
    const std::size_t bytes = bits / 8;
    const std::size_t row_bytes = static_cast<std::size_t>(field.cols()) * bytes;
    std::vector<png_byte> pixels(static_cast<std::size_t>(field.rows()) * row_bytes, 0);
    for (std::size_t i = 0; i < field.size(); ++i) {
        if (!field.mask()[i])
            continue;
        const double level = std::round((double(field.heights()[i]) - lo) * scale);
        // NaN heights fail both comparisons and land on 0, like background.
        const unsigned value = level > 0.0 ? unsigned(std::min(level, top)) : 0u;
        if (bytes == 2) {
            pixels[2 * i] = png_byte(value >> 8);
            pixels[2 * i + 1] = png_byte(value & 0xff);
        } else {
            pixels[i] = png_byte(value);
        }
    }
    detail::write_png_image(path, field.cols(), field.rows(), bits, detail::PngColour::grey, pixels,
                            row_bytes);
}

void write_png16(const fs::path& path, const HeightField& field, double lo, double hi)
{
    write_png(path, field, 16, lo, hi);
}

void write_rgb_png(const fs::path& path, int width, int height,
                   const std::vector<std::uint8_t>& rgb)
{
    check_grid_size(height, width, path.string());
    const std::size_t row_bytes = static_cast<std::size_t>(width) * 3;
    if (rgb.size() != row_bytes * static_cast<std::size_t>(height))
        throw InputError(path.string(), "RGB buffer holds " + std::to_string(rgb.size()) +
                                            " bytes, not " + std::to_string(width) + "x" +
                                            std::to_string(height) + "x3");
    detail::write_png_image(path, width, height, 8, detail::PngColour::rgb, rgb, row_bytes);
}

} // namespace basso::io
