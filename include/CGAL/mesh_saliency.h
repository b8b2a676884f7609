// Copyright (c) 2026 The Mesh_saliency authors.
//
// This file is part of CGAL (www.cgal.org).
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : The Mesh_saliency authors

#ifndef CGAL_MESH_SALIENCY_H
#define CGAL_MESH_SALIENCY_H

#include <CGAL/license/Mesh_saliency.h>

#include <CGAL/Mesh_saliency/internal/mesh_arrays.h>
#include <CGAL/Mesh_saliency/internal/vertex_saliency.h>
#include <CGAL/Mesh_saliency/parameters.h>

#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/Named_function_parameters.h>

#include <CGAL/tags.h>

#include <algorithm>
#include <type_traits>
#include <utility>

namespace CGAL {
namespace Mesh_saliency {

/// \cond SKIP_IN_MANUAL
namespace internal {

template <class Tag, class NamedParameters, class TriangleMesh, class VertexIndexMap>
void write_optional_vertex_map(const NamedParameters& np, const TriangleMesh& tm, VertexIndexMap vim,
                               const Array<double>& values)
{
  if constexpr(!CGAL::parameters::is_default_parameter<NamedParameters, Tag>::value)
  {
    auto map = CGAL::parameters::get_parameter(np, Tag{});
    for(auto v : vertices(tm))
      put(map, v, values[get(vim, v)]);
  }
}

} // namespace internal
/// \endcond

/*!
  \ingroup PkgMeshSaliencyRef

  computes the saliency of every vertex of a triangle mesh: the weighted sum
  \f$VS(v) = \alpha\,PD(R_k(v)) + \beta\,BS(R_k(v)) + \gamma\,RS(R_k(v))\f$ (paper Eq. 20)
  of the protrusion degree, boundary strength and relative size of the k-ring
  neighbourhood \f$R_k(v)\f$ (the faces incident to the vertices at edge-hop distance
  less than \f$k\f$ from \f$v\f$), each factor min-max normalised to [0, 1] over the mesh
  (with a floor on the range, so that the small variations of a shape without features,
  such as a sphere, are not stretched over [0, 1]) and the weights scaled to sum to 1.

  - \f$PD\f$: length of the polyline through the centroids of the crowns
    \f$C_0 = \{v\}, C_1, \dots, C_k\f$ (vertices at distance exactly \f$i\f$) divided by the
    diameter of \f$C_k\f$ (paper Eqs. 11, 12, 19). The diameter is computed by a double sweep
    (exact for near-circular crowns, at least half the true diameter in any case).
  - \f$BS\f$: mean of \f$(1 - N_i\cdot N_j)/2\f$ over the edges between a face of \f$R_k(v)\f$
    and a face outside it (Eq. 14); border edges of open meshes do not count.
  - \f$RS\f$: area of \f$R_k(v)\f$ divided by the area of the mesh (Eq. 13).

  \tparam ConcurrencyTag `CGAL::Sequential_tag` (the default), `CGAL::Parallel_tag` (needs TBB) or
          `CGAL::Parallel_if_available_tag`; the values are the same whichever is chosen
  \tparam TriangleMesh a model of `FaceListGraph` and `VertexListGraph` whose faces are triangles
  \tparam VertexSaliencyMap a model of `WritablePropertyMap` with
          `boost::graph_traits<TriangleMesh>::%vertex_descriptor` as key and `double` as value
  \tparam NamedParameters a sequence of named parameters

  \param tm the mesh; it may be open, have several connected components and isolated vertices
         (the coordinates of an isolated vertex are checked, not used). Faces of zero area count
         for nothing (a mesh of only zero-area faces gives 0 everywhere); coordinates of any
         magnitude give the values of the same mesh scaled to unit size. At a non-manifold
         (pinched) vertex, the neighbourhood is what the halfedge circulation around it reaches.
  \param saliency receives \f$VS(v) \in [0, 1]\f$ for every vertex; 0 for an isolated vertex.
         Higher is more salient.
  \param np an optional sequence of named parameters among the ones listed below;
            the functions of `CGAL::Mesh_saliency::parameters` build the package's own ones

  \cgalNamedParamsBegin
    \cgalParamNBegin{vertex_point_map}
      \cgalParamDescription{a property map associating points to the vertices of `tm`}
      \cgalParamType{a model of `ReadablePropertyMap` with `boost::graph_traits<TriangleMesh>::%vertex_descriptor`
                     as key type and `%Point_3` as value type}
      \cgalParamDefault{`boost::get(CGAL::vertex_point, tm)`}
    \cgalParamNEnd
    \cgalParamNBegin{geom_traits}
      \cgalParamDescription{an instance of a geometric traits class, used for face normals and areas}
      \cgalParamType{a class model of `Kernel`}
      \cgalParamDefault{a \cgal Kernel deduced from the point type}
    \cgalParamNEnd
    \cgalParamNBegin{vertex_index_map}
      \cgalParamDescription{property maps associating to each vertex (face) a unique index in
                            `[0, num_vertices(tm))` (`[0, num_faces(tm))`)}
      \cgalParamDefault{an automatically indexed internal map, or a dynamic one if the mesh has none}
    \cgalParamNEnd
    \cgalParamNBegin{face_index_map}
      \cgalParamDescription{property maps associating to each vertex (face) a unique index in
                            `[0, num_vertices(tm))` (`[0, num_faces(tm))`)}
      \cgalParamDefault{an automatically indexed internal map, or a dynamic one if the mesh has none}
    \cgalParamNEnd
    \cgalParamNBegin{number_of_rings}
      \cgalParamDescription{\f$k\f$, the number of rings of the neighbourhood}
      \cgalParamType{`int`, at least 1}
      \cgalParamDefault{3}
    \cgalParamNEnd
    \cgalParamNBegin{protrusion_weight}
      \cgalParamDescription{\f$\alpha\f$ of Eq. 20 (the three weights are divided by their sum)}
      \cgalParamType{`double`, finite, non-negative, not all zero}
      \cgalParamDefault{0.5}
    \cgalParamNEnd
    \cgalParamNBegin{boundary_weight}
      \cgalParamDescription{\f$\beta\f$ of Eq. 20 (the three weights are divided by their sum)}
      \cgalParamType{`double`, finite, non-negative, not all zero}
      \cgalParamDefault{0.3}
    \cgalParamNEnd
    \cgalParamNBegin{part_size_weight}
      \cgalParamDescription{\f$\gamma\f$ of Eq. 20 (the three weights are divided by their sum)}
      \cgalParamType{`double`, finite, non-negative, not all zero}
      \cgalParamDefault{0.2}
    \cgalParamNEnd
    \cgalParamNBegin{convex_protrusion_only}
      \cgalParamDescription{if `true`, a vertex whose outermost crown centroid lies in front of it along
                            its outward normal (a pit rather than a tip) gets protrusion degree 0.
                            `false` is the paper's unsigned measure.}
      \cgalParamType{`bool`}
      \cgalParamDefault{`true`}
    \cgalParamNEnd
    \cgalParamNBegin{vertex_protrusion_map}
      \cgalParamDescription{optional outputs: the normalised factors \f$PD\f$, \f$BS\f$, \f$RS\f$ of each vertex,
                            each in [0, 1] (0 for an isolated vertex)}
      \cgalParamType{models of `WritablePropertyMap` with `boost::graph_traits<TriangleMesh>::%vertex_descriptor`
                     as key and `double` as value}
      \cgalParamDefault{not written}
    \cgalParamNEnd
    \cgalParamNBegin{vertex_boundary_strength_map}
      \cgalParamDescription{optional outputs: the normalised factors \f$PD\f$, \f$BS\f$, \f$RS\f$ of each vertex,
                            each in [0, 1] (0 for an isolated vertex)}
      \cgalParamType{models of `WritablePropertyMap` with `boost::graph_traits<TriangleMesh>::%vertex_descriptor`
                     as key and `double` as value}
      \cgalParamDefault{not written}
    \cgalParamNEnd
    \cgalParamNBegin{vertex_relative_size_map}
      \cgalParamDescription{optional outputs: the normalised factors \f$PD\f$, \f$BS\f$, \f$RS\f$ of each vertex,
                            each in [0, 1] (0 for an isolated vertex)}
      \cgalParamType{models of `WritablePropertyMap` with `boost::graph_traits<TriangleMesh>::%vertex_descriptor`
                     as key and `double` as value}
      \cgalParamDefault{not written}
    \cgalParamNEnd
  \cgalNamedParamsEnd

  \returns the minimum and maximum saliency written (both 0 for a mesh without faces).

  \throws std::invalid_argument if a face is not a triangle, a coordinate is not finite,
          `number_of_rings < 1`, a weight is negative, not finite, or all weights are zero, or an
          index map does not number the vertices (faces) 0 to `num_vertices(tm) - 1`
          (`num_faces(tm) - 1`), as for a `CGAL::Surface_mesh` with removed elements before
          `collect_garbage()`. The message starts with the function's name and names the
          problem. Nothing is written then.

  Complexity: \f$O(\sum_v |R_k(v)|)\f$ time, that is linear in the number of vertices for a
  fixed \f$k\f$ and bounded valence, and \f$O(n)\f$ extra memory.
*/
template <class ConcurrencyTag = CGAL::Sequential_tag, class TriangleMesh, class VertexSaliencyMap,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
std::pair<double, double> vertex_saliency_values(const TriangleMesh& tm, VertexSaliencyMap saliency,
                                                 const NamedParameters& np = CGAL::parameters::default_values())
{
  const char* name = "CGAL::Mesh_saliency::vertex_saliency_values";
  const internal::Saliency_settings settings = internal::saliency_settings(np, name);
  constexpr bool parallel = internal::runs_in_parallel<ConcurrencyTag>();
  const internal::Mesh_arrays mesh = internal::make_mesh_arrays(tm, np, name, parallel);

  internal::Vertex_factors factors;
  const std::vector<double> values = internal::compute_vertex_saliency(mesh, settings, factors, parallel);

  const auto vim = get_initialized_vertex_index_map(tm, np);
  for(auto v : vertices(tm))
    put(saliency, v, values[get(vim, v)]);
  internal::write_optional_vertex_map<internal_np::vertex_protrusion_map_t>(np, tm, vim, factors.protrusion);
  internal::write_optional_vertex_map<internal_np::vertex_boundary_strength_map_t>(np, tm, vim,
                                                                                  factors.boundary_strength);
  internal::write_optional_vertex_map<internal_np::vertex_relative_size_map_t>(np, tm, vim, factors.relative_size);

  if(mesh.number_of_faces == 0)
    return {0.0, 0.0};
  const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
  return {*lo, *hi};
}

} // namespace Mesh_saliency
} // namespace CGAL

#ifndef CGAL_MESH_SALIENCY_COMPILED_CORE // else compiled apart (internal/compiled_core.h)
#  include <CGAL/Mesh_saliency/internal/vertex_saliency_impl.h>
#endif

#endif // CGAL_MESH_SALIENCY_H
