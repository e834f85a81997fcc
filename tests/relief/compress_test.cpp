#include "basso/core/error.hpp"
#include "basso/relief/compress.hpp"
#include "relief_fixtures.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

using namespace basso;
using relief::Method;
using relief::ReliefParams;
using test::relief::band_rms;
using test::relief::detail_rms;
using test::relief::sample;

namespace {

const double no_model = std::numeric_limits<double>::quiet_NaN(); // background
const double inf = std::numeric_limits<double>::infinity();

// Zero value and zero slope on its silhouette (a circle of radius 0.8).
double smooth_bump(double x, double y)
{
    const double t = 1 - (x * x + y * y) / 0.64;
    return t > 0 ? 100 * t * t : no_model;
}

// A dome with ripples of two sizes, a step at x = 0.2 and a blob: what a model has.
double model(double x, double y)
{
    const double rr = x * x + y * y;
    if (rr >= 0.72)
        return no_model;
    double h = 200 * std::sqrt(0.72 - rr) + 3 * std::sin(30 * x) * std::sin(27 * y) +
               1.5 * std::sin(70 * x + 20 * y);
    h += x > 0.2 ? 60 : 0;
    return h + 25 * std::exp(-((x + 0.35) * (x + 0.35) + (y - 0.3) * (y - 0.3)) * 60);
}

HeightField model_field(int n)
{
    return sample(n, n, model);
}

// The model without its step: a dome with ripples and a blob.
double rippled_dome(double x, double y)
{
    return model(x, y) - (x > 0.2 ? 60 : 0);
}

// Bilinear sample of a relief divided by `range` at [-1, 1]^2 point (x, y).
double normalised_at(const HeightField& h, double range, double x, double y)
{
    const double fc = (x + 1) / 2 * h.cols() - 0.5, fr = (y + 1) / 2 * h.rows() - 0.5;
    const int c = std::clamp(int(fc), 0, h.cols() - 2), r = std::clamp(int(fr), 0, h.rows() - 2);
    const double a = fc - c, b = fr - r;
    const double v = (1 - a) * (1 - b) * h.at(r, c) + a * (1 - b) * h.at(r, c + 1) +
                     (1 - a) * b * h.at(r + 1, c) + a * b * h.at(r + 1, c + 1);
    return v / range;
}

// RMS difference of two reliefs of the same model, each normalised to its
// range, at pixel centres of the coarser one well inside the silhouette.
double normalised_rms_difference(const HeightField& coarse, const HeightField& fine)
{
    const double range_c = coarse.foreground_range().span(),
                 range_f = fine.foreground_range().span();
    double acc = 0;
    int n = 0;
    for (int r = 0; r < coarse.rows(); ++r)
        for (int c = 0; c < coarse.cols(); ++c) {
            const double x = (c + 0.5) / coarse.cols() * 2 - 1,
                         y = (r + 0.5) / coarse.rows() * 2 - 1;
            if (x * x + y * y > 0.6)
                continue;
            const double d =
                normalised_at(coarse, range_c, x, y) - normalised_at(fine, range_f, x, y);
            acc += d * d;
            ++n;
        }
    return std::sqrt(acc / n);
}

// Mean jump across the step at x = 0.2, as a fraction of the relief's range.
double step_fraction(const HeightField& h)
{
    const int c = int((0.2 + 1) / 2 * h.cols() - 0.5);
    double acc = 0;
    int n = 0;
    for (int r = h.rows() / 2 - 10; r < h.rows() / 2 + 10; ++r) {
        acc += h.at(r, c + 1) - h.at(r, c);
        ++n;
    }
    return acc / n / h.foreground_range().span();
}

std::string source_of(const HeightField& h, const ReliefParams& p)
{
    try {
        relief::compress(h, p);
    } catch (const InputError& e) {
        return e.source();
    }
    return "no error";
}

} // namespace

TEST_CASE("neutral parameters reproduce a model zero on its silhouette", "[relief]")
{
    const HeightField in = sample(200, 200, smooth_bump);
    ReliefParams p;
    p.tau = inf, p.b = 1.0, p.alpha = 1.0, p.sigma2 = 0.0;
    relief::ReliefStats stats;
    const HeightField out = relief::compress(in, p, {}, &stats);
    CHECK(stats.solver_residual <= 1.1 * p.solver_tolerance); // the true residual, recomputed
    double worst = 0;
    for (int r = 0; r < in.rows(); ++r)
        for (int c = 0; c < in.cols(); ++c)
            if (in.foreground(r, c))
                worst = std::max(worst, std::fabs(out.at(r, c) / stats.output_range -
                                                  in.at(r, c) / stats.input_range));
    CHECK(worst < 0.01);
}

TEST_CASE("the default solve tolerance changes the relief by a negligible depth", "[relief]")
{
    // The relief is made for cutting: what the solve leaves must stay far
    // below a cutting tolerance (0.01 mm) per mm of depth.
    const HeightField in = model_field(400);
    for (Method m : {Method::gradient, Method::laplacian}) {
        INFO(relief::method_name(m));
        ReliefParams p;
        p.method = m, p.depth_mm = 1.0;
        relief::ReliefStats loose, tight;
        const HeightField a = relief::compress(in, p, {}, &loose);
        p.solver_tolerance = 1e-8;
        const HeightField b = relief::compress(in, p, {}, &tight);
        CHECK(tight.solver_iterations > loose.solver_iterations);
        double worst = 0;
        for (std::size_t k = 0; k < a.size(); ++k)
            worst = std::max(worst, double(std::fabs(a.heights()[k] - b.heights()[k])));
        CHECK(worst < 1e-4); // mm per mm of depth
    }
}

TEST_CASE("the result has the requested range, minimum 0 and background 0", "[relief]")
{
    const HeightField in = model_field(300);
    for (Method m : {Method::gradient, Method::laplacian, Method::linear}) {
        INFO(relief::method_name(m));
        ReliefParams p;
        p.method = m;
        relief::ReliefStats stats;
        const HeightField out = relief::compress(in, p, {}, &stats);
        CHECK(out.rows() == in.rows());
        CHECK(out.mask() == in.mask());
        CHECK(out.foreground_range().min == 0.0f);
        CHECK(stats.achieved_ratio == Approx(0.02).epsilon(1e-3)); // default ratio
        CHECK(out.foreground_range().span() / in.foreground_range().span() ==
              Approx(0.02).epsilon(1e-3));
        for (std::size_t k = 0; k < out.size(); ++k)
            if (!out.mask()[k])
                REQUIRE(out.heights()[k] == 0.0f);
        p.depth_mm = 3.0;
        CHECK(relief::compress(in, p).foreground_range().span() == Approx(3.0).epsilon(1e-5));
    }
}

TEST_CASE("linear rescaling is exactly linear", "[relief]")
{
    const HeightField in = model_field(64);
    ReliefParams p;
    p.method = Method::linear;
    p.ratio = 0.1;
    const HeightField out = relief::compress(in, p);
    const float lo = in.foreground_range().min;
    for (std::size_t k = 0; k < in.size(); ++k)
        if (in.mask()[k])
            REQUIRE(out.heights()[k] == Approx((in.heights()[k] - lo) * 0.1).margin(1e-4));
}

TEST_CASE("the gradient method keeps more fine detail than linear rescaling", "[relief]")
{
    const HeightField in = sample(400, 400, rippled_dome);
    ReliefParams p;
    const double gradient = band_rms(relief::compress(in, p), 1, 6);
    p.method = Method::linear;
    const double linear = band_rms(relief::compress(in, p), 1, 6);
    INFO("detail gradient " << gradient << " linear " << linear);
    CHECK(gradient > 1.5 * linear); // the 3x of the issue is checked on the armadillo
}

TEST_CASE("larger alpha boosts band-pass detail", "[relief]")
{
    const HeightField in = model_field(300);
    ReliefParams p;
    double last = 0;
    for (double alpha : {1.0, 3.0, 6.0, 12.0}) {
        p.alpha = alpha;
        const double d = detail_rms(relief::compress(in, p), 3);
        INFO("alpha " << alpha << " detail " << d);
        CHECK(d > 1.15 * last);
        last = d;
    }
}

TEST_CASE("a smaller tau removes a step", "[relief]")
{
    const HeightField in = model_field(300);
    ReliefParams p;
    p.tau = inf;
    const double kept = step_fraction(relief::compress(in, p));
    p.tau = 20.0; // the step is 60 high, slopes stay below ~10 per pixel
    const double removed = step_fraction(relief::compress(in, p));
    p.tau.reset(); // auto must remove it too
    relief::ReliefStats stats;
    const double automatic = step_fraction(relief::compress(in, p, {}, &stats));
    INFO("step kept " << kept << " removed " << removed << " auto " << automatic << " (tau "
                      << stats.tau << ")");
    CHECK(kept > 0.1);
    CHECK(std::fabs(removed) < 0.2 * kept);
    CHECK(std::fabs(automatic) < 0.2 * kept);
    CHECK(stats.tau < 60.0);
}

TEST_CASE("b < 1 compresses large slopes more than small ones", "[relief]")
{
    // A radial mesa: a gentle rise (slope 0.4/px) from the silhouette at
    // r = 0.9, then a steep one (4/px), then a plateau.
    const auto mesa = [](double x, double y) {
        const double r = std::hypot(x, y);
        if (r >= 0.9)
            return no_model;
        const double gentle = std::clamp((0.9 - r) / 0.3, 0.0, 1.0) * 12.0;
        const double steep = std::clamp((0.6 - r) / 0.1, 0.0, 1.0) * 40.0;
        return gentle + steep;
    };
    const int n = 200;
    const HeightField in = sample(n, n, mesa);
    const auto at_radius = [n](const HeightField& h, double r) {
        return h.at(n / 2, int((r + 1) / 2 * n));
    };
    ReliefParams p;
    p.tau = inf, p.alpha = 1.0, p.sigma2 = 0.0;
    double last = inf;
    for (double b : {1.0, 0.8, 0.5}) {
        p.b = b;
        const HeightField out = relief::compress(in, p);
        const double steep = at_radius(out, 0.45) - at_radius(out, 0.65);
        const double gentle = at_radius(out, 0.65) - at_radius(out, 0.88);
        INFO("b " << b << ": steep rise / gentle rise = " << steep / gentle);
        CHECK(steep / gentle < 0.8 * last);
        last = steep / gentle;
    }
}

TEST_CASE("defaults are scale-free in height and resolution", "[relief]")
{
    const HeightField base = model_field(300);
    relief::ReliefStats s1, s2;
    const HeightField ref = relief::compress(base, {}, {}, &s1);
    for (float factor : {0.01f, 100.0f}) {
        HeightField scaled = base;
        for (float& h : scaled.heights())
            h *= factor;
        const HeightField out = relief::compress(scaled, {}, {}, &s2);
        CHECK(s2.tau == Approx(s1.tau * factor).epsilon(1e-4));
        double worst = 0;
        for (std::size_t k = 0; k < out.size(); ++k)
            worst = std::max(worst, double(std::fabs(out.heights()[k] / s2.output_range -
                                                     ref.heights()[k] / s1.output_range)));
        CHECK(worst < 1e-3);
    }
    for (int n : {640, 2000}) {
        const HeightField out = relief::compress(model_field(n), {}, {}, &s2);
        const double d = normalised_rms_difference(ref, out);
        INFO(n << " px: sigma1 " << s2.sigma1_px << " px, tau " << s2.tau
               << ", RMS difference to 300 px " << d);
        CHECK(d < 0.03);
    }
}

TEST_CASE("non-finite foreground heights count as background", "[relief]")
{
    HeightField in = model_field(100);
    in.at(50, 50) = std::numeric_limits<float>::infinity();
    const HeightField out = relief::compress(in, {});
    CHECK_FALSE(out.foreground(50, 50));
    CHECK(out.at(50, 50) == 0.0f);
}

TEST_CASE("progress is reported", "[relief]")
{
    std::vector<std::pair<std::string, double>> calls;
    const Progress progress(
        [&](std::string_view task, double f) { calls.emplace_back(std::string(task), f); });
    relief::compress(model_field(100), {}, progress);
    REQUIRE_FALSE(calls.empty());
    CHECK(calls.back() == std::make_pair(std::string("relief: solve"), 1.0));
}

TEST_CASE("bad parameters are InputErrors naming the parameter", "[relief]")
{
    const HeightField in = model_field(40);
    const auto with = [](auto set) {
        ReliefParams p;
        set(p);
        return p;
    };
    CHECK(source_of(in, with([](auto& p) { p.ratio = 0.0; })) == "ratio");
    CHECK(source_of(in, with([](auto& p) { p.ratio = 1.5; })) == "ratio");
    CHECK(source_of(in, with([](auto& p) { p.ratio = no_model; })) == "ratio");
    CHECK(source_of(in, with([](auto& p) { p.ratio = 1.0; })) == "no error");
    CHECK(source_of(in, with([](auto& p) { p.ratio = 0.1, p.depth_mm = 2.0; })) == "ratio");
    CHECK(source_of(in, with([](auto& p) { p.depth_mm = -1.0; })) == "depth");
    CHECK(source_of(in, with([](auto& p) { p.depth_mm = 0.0; })) == "depth");
    CHECK(source_of(in, with([](auto& p) { p.sigma1 = 0.0; })) == "sigma1");
    CHECK(source_of(in, with([](auto& p) { p.sigma2 = -1.0; })) == "sigma2");
    CHECK(source_of(in, with([](auto& p) { p.sigma2 = 0.0; })) == "no error");
    CHECK(source_of(in, with([](auto& p) { p.alpha = 0.0; })) == "alpha");
    CHECK(source_of(in, with([](auto& p) { p.alpha = -2.0; })) == "alpha");
    CHECK(source_of(in, with([](auto& p) { p.b = 0.0; })) == "b");
    CHECK(source_of(in, with([](auto& p) { p.b = 1.2; })) == "b");
    CHECK(source_of(in, with([](auto& p) { p.tau = 0.0; })) == "tau");
    CHECK(source_of(in, with([](auto& p) { p.a_frac = 0.0; })) == "a frac");
    CHECK(source_of(in, with([](auto& p) { p.solver_tolerance = 0.0; })) == "solver_tolerance");
    HeightField empty(10, 10, 1.0, 1.0f);
    empty.mask().assign(100, 0);
    CHECK(source_of(empty, {}) == "input");
    CHECK_THROWS_AS(relief::parse_method("poisson"), InputError);
    CHECK(relief::parse_method("laplacian") == Method::laplacian);
}
