// Generates the example models that ship with basso, so they are basso's own
// work and licence-clean:
//   examples/models/medallion.stl  a spiral sea shell with growth ribs and
//                                  spiral cords, 77 x 68 mm, 35 mm high
//   examples/models/rosette.png    a depth image (16-bit grey, 0 = background):
//                                  a twelve-petal rosette in a beaded rim,
//                                  for the depth-image example job
// Usage: make_example_models [OUTPUT_FOLDER]   (default examples/models)
#include "basso/core/height_field.hpp"
#include "basso/io/mesh.hpp"
#include "basso/io/png.hpp"

#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>

using basso::io::Mesh;

namespace {

const double pi = std::acos(-1.0);

struct ShellShape {
    double turns = 3.5;       // whorls from apex to aperture
    double growth = 0.12;     // log-spiral rate: R(u) = r0 exp(growth u)
    double outer_radius = 34; // centreline radius at the aperture (mm)
    double tube = 0.40;       // tube radius / centreline radius
    double spire = 24;        // apex height above the last whorl (mm)
    int ribs_per_turn = 14;   // growth ribs across the tube
    int cords = 7;            // spiral cords along the tube
    int samples_u = 420;      // along the spiral
    int samples_v = 44;       // around the tube
};

/// Point on the shell surface: u along the spiral (radians), v around the tube.
std::array<double, 3> shell_point(const ShellShape& s, double u, double v)
{
    const double u_end = 2 * pi * s.turns;
    const double r0 = s.outer_radius * std::exp(-s.growth * u_end);
    const double big_r = r0 * std::exp(s.growth * u);
    const double rib = std::pow(std::max(0.0, std::sin(s.ribs_per_turn * u)), 6.0);
    const double cord = std::cos(s.cords * v);
    // Ribs stand 10 % proud, cords 3 %.
    double r = s.tube * big_r * (1 + 0.10 * rib + 0.03 * cord);
    // The aperture flares like a real shell's lip, then both ends round off
    // to a point, so the surface is closed without flat caps.
    const double lip = std::max(0.0, (u - (u_end - 1.5)) / 1.5);
    r *= 1 + 0.15 * lip * lip;
    const double to_apex = std::min(1.0, u / 0.6);
    const double to_lip = std::min(1.0, (u_end - u) / 0.8);
    r *= std::sqrt(1 - (1 - to_apex) * (1 - to_apex)) * std::sqrt(1 - (1 - to_lip) * (1 - to_lip));
    const double centre_z = s.spire * (1 - big_r / s.outer_radius);
    const double radial = big_r + r * std::cos(v);
    return {radial * std::cos(u), radial * std::sin(u), centre_z + r * std::sin(v)};
}

Mesh make_shell(const ShellShape& s)
{
    Mesh mesh;
    const int nu = s.samples_u, nv = s.samples_v;
    const double u_end = 2 * pi * s.turns;
    for (int i = 0; i <= nu; ++i)
        for (int j = 0; j < nv; ++j)
            mesh.vertices.push_back(shell_point(s, u_end * i / nu, 2 * pi * j / nv));
    auto at = [&](int i, int j) { return static_cast<std::uint32_t>(i * nv + (j % nv)); };
    for (int i = 0; i < nu; ++i)
        for (int j = 0; j < nv; ++j) {
            mesh.triangles.push_back({at(i, j), at(i, j + 1), at(i + 1, j + 1)});
            mesh.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i + 1, j)});
        }
    // The radius is 0 at both ends: each end ring is one point, so the tube
    // is closed already.
    return mesh;
}

/// Signed volume (divergence theorem); negative means inward-facing triangles.
double signed_volume(const Mesh& mesh)
{
    double volume = 0;
    for (const auto& t : mesh.triangles) {
        const auto& a = mesh.vertices[t[0]];
        const auto& b = mesh.vertices[t[1]];
        const auto& c = mesh.vertices[t[2]];
        volume += (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
                   a[2] * (b[0] * c[1] - b[1] * c[0])) /
                  6.0;
    }
    return volume;
}

/// Height (arbitrary units, > 0) of the rosette at (x, y) in [-1, 1]^2, or
/// -1 outside its disk (background).
double rosette_height(double x, double y)
{
    const double r = std::hypot(x, y), a = std::atan2(y, x);
    if (r > 0.98)
        return -1;
    // A beaded rim: a torus ring with 48 beads on it.
    const double rim_d = (r - 0.90) / 0.07;
    const double beads = 0.5 + 0.5 * std::cos(48 * a);
    const double rim = rim_d * rim_d < 1 ? (0.25 + 0.1 * beads) * std::sqrt(1 - rim_d * rim_d) : 0;
    // Twelve petals that curl slightly with the radius, over a low dome.
    const double dome = 0.15 * std::sqrt(std::max(0.0, 1 - r * r));
    const double phase = 12 * a + 3 * r;
    const double petal =
        std::pow(std::max(0.0, std::cos(phase / 2)), 4) * std::sin(pi * std::min(1.0, r / 0.82));
    const double vein = 0.02 * std::cos(40 * r) * petal;
    const double centre = r < 0.16 ? 0.3 * std::sqrt(1 - (r / 0.16) * (r / 0.16)) : 0;
    return 0.05 + dome + std::max(0.0, 0.45 * petal + vein) + std::max(rim, centre);
}

void write_rosette(const std::filesystem::path& path, int size)
{
    basso::HeightField field(size, size, 1.0, 0.0f);
    double top = 0;
    for (int r = 0; r < size; ++r)
        for (int c = 0; c < size; ++c) {
            const double h = rosette_height(2.0 * (c + 0.5) / size - 1, 1 - 2.0 * (r + 0.5) / size);
            field.at(r, c) = static_cast<float>(std::max(0.0, h));
            field.set_foreground(r, c, h >= 0);
            top = std::max(top, h);
        }
    basso::io::write_png16(path, field, 0.0, top);
    std::printf("{\"model\":\"%s\",\"pixels\":%d}\n", path.string().c_str(), size * size);
}

} // namespace

int main(int argc, char** argv)
{
    try {
        const std::filesystem::path folder = argc > 1 ? argv[1] : "examples/models";
        std::filesystem::create_directories(folder);
        Mesh shell = make_shell(ShellShape{});
        if (signed_volume(shell) < 0)
            for (auto& t : shell.triangles)
                std::swap(t[1], t[2]);
        const auto path = folder / "medallion.stl";
        basso::io::write_mesh_stl(path, shell);
        std::printf("{\"model\":\"%s\",\"triangles\":%zu,\"volume_mm3\":%.1f}\n",
                    path.string().c_str(), shell.triangles.size(), signed_volume(shell));
        write_rosette(folder / "rosette.png", 480);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "make_example_models: %s\n", e.what());
        return 1;
    }
    return 0;
}
