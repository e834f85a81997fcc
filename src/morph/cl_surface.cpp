#include "basso/morph/cl_surface.hpp"

#include "dilate.hpp"

#include "basso/core/error.hpp"

#include <algorithm>
#include <limits>
#include <utility>

namespace basso::morph {

namespace {

constexpr float minus_infinity = -std::numeric_limits<float>::infinity();

/// An empty grid (margin cells background) with the input's pixel size and
/// the input's mask in the middle.
HeightField framed_like(const HeightField& field, int margin, float fill)
{
    const int rows = field.rows() + 2 * margin;
    const int cols = field.cols() + 2 * margin;
    check_grid_size(rows, cols, "cl surface");
    HeightField out(rows, cols, field.pixel(), fill);
    out.set_pixel_known(field.pixel_known());
    if (margin > 0)
        std::fill(out.mask().begin(), out.mask().end(), std::uint8_t{0});
    for (int r = 0; r < field.rows(); ++r)
        std::copy_n(
            field.mask().begin() + static_cast<std::ptrdiff_t>(field.index(r, 0)), field.cols(),
            out.mask().begin() + static_cast<std::ptrdiff_t>(out.index(r + margin, margin)));
    return out;
}

/// The CL surface with `margin` cells around the grid. arg (may be null):
/// for each CL cell, the index of a grid cell the tool touches there.
HeightField cl_with_margin(const HeightField& field, const float* heights,
                           const Footprint& footprint, int margin, std::vector<int>* arg)
{
    HeightField cl = framed_like(field, margin, minus_infinity);
    if (arg)
        arg->assign(cl.size(), -1);
    detail::dilate(heights, field.rows(), field.cols(), margin, footprint, cl.heights().data(),
                   arg ? arg->data() : nullptr, cl.rows(), cl.cols());
    return cl;
}

/// M from the CL surface extended by the footprint's reach: a min-plus
/// dilation, done as the max-plus one on -CL (negated in place: the caller
/// is done with it). A cell the tool touches from some position is left
/// exactly as it is (M <= CL + t = h there, and M >= h always), so only the
/// cells no position touches are computed.
HeightField open_from_extended(const HeightField& field, const float* heights,
                               HeightField& cl_extended, const std::vector<int>& touching,
                               const Footprint& footprint)
{
    // Plain loops on every thread: on two cores these serial steps were a
    // tenth of the time.
    const std::size_t cells = field.size();
    std::vector<std::uint8_t> untouched(cells, 1);
    for (std::size_t q = 0; q < touching.size(); ++q) // scattered writes: serial
        if (touching[q] >= 0)
            untouched[static_cast<std::size_t>(touching[q])] = 0;
    const int margin = footprint.reach();
    const detail::RowIntervals wanted =
        detail::intervals_of(untouched, field.rows(), field.cols(), 2 * margin + 1);
    float* negated = cl_extended.heights().data();
    const std::ptrdiff_t extended_size = static_cast<std::ptrdiff_t>(cl_extended.size());
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < extended_size; ++i)
        negated[i] = negated[i] == minus_infinity ? minus_infinity : -negated[i];
    HeightField opened = framed_like(field, 0, minus_infinity);
    detail::dilate(negated, cl_extended.rows(), cl_extended.cols(), -margin, footprint,
                   opened.heights().data(), nullptr, opened.rows(), opened.cols(), &wanted);
    float* out = opened.heights().data();
    const std::ptrdiff_t size = static_cast<std::ptrdiff_t>(cells);
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < size; ++i)
        out[i] = untouched[i] ? -out[i] : heights[i];
    return opened;
}

HeightField crop(const HeightField& extended, const HeightField& like, int margin)
{
    HeightField out = framed_like(like, 0, 0.0f);
#pragma omp parallel for schedule(static)
    for (int r = 0; r < like.rows(); ++r)
        std::copy_n(extended.heights().begin() +
                        static_cast<std::ptrdiff_t>(extended.index(r + margin, margin)),
                    like.cols(),
                    out.heights().begin() + static_cast<std::ptrdiff_t>(out.index(r, 0)));
    return out;
}

} // namespace

HeightField cl_surface(const HeightField& field, const tool::Cutter& cutter, int margin_px)
{
    if (margin_px < 0)
        throw InputError("cl surface", "margin must be >= 0 cells");
    std::vector<float> storage;
    const float* heights = detail::material_heights(field, "cl surface", storage);
    return cl_with_margin(field, heights, Footprint(cutter, field.pixel()), margin_px, nullptr);
}

namespace {

/// The opening, and into `cl` (when given) the CL surface on the input grid:
/// the extended CL surface is computed once for both (cropped before the
/// opening negates it in place).
HeightField open_field(const HeightField& field, const tool::Cutter& cutter, HeightField* cl)
{
    std::vector<float> storage;
    const float* heights = detail::material_heights(field, "cl surface", storage);
    const Footprint footprint(cutter, field.pixel());
    std::vector<int> touching;
    HeightField extended = cl_with_margin(field, heights, footprint, footprint.reach(), &touching);
    if (cl)
        *cl = crop(extended, field, footprint.reach());
    return open_from_extended(field, heights, extended, touching, footprint);
}

} // namespace

HeightField opening(const HeightField& field, const tool::Cutter& cutter)
{
    return open_field(field, cutter, nullptr); // no copy of the CL surface
}

Machinable machinable(const HeightField& field, const tool::Cutter& cutter)
{
    Machinable m;
    m.opened = open_field(field, cutter, &m.cl);
    return m;
}

double estimated_machinable_bytes(double rows, double cols, double reach_cells)
{
    return 27.0 * (rows + 2.0 * reach_cells) * (cols + 2.0 * reach_cells) + 8e6;
}

} // namespace basso::morph
