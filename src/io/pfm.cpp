#include "basso/io/pfm.hpp"

#include "basso/core/error.hpp"
#include "basso/core/output_file.hpp"
#include "io_util.hpp"

#include <algorithm>
#include <bit>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

namespace basso::io {

namespace fs = std::filesystem;

namespace {

/// A PFM header is four short tokens; anything longer is not a PFM.
constexpr std::size_t max_header_bytes = 256;

struct PfmHeader {
    int channels = 1;
    std::int64_t cols = 0;
    std::int64_t rows = 0;
    bool little_endian = true;
    std::size_t data_offset = 0;
};

bool is_space(char ch)
{
    return ch == ' ' || ch == '\t' || ch == '\r' || ch == '\n';
}

/// The next whitespace-separated token of `head` from `pos`, "" at the end.
std::string_view next_token(std::string_view head, std::size_t& pos)
{
    while (pos < head.size() && is_space(head[pos]))
        ++pos;
    const std::size_t start = pos;
    while (pos < head.size() && !is_space(head[pos]))
        ++pos;
    return head.substr(start, pos - start);
}

std::int64_t parse_dimension(std::string_view token, const char* what, const fs::path& path)
{
    std::int64_t value = 0;
    const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
    if (token.empty() || ec != std::errc() || end != token.data() + token.size())
        throw InputError(path.string(), "header",
                         std::string("PFM ") + what + " '" + std::string(token) +
                             "' is not a whole number");
    return value;
}

PfmHeader parse_header(std::string_view head, const fs::path& path)
{
    std::size_t pos = 0;
    PfmHeader header;
    const std::string_view magic = next_token(head, pos);
    if (magic != "Pf" && magic != "PF")
        throw InputError(path.string(), "header", "not a PFM file (no 'Pf' or 'PF' at the start)");
    header.channels = magic == "PF" ? 3 : 1;
    header.cols = parse_dimension(next_token(head, pos), "width", path);
    header.rows = parse_dimension(next_token(head, pos), "height", path);
    const std::string_view scale_text = next_token(head, pos);
    double scale = std::numeric_limits<double>::quiet_NaN();
    const auto [end, ec] =
        std::from_chars(scale_text.data(), scale_text.data() + scale_text.size(), scale);
    if (scale_text.empty() || ec != std::errc() || end != scale_text.data() + scale_text.size() ||
        !std::isfinite(scale) || scale == 0.0)
        throw InputError(path.string(), "header",
                         "PFM scale '" + std::string(scale_text) +
                             "' is not a finite non-zero number");
    // Exactly one whitespace byte separates the header from the pixels.
    if (pos >= head.size() || !is_space(head[pos]))
        throw InputError(path.string(), "header", "PFM header is incomplete");
    header.little_endian = scale < 0.0;
    header.data_offset = pos + 1;
    return header;
}

std::string read_bytes(std::ifstream& in, std::size_t offset, std::size_t count,
                       const fs::path& path)
{
    std::string bytes(count, '\0');
    in.seekg(static_cast<std::streamoff>(offset));
    in.read(bytes.data(), static_cast<std::streamsize>(count));
    if (static_cast<std::size_t>(in.gcount()) != count)
        throw InputError(path.string(), "cannot read the file");
    return bytes;
}

float decode_float(const char* bytes, bool swap)
{
    std::uint32_t word = 0;
    std::memcpy(&word, bytes, 4);
    if (swap)
        word = (word >> 24) | ((word >> 8) & 0xff00u) | ((word << 8) & 0xff0000u) | (word << 24);
    return std::bit_cast<float>(word);
}

} // namespace

HeightField read_pfm(const fs::path& path, std::optional<float> background)
{
    const std::uintmax_t file_size = detail::input_file_size(path);
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw InputError(path.string(), std::string("cannot open: ") + std::strerror(errno));
    const std::size_t head_size =
        static_cast<std::size_t>(std::min<std::uintmax_t>(file_size, max_header_bytes));
    const PfmHeader header = parse_header(read_bytes(in, 0, head_size, path), path);
    check_grid_size(header.rows, header.cols, path.string());
    const std::uintmax_t need = static_cast<std::uintmax_t>(header.rows * header.cols) *
                                static_cast<std::uintmax_t>(header.channels) * 4u;
    if (file_size - header.data_offset < need)
        throw InputError(path.string(),
                         "truncated: " + std::to_string(file_size - header.data_offset) +
                             " bytes of pixels, " + std::to_string(need) + " needed");
    const std::string data = read_bytes(in, header.data_offset, need, path);

    const bool swap = header.little_endian != (std::endian::native == std::endian::little);
    HeightField field(static_cast<int>(header.rows), static_cast<int>(header.cols));
    const std::size_t stride = static_cast<std::size_t>(header.channels) * 4;
    const char* cursor = data.data();
    // The file's first row is the bottom (south) row of the image.
    for (int r = field.rows() - 1; r >= 0; --r) {
        for (int c = 0; c < field.cols(); ++c, cursor += stride) {
            float sum = 0.0f;
            for (int k = 0; k < header.channels; ++k)
                sum += decode_float(cursor + 4 * k, swap);
            field.at(r, c) = header.channels == 1 ? sum : sum / float(header.channels);
        }
    }
    detail::apply_background(field, background);
    return field;
}

void write_pfm(const fs::path& path, const HeightField& field,
               std::optional<float> background_value)
{
    detail::require_nonempty(field, path);
    const bool little = std::endian::native == std::endian::little;
    const float fill = background_value.value_or(std::numeric_limits<float>::quiet_NaN());
    std::string bytes = "Pf\n" + std::to_string(field.cols()) + " " + std::to_string(field.rows()) +
                        "\n" + (little ? "-1.0\n" : "1.0\n");
    const std::size_t header_size = bytes.size();
    bytes.resize(header_size + field.size() * 4);
    char* cursor = bytes.data() + header_size;
    for (int r = field.rows() - 1; r >= 0; --r) {
        for (int c = 0; c < field.cols(); ++c, cursor += 4) {
            const float value = field.foreground(r, c) ? field.at(r, c) : fill;
            std::memcpy(cursor, &value, 4);
        }
    }
    write_text_file(path, bytes);
}

} // namespace basso::io
