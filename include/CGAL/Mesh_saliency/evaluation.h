// Copyright (c) 2026 The Mesh_saliency authors.
//
// This file is part of CGAL (www.cgal.org).
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : The Mesh_saliency authors

#ifndef CGAL_MESH_SALIENCY_EVALUATION_H
#define CGAL_MESH_SALIENCY_EVALUATION_H

#include <CGAL/license/Mesh_saliency.h>

#include <CGAL/Mesh_saliency/internal/evaluation_contingency.h>
#include <CGAL/Mesh_saliency/internal/evaluation_cut_discrepancy.h>
#include <CGAL/Mesh_saliency/internal/evaluation_labels.h>
#include <CGAL/Mesh_saliency/internal/evaluation_mesh.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Mesh_saliency {

/*!
  \ingroup PkgMeshSaliencyRef

  Directional and symmetric Hamming distances of a segmentation \f$S_1\f$
  against a reference \f$S_2\f$, measured by area (Chen et al. 2009, §4.2).
  All three lie in [0, 1), 0 meaning the segmentations are equal up to relabelling.
*/
struct Hamming_distance
{
  /// \f$R_m = \sum_j (|S_{2,j}| - \max_i |S_{1,i} \cap S_{2,j}|) / A\f$ (the benchmark's
  /// "missing rate" when \f$S_2\f$ is the reference): the area fraction of the reference
  /// outside the best match in \f$S_1\f$ of each of its segments. Large when \f$S_1\f$
  /// splits reference segments; 0 when every reference segment lies inside one segment
  /// of \f$S_1\f$ (e.g.\ \f$S_1\f$ a single segment).
  double rm = 0;
  /// \f$R_f\f$ ("false-alarm rate"): the same with \f$S_1\f$ and \f$S_2\f$ swapped. Large
  /// when \f$S_1\f$ merges reference segments; 0 when \f$S_1\f$ refines \f$S_2\f$.
  double rf = 0;
  /// \f$(R_m + R_f) / 2\f$, symmetric in \f$S_1, S_2\f$.
  double hd = 0;
};

/*!
  \ingroup PkgMeshSaliencyRef

  Rand index of two segmentations over the \f$n(n-1)/2\f$ unordered pairs of faces
  (not area weighted).
*/
struct Rand_index
{
  /// \f$1 - RI\f$, in [0, 1]: the fraction of face pairs on which the segmentations
  /// disagree (same segment in one, different segments in the other). 0 for equal
  /// segmentations up to relabelling; symmetric.
  double error = 0;
  /// \f$RI = 1 - \f$ `error`, in [0, 1].
  double ri = 1;
  /// The value the benchmark's own program prints: the same count of disagreeing pairs
  /// divided by \f$n \lfloor (n-1)/2 \rfloor\f$ instead of \f$n(n-1)/2\f$ (an integer
  /// division), i.e. `error` times \f$\frac{(n-1)/2}{\lfloor (n-1)/2 \rfloor}\f$; about
  /// \f$1/n\f$ larger in relative terms when \f$n\f$ is even, equal when it is odd.
  /// Use it only to compare with published figures.
  double benchmark_error = 0;
};

/*!
  \ingroup PkgMeshSaliencyRef

  Global and local consistency errors of two segmentations (Martin et al. 2001, as the
  Princeton benchmark computes them). With \f$R_k(f)\f$ the segment of face \f$f\f$ in
  \f$S_k\f$ and \f$E(S_1,S_2,f) = |R_1(f) \setminus R_2(f)| / |R_1(f)|\f$:
  \f$GCE = \min(\sum_f E(S_1,S_2,f), \sum_f E(S_2,S_1,f)) / n\f$ and
  \f$LCE = \sum_f \min(E(S_1,S_2,f), E(S_2,S_1,f)) / n\f$. All four values lie in [0, 1),
  are symmetric, are 0 for equal segmentations up to relabelling, and \f$LCE \le GCE\f$.
  They are 0 whenever one segmentation refines the other; in particular when either
  has a single segment or \f$n\f$ segments. The benchmark's program returns 0 in these
  last two cases by an explicit test; the formulas give 0 there as well, so the values
  agree with it.
*/
struct Consistency_error
{
  /// GCE with the sets \f$|\cdot|\f$ measured by area (the benchmark's headline GCE);
  /// the sum over faces is still divided by the number of faces.
  double gce = 0;
  /// LCE with the sets measured by area (the benchmark's headline LCE).
  double lce = 0;
  /// GCE with the sets measured by face count.
  double gce_faces = 0;
  /// LCE with the sets measured by face count.
  double lce_faces = 0;
};

/*!
  \ingroup PkgMeshSaliencyRef

  All the metrics of the Princeton Segmentation Benchmark for one pair of segmentations.
  Lower is better for every number but `rand_index.ri`.
*/
struct Segmentation_comparison
{
  /// Cut discrepancy, see `cut_discrepancy()`; empty when undefined.
  std::optional<double> cut_discrepancy;
  /// See `hamming_distance()`.
  Hamming_distance hamming;
  /// See `rand_index()`.
  Rand_index rand;
  /// See `consistency_error()`.
  Consistency_error consistency;
};

/// \cond SKIP_IN_MANUAL
namespace internal {

template <class TriangleMesh, class FaceSegmentMap, class FaceIndexMap>
std::vector<typename boost::property_traits<FaceSegmentMap>::value_type>
ids_of(const TriangleMesh& tm, const FaceSegmentMap& segment_ids, FaceIndexMap fim, const char*)
{
  return ids_by_face_index(tm, segment_ids, fim);
}

template <class TriangleMesh, class Id, class FaceIndexMap>
const std::vector<Id>& ids_of(const TriangleMesh& tm, const std::vector<Id>& segment_ids,
                              FaceIndexMap, const char* which)
{
  static_assert(std::is_integral<Id>::value, "segment ids must be integers");
  check_number_of_ids(segment_ids, static_cast<std::size_t>(num_faces(tm)), which);
  return segment_ids;
}

inline Hamming_distance make_hamming_distance(const Contingency_table& t, double total_area)
{
  const std::pair<double, double> r = hamming_rates(t, total_area);
  Hamming_distance h;
  h.rm = r.first;
  h.rf = r.second;
  h.hd = (h.rm + h.rf) / 2;
  return h;
}

inline Rand_index make_rand_index(const Contingency_table& t)
{
  Rand_index r;
  const std::uint64_t n = t.number_of_faces;
  if(n < 2)
    return r; // no pair, nothing to disagree on
  const double disagreements = double(rand_disagreements(t));
  r.error = disagreements / double(pairs_of(n));
  r.ri = 1 - r.error;
  r.benchmark_error = disagreements / (double(n) * double((n - 1) / 2));
  return r;
}

inline Consistency_error make_consistency_error(const Contingency_table& t)
{
  Consistency_error c;
  const std::size_t n = t.number_of_faces, k1 = t.row_counts.size(), k2 = t.column_counts.size();
  if(k1 == 1 || k2 == 1 || k1 == n || k2 == n)
    return c; // the benchmark's shortcut; the formulas give 0 here too
  const Consistency_sums area = consistency_sums(t, true), count = consistency_sums(t, false);
  c.gce = area.gce;
  c.lce = area.lce;
  c.gce_faces = count.gce;
  c.lce_faces = count.lce;
  return c;
}

} // namespace internal
/// \endcond

/*!
  \ingroup PkgMeshSaliencyRef

  Evaluates many segmentations of one mesh against each other, sharing the set-up.

  The free functions `cut_discrepancy()`, `hamming_distance()`, `rand_index()`,
  `consistency_error()` and `compare_segmentations()` each copy the mesh data
  (\f$O(n)\f$) and, for the cut discrepancy, run one Dijkstra search per segmentation.
  A benchmark comparing each of \f$m\f$ segmentations of a model with \f$h\f$ others
  should rather build one evaluator per mesh and one `Segmentation` per segmentation
  (one search each), then call `compare()` for each pair at \f$O(n \log n)\f$ cost.

  The evaluator copies what it needs and keeps no reference to the mesh. Its member
  functions are `const` and may be called concurrently.
*/
class Segmentation_evaluator
{
public:
  /*!
    A segmentation prepared for comparisons: dense labels, cut vertices, and the
    edge-path distance of every vertex to the nearest cut vertex.
  */
  class Segmentation
  {
  public:
    /// Number of distinct segment ids.
    std::size_t number_of_segments() const { return labels_.number_of_segments; }
    /// Number of cut vertices: endpoints of interior edges whose two faces lie in
    /// different segments.
    std::size_t number_of_cut_vertices() const { return cut_.size(); }

  private:
    friend class Segmentation_evaluator;
    internal::Dense_labels labels_;
    std::vector<std::size_t> cut_;
    std::vector<double> distance_to_cut_;
  };

  /*!
    Copies the face areas, the face centroids' average radius and the vertex graph of `tm`.

    \tparam TriangleMesh a model of `FaceListGraph` and `EdgeListGraph` whose faces are triangles
    \tparam NamedParameters a sequence of named parameters

    \param tm the mesh
    \param np an optional sequence of
      <a href="https://doc.cgal.org/latest/BGL/group__bgl__namedparameters.html">named parameters</a>
      among the ones listed below

    \cgalNamedParamsBegin
      \cgalParamNBegin{vertex_point_map}
        \cgalParamDescription{a property map associating points to the vertices of `tm`}
        \cgalParamType{a model of `ReadablePropertyMap` with `boost::graph_traits<TriangleMesh>::%vertex_descriptor` as key type and `%Point_3` as value type}
        \cgalParamDefault{`boost::get(CGAL::vertex_point, tm)`}
      \cgalParamNEnd
      \cgalParamNBegin{vertex_index_map}
        \cgalParamDescription{a property map associating to each vertex of `tm` a unique index between `0` and `num_vertices(tm) - 1`}
        \cgalParamDefault{an automatically indexed internal map}
      \cgalParamNEnd
      \cgalParamNBegin{face_index_map}
        \cgalParamDescription{a property map associating to each face of `tm` a unique index between `0` and `num_faces(tm) - 1`; a `std::vector` of ids is indexed by it}
        \cgalParamDefault{an automatically indexed internal map (the order of `faces(tm)`)}
      \cgalParamNEnd
      \cgalParamNBegin{geom_traits}
        \cgalParamDescription{an instance of a geometric traits class}
        \cgalParamType{a model of `Kernel`}
        \cgalParamDefault{a \cgal kernel deduced from the point type}
      \cgalParamNEnd
    \cgalNamedParamsEnd

    \throws std::invalid_argument if `tm` has no face, is not a triangle mesh, has a total area
      that is zero (all faces degenerate, or coordinates below about 1e-160) or not finite (a
      non-finite coordinate in a face, or coordinates above about 1e150), or an index map is not
      a bijection onto \f$[0, n)\f$ (as for a `CGAL::Surface_mesh` with removed elements before
      `collect_garbage()`). The coordinates of isolated vertices are not used.

    Complexity: \f$O(n + e \log e)\f$ for \f$n\f$ faces and \f$e\f$ edges.
  */
  template <class TriangleMesh, class NamedParameters = CGAL::parameters::Default_named_parameters>
  explicit Segmentation_evaluator(const TriangleMesh& tm,
                                  const NamedParameters& np = CGAL::parameters::default_values())
    : mesh_(internal::make_evaluation_mesh(tm, np))
  {}

  /// Number of faces \f$n\f$ of the mesh.
  std::size_t number_of_faces() const { return mesh_.number_of_faces(); }
  /// Total area \f$A\f$ of the mesh.
  double area() const { return mesh_.total_area; }
  /// Area-weighted mean distance of the face centroids to the area-weighted centroid of
  /// the surface: the length unit of the cut discrepancy.
  double average_radius() const { return mesh_.average_radius; }

  /*!
    Prepares a segmentation given as one integer id per face, indexed by face index.
    Ids are arbitrary integers (not necessarily contiguous, possibly negative).

    \throws std::invalid_argument if `ids.size()` differs from the number of faces.

    Complexity: \f$O(n \log n + e \log e)\f$ (one multi-source Dijkstra search).
  */
  template <class Id>
  Segmentation segmentation(const std::vector<Id>& ids) const
  {
    static_assert(std::is_integral<Id>::value, "segment ids must be integers");
    internal::check_number_of_ids(ids, number_of_faces(), "the segmentation");
    Segmentation s;
    s.labels_ = internal::make_dense_labels(ids);
    s.cut_ = internal::cut_vertices(mesh_, s.labels_);
    s.distance_to_cut_ = internal::distances_to(mesh_, s.cut_);
    return s;
  }

  /*!
    Prepares a segmentation given as a face property map of `tm`, which must be the mesh
    the evaluator was built from, with the same named parameters.

    \tparam FaceSegmentMap a model of `ReadablePropertyMap` with
      `boost::graph_traits<TriangleMesh>::%face_descriptor` as key type and an integral value type
  */
  template <class TriangleMesh, class FaceSegmentMap,
            class NamedParameters = CGAL::parameters::Default_named_parameters>
  Segmentation segmentation(const TriangleMesh& tm, FaceSegmentMap segment_ids,
                            const NamedParameters& np = CGAL::parameters::default_values()) const
  {
    return segmentation(
      internal::ids_by_face_index(tm, segment_ids, CGAL::get_initialized_face_index_map(tm, np)));
  }

  /// Cut discrepancy of `s1` and `s2`, see `cut_discrepancy()`. Complexity: \f$O(|C_1| + |C_2|)\f$.
  std::optional<double> cut_discrepancy(const Segmentation& s1, const Segmentation& s2) const
  {
    return internal::cut_discrepancy(mesh_, s1.cut_, s1.distance_to_cut_, s2.cut_,
                                     s2.distance_to_cut_);
  }
  /// Hamming distance of `s1` against the reference `s2`. Complexity: \f$O(n \log n)\f$.
  Hamming_distance hamming_distance(const Segmentation& s1, const Segmentation& s2) const
  {
    return internal::make_hamming_distance(table(s1, s2), mesh_.total_area);
  }
  /// Rand index of `s1` and `s2`. Complexity: \f$O(n \log n)\f$.
  Rand_index rand_index(const Segmentation& s1, const Segmentation& s2) const
  {
    return internal::make_rand_index(table(s1, s2));
  }
  /// Consistency errors of `s1` and `s2`. Complexity: \f$O(n \log n)\f$.
  Consistency_error consistency_error(const Segmentation& s1, const Segmentation& s2) const
  {
    return internal::make_consistency_error(table(s1, s2));
  }
  /// All the metrics of `s1` against the reference `s2`, from one contingency table.
  Segmentation_comparison compare(const Segmentation& s1, const Segmentation& s2) const
  {
    const internal::Contingency_table t = table(s1, s2);
    Segmentation_comparison c;
    c.cut_discrepancy = cut_discrepancy(s1, s2);
    c.hamming = internal::make_hamming_distance(t, mesh_.total_area);
    c.rand = internal::make_rand_index(t);
    c.consistency = internal::make_consistency_error(t);
    return c;
  }

private:
  internal::Contingency_table table(const Segmentation& s1, const Segmentation& s2) const
  {
    return internal::make_contingency_table(s1.labels_, s2.labels_, mesh_.face_areas);
  }

  internal::Evaluation_mesh mesh_;
};

/*!
  \ingroup PkgMeshSaliencyRef

  Cut discrepancy of the segmentation `segmentation` against `reference` (Chen et al. 2009,
  §4.1), as the Princeton benchmark's evaluator computes it.

  The cut vertices \f$C_k\f$ of a segmentation are the endpoints of the interior edges whose
  two faces lie in different segments. With \f$d(v, C)\f$ the length of the shortest path
  along mesh edges (Euclidean edge lengths) from \f$v\f$ to \f$C\f$,
  \f[ CD = \frac{\sum_{v \in C_1} d(v, C_2) + \sum_{v \in C_2} d(v, C_1)}{(|C_1| + |C_2|)\, r} \f]
  where \f$r\f$ is the area-weighted mean distance of the face centroids to the area-weighted
  centroid of the surface. Symmetric; 0 when the cuts coincide; not bounded above
  (typically below 1).

  \tparam TriangleMesh a model of `FaceListGraph` and `EdgeListGraph` whose faces are triangles
  \tparam FaceSegmentMap1, FaceSegmentMap2 models of `ReadablePropertyMap` with
    `boost::graph_traits<TriangleMesh>::%face_descriptor` as key type and an integral value
    type (the segment id), or `std::vector`s of integers indexed by face index
  \tparam NamedParameters a sequence of named parameters

  \param tm the mesh
  \param segmentation the segmentation to evaluate (arbitrary integer ids)
  \param reference the reference segmentation
  \param np optional named parameters: `vertex_point_map`, `vertex_index_map`,
    `face_index_map` and `geom_traits`, as for the constructor of `Segmentation_evaluator`

  \returns the cut discrepancy, or an empty optional when it is undefined: when either
    segmentation has no cut vertex (a single segment), or when no cut vertex of one can
    reach a cut vertex of the other. Cut vertices of a connected component that has no
    cut in the other segmentation are left out of the mean.

  \throws std::invalid_argument in the cases of the `Segmentation_evaluator` constructor, or if a
    `std::vector` of ids does not have one entry per face.

  Complexity: \f$O(n \log n + e \log e)\f$: one multi-source Dijkstra search
  (`boost::dijkstra_shortest_paths`) from each cut.
*/
template <class TriangleMesh, class FaceSegmentMap1, class FaceSegmentMap2,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
std::optional<double> cut_discrepancy(const TriangleMesh& tm, const FaceSegmentMap1& segmentation,
                                      const FaceSegmentMap2& reference,
                                      const NamedParameters& np = CGAL::parameters::default_values())
{
  const Segmentation_evaluator e(tm, np);
  const auto fim = CGAL::get_initialized_face_index_map(tm, np);
  return e.cut_discrepancy(
    e.segmentation(internal::ids_of(tm, segmentation, fim, "the segmentation")),
    e.segmentation(internal::ids_of(tm, reference, fim, "the reference")));
}

/*!
  \ingroup PkgMeshSaliencyRef

  Hamming distance of `segmentation` against `reference`, see `Hamming_distance` for the
  definitions and ranges. Template parameters, parameters and exceptions as for
  `cut_discrepancy()`.

  Complexity: \f$O(n \log n)\f$ (a sparse contingency table of the two segmentations).
*/
template <class TriangleMesh, class FaceSegmentMap1, class FaceSegmentMap2,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
Hamming_distance hamming_distance(const TriangleMesh& tm, const FaceSegmentMap1& segmentation,
                                  const FaceSegmentMap2& reference,
                                  const NamedParameters& np = CGAL::parameters::default_values())
{
  const internal::Evaluation_mesh m = internal::make_evaluation_mesh(tm, np, false);
  const auto fim = CGAL::get_initialized_face_index_map(tm, np);
  return internal::make_hamming_distance(
    internal::make_contingency_table(
      internal::make_dense_labels(internal::ids_of(tm, segmentation, fim, "the segmentation")),
      internal::make_dense_labels(internal::ids_of(tm, reference, fim, "the reference")),
      m.face_areas),
    m.total_area);
}

/*!
  \ingroup PkgMeshSaliencyRef

  Rand index of `segmentation` and `reference`, see `Rand_index` for the definitions and
  ranges (including the benchmark program's slightly different normalisation). A mesh with
  a single face has no pair of faces: `error` is then 0. Template parameters, parameters
  and exceptions as for `cut_discrepancy()`; the geometry is not used.

  Complexity: \f$O(n \log n)\f$ (a sparse contingency table of the two segmentations).
*/
template <class TriangleMesh, class FaceSegmentMap1, class FaceSegmentMap2,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
Rand_index rand_index(const TriangleMesh& tm, const FaceSegmentMap1& segmentation,
                      const FaceSegmentMap2& reference,
                      const NamedParameters& np = CGAL::parameters::default_values())
{
  internal::check_triangle_mesh(tm);
  const auto fim = CGAL::get_initialized_face_index_map(tm, np);
  return internal::make_rand_index(internal::make_contingency_table(
    internal::make_dense_labels(internal::ids_of(tm, segmentation, fim, "the segmentation")),
    internal::make_dense_labels(internal::ids_of(tm, reference, fim, "the reference")),
    std::vector<double>()));
}

/*!
  \ingroup PkgMeshSaliencyRef

  Global and local consistency errors of `segmentation` and `reference`, by area and by
  face count, see `Consistency_error` for the definitions and ranges. A segment of zero
  area counts as error 0 in the area-based variants. Template parameters, parameters and
  exceptions as for `cut_discrepancy()`.

  Complexity: \f$O(n \log n)\f$ (a sparse contingency table of the two segmentations).
*/
template <class TriangleMesh, class FaceSegmentMap1, class FaceSegmentMap2,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
Consistency_error consistency_error(const TriangleMesh& tm, const FaceSegmentMap1& segmentation,
                                    const FaceSegmentMap2& reference,
                                    const NamedParameters& np = CGAL::parameters::default_values())
{
  const internal::Evaluation_mesh m = internal::make_evaluation_mesh(tm, np, false);
  const auto fim = CGAL::get_initialized_face_index_map(tm, np);
  return internal::make_consistency_error(internal::make_contingency_table(
    internal::make_dense_labels(internal::ids_of(tm, segmentation, fim, "the segmentation")),
    internal::make_dense_labels(internal::ids_of(tm, reference, fim, "the reference")),
    m.face_areas));
}

/*!
  \ingroup PkgMeshSaliencyRef

  All the benchmark's metrics of `segmentation` against `reference` at once (one set-up,
  one contingency table). Template parameters, parameters and exceptions as for
  `cut_discrepancy()`. To compare many segmentations of one mesh, use a
  `Segmentation_evaluator`.

  Complexity: \f$O(n \log n + e \log e)\f$.
*/
template <class TriangleMesh, class FaceSegmentMap1, class FaceSegmentMap2,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
Segmentation_comparison compare_segmentations(const TriangleMesh& tm,
                                              const FaceSegmentMap1& segmentation,
                                              const FaceSegmentMap2& reference,
                                              const NamedParameters& np = CGAL::parameters::default_values())
{
  const Segmentation_evaluator e(tm, np);
  const auto fim = CGAL::get_initialized_face_index_map(tm, np);
  return e.compare(e.segmentation(internal::ids_of(tm, segmentation, fim, "the segmentation")),
                   e.segmentation(internal::ids_of(tm, reference, fim, "the reference")));
}

} // namespace Mesh_saliency
} // namespace CGAL

#endif // CGAL_MESH_SALIENCY_EVALUATION_H
