#include "basso/core/error.hpp"
#include "basso/io/mesh.hpp"
#include "basso/io/rasterize.hpp"

#include "test_support.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>

using namespace basso;
using io::Mesh;
using io::RasterOptions;
using io::View;

namespace {

using Vec = std::array<double, 3>;

std::uint32_t add_vertex(Mesh& mesh, const Vec& v)
{
    mesh.vertices.push_back(v);
    return static_cast<std::uint32_t>(mesh.vertices.size() - 1);
}

/// Axis-aligned closed box [lo, hi], outward-facing triangles.
void add_box(Mesh& mesh, const Vec& lo, const Vec& hi)
{
    const std::uint32_t base = static_cast<std::uint32_t>(mesh.vertices.size());
    for (int i = 0; i < 8; ++i)
        add_vertex(mesh,
                   {(i & 1) ? hi[0] : lo[0], (i & 2) ? hi[1] : lo[1], (i & 4) ? hi[2] : lo[2]});
    const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                             {2, 6, 7, 3}, {1, 3, 7, 5}, {0, 4, 6, 2}};
    for (const auto& q : quads) {
        mesh.triangles.push_back({base + q[0], base + q[1], base + q[2]});
        mesh.triangles.push_back({base + q[0], base + q[2], base + q[3]});
    }
}

/// UV sphere of radius r around c with `rings` x `segments` quads.
Mesh uv_sphere(const Vec& c, double r, int rings, int segments)
{
    Mesh mesh;
    const double pi = std::acos(-1.0);
    for (int i = 0; i <= rings; ++i)
        for (int j = 0; j < segments; ++j) {
            const double theta = pi * i / rings, phi = 2 * pi * j / segments;
            add_vertex(mesh,
                       {c[0] + r * std::sin(theta) * std::cos(phi),
                        c[1] + r * std::sin(theta) * std::sin(phi), c[2] + r * std::cos(theta)});
        }
    auto at = [&](int i, int j) {
        return static_cast<std::uint32_t>(i * segments + (j % segments));
    };
    for (int i = 0; i < rings; ++i)
        for (int j = 0; j < segments; ++j) {
            mesh.triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
            mesh.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
        }
    return mesh;
}

/// Reference for the +z view: at each cell centre, the highest plane height
/// of the triangles that contain it, found by testing every triangle.
/// `ambiguous` marks cells within `eps` of some triangle's edge, where the
/// coverage may legitimately go either way.
struct Reference {
    std::vector<double> height; // -inf where nothing covers
    std::vector<bool> ambiguous;
};

Reference brute_force(const Mesh& mesh, const HeightField& field, double x0, double y0)
{
    const double eps = 1e-7;
    Reference ref{std::vector<double>(field.size(), -INFINITY),
                  std::vector<bool>(field.size(), false)};
    for (int r = 0; r < field.rows(); ++r)
        for (int c = 0; c < field.cols(); ++c) {
            const double px = x0 + field.x_of(c), py = y0 + field.y_of(r);
            const std::size_t i = field.index(r, c);
            for (const auto& t : mesh.triangles) {
                const Vec& a = mesh.vertices[t[0]];
                const Vec& b = mesh.vertices[t[1]];
                const Vec& d = mesh.vertices[t[2]];
                const double det = (b[0] - a[0]) * (d[1] - a[1]) - (d[0] - a[0]) * (b[1] - a[1]);
                if (std::abs(det) < 1e-12)
                    continue;
                const double l1 = ((px - a[0]) * (d[1] - a[1]) - (d[0] - a[0]) * (py - a[1])) / det;
                const double l2 = ((b[0] - a[0]) * (py - a[1]) - (px - a[0]) * (b[1] - a[1])) / det;
                const double l0 = 1 - l1 - l2;
                const double lo = std::min({l0, l1, l2});
                if (lo < -eps)
                    continue;
                if (lo < eps)
                    ref.ambiguous[i] = true;
                ref.height[i] = std::max(ref.height[i], l0 * a[2] + l1 * b[2] + l2 * d[2]);
            }
        }
    return ref;
}

/// Compares a +z raster with the brute-force reference. The grid's corner
/// is the mesh's bounding box corner (no margin).
void check_against_brute_force(const Mesh& mesh, const HeightField& field, double tolerance)
{
    double x0 = INFINITY, y0 = INFINITY;
    for (const auto& v : mesh.vertices) {
        x0 = std::min(x0, v[0]);
        y0 = std::min(y0, v[1]);
    }
    const Reference ref = brute_force(mesh, field, x0, y0);
    int compared = 0;
    for (int r = 0; r < field.rows(); ++r)
        for (int c = 0; c < field.cols(); ++c) {
            const std::size_t i = field.index(r, c);
            if (ref.ambiguous[i])
                continue;
            INFO("cell " << r << ", " << c);
            REQUIRE(field.foreground(r, c) == std::isfinite(ref.height[i]));
            if (field.foreground(r, c)) {
                REQUIRE(field.at(r, c) == Approx(ref.height[i]).margin(tolerance));
                ++compared;
            }
        }
    CHECK(compared > 0);
}

} // namespace

TEST_CASE("views parse from their names and print back")
{
    for (const char* name : {"+z", "-z", "+x", "-x", "+y", "-y"})
        CHECK(io::to_string(io::parse_view(name)) == name);
    CHECK(io::parse_view("Z") == View::pos_z);
    CHECK(io::parse_view("-Y") == View::neg_y);
    CHECK_THROWS_AS(io::parse_view("w"), InputError);
    CHECK_THROWS_AS(io::parse_view("+"), InputError);
    CHECK_THROWS_AS(io::parse_view(""), InputError);
}

TEST_CASE("every view is a rotation: east x north points at the viewer")
{
    const std::pair<View, Vec> views[] = {{View::pos_z, {0, 0, 1}}, {View::neg_z, {0, 0, -1}},
                                          {View::pos_x, {1, 0, 0}}, {View::neg_x, {-1, 0, 0}},
                                          {View::pos_y, {0, 1, 0}}, {View::neg_y, {0, -1, 0}}};
    for (const auto& [view, towards_viewer] : views) {
        INFO(io::to_string(view));
        // Rows of the map: the model direction of east, north and height.
        Vec axes[3];
        for (int k = 0; k < 3; ++k)
            for (int j = 0; j < 3; ++j) {
                Vec unit{0, 0, 0};
                unit[static_cast<std::size_t>(j)] = 1;
                axes[k][static_cast<std::size_t>(j)] =
                    io::view_coordinates(view, unit)[static_cast<std::size_t>(k)];
            }
        const Vec& e = axes[0];
        const Vec& n = axes[1];
        const Vec cross = {e[1] * n[2] - e[2] * n[1], e[2] * n[0] - e[0] * n[2],
                           e[0] * n[1] - e[1] * n[0]};
        CHECK(cross == towards_viewer);
        CHECK(axes[2] == towards_viewer);
    }
}

TEST_CASE("a tilted plane of two triangles rasterizes to its plane equation")
{
    // z = 5 + 0.3 x - 0.2 y over [0, 10] x [0, 8].
    auto plane = [](double x, double y) { return 5 + 0.3 * x - 0.2 * y; };
    Mesh mesh;
    for (const Vec& v : {Vec{0, 0, 0}, Vec{10, 0, 0}, Vec{10, 8, 0}, Vec{0, 8, 0}})
        add_vertex(mesh, {v[0], v[1], plane(v[0], v[1])});
    mesh.triangles = {{0, 1, 2}, {0, 2, 3}};
    RasterOptions options;
    options.width_px = 40;
    const HeightField field = io::rasterize(mesh, options);
    REQUIRE(field.cols() == 40);
    REQUIRE(field.rows() == 32);
    CHECK(field.pixel() == Approx(0.25));
    CHECK(field.pixel_known());
    for (int r = 0; r < field.rows(); ++r)
        for (int c = 0; c < field.cols(); ++c) {
            REQUIRE(field.foreground(r, c));
            const float expected = static_cast<float>(plane(field.x_of(c), field.y_of(r)));
            REQUIRE(field.at(r, c) == Approx(expected).epsilon(1e-7).margin(1e-6));
        }
}

TEST_CASE("pixel size and margin set the grid")
{
    Mesh mesh;
    add_box(mesh, {1, 2, 0}, {11, 7, 2});
    RasterOptions options;
    options.pixel_mm = 0.5;
    options.margin_px = 3;
    const HeightField field = io::rasterize(mesh, options);
    CHECK(field.cols() == 20 + 6);
    CHECK(field.rows() == 10 + 6);
    CHECK(field.pixel() == 0.5);
    CHECK(field.foreground_count() == 20 * 10);
    for (int r = 0; r < field.rows(); ++r)
        for (int c = 0; c < field.cols(); ++c) {
            const bool inside = r >= 3 && r < 13 && c >= 3 && c < 23;
            REQUIRE(field.foreground(r, c) == inside);
            REQUIRE(field.at(r, c) == (inside ? 2.0f : 0.0f));
        }
}

TEST_CASE("a box shows the face towards the viewer")
{
    Mesh mesh;
    add_box(mesh, {1, 2, -3}, {4, 5, 2});
    const std::pair<View, float> faces[] = {{View::pos_z, 2.0f}, {View::neg_z, 3.0f},
                                            {View::pos_x, 4.0f}, {View::neg_x, -1.0f},
                                            {View::pos_y, 5.0f}, {View::neg_y, -2.0f}};
    for (const auto& [view, height] : faces) {
        INFO(io::to_string(view));
        RasterOptions options;
        options.view = view;
        options.width_px = 30;
        const HeightField field = io::rasterize(mesh, options);
        CHECK(field.foreground_count() == field.size());
        CHECK(field.foreground_range().min == height);
        CHECK(field.foreground_range().max == height);
    }
}

TEST_CASE("each view puts the model where its viewer sees it")
{
    // Cubes of half-size 1 at the origin and 8 along +x, +y, +z.
    Mesh mesh;
    for (const Vec& c : {Vec{0, 0, 0}, Vec{8, 0, 0}, Vec{0, 8, 0}, Vec{0, 0, 8}})
        add_box(mesh, {c[0] - 1, c[1] - 1, c[2] - 1}, {c[0] + 1, c[1] + 1, c[2] + 1});
    struct Seen {
        double east, north; // picture position of a cube's centre
        float height;       // its face towards the viewer
    };
    struct Case {
        View view;
        double east_min, north_min; // picture bounding box corner
        Seen x_cube, y_cube, z_cube;
    };
    // Written out by hand from the table in rasterize.hpp.
    const Case cases[] = {
        {View::pos_z, -1, -1, {8, 0, 1}, {0, 8, 1}, {0, 0, 9}},
        {View::neg_z, -9, -1, {-8, 0, 1}, {0, 8, 1}, {0, 0, 1}}, // z cube hidden
        {View::pos_x, -1, -1, {0, 0, 9}, {8, 0, 1}, {0, 8, 1}},
        {View::neg_x, -9, -1, {0, 0, 1}, {-8, 0, 1}, {0, 8, 1}}, // x cube hidden
        {View::pos_y, -9, -1, {-8, 0, 1}, {0, 0, 9}, {0, 8, 1}},
        {View::neg_y, -1, -1, {8, 0, 1}, {0, 0, 1}, {0, 8, 1}}, // y cube hidden
    };
    for (const Case& k : cases) {
        INFO(io::to_string(k.view));
        RasterOptions options;
        options.view = k.view;
        options.width_px = 50; // 10 mm across: 0.2 mm pixels
        const HeightField field = io::rasterize(mesh, options);
        REQUIRE(field.rows() == 50);
        for (const Seen& s : {k.x_cube, k.y_cube, k.z_cube}) {
            const int col = static_cast<int>((s.east - k.east_min) / field.pixel());
            const int row =
                field.rows() - 1 - static_cast<int>((s.north - k.north_min) / field.pixel());
            INFO("east " << s.east << " north " << s.north << " -> row " << row << " col " << col);
            REQUIRE(field.foreground(row, col));
            CHECK(field.at(row, col) == s.height);
        }
        // The far corner of the L the cubes make (east +-8, north 8) is empty.
        const double far_east = k.x_cube.east != 0 ? k.x_cube.east : k.y_cube.east;
        const int col = static_cast<int>((far_east - k.east_min) / field.pixel());
        const int row = field.rows() - 1 - static_cast<int>((8 - k.north_min) / field.pixel());
        CHECK_FALSE(field.foreground(row, col));
    }
}

TEST_CASE("a tessellated sphere matches the exact planes of its triangles")
{
    const Mesh mesh = uv_sphere({3, -2, 1}, 10, 24, 48);
    RasterOptions options;
    options.width_px = 64;
    const HeightField field = io::rasterize(mesh, options);
    check_against_brute_force(mesh, field, 1e-5 * 20);
    // And it is close to the true sphere (chord error of the tessellation).
    const double pi = std::acos(-1.0);
    const double chord = 10 * (1 - std::cos(pi / 24)) * 2;
    for (int r = 0; r < field.rows(); ++r)
        for (int c = 0; c < field.cols(); ++c) {
            if (!field.foreground(r, c))
                continue;
            const double dx = field.x_of(c) - 10, dy = field.y_of(r) - 10;
            const double d2 = dx * dx + dy * dy;
            if (d2 < 81)
                REQUIRE(std::abs(field.at(r, c) - (1 + std::sqrt(100 - d2))) < chord);
        }
}

TEST_CASE("random triangle soups match a brute-force rasterizer")
{
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> coordinate(0.0, 10.0);
    for (int trial = 0; trial < 5; ++trial) {
        Mesh mesh;
        for (int t = 0; t < 60; ++t) {
            const std::uint32_t a =
                add_vertex(mesh, {coordinate(rng), coordinate(rng), coordinate(rng)});
            const std::uint32_t b =
                add_vertex(mesh, {coordinate(rng), coordinate(rng), coordinate(rng)});
            const std::uint32_t c =
                add_vertex(mesh, {coordinate(rng), coordinate(rng), coordinate(rng)});
            mesh.triangles.push_back({a, b, c});
        }
        RasterOptions options;
        options.width_px = 57;
        check_against_brute_force(mesh, io::rasterize(mesh, options), 1e-5 * 10);
    }
}

TEST_CASE("a finely split square leaves no hole on shared edges")
{
    // A 1 x 1 square split at random interior points into a fan of thin
    // triangles, and a regular grid whose vertices sit on cell centres.
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> inner(0.01, 0.99);
    Mesh mesh;
    const std::uint32_t centre = add_vertex(mesh, {inner(rng), inner(rng), 1});
    std::vector<Vec> rim;
    for (int i = 0; i < 200; ++i) {
        const double s = i / 50.0;
        const int side = i / 50;
        const double f = s - side;
        const Vec corners[4] = {{0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
        const Vec& p = corners[side];
        const Vec& q = corners[(side + 1) % 4];
        rim.push_back({p[0] + f * (q[0] - p[0]), p[1] + f * (q[1] - p[1]), 1});
    }
    for (std::size_t i = 0; i < rim.size(); ++i) {
        const std::uint32_t a = add_vertex(mesh, rim[i]);
        const std::uint32_t b = add_vertex(mesh, rim[(i + 1) % rim.size()]);
        mesh.triangles.push_back({centre, a, b});
    }
    for (int width : {7, 50, 100, 333}) {
        RasterOptions options;
        options.width_px = width;
        const HeightField field = io::rasterize(mesh, options);
        INFO("width " << width);
        CHECK(field.foreground_count() == field.size());
    }
}

TEST_CASE("rasterize refuses bad meshes and options")
{
    Mesh mesh;
    CHECK_THROWS_AS(io::rasterize(mesh), InputError);
    add_box(mesh, {0, 0, 0}, {1, 1, 1});
    RasterOptions options;
    options.width_px = 0;
    CHECK_THROWS_AS(io::rasterize(mesh, options), InputError);
    options.width_px = 10;
    options.pixel_mm = -1;
    CHECK_THROWS_AS(io::rasterize(mesh, options), InputError);
    options.pixel_mm = 1e-9; // 1e9 columns
    CHECK_THROWS_AS(io::rasterize(mesh, options), InputError);
    options.pixel_mm = 0;
    options.margin_px = -1;
    CHECK_THROWS_AS(io::rasterize(mesh, options), InputError);
    options.margin_px = 0;
    CHECK(io::rasterize(mesh, options).cols() == 10);

    Mesh nan_mesh = mesh;
    nan_mesh.vertices[3][2] = std::numeric_limits<double>::quiet_NaN();
    CHECK_THROWS_AS(io::rasterize(nan_mesh, options), InputError);
    Mesh bad_index = mesh;
    bad_index.triangles[0][1] = 99;
    CHECK_THROWS_AS(io::rasterize(bad_index, options), InputError);

    // A wall in the plane x = 0 has no width seen from +z.
    Mesh wall;
    for (const Vec& v : {Vec{0, 0, 0}, Vec{0, 1, 0}, Vec{0, 1, 1}})
        add_vertex(wall, v);
    wall.triangles = {{0, 1, 2}};
    CHECK_THROWS_AS(io::rasterize(wall, options), InputError);
}

TEST_CASE("the armadillo reads and rasterizes from every side")
{
    const Mesh mesh = io::read_mesh(test::cgal_data_path("armadillo.off"));
    double z_lo = INFINITY, z_hi = -INFINITY;
    for (const auto& v : mesh.vertices) {
        z_lo = std::min(z_lo, v[2]);
        z_hi = std::max(z_hi, v[2]);
    }
    for (View view :
         {View::pos_z, View::neg_z, View::pos_x, View::neg_x, View::pos_y, View::neg_y}) {
        INFO(io::to_string(view));
        RasterOptions options;
        options.view = view;
        options.width_px = 300;
        options.margin_px = 2;
        const HeightField field = io::rasterize(mesh, options);
        const double fraction = double(field.foreground_count()) / double(field.size());
        CHECK(fraction > 0.2);
        CHECK(fraction < 0.9);
        if (view == View::pos_z) {
            CHECK(field.foreground_range().max <= z_hi + 1e-4);
            CHECK(field.foreground_range().min >= z_lo - 1e-4);
        }
    }
}
