// Copyright (c) 2026 The Mesh_saliency authors.
//
// This file is part of CGAL (www.cgal.org).
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : The Mesh_saliency authors

#ifndef CGAL_MESH_SALIENCY_INTERNAL_MESH_ARRAYS_H
#define CGAL_MESH_SALIENCY_INTERNAL_MESH_ARRAYS_H

#include <CGAL/license/Mesh_saliency.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/Mesh_saliency/internal/parallel_blocks.h>

#include <boost/range/value_type.hpp>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <memory>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Mesh_saliency {
namespace internal {

using Vec3 = std::array<double, 3>;

inline Vec3 operator-(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline Vec3 operator+(const Vec3& a, const Vec3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
inline Vec3 operator*(double s, const Vec3& a) { return {s * a[0], s * a[1], s * a[2]}; }
inline double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline Vec3 cross(const Vec3& a, const Vec3& b)
{
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
inline double squared_distance(const Vec3& a, const Vec3& b) { const Vec3 d = a - b; return dot(d, d); }
inline double distance(const Vec3& a, const Vec3& b) { return std::sqrt(squared_distance(a, b)); }

// The allocator of Array: like std::allocator, but resize() default-initialises the new
// elements, which for the numbers and std::arrays stored here means it leaves them unwritten.
// With std::vector's value-initialisation, every array of the mesh copy was first zeroed by
// the calling thread, then overwritten by the fill loops; the zeroing cost a pass over memory
// and, on fresh memory, all the page faults (several ns per byte on some virtual machines),
// on one thread. Now the fill loops, run on TBB's threads, are the first to touch the memory.
// Every element of an Array must therefore be written before it is read.
template <class T>
struct Default_init_allocator : std::allocator<T>
{
  template <class U>
  struct rebind
  {
    using other = Default_init_allocator<U>;
  };
  Default_init_allocator() = default;
  template <class U>
  Default_init_allocator(const Default_init_allocator<U>&) noexcept
  {}
  template <class U>
  void construct(U* p) noexcept(std::is_nothrow_default_constructible<U>::value)
  {
    ::new(static_cast<void*>(p)) U;
  }
  template <class U, class... Args>
  void construct(U* p, Args&&... args)
  {
    ::new(static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
};

template <class T>
using Array = std::vector<T, Default_init_allocator<T>>;

// 32-bit indices: half the memory traffic of std::size_t, for meshes of up to 4 billion elements.
using Index = std::uint32_t;
constexpr Index no_index = (std::numeric_limits<Index>::max)();

// Compressed rows: the items of row i are items[offsets[i]] .. items[offsets[i+1]-1].
struct Compressed_rows
{
  Array<Index> offsets;
  Array<Index> items;

  std::size_t begin(std::size_t i) const { return offsets[i]; }
  std::size_t end(std::size_t i) const { return offsets[i + 1]; }
  std::size_t size(std::size_t i) const { return offsets[i + 1] - offsets[i]; }
};

// A flat, index-based copy of a triangle mesh. The saliency and segmentation
// algorithms visit millions of small neighbourhoods; reading contiguous arrays
// instead of going through the graph traits and property maps each time is what
// keeps them near one microsecond per vertex, and the copy is made once per call.
struct Mesh_arrays
{
  std::size_t number_of_vertices = 0;
  std::size_t number_of_faces = 0;
  Array<Vec3> points;
  Array<std::array<Index, 3>> face_vertices;
  // face_neighbors[f][j]: the face across the edge (face_vertices[f][j], face_vertices[f][(j+1)%3]),
  // no_index on a border edge.
  Array<std::array<Index, 3>> face_neighbors;
  Array<Vec3> face_normals;   // unit length, or zero for a degenerate face
  Array<Vec3> vertex_normals; // unit length, or zero for an isolated vertex
  Array<double> face_areas;
  double total_area = 0;
  double orientation = 1; // +1 if the faces are oriented outwards (positive signed volume), -1 if inwards
  Compressed_rows vertex_neighbors; // adjacent vertices, in the order of the halfedges around the vertex
  Compressed_rows vertex_faces;     // incident faces
};

// Face f's unit normal and area from `nd`, the cross product of two of its edges (twice its
// vector area): a zero normal for a degenerate face.
inline void set_face_normal_and_area(Array<Vec3>& face_normals, Array<double>& face_areas, std::size_t f,
                                     const Vec3& nd)
{
  const double length = std::sqrt(dot(nd, nd));
  face_areas[f] = 0.5 * length;
  face_normals[f] = length > 0 ? (1.0 / length) * nd : Vec3{0, 0, 0};
}
inline void set_face_normal_and_area(Mesh_arrays& m, std::size_t f, const Vec3& nd)
{
  set_face_normal_and_area(m.face_normals, m.face_areas, f, nd);
}

// Area-weighted vertex normals, from the face normals: degenerate faces add nothing.
// Each vertex sums its own row of incident faces, in the row's order, so the sums are the same
// in parallel. (A scatter over the faces would be sequential; at a non-manifold vertex, the
// row holds what the halfedge circulation reaches, as for the rings.) The faces are
// `connectivity`'s, their normals and areas given apart (those of points that moved, or its own).
inline void set_vertex_normals(const Mesh_arrays& connectivity, const Array<Vec3>& face_normals,
                               const Array<double>& face_areas, Array<Vec3>& vertex_normals, bool parallel)
{
  const Compressed_rows& vertex_faces = connectivity.vertex_faces;
  vertex_normals.resize(connectivity.number_of_vertices);
  for_each_block(connectivity.number_of_vertices, parallel, [&](std::size_t first, std::size_t last) {
    for(std::size_t v = first; v < last; ++v)
    {
      Vec3 n{0, 0, 0};
      for(std::size_t j = vertex_faces.begin(v); j < vertex_faces.end(v); ++j)
      {
        const Index f = vertex_faces.items[j];
        n = n + face_areas[f] * face_normals[f];
      }
      const double len = std::sqrt(dot(n, n));
      vertex_normals[v] = (len > 0) ? (1.0 / len) * n : Vec3{0, 0, 0};
    }
  });
}
inline void set_vertex_normals(Mesh_arrays& m, bool parallel)
{
  set_vertex_normals(m, m.face_normals, m.face_areas, m.vertex_normals, parallel);
}

// +1 if the mesh's faces are oriented outwards (positive signed volume), -1 otherwise: what
// tells a protrusion from a pit and a concave crease from a convex one, whichever way the
// faces of a closed mesh are oriented. The volume is that of the cones from the centroid of the
// vertices, so that on an open mesh too the answer does not change when the mesh is moved.
inline double outward_orientation(const Mesh_arrays& mesh)
{
  Vec3 centroid{0, 0, 0};
  for(const Vec3& p : mesh.points)
    centroid = centroid + p;
  if(!mesh.points.empty())
    centroid = (1.0 / double(mesh.points.size())) * centroid;
  double six_volume = 0;
  for(const auto& fv : mesh.face_vertices)
    six_volume += dot(mesh.points[fv[0]] - centroid,
                      cross(mesh.points[fv[1]] - centroid, mesh.points[fv[2]] - centroid));
  return six_volume < 0 ? -1.0 : 1.0;
}

// The edge on side `side` of face f (from its vertex `side` to the next), shared with the face g
// across it: its length and whether the surface folds inwards there (for the outside of the mesh).
struct Edge_geometry
{
  double length = 0;
  bool concave = false;
  double one_minus_cos = 0; // 1 - cos of the dihedral angle between the face normals
  // in [0, 1]: (1 - cos dihedral) / 2 where the surface folds inwards, 0 where it is convex
  double concavity() const { return concave ? 0.5 * one_minus_cos : 0.0; }
};

inline Edge_geometry edge_geometry(const Mesh_arrays& mesh, Index f, int side)
{
  const Index g = mesh.face_neighbors[f][side];
  const auto& fv = mesh.face_vertices[f];
  const Index a = fv[side], b = fv[(side + 1) % 3];
  Edge_geometry e;
  e.length = distance(mesh.points[a], mesh.points[b]);
  e.one_minus_cos = std::max(0.0, 1.0 - dot(mesh.face_normals[f], mesh.face_normals[g]));
  for(Index c : mesh.face_vertices[g])
    if(c != a && c != b)
      e.concave = mesh.orientation * dot(mesh.face_normals[f], mesh.points[c] - mesh.points[a]) > 0;
  return e;
}

// The length-weighted mean of Edge_geometry::concavity() over the mesh's inner edges (0 without
// any): what a crease is measured against, so that the test does not depend on the sampling.
inline double mean_concavity(const Mesh_arrays& mesh)
{
  double length = 0, concavity = 0;
  for(std::size_t f = 0; f < mesh.number_of_faces; ++f)
    for(int side = 0; side < 3; ++side)
    {
      const Index g = mesh.face_neighbors[f][side];
      if(g == no_index || g < f)
        continue;
      const Edge_geometry e = edge_geometry(mesh, Index(f), side);
      length += e.length;
      concavity += e.length * e.concavity();
    }
  return length > 0 ? concavity / length : 0.0;
}

template <class TriangleMesh>
void check_triangle_mesh(const TriangleMesh& tm, const char* function_name)
{
  for(auto f : faces(tm))
    if(!CGAL::is_triangle(halfedge(f, tm), tm))
      throw std::invalid_argument(std::string(function_name) +
                                  ": the mesh has a face that is not a triangle "
                                  "(triangulate it first, e.g. with CGAL::Polygon_mesh_processing::triangulate_faces())");
}

// The elements of `range` by index: throws unless `index` maps them one-to-one onto [0, n),
// since the arrays below are indexed with it and every entry must be a real element. A
// CGAL::Surface_mesh with removed elements (before collect_garbage()) counts them in
// num_faces() and num_vertices(), so its ranges have fewer elements than that; a user map
// that is not initialised has any values.
template <class Range, class IndexMap>
std::vector<typename boost::range_value<Range>::type>
descriptors_by_index(const Range& range, const IndexMap& index, std::size_t n, const char* what,
                     const char* function_name)
{
  std::vector<typename boost::range_value<Range>::type> at(n);
  std::vector<char> seen(n, 0);
  std::size_t count = 0;
  bool ok = true;
  for(auto x : range)
  {
    const auto i = static_cast<std::size_t>(get(index, x));
    ++count;
    if(i >= n || seen[i])
      ok = false;
    else
    {
      seen[i] = 1;
      at[i] = x;
    }
  }
  if(!ok || count != n)
    throw std::invalid_argument(std::string(function_name) + ": the " + what + " index map does not number the " +
                                std::to_string(count) + " " + what + "s 0 to " + std::to_string(n) + " - 1 "
                                "(a CGAL::Surface_mesh with removed elements needs collect_garbage() first)");
  return at;
}

// make_mesh_arrays(), from the traits and maps of the named parameters: a template on their
// types only, so that the calls with different named parameters but the same maps (every
// public function's defaults) share one instance.
template <class TriangleMesh, class GeomTraits, class VertexPointMap, class VertexIndexMap, class FaceIndexMap>
Mesh_arrays make_mesh_arrays_from_maps(const TriangleMesh& tm, const GeomTraits& gt, const VertexPointMap& vpm,
                                       const VertexIndexMap& vim, const FaceIndexMap& fim,
                                       const char* function_name, bool parallel)
{
  using halfedge_descriptor = typename boost::graph_traits<TriangleMesh>::halfedge_descriptor;
  const halfedge_descriptor null_halfedge = boost::graph_traits<TriangleMesh>::null_halfedge();

  Mesh_arrays m;
  m.number_of_vertices = num_vertices(tm);
  m.number_of_faces = num_faces(tm);
  if(num_halfedges(tm) >= no_index)
    throw std::invalid_argument(std::string(function_name) + ": the mesh has too many elements (at most 2^32 - 1 halfedges)");
  // descriptors by index, so that the loops below can be split into blocks of indices
  const auto vertex_at = descriptors_by_index(vertices(tm), vim, m.number_of_vertices, "vertex", function_name);
  const auto face_at = descriptors_by_index(faces(tm), fim, m.number_of_faces, "face", function_name);

  // The points, checked in the same pass: the largest absolute coordinate of a vertex with faces
  // (a maximum, which does not depend on the blocks), and whether a coordinate is not finite.
  m.points.resize(m.number_of_vertices);
  std::atomic<double> magnitude{0};
  std::atomic<bool> has_non_finite{false};
  for_each_block(m.number_of_vertices, parallel, [&](std::size_t first, std::size_t last) {
    double block_magnitude = 0;
    for(std::size_t i = first; i < last; ++i)
    {
      const auto& p = get(vpm, vertex_at[i]);
      const Vec3 q{CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
      m.points[i] = q;
      if(!std::isfinite(q[0]) || !std::isfinite(q[1]) || !std::isfinite(q[2]))
        has_non_finite = true;
      else if(halfedge(vertex_at[i], tm) != null_halfedge)
        block_magnitude = (std::max)({block_magnitude, std::fabs(q[0]), std::fabs(q[1]), std::fabs(q[2])});
    }
    double seen = magnitude.load();
    while(block_magnitude > seen && !magnitude.compare_exchange_weak(seen, block_magnitude))
    {
    }
  });
  if(has_non_finite) // the message names the first such vertex, whichever block saw one
    for(std::size_t i = 0; i < m.number_of_vertices; ++i)
    {
      const Vec3& q = m.points[i];
      if(!std::isfinite(q[0]) || !std::isfinite(q[1]) || !std::isfinite(q[2]))
        throw std::invalid_argument(std::string(function_name) + ": vertex " + std::to_string(i) +
                                    " has a coordinate that is not a finite number");
    }
  // Every result is scale-invariant, but cross products (areas, normals) overflow beyond about
  // 1e154 and underflow below 1e-162. Far from that, points are scaled by a power of two, which
  // is exact: the results are those of the same mesh at unit size. Otherwise nothing changes.
  const double largest = magnitude;
  const bool rescale = largest > 0 && (largest > std::ldexp(1.0, 256) || largest < std::ldexp(1.0, -256));
  if(rescale)
  {
    int exponent = 0;
    std::frexp(largest, &exponent);
    for_each_block(m.number_of_vertices, parallel, [&](std::size_t first, std::size_t last) {
      for(std::size_t i = first; i < last; ++i)
        m.points[i] = std::ldexp(1.0, -exponent) * m.points[i];
    });
  }

  m.face_vertices.resize(m.number_of_faces);
  m.face_neighbors.resize(m.number_of_faces);
  m.face_normals.resize(m.number_of_faces);
  m.face_areas.resize(m.number_of_faces);
  const auto cross_product = gt.construct_cross_product_vector_3_object();
  const auto vector = gt.construct_vector_3_object();
  std::atomic<bool> has_other_polygons{false};
  for_each_block(m.number_of_faces, parallel, [&](std::size_t first, std::size_t last) {
    for(std::size_t fi = first; fi < last; ++fi)
    {
      const auto f = face_at[fi];
      const auto h = halfedge(f, tm);
      if(!CGAL::is_triangle(h, tm))
      {
        has_other_polygons = true;
        continue;
      }
      int j = 0;
      for(auto e : halfedges_around_face(h, tm))
      {
        m.face_vertices[fi][j] = Index(get(vim, source(e, tm)));
        const auto g = face(opposite(e, tm), tm);
        m.face_neighbors[fi][j] = (g == boost::graph_traits<TriangleMesh>::null_face()) ? no_index : Index(get(fim, g));
        ++j;
      }
      // One cross product gives both the normal and the area of a triangle: cheaper than
      // PMP::compute_face_normal() plus PMP::face_area(), which this loop would call for
      // every face of meshes with millions of them.
      Vec3 nd;
      if(rescale)
      {
        const auto& fv = m.face_vertices[fi];
        nd = cross(m.points[fv[1]] - m.points[fv[0]], m.points[fv[2]] - m.points[fv[0]]);
      }
      else
      {
        const auto& p = get(vpm, source(h, tm));
        const auto n = cross_product(vector(p, get(vpm, target(h, tm))), vector(p, get(vpm, target(next(h, tm), tm))));
        nd = Vec3{CGAL::to_double(n.x()), CGAL::to_double(n.y()), CGAL::to_double(n.z())};
      }
      set_face_normal_and_area(m, fi, nd);
    }
  });
  if(has_other_polygons)
    check_triangle_mesh(tm, function_name); // throws
  for(double area : m.face_areas)
    m.total_area += area;

  // Rows of vertex neighbours and incident faces: counted, summed up, then filled, each vertex
  // on its own.
  m.vertex_neighbors.offsets.resize(m.number_of_vertices + 1);
  m.vertex_faces.offsets.resize(m.number_of_vertices + 1);
  m.vertex_neighbors.offsets[0] = m.vertex_faces.offsets[0] = 0;
  for_each_block(m.number_of_vertices, parallel, [&](std::size_t first, std::size_t last) {
    for(std::size_t vi = first; vi < last; ++vi)
    {
      Index neighbors = 0, faces = 0;
      const halfedge_descriptor start = halfedge(vertex_at[vi], tm);
      if(start != null_halfedge)
        for(auto h : halfedges_around_target(start, tm))
        {
          ++neighbors;
          if(!is_border(h, tm))
            ++faces;
        }
      m.vertex_neighbors.offsets[vi + 1] = neighbors;
      m.vertex_faces.offsets[vi + 1] = faces;
    }
  });
  for(std::size_t i = 0; i < m.number_of_vertices; ++i)
  {
    m.vertex_neighbors.offsets[i + 1] += m.vertex_neighbors.offsets[i];
    m.vertex_faces.offsets[i + 1] += m.vertex_faces.offsets[i];
  }
  m.vertex_neighbors.items.resize(m.vertex_neighbors.offsets.back());
  m.vertex_faces.items.resize(m.vertex_faces.offsets.back());
  for_each_block(m.number_of_vertices, parallel, [&](std::size_t first, std::size_t last) {
    for(std::size_t vi = first; vi < last; ++vi)
    {
      const halfedge_descriptor start = halfedge(vertex_at[vi], tm);
      if(start == null_halfedge)
        continue;
      Index nn = m.vertex_neighbors.offsets[vi], nf = m.vertex_faces.offsets[vi];
      for(auto h : halfedges_around_target(start, tm))
      {
        m.vertex_neighbors.items[nn++] = Index(get(vim, source(h, tm)));
        if(!is_border(h, tm))
          m.vertex_faces.items[nf++] = Index(get(fim, face(h, tm)));
      }
    }
  });

  set_vertex_normals(m, parallel);
  m.orientation = outward_orientation(m);
  return m;
}

// The copy of `tm` that the algorithms work on, indexed by the vertex and face index maps of
// `np`. With `parallel`, its loops run on TBB's threads; every element is computed on its own,
// and sums run in the same order either way, so the copy is the same.
template <class TriangleMesh, class NamedParameters>
Mesh_arrays make_mesh_arrays(const TriangleMesh& tm, const NamedParameters& np, const char* function_name,
                             bool parallel = false)
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  using GT = typename GetGeomTraits<TriangleMesh, NamedParameters>::type;
  using VPM = typename GetVertexPointMap<TriangleMesh, NamedParameters>::const_type;
  const GT gt = choose_parameter<GT>(get_parameter(np, CGAL::internal_np::geom_traits));
  const VPM vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                   get_const_property_map(CGAL::vertex_point, tm));
  return make_mesh_arrays_from_maps(tm, gt, vpm, get_initialized_vertex_index_map(tm, np),
                                    get_initialized_face_index_map(tm, np), function_name, parallel);
}

// The number of mean edge lengths in `width` times the square root of the surface area: a
// length relative to the shape's size, counted in the sampling's units (face or vertex rings).
inline double rings_spanning(const Mesh_arrays& mesh, double width)
{
  if(mesh.number_of_faces == 0)
    return 0;
  double length_sum = 0;
  for(const auto& fv : mesh.face_vertices)
    for(int side = 0; side < 3; ++side)
      length_sum += distance(mesh.points[fv[side]], mesh.points[fv[(side + 1) % 3]]);
  const double mean_edge = length_sum / (3.0 * double(mesh.number_of_faces));
  return mean_edge > 0 ? width * std::sqrt(mesh.total_area) / mean_edge : 0.0;
}

} // namespace internal
} // namespace Mesh_saliency
} // namespace CGAL

#endif // CGAL_MESH_SALIENCY_INTERNAL_MESH_ARRAYS_H
