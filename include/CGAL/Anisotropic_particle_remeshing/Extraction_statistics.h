// Copyright (c) 2026  Anisotropic_particle_remeshing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : Anisotropic_particle_remeshing contributors

#ifndef CGAL_ANISOTROPIC_PARTICLE_REMESHING_EXTRACTION_STATISTICS_H
#define CGAL_ANISOTROPIC_PARTICLE_REMESHING_EXTRACTION_STATISTICS_H

#include <cstddef>
#include <array>
#include <string>

namespace CGAL {
namespace Anisotropic_particle_remeshing {

/*!
\ingroup PkgAnisotropicParticleRemeshingRef

What `CGAL::Anisotropic_particle_remesher::extract_mesh()` did: whether it succeeded,
and the work done by the labelled refinement, the topology control and the post-pass.

\code
#include <CGAL/Anisotropic_particle_remesher.h>
\endcode
*/
struct Extraction_statistics
{
  /// whether the output passed every check (2-manifold, no duplicate or degenerate
  /// triangle, orientation agreeing with the input, components, Euler characteristics
  /// and boundary loops equal to the input's); the output mesh must not be used otherwise
  bool valid = false;
  /// why the extraction failed if `!valid`, empty otherwise, with where when known; when
  /// the input self-intersects, `Anisotropic_particle_remesher::extract_mesh()` appends a
  /// note that says where (near a self-intersection no valid output exists), and when the
  /// input is thinner than 1 % of its bounding-box diagonal at `failure_point`, a note
  /// that says how thin
  std::string failure;
  /// whether `failure_point` says where the first remaining problem is (`!valid` only)
  bool failure_located = false;
  /// a point near the first problem left when the extraction failed: the mean position
  /// of the particles it blames (the failure message names it too)
  std::array<double, 3> failure_point = {{0.0, 0.0, 0.0}};
  /// particles appended by the topology control (the output has that many more
  /// vertices than there were particles)
  std::size_t inserted_particles = 0;
  /// feature particles that the topology control confined to their strips (their cells
  /// no longer reach into the patches next to the features)
  std::size_t confined_feature_particles = 0;
  /// moves of surface particles to the centroid of their cell (one Lloyd step) by the
  /// topology control, instead of an insertion: those of a folded dual triangle with a
  /// feature particle, which stood too close to the curve
  std::size_t relaxed_surface_particles = 0;
  /// rounds of particle insertion done
  std::size_t topology_repair_rounds = 0;
  /// dual polygons with 4 corners or more (points where four cells or more meet); a
  /// quadrilateral is split along the diagonal that gives the larger minimal metric
  /// quality, a larger polygon by clipping its best ear first
  std::size_t junctions_of_degree_4_or_more = 0;
  /// edge flips of the post-pass that were kept
  std::size_t flips = 0;
  /// vertex moves of the post-pass smoothing that were kept
  std::size_t smoothing_moves = 0;
  /// whether the post-pass could not be kept whole: after the vertices of failing
  /// triangles were frozen a few times, the flips are kept alone, or, if they broke a
  /// check as well, the raw dual is kept
  bool post_pass_reverted = false;
  /// input faces merged before the refinement, where the surface is flat and they are far
  /// finer than a cell across the cells (`Dual_options::flat_merge_width`)
  std::size_t merged_input_faces = 0;
  /// faces of the labelled refinement of the input
  std::size_t refined_faces = 0;
  /// rounds of local refinement of cells with too few refined faces
  std::size_t refinement_rounds = 0;
  /// the smallest cell, in refined faces
  std::size_t min_faces_per_region = 0;
  /// refined faces per particle
  double mean_faces_per_region = 0;
  /// triangles of the output
  std::size_t triangles = 0;
  /// seconds spent in the refinement
  double time_refinement = 0;
  /// seconds spent in the labelling of the refined faces
  double time_labelling = 0;
  /// seconds spent in the checks and the construction of the dual
  double time_dual = 0;
  /// seconds spent in the post-pass
  double time_post = 0;
};

} // namespace Anisotropic_particle_remeshing
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_PARTICLE_REMESHING_EXTRACTION_STATISTICS_H
