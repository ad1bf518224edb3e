#pragma once
/// @file
/// An organ's surface as triangles, for drawings (videos, plots): the primitives tessellated, a mesh as it
/// is. Distances never use these: they come from the exact geometry (organ_geometry.hpp). Units: mm.

#include "anatomy/organ_at_risk.hpp"
#include "anatomy/triangle_mesh.hpp"

namespace stylet {

/// A closed surface, counter-clockwise seen from outside, whose vertices lie on the organ's surface
/// (a sphere, capsule or ellipsoid at about 6 degrees of arc per edge; a mesh organ's own triangles).
TriangleMesh organSurface(const OrganShape& shape);

}  // namespace stylet
