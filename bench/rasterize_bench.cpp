// Rasterization timings as JSON lines:
//   {"bench":"rasterize","model":...,"triangles":...,"width_px":...,"seconds":...}
// Usage: rasterize_bench [MESH_FILE ...]   (generated models always run)
// Each figure is the best of 5 runs, on all OpenMP threads.
#include "basso/io/mesh.hpp"
#include "basso/io/rasterize.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <exception>
#include <omp.h>
#include <random>
#include <string>

using basso::io::Mesh;

namespace {

/// UV sphere of radius 50 with 2 * rings * segments triangles.
Mesh sphere(int rings, int segments)
{
    Mesh mesh;
    const double pi = std::acos(-1.0);
    for (int i = 0; i <= rings; ++i)
        for (int j = 0; j < segments; ++j) {
            const double t = pi * i / rings, p = 2 * pi * j / segments;
            mesh.vertices.push_back(
                {50 * std::sin(t) * std::cos(p), 50 * std::sin(t) * std::sin(p), 50 * std::cos(t)});
        }
    auto at = [&](int i, int j) { return static_cast<std::uint32_t>(i * segments + j % segments); };
    for (int i = 0; i < rings; ++i)
        for (int j = 0; j < segments; ++j) {
            mesh.triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
            mesh.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
        }
    return mesh;
}

/// Random terrain: an n x n grid of heights (seeded), 2 (n-1)^2 triangles.
Mesh terrain(int n)
{
    Mesh mesh;
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> noise(-0.2, 0.2);
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
            mesh.vertices.push_back(
                {j * 0.1, i * 0.1, std::sin(i * 0.05) * std::cos(j * 0.03) * 5 + noise(rng)});
    auto at = [&](int i, int j) { return static_cast<std::uint32_t>(i * n + j); };
    for (int i = 0; i + 1 < n; ++i)
        for (int j = 0; j + 1 < n; ++j) {
            mesh.triangles.push_back({at(i, j), at(i, j + 1), at(i + 1, j + 1)});
            mesh.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i + 1, j)});
        }
    return mesh;
}

void run(const std::string& model, const Mesh& mesh, int width_px)
{
    basso::io::RasterOptions options;
    options.width_px = width_px;
    double best = 1e30, best_cpu = 1e30;
    std::size_t foreground = 0;
    for (int repeat = 0; repeat < 5; ++repeat) {
        const auto start = std::chrono::steady_clock::now();
        const std::clock_t cpu_start = std::clock();
        const basso::HeightField field = basso::io::rasterize(mesh, options);
        const std::chrono::duration<double> took = std::chrono::steady_clock::now() - start;
        best = std::min(best, took.count());
        // CPU time of all threads: on a busy machine wall time says little.
        best_cpu = std::min(best_cpu, double(std::clock() - cpu_start) / CLOCKS_PER_SEC);
        foreground = field.foreground_count();
    }
    std::printf("{\"bench\":\"rasterize\",\"model\":\"%s\",\"triangles\":%zu,\"width_px\":%d,"
                "\"threads\":%d,\"foreground\":%zu,\"seconds\":%.4f,\"cpu_seconds\":%.4f}\n",
                model.c_str(), mesh.triangles.size(), width_px, omp_get_max_threads(), foreground,
                best, best_cpu);
    std::fflush(stdout);
}

} // namespace

int main(int argc, char** argv)
{
    try {
        const Mesh ball = sphere(500, 1000); // 1,000,000 triangles
        run("sphere", ball, 2000);
        run("sphere", ball, 4000);
        const Mesh land = terrain(708); // 1,000,018 triangles
        run("terrain", land, 2000);
        for (int i = 1; i < argc; ++i) {
            const Mesh mesh = basso::io::read_mesh(argv[i]);
            run(argv[i], mesh, 2000);
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "rasterize_bench: %s\n", e.what());
        return 1;
    }
    return 0;
}
