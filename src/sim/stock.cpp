#include "basso/sim/stock.hpp"

#include "basso/core/error.hpp"
#include "basso/core/units.hpp"

#include <cmath>

namespace basso::sim {

namespace {

int cells(double size, double pixel)
{
    const double n = size / pixel;
    const double rounded = std::round(n);
    return static_cast<int>(std::abs(n - rounded) < 1e-6 ? rounded : std::ceil(n));
}

} // namespace

int StockSpec::cols() const
{
    return cells(width, pixel);
}
int StockSpec::rows() const
{
    return cells(height, pixel);
}

StockSpec parse_stock_size(const std::string& text, const std::string& source)
{
    StockSpec stock;
    double* parts[3] = {&stock.width, &stock.height, &stock.thickness};
    std::size_t begin = 0;
    for (int i = 0; i < 3; ++i) {
        const std::size_t x = text.find_first_of("xX", begin);
        if ((i < 2) == (x == std::string::npos))
            throw InputError(source, "expected WxHxT in mm (e.g. 80x60x10), got '" + text + "'");
        const std::string part = text.substr(begin, i < 2 ? x - begin : std::string::npos);
        *parts[i] = require_positive(parse_number(part, source), source);
        begin = x + 1;
    }
    return stock;
}

void check_stock(const StockSpec& stock, const std::string& source)
{
    require_positive(stock.pixel, source);
    require_positive(stock.width, source);
    require_positive(stock.height, source);
    require_positive(stock.thickness, source);
    const double cols = std::ceil(stock.width / stock.pixel);
    const double rows = std::ceil(stock.height / stock.pixel);
    if (cols > max_grid_side || rows > max_grid_side)
        throw InputError(source, "stock of " + std::to_string(static_cast<long long>(cols)) +
                                     " x " + std::to_string(static_cast<long long>(rows)) +
                                     " cells is too large (at most " +
                                     std::to_string(max_grid_side) + " a side)");
    check_grid_size(stock.rows(), stock.cols(), source);
}

HeightField make_stock_map(const StockSpec& stock)
{
    HeightField map(stock.rows(), stock.cols(), stock.pixel, 0.0f);
    map.set_pixel_known(true);
    return map;
}

double estimated_simulation_bytes(const StockSpec& stock, double target_cells)
{
    const double cells = static_cast<double>(stock.cols()) * stock.rows();
    return 15.0 * (cells + target_cells) + 10e6;
}

} // namespace basso::sim
