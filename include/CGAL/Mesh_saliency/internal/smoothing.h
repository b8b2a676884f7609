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

// Taubin's lambda|mu smoothing of the copy the algorithms work on (the user's mesh is not
// touched): what the saliency and the segmentation then measure is the shape at a coarser scale
// than the triangles, which noise of the order of the edge length does not reach. Experimental,
// used by the benchmark only (psb_benchmark --set presmooth=K, presmooth_roughness=T,
// presmooth_factor=F, presmooth_where=W; measured in benchmark/README.md, "Noise"): not part
// of the pipeline's defaults.

#include <CGAL/Mesh_saliency/internal/mesh_arrays.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Mesh_saliency {
namespace internal {

// The face normals and areas, the total area, the vertex normals and the orientation, from the
// points (after they moved).
inline void update_geometry(Mesh_arrays& m)
{
  m.total_area = 0;
  for(std::size_t f = 0; f < m.number_of_faces; ++f)
  {
    const auto& fv = m.face_vertices[f];
    const Vec3 nd = cross(m.points[fv[1]] - m.points[fv[0]], m.points[fv[2]] - m.points[fv[0]]);
    const double length = std::sqrt(dot(nd, nd));
    m.face_areas[f] = 0.5 * length;
    m.face_normals[f] = length > 0 ? (1.0 / length) * nd : Vec3{0, 0, 0};
    m.total_area += m.face_areas[f];
  }
  for(std::size_t v = 0; v < m.number_of_vertices; ++v)
  {
    Vec3 n{0, 0, 0};
    for(std::size_t j = m.vertex_faces.begin(v); j < m.vertex_faces.end(v); ++j)
      n = n + m.face_areas[m.vertex_faces.items[j]] * m.face_normals[m.vertex_faces.items[j]];
    const double len = std::sqrt(dot(n, n));
    m.vertex_normals[v] = (len > 0) ? (1.0 / len) * n : Vec3{0, 0, 0};
  }
  m.orientation = outward_orientation(m);
}

// `iterations` lambda|mu pairs with the umbrella operator (lambda = 0.5, mu = -0.53: the
// pass band of Taubin 1995), border vertices kept.
inline void taubin_smoothing(Mesh_arrays& m, unsigned iterations)
{
  if(iterations == 0)
    return;
  std::vector<char> on_border(m.number_of_vertices, 0);
  for(std::size_t f = 0; f < m.number_of_faces; ++f)
    for(int j = 0; j < 3; ++j)
      if(m.face_neighbors[f][j] == no_index)
        on_border[m.face_vertices[f][j]] = on_border[m.face_vertices[f][(j + 1) % 3]] = 1;
  std::vector<Vec3> moved(m.number_of_vertices);
  auto step = [&](double factor) {
    for(std::size_t v = 0; v < m.number_of_vertices; ++v)
    {
      const std::size_t n = m.vertex_neighbors.size(v);
      if(n == 0 || on_border[v])
      {
        moved[v] = m.points[v];
        continue;
      }
      Vec3 mean{0, 0, 0};
      for(std::size_t j = m.vertex_neighbors.begin(v); j < m.vertex_neighbors.end(v); ++j)
        mean = mean + m.points[m.vertex_neighbors.items[j]];
      mean = (1.0 / double(n)) * mean;
      moved[v] = m.points[v] + factor * (mean - m.points[v]);
    }
    for(std::size_t v = 0; v < m.number_of_vertices; ++v)
      m.points[v] = moved[v];
  };
  for(unsigned i = 0; i < iterations; ++i)
  {
    step(0.5);
    step(-0.53);
  }
  update_geometry(m);
}

// How rough the surface is at the scale of its edges: the median, over the vertices not on a
// border, of the umbrella vector's component along the vertex normal, relative to the mean edge
// length. Smooth surfaces of the benchmark: 0 to 0.11; with normal noise of 0.2 edge lengths:
// 0.12 to 0.17.
inline double roughness(const Mesh_arrays& m, const std::vector<char>& on_border)
{
  double edge_sum = 0;
  std::size_t edges = 0;
  for(std::size_t f = 0; f < m.number_of_faces; ++f)
    for(int j = 0; j < 3; ++j)
    {
      edge_sum += distance(m.points[m.face_vertices[f][j]], m.points[m.face_vertices[f][(j + 1) % 3]]);
      ++edges;
    }
  if(edges == 0 || !(edge_sum > 0))
    return 0;
  const double mean_edge = edge_sum / double(edges);
  std::vector<double> offsets;
  offsets.reserve(m.number_of_vertices);
  for(std::size_t v = 0; v < m.number_of_vertices; ++v)
  {
    const std::size_t n = m.vertex_neighbors.size(v);
    if(n == 0 || on_border[v])
      continue;
    Vec3 mean{0, 0, 0};
    for(std::size_t j = m.vertex_neighbors.begin(v); j < m.vertex_neighbors.end(v); ++j)
      mean = mean + m.points[m.vertex_neighbors.items[j]];
    offsets.push_back(std::fabs(dot((1.0 / double(n)) * mean - m.points[v], m.vertex_normals[v])) / mean_edge);
  }
  if(offsets.empty())
    return 0;
  std::nth_element(offsets.begin(), offsets.begin() + std::ptrdiff_t(offsets.size() / 2), offsets.end());
  return offsets[offsets.size() / 2];
}

// Taubin pairs until the roughness is at most `target` (none on a surface smooth enough), at
// most `maximum_iterations`; returns how many.
inline unsigned smooth_to_roughness(Mesh_arrays& m, double target, unsigned maximum_iterations)
{
  std::vector<char> on_border(m.number_of_vertices, 0);
  for(std::size_t f = 0; f < m.number_of_faces; ++f)
    for(int j = 0; j < 3; ++j)
      if(m.face_neighbors[f][j] == no_index)
        on_border[m.face_vertices[f][j]] = on_border[m.face_vertices[f][(j + 1) % 3]] = 1;
  unsigned done = 0;
  while(done < maximum_iterations && roughness(m, on_border) > target)
  {
    taubin_smoothing(m, 1);
    ++done;
  }
  return done;
}

} // namespace internal
} // namespace Mesh_saliency
} // namespace CGAL

#endif // CGAL_MESH_SALIENCY_INTERNAL_SMOOTHING_H
