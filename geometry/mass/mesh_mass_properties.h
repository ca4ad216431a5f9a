#pragma once
// Mass properties of a homogeneous solid bounded by a closed triangle mesh: volume,
// centre of mass and inertia tensor, exact for the polyhedron (no sampling).
//
// Method: the divergence theorem turns each volume integral of 1, x, y, z, x^2, y^2,
// z^2, xy, yz, zx into a sum over the boundary triangles of closed-form polynomial
// terms; we use the formulas of D. Eberly, "Polyhedral Mass Properties (Revisited)",
// Geometric Tools (2002), a simplification of B. Mirtich, "Fast and Accurate
// Computation of Polyhedral Mass Properties", J. Graphics Tools 1(2), 1996.  The
// corners are first moved by their centroid so that a part drawn far from its origin
// (the robot's parts sit up to a metre away) loses no digits to cancellation.
//
// Units follow the mesh: with a mesh in mm and a density in kg/mm^3, volume is in mm^3,
// mass in kg, the centre in mm and inertia in kg mm^2.  The inertia tensor is
// I = integral of rho (|r|^2 E - r r^T) dV (so off-diagonal entries are the negated
// products of inertia), in the mesh's axes.

#include <Eigen/Core>

#include "geometry/meshfile/triangle_soup.h"

namespace bondsim::geometry {

struct MassProperties {
  double volume = 0.0;
  double mass = 0.0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia_com = Eigen::Matrix3d::Zero();     // about the centre of mass
  Eigen::Matrix3d inertia_origin = Eigen::Matrix3d::Zero();  // about the mesh's origin
};

// Throws MeshError (see mesh_topology.h) for an open, non-manifold or inconsistently
// oriented mesh, or one with a shell that faces inward (negative volume; cavities are
// not supported); throws std::invalid_argument unless density is finite and > 0.
MassProperties mass_properties(const geometry::TriangleSoup& soup, double density);

// The same solid with its total mass set to `mass` (the density that gives it), for
// spreading a known total over parts by volume.
MassProperties with_mass(const MassProperties& props, double mass);

// Inertia about an arbitrary point, by the parallel-axis theorem from inertia_com.
Eigen::Matrix3d inertia_about(const MassProperties& props, const Eigen::Vector3d& point);

}  // namespace bondsim::geometry
