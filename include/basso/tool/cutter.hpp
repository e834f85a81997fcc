#pragma once
/// Cutter: a rotating tool described by its radial profile (the OpenCAMLib
/// model). The CL surface, the opening and the drop-cutter need nothing
/// else. The simulator's sweeps (sim/sweep.cpp) also ask for the shape, to
/// split the profile into flat, sphere, torus and cone pieces whose swept
/// volumes have closed forms.
///
/// profile t(r): height of the cutting surface above the tool tip at distance
/// r (mm) from the axis, for 0 <= r <= radius(); t(0) = 0, t is
/// non-decreasing. Beyond radius() the tool does not cut.
#include <string>

namespace basso::tool {

/// Shank diameter (mm) a `taper:TIPD:ANGLE` SPEC assumes when it gives none:
/// 1/4 inch, the common shank of tapered ball nose carving bits.
constexpr double default_shank_diameter = 6.35;

enum class Shape {
    flat,        ///< flat end mill: t(r) = 0
    ball,        ///< ball nose of radius R: t(r) = R - sqrt(R^2 - r^2)
    bull,        ///< bull nose: flat centre, corner radius rc
    vbit,        ///< V-bit (engraving cone), optional flat tip
    tapered_ball ///< tapered ball nose: ball tip, conical flank, up to the shank
};

class Cutter {
public:
    /// Factories; every size in mm, angles in degrees. Throw InputError for
    /// non-finite or non-positive sizes, corner radius > radius, angles outside
    /// (0, 180) (V-bit included angle) or (0, 90) (taper half-angle), shank
    /// smaller than the tip.
    static Cutter flat(double diameter);
    static Cutter ball(double diameter);
    static Cutter bull(double diameter, double corner_radius);
    /// included_angle: full angle of the cone (e.g. 60 or 90); tip_diameter:
    /// width of the flat at the tip (0 for a sharp V).
    static Cutter vbit(double diameter, double included_angle, double tip_diameter = 0.0);
    /// tip_diameter: diameter of the ball at the tip; half_angle: taper per side
    /// (angle between the flank and the axis); shank_diameter: where the cone
    /// stops (the cutter's largest radius). The cone is tangent to the ball.
    static Cutter tapered_ball(double tip_diameter, double half_angle, double shank_diameter);

    Shape shape() const noexcept { return m_shape; }
    /// Largest cutting radius (mm): the footprint is the disk |d| <= radius().
    double radius() const noexcept { return m_radius; }
    double diameter() const noexcept { return 2.0 * m_radius; }
    /// t(r) in mm for 0 <= r <= radius(); r > radius() returns +infinity (no
    /// cutting surface there). Exact, closed form.
    double height_at(double r) const noexcept;
    /// Inverse profile: the radius of the cutting surface at height h above the
    /// tip (largest r with t(r) <= h), clamped to radius().
    double radius_at(double h) const noexcept;
    /// Height of the profile at radius() (where the cutting surface ends).
    double profile_height() const noexcept { return height_at(m_radius); }

    /// Cutting length along the axis (mm); 0 = unknown/unlimited.
    double flute_length() const noexcept { return m_flute_length; }
    void set_flute_length(double mm);
    /// Name for humans and G-code comments ("ball 3.175 mm").
    std::string describe() const;
    /// The SPEC string that recreates the cutter ("ball:3.175").
    std::string spec() const;

    /// Shape parameters (mm / degrees) as given to the factory.
    double corner_radius() const noexcept { return m_corner_radius; }
    double tip_radius() const noexcept { return m_tip_radius; }
    double angle() const noexcept { return m_angle; }

private:
    Cutter() = default;
    Shape m_shape = Shape::flat;
    double m_radius = 0.0;
    double m_corner_radius = 0.0; // bull: corner; ball: = radius
    double m_tip_radius = 0.0;    // vbit: flat tip radius; tapered: ball radius
    double m_angle = 0.0;         // vbit: included angle; tapered: half-angle (deg)
    double m_flute_length = 0.0;
};

/// Parses a tool SPEC (ARCHITECTURE.md): flat:D, ball:D, bull:D:r,
/// vbit:D:ANGLE[:TIPD], taper:TIPD:ANGLE[:SHANKD] (SHANKD defaults to
/// default_shank_diameter). Every number in mm or degrees. Throws InputError
/// naming `source` (e.g. "--tool") and the problem.
Cutter parse_cutter_spec(const std::string& spec, const std::string& source);

} // namespace basso::tool
