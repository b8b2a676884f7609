// Copyright (c) 2026 The Mesh_saliency authors.
//
// This file is part of CGAL (www.cgal.org).
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : The Mesh_saliency authors

#ifndef CGAL_MESH_SALIENCY_INTERNAL_SMOOTHING_H
#define CGAL_MESH_SALIENCY_INTERNAL_SMOOTHING_H

#include <CGAL/license/Mesh_saliency.h>

// The segmentation's noise step (smooth_noisy_mesh(), Noise_settings): a noisy mesh is told
// from a curved one by how much Taubin's lambda|mu smoothing takes its roughness away, and then
// segmented on a smoothed copy (the user's mesh is not touched), whose shape is seen at a
// coarser scale than the noise's (benchmark/README.md, "Noise and re-tessellation").

#include <CGAL/Mesh_saliency/internal/mesh_arrays.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Mesh_saliency {
namespace internal {

// What the smoothing moves: the points, and the normals and areas that follow from them, over a
// mesh's connectivity that it does not copy (the probe of smooth_noisy_mesh() smooths most meshes
// only to find them not noisy).
struct Moved_geometry
{
  Array<Vec3> points, face_normals, vertex_normals;
  Array<double> face_areas;
  Array<Vec3> next_points; // scratch of taubin_smoothing(), kept so that each pair costs no fresh memory
};

// The face normals and areas and the vertex normals of `geometry`'s points, per face and per
// vertex on TBB's threads if `parallel`.
inline void update_geometry(const Mesh_arrays& connectivity, Moved_geometry& geometry, bool parallel)
{
  geometry.face_normals.resize(connectivity.number_of_faces);
  geometry.face_areas.resize(connectivity.number_of_faces);
  for_each_block(connectivity.number_of_faces, parallel, [&](std::size_t first, std::size_t last) {
    for(std::size_t f = first; f < last; ++f)
    {
      const auto& fv = connectivity.face_vertices[f];
      const auto& p = geometry.points;
      set_face_normal_and_area(geometry.face_normals, geometry.face_areas, f,
                               cross(p[fv[1]] - p[fv[0]], p[fv[2]] - p[fv[0]]));
    }
  });
  set_vertex_normals(connectivity, geometry.face_normals, geometry.face_areas, geometry.vertex_normals, parallel);
}

// on_border[v] is 1 for the vertices of border edges: the smoothing keeps them where they are.
inline std::vector<char> border_vertices(const Mesh_arrays& m)
{
  std::vector<char> on_border(m.number_of_vertices, 0);
  for(std::size_t f = 0; f < m.number_of_faces; ++f)
    for(int j = 0; j < 3; ++j)
      if(m.face_neighbors[f][j] == no_index)
        on_border[m.face_vertices[f][j]] = on_border[m.face_vertices[f][(j + 1) % 3]] = 1;
  return on_border;
}

// The mean of the neighbours of vertex v, which has at least one: v plus its umbrella vector.
inline Vec3 neighbour_mean(const Mesh_arrays& connectivity, const Array<Vec3>& points, std::size_t v)
{
  const Compressed_rows& neighbors = connectivity.vertex_neighbors;
  Vec3 sum{0, 0, 0};
  for(std::size_t j = neighbors.begin(v); j < neighbors.end(v); ++j)
    sum = sum + points[neighbors.items[j]];
  return (1.0 / double(neighbors.size(v))) * sum;
}

// The umbrella vector of vertex v (which has neighbours) along its normal: how far the vertex
// stands out of its neighbours' mean, signed (positive where they lie on the normal's side).
inline double normal_offset(const Mesh_arrays& connectivity, const Array<Vec3>& points,
                            const Array<Vec3>& vertex_normals, std::size_t v)
{
  return dot(neighbour_mean(connectivity, points, v) - points[v], vertex_normals[v]);
}

// The mean of the neighbours of vertex v (which has at least one), each weighted by the inverse
// of its distance to v: Fujiwara's weights, the scale-dependent umbrella of Desbrun et al. 1999.
// Where v's edges differ in length (a sliver's long and short sides, a coarse and a fine side),
// the uniform mean lies towards the far neighbours and drags v along the surface, across the
// creases it should keep; this one stays with the near ones. A distance is taken as at least
// 1e-6 of v's longest edge, so that a neighbour on v's point has a finite weight; all neighbours
// on v's point: v itself.
inline Vec3 scale_dependent_neighbour_mean(const Mesh_arrays& connectivity, const Array<Vec3>& points, std::size_t v)
{
  const Compressed_rows& neighbors = connectivity.vertex_neighbors;
  double longest = 0;
  for(std::size_t j = neighbors.begin(v); j < neighbors.end(v); ++j)
    longest = (std::max)(longest, squared_distance(points[neighbors.items[j]], points[v]));
  if(!(longest > 0))
    return points[v];
  const double shortest = 1e-6 * std::sqrt(longest);
  Vec3 sum{0, 0, 0};
  double weights = 0;
  for(std::size_t j = neighbors.begin(v); j < neighbors.end(v); ++j)
  {
    const Vec3& u = points[neighbors.items[j]];
    const double weight = 1.0 / (std::max)(distance(u, points[v]), shortest);
    sum = sum + weight * u;
    weights += weight;
  }
  return (1.0 / weights) * sum;
}

// `iterations` lambda|mu pairs with the umbrella operator (lambda = 0.5, mu = -0.53: the
// pass band of Taubin 1995), uniform or `scale_dependent` (scale_dependent_neighbour_mean()),
// the vertices `on_border` kept; then the normals and areas again. Each step moves every vertex
// from the points before it, so that the vertices can move on TBB's threads (`parallel`) with
// the same result.
inline void taubin_smoothing(const Mesh_arrays& connectivity, Moved_geometry& geometry, unsigned iterations,
                             const std::vector<char>& on_border, bool scale_dependent, bool parallel = false)
{
  if(iterations == 0)
    return;
  Array<Vec3>& points = geometry.points;
  Array<Vec3>& moved = geometry.next_points;
  moved.resize(connectivity.number_of_vertices); // every element written before it is read
  auto step = [&](double factor) {
    for_each_block(connectivity.number_of_vertices, parallel, [&](std::size_t first, std::size_t last) {
      for(std::size_t v = first; v < last; ++v)
      {
        if(connectivity.vertex_neighbors.size(v) == 0 || on_border[v])
        {
          moved[v] = points[v];
          continue;
        }
        const Vec3 mean = scale_dependent ? scale_dependent_neighbour_mean(connectivity, points, v)
                                          : neighbour_mean(connectivity, points, v);
        moved[v] = points[v] + factor * (mean - points[v]);
      }
    });
    points.swap(moved);
  };
  for(unsigned i = 0; i < iterations; ++i)
  {
    step(0.5);
    step(-0.53);
  }
  update_geometry(connectivity, geometry, parallel);
}

// How finely `faces` faces of total area `twice_area` / 2 sample a surface: the side of the
// equilateral triangle of their mean area. Near the mean edge length on well-shaped triangles
// (which is 1 to 1.19 times it on the benchmark's 190 development models, the bearings left
// out), and far shorter on slivers, whose long sides overstate it: the mean edge is 1.67 to 2.73
// times it on five of the ten bearings (CAD exports, long sides up to 70 times the short ones).
inline double sampling_length(double twice_area, std::size_t faces)
{
  return faces == 0 ? 0.0 : std::sqrt(2 * twice_area / (std::sqrt(3.0) * double(faces)));
}

// How rough the surface is at the scale of its edges: the median, over the vertices not on a
// border, of the umbrella vector's component along the vertex normal, relative to the mean edge
// length. The benchmark's 190 development models: 0 to 0.123 clean, 0.063 to 0.176 with normal
// noise of 0.2 mean edge lengths (so the roughness alone does not tell noise from curvature).
// Relative to `length_cap` instead where that is shorter (sampling_cap(): slivers).
// `points` and `vertex_normals` are those of `connectivity` or of a Moved_geometry over it.
inline double roughness(const Mesh_arrays& connectivity, const Array<Vec3>& points, const Array<Vec3>& vertex_normals,
                        const std::vector<char>& on_border,
                        double length_cap = std::numeric_limits<double>::infinity())
{
  const Mesh_arrays& m = connectivity;
  double edge_sum = 0;
  std::size_t edges = 0;
  for(std::size_t f = 0; f < m.number_of_faces; ++f)
    for(int j = 0; j < 3; ++j)
    {
      edge_sum += distance(points[m.face_vertices[f][j]], points[m.face_vertices[f][(j + 1) % 3]]);
      ++edges;
    }
  if(edges == 0 || !(edge_sum > 0))
    return 0;
  const double mean_edge = (std::min)(edge_sum / double(edges), length_cap);
  std::vector<double> offsets;
  offsets.reserve(m.number_of_vertices);
  for(std::size_t v = 0; v < m.number_of_vertices; ++v)
    if(m.vertex_neighbors.size(v) > 0 && !on_border[v])
      offsets.push_back(std::fabs(normal_offset(m, points, vertex_normals, v)) / mean_edge);
  if(offsets.empty())
    return 0;
  std::nth_element(offsets.begin(), offsets.begin() + std::ptrdiff_t(offsets.size() / 2), offsets.end());
  return offsets[offsets.size() / 2];
}

// How alike the offsets along the normal (normal_offset(), as in roughness())
// of neighbouring vertices are: sum of o_u o_v over sum of (o_u^2 + o_v^2) / 2, over the edges
// between vertices not on a border, in [-1, 1] (0 without any offset). Noise moves each vertex on
// its own, and a vertex it raises lowers its neighbours' offsets: on the benchmark's 190
// development models with noise of 0.1 to 0.4 mean edge lengths or 0.002 of the bounding box,
// -0.23 to 0.49 (at most 0.44 among those found noisy). Curvature gives neighbours alike offsets,
// also where a thin part is sampled by a few edges and the Taubin pairs take for noise what is
// shape: 0.82 and 0.89 on the two octopuses remeshed to twice the mean edge length that the
// roughness test alone finds noisy (one of them then lost all of its tentacles).
inline double offset_correlation(const Mesh_arrays& connectivity, const Array<Vec3>& points,
                                 const Array<Vec3>& vertex_normals, const std::vector<char>& on_border)
{
  const Mesh_arrays& m = connectivity;
  const auto counts = [&](std::size_t v) { return m.vertex_neighbors.size(v) > 0 && !on_border[v]; };
  std::vector<double> offset(m.number_of_vertices, 0.0);
  for(std::size_t v = 0; v < m.number_of_vertices; ++v)
    if(counts(v))
      offset[v] = normal_offset(m, points, vertex_normals, v);
  double alike = 0, size = 0;
  for(std::size_t v = 0; v < m.number_of_vertices; ++v)
  {
    if(!counts(v))
      continue;
    for(std::size_t j = m.vertex_neighbors.begin(v); j < m.vertex_neighbors.end(v); ++j)
    {
      const Index u = m.vertex_neighbors.items[j];
      if(u <= v || !counts(u))
        continue;
      alike += offset[u] * offset[v];
      size += 0.5 * (offset[u] * offset[u] + offset[v] * offset[v]);
    }
  }
  return size > 0 ? alike / size : 0.0;
}

// When the segmentation treats a mesh as noisy, and what it does then (smooth_noisy_mesh()).
struct Noise_settings
{
  // A mesh is noisy when three Taubin pairs lower its roughness by more than this. Measured on
  // the benchmark's 190 development models: 0.02 at most on the clean models (curvature is what
  // the pairs keep), 0.03 to 0.10 with normal noise of 0.2 mean edge lengths. +infinity: never.
  double detection = 0.025;
  // ... unless the offsets of its neighbouring vertices correlate by at least this
  // (offset_correlation()): curvature at the scale of the edges; 1: the drop alone decides.
  double curvature_correlation = 0.6;
  // A mesh rougher than `roughness` whose offsets correlate by less than this is noisy whatever
  // the drop (mild noise, which the three pairs lower by less than `detection`); -1: never.
  double noise_correlation = 0.3;
  // A noisy mesh's pairs weight each neighbour by the inverse of its edge's length
  // (scale_dependent_neighbour_mean()), so that slivers (CAD meshes, a cup's inner wall) do not
  // drag their vertices across the creases; false: all alike. The probe's three pairs, which
  // decide whether a mesh is noisy, stay uniform: the thresholds above were measured with them.
  // (Measured on the benchmark's 190 development models, benchmark/README.md, issue 26.)
  bool scale_dependent = true;
  // The roughness is taken relative to this many times the sampling's length (the side of the
  // equilateral triangle of the mean face area, sampling_length()) where that is shorter than the
  // mean edge length; +infinity: the mean edge length. Triangles' shapes alone make the mean edge
  // up to 1.19 times the sampling's length on the benchmark's development models, which this
  // leaves as they are; on a mesh of slivers (CAD exports) noise small against the long sides is
  // large against the short ones: a bearing of the benchmark with noise of 0.002 bounding-box
  // diagonals, 0.05 of its mean edge length, has a roughness of 0.031 for the mean edge, and came
  // back in 16 strips when it was not found noisy. Both the tests and the smoothing's target use
  // it. (Measured with three seeds of noise at 0.1, 0.2 and 0.4 edge lengths and 0.002 diagonals:
  // benchmark/README.md, issue 26, stop 41. A ratio of 1 moves the smoothing's target of
  // well-shaped meshes too: 115 of 570 results changed at 0.2 edge lengths, 1 - RI 0.1191 ->
  // 0.1203 without a target.)
  double sampling_ratio = 1.2;
  double roughness = 0.05;            // a noisy mesh is smoothed until its roughness is at most this,
  double smoothing_factor = 2;        // then until it has had this many times as many pairs,
  unsigned maximum_iterations = 30;   // at most this many before the factor
  // On a noisy mesh, a boundary counts its crease edges in full only when its mean concavity is
  // this many times the mesh's mean, in proportion below (Segment_table::set_crease_magnitude()).
  double crease_magnitude = 10;
  // ... except that the factor d becomes d + (1 - d) s^p, with s the shortness of the boundary's
  // smaller side for its whole perimeter and p this (Segment_table::set_crease_magnitude()); 0: d.
  // (Measured with three seeds of noise: p = 2 chosen over 3 by every fold at 0.1, 0.2 and 0.4
  // edge lengths, 1.5 as good, 1 worse; benchmark/README.md, issue 26, stop 40.)
  double shortness_relief = 2;
  // ... and that perimeter leaves out the boundaries with neighbours smaller than this times the
  // side's area, the parts it carries (Segment_table::relief_perimeters()); 0: none left out.
  // (Measured with three seeds of noise at 0.1, 0.2 and 0.4 edge lengths and 0.002 bounding-box
  // diagonals, pooled: 1 chosen over 0 and 0.5 by every fold; benchmark/README.md, issue 26,
  // stop 42.)
  double relief_carried_ratio = 1.0;
  // On a noisy mesh, Segmentation_settings::remainder_crease_ratio is this instead: a part of the
  // main loop must pass the merging's own crease test against the remainder, or be short.
  double remainder_crease_ratio = 1.0;

  void check(const char* function_name) const
  {
    auto fail = [&](const std::string& what) {
      throw std::invalid_argument(std::string(function_name) + ": " + what);
    };
    if(!(detection >= 0)) // +infinity: never
      fail("the noise detection threshold must be non-negative");
    if(!(curvature_correlation >= -1 && curvature_correlation <= 1))
      fail("the noise step's curvature correlation must lie in [-1, 1]");
    if(!(noise_correlation >= -1 && noise_correlation <= 1))
      fail("the noise step's noise correlation must lie in [-1, 1]");
    if(!(roughness >= 0) || !std::isfinite(roughness))
      fail("the noise roughness target must be finite and non-negative");
    if(!(smoothing_factor >= 1 && smoothing_factor <= 16))
      fail("the noise smoothing factor must lie in [1, 16]");
    if(!(sampling_ratio > 0)) // +infinity: the mean edge length
      fail("the noise sampling ratio must be positive");
    if(maximum_iterations > 1000)
      fail("the noise smoothing iterations must be at most 1000");
    if(!(crease_magnitude >= 0) || !std::isfinite(crease_magnitude))
      fail("the noise crease magnitude must be finite and non-negative");
    if(!(shortness_relief >= 0) || !std::isfinite(shortness_relief))
      fail("the noise shortness relief must be finite and non-negative");
    if(!(relief_carried_ratio >= 0) || !std::isfinite(relief_carried_ratio))
      fail("the noise relief carried ratio must be finite and non-negative");
    if(!(remainder_crease_ratio >= 0) || !std::isfinite(remainder_crease_ratio))
      fail("the noise remainder crease ratio must be finite and non-negative");
  }
};

// The longest length a roughness of the noise step is measured in (roughness()):
// `settings.sampling_ratio` times the sampling's length of faces of these areas; +infinity for
// faces of no area, which sample nothing.
inline double sampling_cap(const Noise_settings& settings, const Array<double>& face_areas)
{
  double area = 0;
  for(double a : face_areas)
    area += a;
  return area > 0 ? settings.sampling_ratio * sampling_length(2 * area, face_areas.size())
                  : std::numeric_limits<double>::infinity();
}

// The copy of a noisy mesh that the segmentation works on. A mesh whose roughness is at most
// `settings.roughness` is smooth enough (every roughness here at most at the scale of
// sampling_cap()); otherwise three Taubin pairs tell noise from curvature (noise is
// what they remove: the roughness falls by more than `settings.detection`), unless the offsets of
// neighbouring vertices are alike (offset_correlation() at least
// `settings.curvature_correlation`); a mesh whose offsets are unlike (below
// `settings.noise_correlation`) is noisy even when the pairs lower its roughness less. A noisy
// mesh's copy, `smoothed`, then gets pairs until its roughness is at most `settings.roughness` (at
// most `settings.maximum_iterations`), then `smoothing_factor` - 1 times as many again. Returns
// the number of pairs, 0 (and `smoothed` left empty) for a mesh that is not noisy. The pairs move
// a copy of the points alone: only a noisy mesh's connectivity is copied. Linear in the mesh's
// size: each pair and each roughness is one pass, and there are at most 3 + smoothing_factor *
// max(3, maximum_iterations) pairs.
inline unsigned smooth_noisy_mesh(const Mesh_arrays& mesh, const Noise_settings& settings, Mesh_arrays& smoothed,
                                  bool parallel = false)
{
  smoothed = Mesh_arrays();
  if(!std::isfinite(settings.detection) || mesh.number_of_faces == 0)
    return 0;
  const std::vector<char> on_border = border_vertices(mesh);
  const double initial =
      roughness(mesh, mesh.points, mesh.vertex_normals, on_border, sampling_cap(settings, mesh.face_areas));
  if(!(initial > settings.roughness))
    return 0;
  const unsigned probe = 3;
  Moved_geometry geometry;
  geometry.points = mesh.points;
  taubin_smoothing(mesh, geometry, probe, on_border, false, parallel);
  const auto moved_roughness = [&] {
    return roughness(mesh, geometry.points, geometry.vertex_normals, on_border, sampling_cap(settings, geometry.face_areas));
  };
  double current = moved_roughness();
  const double correlation = offset_correlation(mesh, mesh.points, mesh.vertex_normals, on_border);
  const bool noisy = (initial - current > settings.detection &&
                      (settings.curvature_correlation >= 1 || correlation < settings.curvature_correlation)) ||
                     correlation < settings.noise_correlation;
  if(!noisy)
    return 0;
  if(settings.scale_dependent) // the probe's pairs were uniform: the copy starts again from the input
  {
    geometry.points = mesh.points;
    taubin_smoothing(mesh, geometry, probe, on_border, true, parallel);
    current = moved_roughness();
  }
  unsigned done = probe;
  while(done < settings.maximum_iterations && current > settings.roughness)
  {
    taubin_smoothing(mesh, geometry, 1, on_border, settings.scale_dependent, parallel);
    ++done;
    current = moved_roughness();
  }
  const unsigned more = unsigned(std::lround((settings.smoothing_factor - 1) * double(done)));
  taubin_smoothing(mesh, geometry, more, on_border, settings.scale_dependent, parallel);

  // the input's connectivity, and the moved geometry (every member of Mesh_arrays)
  smoothed.number_of_vertices = mesh.number_of_vertices;
  smoothed.number_of_faces = mesh.number_of_faces;
  smoothed.face_vertices = mesh.face_vertices;
  smoothed.face_neighbors = mesh.face_neighbors;
  smoothed.vertex_neighbors = mesh.vertex_neighbors;
  smoothed.vertex_faces = mesh.vertex_faces;
  smoothed.points.swap(geometry.points);
  smoothed.face_normals.swap(geometry.face_normals);
  smoothed.vertex_normals.swap(geometry.vertex_normals);
  smoothed.face_areas.swap(geometry.face_areas);
  smoothed.total_area = 0;
  for(double area : smoothed.face_areas)
    smoothed.total_area += area;
  smoothed.orientation = outward_orientation(smoothed);
  return done + more;
}

} // namespace internal
} // namespace Mesh_saliency
} // namespace CGAL

#endif // CGAL_MESH_SALIENCY_INTERNAL_SMOOTHING_H
