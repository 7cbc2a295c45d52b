// Copyright (c) 2026  Anisotropic_particle_remeshing contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : Anisotropic_particle_remeshing contributors

#ifndef CGAL_ANISOTROPIC_PARTICLE_REMESHING_IO_WRITE_MEDIT_MESH_H
#define CGAL_ANISOTROPIC_PARTICLE_REMESHING_IO_WRITE_MEDIT_MESH_H

#include <CGAL/Anisotropic_particle_remeshing/IO/write_metric_file.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <boost/graph/graph_traits.hpp>

#include <cstddef>
#include <ostream>
#include <vector>

namespace CGAL {
namespace Anisotropic_particle_remeshing {

/// \ingroup PkgAnisotropicParticleRemeshingRef
///
/// Writes a triangle mesh as a Medit ASCII mesh file (`.mesh`, what MMG and
/// `read_medit_mesh()` read): `MeshVersionFormatted 2`, `Dimension 3` (or 2 for a
/// planar domain: the z coordinates are dropped), `Vertices` in vertex-index order
/// (17 significant digits, reference 0), `Triangles` with 1-based indices (reference 0)
/// and `End`.  Vertex `i` of the mesh is vertex `i + 1` of the file, so that a per-vertex
/// metric written in vertex-index order (`write_medit_sol()`) belongs to it.
///
/// \tparam TriangleMesh a model of `FaceListGraph` with an internal vertex point map
/// \param os the output stream
/// \param tm the mesh
/// \param planar `true` to write a planar domain as `Dimension 2`
/// \returns `os.good()` after writing
template <typename TriangleMesh>
bool write_medit_mesh(std::ostream& os, const TriangleMesh& tm, bool planar = false)
{
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
  typedef typename boost::graph_traits<TriangleMesh>::face_descriptor face_descriptor;
  const auto vimap = CGAL::get_initialized_vertex_index_map(tm);
  const auto vpm = get(CGAL::vertex_point, tm);
  const std::size_t nv = static_cast<std::size_t>(num_vertices(tm));
  std::vector<vertex_descriptor> by_index(nv);
  for(vertex_descriptor v : vertices(tm))
    by_index[static_cast<std::size_t>(get(vimap, v))] = v;
  os << "MeshVersionFormatted 2\n\nDimension " << (planar ? 2 : 3) << "\n\nVertices\n" << nv << '\n';
  for(vertex_descriptor v : by_index)
  {
    const auto& p = get(vpm, v);
    const double c[3] = {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
    for(int i = 0; i < (planar ? 2 : 3); ++i)
    {
      internal::write_exact(os, c[i]);
      os << ' ';
    }
    os << "0\n";
  }
  os << "\nTriangles\n" << num_faces(tm) << '\n';
  for(face_descriptor f : faces(tm))
  {
    for(vertex_descriptor v : CGAL::vertices_around_face(halfedge(f, tm), tm))
      os << get(vimap, v) + 1 << ' ';
    os << "0\n";
  }
  os << "\nEnd\n";
  return os.good();
}

} // namespace Anisotropic_particle_remeshing
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_PARTICLE_REMESHING_IO_WRITE_MEDIT_MESH_H
