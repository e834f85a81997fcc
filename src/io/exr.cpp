#include "basso/io/exr.hpp"

#include "basso/core/error.hpp"
#include "basso/core/output_file.hpp"
#include "io_util.hpp"

#include <ImfChannelList.h>
#include <ImfDoubleAttribute.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>
#include <half.h>

#include <algorithm>
#include <cmath>
#include <mutex>
#include <string>
#include <vector>

namespace basso::io {

namespace fs = std::filesystem;

namespace {

constexpr const char* pixel_attribute = "bassoPixelMm";

/// OpenEXR allocates line and tile buffers from the header before we see it;
/// its own limits make a damaged header fail instead of allocating gigabytes.
void limit_openexr_sizes()
{
    static std::once_flag once;
    std::call_once(once, [] {
        Imf::Header::setMaxImageSize(max_grid_side, max_grid_side);
        Imf::Header::setMaxTileSize(8192, 8192);
    });
}

/// The first line of an OpenEXR message (they can carry long file offsets).
std::string first_line(const char* message)
{
    std::string text(message ? message : "unknown error");
    const auto end = text.find('\n');
    return end == std::string::npos ? text : text.substr(0, end);
}

std::string channel_names(const Imf::ChannelList& channels)
{
    std::string names;
    for (auto it = channels.begin(); it != channels.end(); ++it)
        names += (names.empty() ? "" : ", ") + std::string(it.name());
    return names.empty() ? "none" : names;
}

std::string choose_channel(const Imf::ChannelList& channels, const fs::path& path)
{
    for (const char* name : {"Z", "Y", "R"})
        if (channels.findChannel(name))
            return name;
    int count = 0;
    for (auto it = channels.begin(); it != channels.end(); ++it)
        ++count;
    if (count == 1)
        return channels.begin().name();
    throw InputError(path.string(), "channels",
                     "no height channel Z, Y or R and not exactly one channel (channels: " +
                         channel_names(channels) + ")");
}

void require_full_resolution(const Imf::Channel& channel, const std::string& name,
                             const fs::path& path)
{
    if (channel.xSampling != 1 || channel.ySampling != 1)
        throw InputError(path.string(), "channels",
                         "channel " + name + " is subsampled, which basso does not read");
}

/// Raw bytes per pixel over all channels, for the size plausibility guard.
double bytes_per_pixel(const Imf::ChannelList& channels)
{
    double bytes = 0.0;
    for (auto it = channels.begin(); it != channels.end(); ++it) {
        const Imf::Channel& ch = it.channel();
        const double size = ch.type == Imf::HALF ? 2.0 : 4.0;
        bytes += size / (std::max(ch.xSampling, 1) * std::max(ch.ySampling, 1));
    }
    return std::max(bytes, 1.0);
}

void read_pixel_size(const Imf::Header& header, HeightField& field, const fs::path& path)
{
    const auto* attr = header.findTypedAttribute<Imf::DoubleAttribute>(pixel_attribute);
    if (!attr)
        return;
    const double pixel = attr->value();
    if (!std::isfinite(pixel) || pixel <= 0.0)
        throw InputError(path.string(), pixel_attribute,
                         "pixel size must be a positive number of mm, not " +
                             std::to_string(pixel));
    field.set_pixel(pixel);
    field.set_pixel_known(true);
}

HeightField read_exr_file(const fs::path& path, std::uintmax_t file_size,
                          std::optional<float> background, BackgroundHeights background_heights)
{
    limit_openexr_sizes();
    Imf::InputFile file(path.c_str());
    const Imf::Header& header = file.header();
    const Imath::Box2i window = header.dataWindow();
    const std::int64_t cols = std::int64_t(window.max.x) - window.min.x + 1;
    const std::int64_t rows = std::int64_t(window.max.y) - window.min.y + 1;
    const Imf::ChannelList& channels = header.channels();
    const std::string name = choose_channel(channels, path);
    require_full_resolution(*channels.findChannel(name), name, path);
    const Imf::Channel* alpha_channel = name == "A" ? nullptr : channels.findChannel("A");
    if (alpha_channel)
        require_full_resolution(*alpha_channel, "A", path);
    detail::check_claimed_size(rows, cols, bytes_per_pixel(channels), file_size, path);

    HeightField field(static_cast<int>(rows), static_cast<int>(cols));
    std::vector<float> alpha(alpha_channel ? field.size() : 0, 1.0f);
    Imf::FrameBuffer frame;
    frame.insert(name, Imf::Slice::Make(Imf::FLOAT, field.heights().data(), window));
    if (alpha_channel)
        frame.insert("A", Imf::Slice::Make(Imf::FLOAT, alpha.data(), window));
    file.setFrameBuffer(frame);
    file.readPixels(window.min.y, window.max.y);

    std::vector<std::uint8_t> by_alpha(alpha.size(), 0);
    for (std::size_t i = 0; i < alpha.size(); ++i)
        if (!(alpha[i] >= 0.5f)) // NaN counts as background too
            by_alpha[i] = 1;
    if (background_heights == BackgroundHeights::zeroed)
        for (std::size_t i = 0; i < alpha.size(); ++i)
            if (by_alpha[i])
                field.mask()[i] = 0;
    detail::apply_background(field, background);
    // Kept: the height was read with the cell counted as foreground (a
    // non-finite or `background` value made it background and 0 above).
    for (std::size_t i = 0; i < by_alpha.size(); ++i)
        if (by_alpha[i])
            field.mask()[i] = 0;
    read_pixel_size(header, field, path);
    return field;
}

void write_exr_file(const fs::path& temp, const HeightField& field,
                    BackgroundHeights background_heights)
{
    const int rows = field.rows();
    const int cols = field.cols();
    Imf::Header header(cols, rows);
    // Float heights barely compress, so the cheap run-length coding, which
    // still packs a background of zeros: measured on the 1600-px plaque job's
    // files, relief.exr writes in 0.057 s instead of ZIP level 1's 0.237 s and
    // is 6 % larger (6.5 MB), cut.exr in 0.064 s instead of 0.306 s, 36 %
    // larger (10.2 MB); both read faster. (PIZ: 0.47 s, 4 % smaller.)
    header.compression() = Imf::RLE_COMPRESSION;
    header.channels().insert("Y", Imf::Channel(Imf::FLOAT));
    header.channels().insert("A", Imf::Channel(Imf::HALF));
    if (field.pixel_known())
        header.insert(pixel_attribute, Imf::DoubleAttribute(field.pixel()));

    std::vector<float> heights(field.heights());
    std::vector<half> alpha(field.size());
    for (std::size_t i = 0; i < heights.size(); ++i) {
        const bool fg = field.mask()[i] != 0;
        if (!fg && (background_heights == BackgroundHeights::zeroed || !std::isfinite(heights[i])))
            heights[i] = 0.0f;
        alpha[i] = half(fg ? 1.0f : 0.0f);
    }
    const std::size_t row_floats = static_cast<std::size_t>(cols);
    Imf::FrameBuffer frame;
    frame.insert("Y", Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(heights.data()), sizeof(float),
                                 sizeof(float) * row_floats));
    frame.insert("A", Imf::Slice(Imf::HALF, reinterpret_cast<char*>(alpha.data()), sizeof(half),
                                 sizeof(half) * row_floats));
    Imf::OutputFile file(temp.c_str(), header);
    file.setFrameBuffer(frame);
    file.writePixels(rows);
}

} // namespace

HeightField read_exr(const fs::path& path, std::optional<float> background,
                     BackgroundHeights background_heights)
{
    const std::uintmax_t file_size = detail::input_file_size(path);
    try {
        return read_exr_file(path, file_size, background, background_heights);
    } catch (const basso::Error&) {
        throw;
    } catch (const std::exception& e) {
        throw InputError(path.string(), "not a readable OpenEXR file: " + first_line(e.what()));
    }
}

void write_exr(const fs::path& path, const HeightField& field, BackgroundHeights background_heights)
{
    detail::require_nonempty(field, path);
    basso::OutputFile out(path);
    try {
        write_exr_file(out.temp_path(), field, background_heights);
    } catch (const basso::Error&) {
        throw;
    } catch (const std::exception& e) {
        throw InputError(path.string(), "cannot write OpenEXR file: " + first_line(e.what()));
    }
    out.commit();
}

} // namespace basso::io
