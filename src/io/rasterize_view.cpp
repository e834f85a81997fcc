// The six orthographic views: names and the model -> picture axis mapping
// (the table in rasterize.hpp).
#include "basso/io/rasterize.hpp"

#include "basso/core/error.hpp"

#include <algorithm>
#include <cctype>

namespace basso::io {

View parse_view(std::string_view text, const std::string& source)
{
    std::string key(text);
    std::transform(key.begin(), key.end(), key.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (key.size() == 1)
        key = "+" + key;
    static const std::pair<const char*, View> names[] = {{"+z", View::pos_z}, {"-z", View::neg_z},
                                                         {"+x", View::pos_x}, {"-x", View::neg_x},
                                                         {"+y", View::pos_y}, {"-y", View::neg_y}};
    for (const auto& [name, view] : names)
        if (key == name)
            return view;
    throw InputError(source,
                     "view '" + std::string(text) + "' is not one of +z, -z, +x, -x, +y, -y");
}

std::string to_string(View view)
{
    switch (view) {
    case View::pos_z:
        return "+z";
    case View::neg_z:
        return "-z";
    case View::pos_x:
        return "+x";
    case View::neg_x:
        return "-x";
    case View::pos_y:
        return "+y";
    case View::neg_y:
        return "-y";
    }
    return "?";
}

std::array<double, 3> view_coordinates(View view, const std::array<double, 3>& p) noexcept
{
    const double x = p[0], y = p[1], z = p[2];
    switch (view) {
    case View::pos_z:
        return {x, y, z};
    case View::neg_z:
        return {-x, y, -z};
    case View::pos_x:
        return {y, z, x};
    case View::neg_x:
        return {-y, z, -x};
    case View::pos_y:
        return {-x, z, y};
    case View::neg_y:
        return {x, z, -y};
    }
    return {x, y, z};
}

} // namespace basso::io
