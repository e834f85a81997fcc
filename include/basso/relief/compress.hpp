#pragma once
/// relief::compress: depth compression of a height field into a bas-relief
/// (relief-method.md): gradient domain (default), Laplacian domain, or plain
/// linear rescaling.
///
/// Scale-free defaults (so the same model looks the same at any resolution and
/// any height unit):
/// - tau (auto): tau = 4 x the 90th percentile of the non-zero |forward
///   differences| (gradient method; |5-point Laplacian| for the Laplacian
///   method) over foreground pixels whose gradient faces are all inside the
///   foreground. Heights x s scale tau by s; a finer grid scales slopes and
///   tau alike, so the same features survive. Steps larger than tau are removed.
/// - sigma1, sigma2 are in pixels of a reference grid on which the model's
///   foreground spans sigma_reference_px = 640 pixels (its longer
///   bounding-box side), the thesis' scale. The blur uses
///   sigma * (foreground extent / 640) pixels, so detail of the same physical
///   size is boosted at 300, 640 or 2000 px. sigma_reference_px = 0 uses the
///   values as plain pixels.
#include "basso/core/height_field.hpp"
#include "basso/core/progress.hpp"

#include <optional>
#include <string>

namespace basso::relief {

enum class Method { gradient, laplacian, linear };

/// "gradient" | "laplacian" | "linear"; throws InputError("method", ...) otherwise.
Method parse_method(const std::string& name);
const char* method_name(Method method) noexcept;

struct ReliefParams {
    Method method = Method::gradient;
    /// Exactly one of ratio / depth_mm may be set; neither = ratio 0.02.
    /// ratio: output foreground range / input foreground range, in (0, 1].
    std::optional<double> ratio;
    /// depth_mm: output foreground range in mm (> 0).
    std::optional<double> depth_mm;
    /// Gradient threshold in height units per pixel (> 0, may be +infinity);
    /// nullopt = auto (see above). Ignored by the linear method.
    std::optional<double> tau;
    /// Detail boost (> 0; 1 = neutral). nullopt = 6 (gradient), 100 (laplacian).
    std::optional<double> alpha;
    /// Coarse/fine split blur and noise blur, in reference pixels (see above).
    /// sigma1 > 0; sigma2 >= 0 (0 disables it; the Laplacian method ignores it).
    double sigma1 = 4.0;
    double sigma2 = 1.0;
    /// Attenuation exponent in (0, 1] (1 = none) and its fraction a_frac > 0 of
    /// the mean gradient magnitude.
    double b = 0.9;
    double a_frac = 0.1;
    /// Foreground extent (pixels) at which sigma1/sigma2 are taken literally;
    /// 0 = never scale. >= 0.
    double sigma_reference_px = 640.0;
    /// The Poisson solve stops at this relative residual (> 0). 1e-4 moves
    /// the relief by under 0.2 um per 3 mm of depth against a 1e-6 solve
    /// (the medallion at 400-3200 px, both methods, the rosette: measured),
    /// far below any cutting tolerance, and spares a third of the iterations.
    double solver_tolerance = 1e-4;
};

/// What compress() did, for reports and tests.
struct ReliefStats {
    double tau = 0.0;       ///< threshold used (+inf = none)
    double alpha = 0.0;     ///< detail boost used
    double sigma1_px = 0.0; ///< blur sigmas used, in pixels of this grid
    double sigma2_px = 0.0;
    double input_range = 0.0;  ///< foreground max - min of the input
    double output_range = 0.0; ///< foreground max - min of the result
    double achieved_ratio = 0.0;
    double masked_fraction = 0.0; ///< foreground pixels whose gradient was removed
    int solver_iterations = 0;
    double solver_residual = 0.0;
    /// Wall-clock seconds per stage (for benchmarks): reading the input into
    /// the working grid, the filters (steps 1-6), building the multigrid
    /// hierarchy, the solve (step 7), the finish (step 8).
    double seconds_prepare = 0.0, seconds_filter = 0.0, seconds_setup = 0.0, seconds_solve = 0.0,
           seconds_finish = 0.0;
};

/// Compresses `input` into a relief on the same grid (same rows, cols, pixel,
/// mask). Background = the input's mask, plus any non-finite foreground height.
/// Result: foreground minimum 0, foreground range = ratio * input range (or
/// depth_mm), background exactly 0. A flat input (or a flat reconstruction)
/// gives 0 everywhere.
/// Throws InputError naming the parameter in neutral words ("ratio",
/// "depth", "tau", "alpha", "sigma1", "sigma2", "b", "a frac"; "input" for an
/// all-background input); NumericalError if the solver fails.
HeightField compress(const HeightField& input, const ReliefParams& params = {},
                     const Progress& progress = {}, ReliefStats* stats = nullptr);

/// Peak memory (bytes) of making a relief of `cells` cells (rows x cols,
/// background included) with `method`, from the input grid to the written
/// result. Measured with `basso relief` on the medallion mesh at 0.9, 3.5
/// and 14 M cells (bench/memory_bench): 64 B a cell and 20 MB for gradient
/// and laplacian, 16 B a cell and 10 MB for linear (the process's own
/// ~10 MB included).
double estimated_peak_bytes(double cells, Method method);

/// Throws the InputError compress() would throw for these parameters.
void validate(const ReliefParams& params);

} // namespace basso::relief
