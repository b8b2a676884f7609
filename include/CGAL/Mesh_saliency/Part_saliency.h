// Copyright (c) 2026 The Mesh_saliency authors.
//
// This file is part of CGAL (www.cgal.org).
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : The Mesh_saliency authors

#ifndef CGAL_MESH_SALIENCY_PART_SALIENCY_H
#define CGAL_MESH_SALIENCY_PART_SALIENCY_H

#include <CGAL/license/Mesh_saliency.h>

#include <CGAL/Mesh_saliency/internal/mesh_arrays.h>
#include <CGAL/Mesh_saliency/internal/part_saliency.h>
#include <CGAL/Mesh_saliency/internal/vertex_saliency.h>
#include <CGAL/Mesh_saliency/parameters.h>

#include <CGAL/boost/graph/properties.h>
#include <CGAL/Named_function_parameters.h>

#include <memory>
#include <vector>

namespace CGAL {
namespace Mesh_saliency {

/*!
  \ingroup PkgMeshSaliencyRef

  The saliency of a part: a set of faces of a triangle mesh, kept up to date in constant
  time per added or removed face, so that a region can grow face by face in linear time.

  \f$PS(P) = \alpha\,PD(P) + \beta\,BS(P) + \gamma\,RS(P)\f$ (paper Eq. 15, which calls the
  weights of \f$RS\f$ and \f$BS\f$ \f$\beta\f$ and \f$\gamma\f$; here, as in Eq. 20, \f$\alpha\f$, \f$\beta\f$,
  \f$\gamma\f$ are `protrusion_weight`, `boundary_weight` and `part_size_weight`), the weights
  divided by their sum, where each factor lies in [0, 1]:
  - \f$PD(P) = 1 - |\sum_{f\in P} A_f \mathbf{n}_f| / \sum_{f\in P} A_f\f$, Hoffman and Singh's
    protrusion (surface area over base area) mapped to [0, 1): by Stokes' theorem the vector
    area of a patch is that of its boundary loop, so its norm measures the base. 0 for a flat
    patch, 1/2 for a hemisphere, close to 1 for a long finger, 1 for a closed surface.
  - \f$RS(P)\f$: the relative effective area of \f$P\f$, \f$\delta\,A_S(P)/A_S(M) + (1-\delta)\,A_G(P)/A_G(M)\f$
    (Eq. 23 with each area taken relative to the mesh's, since surface and Gauss areas have
    different units). \f$A_G\f$ is the solid angle spanned by the three vertex normals of a face (Eq. 22).
  - \f$BS(P)\f$: the mean of \f$(1 - N_i\cdot N_j)/2\f$ over the edges between a face of \f$P\f$ and
    a face outside it (Eq. 14); 0 if there is no such edge.

  The mesh must outlive this object and stay unchanged.

  \tparam TriangleMesh a model of `FaceListGraph` whose faces are triangles
*/
template <class TriangleMesh>
class Part_saliency
{
  using Face_index_map =
      typename boost::property_map<TriangleMesh, CGAL::dynamic_face_property_t<std::size_t>>::const_type;

public:
  using face_descriptor = typename boost::graph_traits<TriangleMesh>::face_descriptor;

  /*!
    creates an empty part of `tm`.

    \tparam NamedParameters a sequence of named parameters

    \param tm the mesh; it must outlive this object and stay unchanged
    \param np an optional sequence of named parameters among the ones listed below

    \cgalNamedParamsBegin
      \cgalParamNBegin{vertex_point_map}
        \cgalParamDescription{as in `vertex_saliency_values()`}
      \cgalParamNEnd
      \cgalParamNBegin{geom_traits}
        \cgalParamDescription{as in `vertex_saliency_values()`}
      \cgalParamNEnd
      \cgalParamNBegin{face_index_map}
        \cgalParamDescription{as in `vertex_saliency_values()`}
      \cgalParamNEnd
      \cgalParamNBegin{vertex_index_map}
        \cgalParamDescription{as in `vertex_saliency_values()`}
      \cgalParamNEnd
      \cgalParamNBegin{protrusion_weight}
        \cgalParamDescription{the weights, as in `vertex_saliency_values()`}
        \cgalParamDefault{0.5}
      \cgalParamNEnd
      \cgalParamNBegin{boundary_weight}
        \cgalParamDescription{the weights, as in `vertex_saliency_values()`}
        \cgalParamDefault{0.3}
      \cgalParamNEnd
      \cgalParamNBegin{part_size_weight}
        \cgalParamDescription{the weights, as in `vertex_saliency_values()`}
        \cgalParamDefault{0.2}
      \cgalParamNEnd
      \cgalParamNBegin{effective_area_weight}
        \cgalParamDescription{\f$\delta\f$ of Eq. 23: 1 measures parts by surface area only, 0 by Gauss area only}
        \cgalParamType{`double` in [0, 1]}
        \cgalParamDefault{0.5}
      \cgalParamNEnd
    \cgalNamedParamsEnd

    \throws std::invalid_argument on a non-triangle face, a non-finite coordinate, invalid weights or
            `effective_area_weight`, or an index map as refused by `vertex_saliency_values()`.

    Complexity: \f$O(n)\f$ time and memory for a mesh with \f$n\f$ faces; then \f$O(1)\f$ per
    `insert()`, `remove()`, `contains()` and `saliency_with()`.
  */
  template <class NamedParameters = CGAL::parameters::Default_named_parameters>
  explicit Part_saliency(const TriangleMesh& tm, const NamedParameters& np = CGAL::parameters::default_values())
    : face_index_(get(CGAL::dynamic_face_property_t<std::size_t>(), tm))
  {
    const char* name = "CGAL::Mesh_saliency::Part_saliency";
    const internal::Saliency_settings settings = internal::saliency_settings(np, name);
    const double delta = CGAL::parameters::choose_parameter(
        CGAL::parameters::get_parameter(np, internal_np::effective_area_weight), 0.5);
    if(!(delta >= 0 && delta <= 1))
      throw std::invalid_argument(std::string(name) + ": effective_area_weight must lie in [0, 1]");
    mesh_ = std::make_unique<internal::Mesh_arrays>(internal::make_mesh_arrays(tm, np, name));
    relative_areas_ = std::make_unique<std::vector<double>>(internal::relative_effective_areas(*mesh_, delta));
    const auto fim = get_initialized_face_index_map(tm, np);
    for(face_descriptor f : faces(tm))
      put(face_index_, f, get(fim, f));
    state_ = std::make_unique<internal::Part_saliency_state>(*mesh_, *relative_areas_, settings.part_weights());
  }

  /// adds `f` to the part. \pre `f` is not in the part (else throws `std::logic_error`).
  void insert(face_descriptor f) { state_->insert(get(face_index_, f)); }
  /// removes `f` from the part. \pre `f` is in the part (else throws `std::logic_error`).
  void remove(face_descriptor f) { state_->remove(get(face_index_, f)); }
  /// whether `f` is in the part.
  bool contains(face_descriptor f) const { return state_->contains(get(face_index_, f)); }
  /// number of faces in the part.
  std::size_t size() const { return state_->size(); }

  /// \f$PS(P)\f$, in [0, 1]; higher is more salient. 0 for an empty part.
  double saliency() const { return state_->saliency(); }
  /// \f$PS(P \cup \{f\})\f$ for a face `f` not in the part, computed without changing the part.
  double saliency_with(face_descriptor f) const { return state_->saliency_with(get(face_index_, f)); }
  /// \f$PD(P)\f$, in [0, 1].
  double protrusion_degree() const { return state_->protrusion_degree(); }
  /// \f$RS(P)\f$, in [0, 1].
  double relative_size() const { return state_->relative_size(); }
  /// \f$BS(P)\f$, in [0, 1].
  double boundary_strength() const { return state_->boundary_strength(); }

private:
  Face_index_map face_index_;
  std::unique_ptr<internal::Mesh_arrays> mesh_;
  // on the heap, so that the state's references survive a move of this object
  std::unique_ptr<std::vector<double>> relative_areas_;
  std::unique_ptr<internal::Part_saliency_state> state_;
};

} // namespace Mesh_saliency
} // namespace CGAL

#endif // CGAL_MESH_SALIENCY_PART_SALIENCY_H
