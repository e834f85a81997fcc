#include "view_data.hpp"

#include "basso/core/error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace basso::cli {

namespace {

constexpr char alphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

void put_u16(std::string& out, std::uint16_t v)
{
    out.push_back(static_cast<char>(v & 0xff));
    out.push_back(static_cast<char>(v >> 8));
}

std::uint16_t level(double v, double lo, double hi)
{
    if (!(hi > lo))
        return 0;
    const double q = std::round((v - lo) / (hi - lo) * 65534.0);
    return static_cast<std::uint16_t>(std::clamp(q, 0.0, 65534.0));
}

bool is_break(const Vec3& p)
{
    return std::isnan(p.x);
}

const Vec3 break_point{std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0};

double distance_to_segment(const Vec3& p, const Vec3& a, const Vec3& b)
{
    const Vec3 ab{b.x - a.x, b.y - a.y, b.z - a.z};
    const Vec3 ap{p.x - a.x, p.y - a.y, p.z - a.z};
    const double len2 = ab.x * ab.x + ab.y * ab.y + ab.z * ab.z;
    const double t =
        len2 > 0 ? std::clamp((ap.x * ab.x + ap.y * ab.y + ap.z * ab.z) / len2, 0.0, 1.0) : 0.0;
    const double dx = ap.x - t * ab.x, dy = ap.y - t * ab.y, dz = ap.z - t * ab.z;
    return std::sqrt(dx * dx + dy * dy + dz * dz);
}

/// Douglas-Peucker on points[from, to] (inclusive), appending the kept
/// points after `from` to `out`; iterative, so long raster lines cannot
/// overflow the stack.
void simplify(const std::vector<Vec3>& points, std::size_t from, std::size_t to, double tolerance,
              std::vector<Vec3>& out)
{
    std::vector<char> keep(to - from + 1, 0);
    keep.front() = keep.back() = 1;
    std::vector<std::pair<std::size_t, std::size_t>> stack{{from, to}};
    while (!stack.empty()) {
        const auto [a, b] = stack.back();
        stack.pop_back();
        double worst = -1.0;
        std::size_t at = a;
        for (std::size_t i = a + 1; i < b; ++i) {
            const double d = distance_to_segment(points[i], points[a], points[b]);
            if (d > worst)
                worst = d, at = i;
        }
        if (worst > tolerance) {
            keep[at - from] = 1;
            stack.push_back({a, at});
            stack.push_back({at, b});
        }
    }
    for (std::size_t i = from; i <= to; ++i)
        if (keep[i - from])
            out.push_back(points[i]);
}

/// Appends polyline `line` simplified, then a break.
void add_polyline(const std::vector<Vec3>& line, double tolerance, std::vector<Vec3>& out)
{
    if (line.size() < 2)
        return;
    simplify(line, 0, line.size() - 1, tolerance, out);
    out.push_back(break_point);
}

Vec3 tip(const Vec3& p, const gcode::Motion& m)
{
    return {p.x, p.y, p.z - m.tool_length};
}

} // namespace

std::string base64(const std::string& bytes)
{
    // Into a buffer of the final size (a job's page encodes 20 MB: its
    // previews and surfaces), four characters per three bytes.
    // Each group of three bytes on its own, on all threads (report.html is
    // written after the other outputs, by one thread).
    std::string out((bytes.size() + 2) / 3 * 4, '=');
    const auto* b = reinterpret_cast<const unsigned char*>(bytes.data());
    const auto groups = static_cast<std::ptrdiff_t>(bytes.size() / 3);
#pragma omp parallel for schedule(static) if (groups > (1 << 18))
    for (std::ptrdiff_t g = 0; g < groups; ++g) {
        const std::size_t i = 3 * static_cast<std::size_t>(g);
        char* o = out.data() + 4 * static_cast<std::size_t>(g);
        const unsigned v = unsigned(b[i]) << 16 | unsigned(b[i + 1]) << 8 | b[i + 2];
        o[0] = alphabet[(v >> 18) & 63];
        o[1] = alphabet[(v >> 12) & 63];
        o[2] = alphabet[(v >> 6) & 63];
        o[3] = alphabet[v & 63];
    }
    const std::size_t i = 3 * static_cast<std::size_t>(groups);
    char* o = out.data() + 4 * static_cast<std::size_t>(groups);
    if (i < bytes.size()) { // one or two bytes left: '=' pads the rest
        const unsigned v =
            unsigned(b[i]) << 16 | (i + 1 < bytes.size() ? unsigned(b[i + 1]) << 8 : 0u);
        o[0] = alphabet[(v >> 18) & 63];
        o[1] = alphabet[(v >> 12) & 63];
        if (i + 1 < bytes.size())
            o[2] = alphabet[(v >> 6) & 63];
    }
    return out;
}

std::string base64_decode(const std::string& text)
{
    std::string out;
    unsigned v = 0;
    int bits = 0;
    for (const char ch : text) {
        if (ch == '=' || ch == '\n' || ch == '\r' || ch == ' ')
            continue;
        const char* at = std::find(alphabet, alphabet + 64, ch);
        if (at == alphabet + 64)
            throw InputError("base64", "not a base64 character");
        v = (v << 6) | unsigned(at - alphabet);
        bits += 6;
        if (bits >= 8) {
            bits -= 8;
            out.push_back(static_cast<char>((v >> bits) & 0xff));
        }
    }
    return out;
}

Decimation decimate(int rows, int cols, std::size_t max_vertices)
{
    Decimation d;
    const auto count = [&](int s) {
        return std::size_t((rows + s - 1) / s) * std::size_t((cols + s - 1) / s);
    };
    while (count(d.stride) > std::max<std::size_t>(max_vertices, 1) && d.stride < rows + cols)
        ++d.stride;
    d.rows = (rows + d.stride - 1) / d.stride;
    d.cols = (cols + d.stride - 1) / d.stride;
    return d;
}

Quantised quantise(const std::vector<float>& values)
{
    double lo = 1e300, hi = -1e300;
    for (const float v : values)
        if (std::isfinite(v))
            lo = std::min(lo, double(v)), hi = std::max(hi, double(v));
    Quantised q;
    if (lo > hi)
        lo = hi = 0.0;
    q.lo = lo;
    q.step = (hi - lo) / 65534.0;
    q.bytes.resize(values.size() * 2);
    for (std::size_t i = 0; i < values.size(); ++i) { // little-endian, as put_u16
        const float v = values[i];
        const std::uint16_t u = std::isfinite(v) ? level(v, lo, hi) : no_height;
        q.bytes[2 * i] = static_cast<char>(u & 0xff);
        q.bytes[2 * i + 1] = static_cast<char>(u >> 8);
    }
    return q;
}

std::vector<float> sample_vertices(const HeightField& field, const Decimation& d, bool masked)
{
    std::vector<float> out(std::size_t(d.rows) * std::size_t(d.cols));
    for (int i = 0; i < d.rows; ++i)
        for (int j = 0; j < d.cols; ++j) {
            const int r = i * d.stride, c = j * d.stride;
            const bool none = masked && !field.foreground(r, c);
            out[std::size_t(i) * std::size_t(d.cols) + std::size_t(j)] =
                none ? std::numeric_limits<float>::quiet_NaN() : field.at(r, c);
        }
    return out;
}

PathLines path_lines(const gcode::Program& program, int tool, double tolerance_mm)
{
    PathLines out;
    std::vector<Vec3> line; // the cutting polyline being collected
    bool after_rapid = false;
    for (const gcode::Motion& m : program.motions) {
        if (m.kind == gcode::MotionKind::dwell || (tool >= 0 && m.tool != tool))
            continue;
        if (m.kind == gcode::MotionKind::rapid) {
            add_polyline(line, tolerance_mm, out.feed);
            line.clear();
            if (!after_rapid)
                out.rapid.push_back(tip(m.start, m));
            out.rapid.push_back(tip(m.end, m));
            after_rapid = true;
            continue;
        }
        if (after_rapid)
            out.rapid.push_back(break_point);
        after_rapid = false;
        if (line.empty())
            line.push_back(tip(m.start, m));
        for (const Vec3& p : gcode::linearize(m, tolerance_mm * 0.5))
            line.push_back(tip(p, m));
    }
    add_polyline(line, tolerance_mm, out.feed);
    if (after_rapid)
        out.rapid.push_back(break_point);
    return out;
}

std::size_t point_count(const PathLines& lines)
{
    std::size_t n = 0;
    for (const auto* v : {&lines.feed, &lines.rapid})
        n += std::size_t(
            std::count_if(v->begin(), v->end(), [](const Vec3& p) { return !is_break(p); }));
    return n;
}

void Box::add(const std::vector<Vec3>& points)
{
    for (const Vec3& p : points)
        if (!is_break(p)) {
            lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
            hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
        }
}

std::string quantise_points(const std::vector<Vec3>& points, const Box& box)
{
    std::string out;
    out.reserve(points.size() * 6);
    for (const Vec3& p : points) {
        if (is_break(p)) {
            for (int k = 0; k < 3; ++k)
                put_u16(out, no_height);
            continue;
        }
        put_u16(out, level(p.x, box.lo.x, box.hi.x));
        put_u16(out, level(p.y, box.lo.y, box.hi.y));
        put_u16(out, level(p.z, box.lo.z, box.hi.z));
    }
    return out;
}

} // namespace basso::cli
