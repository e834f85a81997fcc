#pragma once
/// The cutter's profile as the contact solves of a drop-cutter on triangles
/// need it (cl_triangles.hpp, triangle_drop.hpp): t(r), its slope, and the
/// best point of a line and of a ray. Optionally grown sideways by a margin m
/// (toolpath::DropCutter's rim margin): t_m(r) = t(max(0, r - m)) out to
/// R + m, still convex and non-decreasing, so every solve below stays exact.
#include "basso/tool/cutter.hpp"

namespace basso::morph {

class ContactProfile {
public:
    /// margin_mm >= 0 (negative counts as 0).
    explicit ContactProfile(const tool::Cutter& cutter, double margin_mm = 0.0);

    /// Reach (mm): the cutter's radius plus the margin.
    double radius() const noexcept { return m_reach; }
    /// t_m(r), r clamped to [0, radius()] (rounding at the rim).
    double t(double r) const noexcept;
    /// t_m'(r) for 0 <= r <= radius() (the right derivative at a kink).
    double slope(double r) const noexcept;

    /// argmax over |s| <= w (w <= sqrt(radius()^2 - p^2)) of
    /// m s - t_m(sqrt(s^2 + p^2)): the best point of a line at distance p
    /// from the axis whose height rises by m per mm (concave in s). Closed
    /// form for flat, ball and sharp V-bit without margin, else Newton's
    /// method on a bracket to ~1e-12 of the chord.
    double along_line(double m, double p, double w) const noexcept;
    /// The same argmax over [lo, hi] (-w <= lo <= hi <= w): the free one
    /// clamped into it (concave), found without leaving it.
    double along_line(double m, double p, double w, double lo, double hi) const noexcept;

    /// argmax over 0 <= rho <= radius() of g rho - t_m(rho) (g >= 0): how
    /// far uphill of the axis a plane of slope g touches. Closed form.
    double along_ray(double g) const noexcept;

    /// An upper bound of the largest eigenvalue of the Hessian of
    /// q -> t_m(|q|) over the annulus lo <= |q| <= hi (0 <= lo <= hi):
    /// max(t_m''(r), t_m'(r) / r) for r in [lo, hi], where t_m' is Lipschitz
    /// there; +inf where it is not (a V-bit's tip edge or apex inside, a
    /// ball's rim) or hi > radius(). Then for every triangle in the annulus,
    /// vertices v_i and s = sum l_i v_i in it,
    ///   sum l_i t_m(|v_i|) - t_m(|s|) <= bound / 2 * sum l_i |v_i - s|^2
    /// (Taylor along s -> v_i with the Hessian at most `bound`, summed with
    /// the weights: the gradient terms cancel).
    double hessian_bound(double lo, double hi) const noexcept;

private:
    double base_slope(double r) const noexcept;
    double curvature(double r) const noexcept;
    double closed_line(double m, double p, double w) const noexcept;
    double solve_line(double m, double p, double w, double lo,
                      double hi) const noexcept; // t_m'' (0 on flat and conical parts)
    double base_t(double r) const noexcept;
    tool::Cutter m_cutter;
    double m_r;             // the cutter's radius
    double m_margin;        // sideways growth
    double m_reach;         // m_r + m_margin
    double m_flat = 0.0;    // bull, vbit: radius of the flat tip
    double m_arc = 0.0;     // bull: corner radius; tapered: ball radius
    double m_tangent = 0.0; // tapered: radius where the cone starts
    double m_cone = 0.0;    // vbit, tapered: slope of the cone
    double m_rise = 0.0;    // vbit: 1 / m_cone; tapered: 1 / m_cone
    double m_knee = 0.0;    // tapered: t at m_tangent
};

} // namespace basso::morph
