#pragma once
/// The CL surface of the triangulated height field (the surface relief.stl
/// shows): the exact drop-cutter on the triangles, at every cell centre.
///
///   CL_tri(p) = max over surface points s with |s_xy - p| <= R of
///               h_lin(s) - t(|s_xy - p|)
///
/// The surface is the one morph::brute_force_triangle_drop defines
/// (brute_force.hpp): every cell centre a vertex at its stored height (every
/// cell, background included; a non-finite background height counts as 0),
/// each 2 x 2 block split along the diagonal whose ends differ less (SW-NE on
/// a tie). CL_tri >= cl_surface (the vertices are surface points); between
/// samples, at steps, it is higher.
///
/// The maximum over one triangle is a vertex, an interior point of an edge or
/// an interior point of the facet. Vertices: cl_surface. Edges: the cell
/// centres seen from a segment at one perpendicular distance p lie on a line
/// parallel to it, one segment length apart, and along that line the tool is
/// the convex profile t(sqrt(s^2 + p^2)): the segment's best point s* depends
/// only on its slope and p, so each (segment, p) pair is solved once and
/// touches at most two cell centres. Facets: the contact is at distance d*
/// (where the profile's slope meets the facet's) uphill from the axis, so each
/// facet touches the one or two centres in its copy shifted by that offset.
/// Cost O(rows * cols * R / pixel) profile solves (closed form for flat, ball
/// and sharp V-bit, bisection otherwise), on every OpenMP thread.
#include "basso/core/height_field.hpp"
#include "basso/tool/cutter.hpp"

namespace basso::morph {

/// CL_tri at every cell centre (mm of the tool tip); the same size, pixel and
/// mask as the field. Agrees with brute_force_triangle_cl to float rounding.
/// Throws as cl_surface.
HeightField cl_surface_triangles(const HeightField& field, const tool::Cutter& cutter);

} // namespace basso::morph
