// Copyright (c) 2026 The Mesh_saliency authors.
//
// This file is part of CGAL (www.cgal.org).
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : The Mesh_saliency authors

#ifndef CGAL_MESH_SALIENCY_IO_INTERNAL_TRIANGULATE_POLYGONS_H
#define CGAL_MESH_SALIENCY_IO_INTERNAL_TRIANGULATE_POLYGONS_H

#include <CGAL/license/Mesh_saliency.h>

// The triangulation of a file's polygons, kept away from what CGAL 5.5's triangulate_faces()
// cannot take: its constrained Delaunay triangulation of a polygon whose projection crosses
// itself constructs intersection points inexactly, and the fuzzer found it then looping without
// end, reading uninitialised data, failing a precondition, or leaving halfedges that do not link
// up. Here a polygon with two corners at one point or without area is refused, one convex in
// its own plane (Newell's normal) is cut into a fan, in linear time;
// a non-convex one goes to CGAL's triangulate_face() only when its projection is simple (no two
// edges meet but at their shared corner, checked in quadratic time, so up to
// `maximum_checked_corners` corners); any other polygon is refused.

#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <boost/graph/graph_traits.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <exception>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Mesh_saliency {
namespace internal {

constexpr std::size_t maximum_checked_corners = 64;

// The corners of a polygon projected onto the plane of its Newell normal, counterclockwise seen
// from the normal's side; empty when the polygon is flat to a segment: its Newell normal (twice
// its vector area) below 1e-9 of its squared perimeter, on which CGAL 5.5's triangulation reads
// uninitialised data (UBSan, found by the fuzzer).
inline std::vector<std::array<double, 2>> projected_corners(const std::vector<std::array<double, 3>>& p)
{
  double n[3] = {0, 0, 0}, perimeter = 0;
  for(std::size_t k = 0; k < p.size(); ++k)
  {
    const auto& a = p[k];
    const auto& b = p[(k + 1) % p.size()];
    n[0] += (a[1] - b[1]) * (a[2] + b[2]);
    n[1] += (a[2] - b[2]) * (a[0] + b[0]);
    n[2] += (a[0] - b[0]) * (a[1] + b[1]);
    perimeter += std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
  }
  const double length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  if(!(length > 1e-9 * perimeter * perimeter) || !std::isfinite(length))
    return {};
  for(double& c : n)
    c /= length;
  // u: perpendicular to n, from the axis n is the least along; v = n x u
  const int axis = std::fabs(n[0]) <= std::fabs(n[1]) && std::fabs(n[0]) <= std::fabs(n[2]) ? 0
                   : std::fabs(n[1]) <= std::fabs(n[2])                                    ? 1
                                                                                            : 2;
  double e[3] = {0, 0, 0};
  e[axis] = 1;
  double u[3] = {n[1] * e[2] - n[2] * e[1], n[2] * e[0] - n[0] * e[2], n[0] * e[1] - n[1] * e[0]};
  const double ul = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
  for(double& c : u)
    c /= ul;
  const double v[3] = {n[1] * u[2] - n[2] * u[1], n[2] * u[0] - n[0] * u[2], n[0] * u[1] - n[1] * u[0]};
  std::vector<std::array<double, 2>> q;
  q.reserve(p.size());
  for(const auto& a : p)
    q.push_back({a[0] * u[0] + a[1] * u[1] + a[2] * u[2], a[0] * v[0] + a[1] * v[1] + a[2] * v[2]});
  return q;
}

inline double turn(const std::array<double, 2>& a, const std::array<double, 2>& b, const std::array<double, 2>& c)
{
  return (b[0] - a[0]) * (c[1] - b[1]) - (b[1] - a[1]) * (c[0] - b[0]);
}

// Every corner turns left by more than a margin (relative to the squared extent).
inline bool strictly_convex(const std::vector<std::array<double, 2>>& q, double margin)
{
  for(std::size_t k = 0; k < q.size(); ++k)
    if(!(turn(q[(k + q.size() - 1) % q.size()], q[k], q[(k + 1) % q.size()]) > margin))
      return false;
  return true;
}

// No two edges of the closed polygon meet, nor come closer than the margin allows, but
// consecutive ones at their shared corner.
inline bool simple(const std::vector<std::array<double, 2>>& q, double margin)
{
  const std::size_t n = q.size();
  auto side = [&](const std::array<double, 2>& a, const std::array<double, 2>& b, const std::array<double, 2>& c) {
    const double t = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
    return t > margin ? 1 : t < -margin ? -1 : 0;
  };
  for(std::size_t i = 0; i < n; ++i)
    for(std::size_t j = i + 1; j < n; ++j)
    {
      if(j == i + 1 || (i == 0 && j == n - 1))
        continue; // adjacent edges
      const auto &a = q[i], &b = q[(i + 1) % n], &c = q[j], &d = q[(j + 1) % n];
      const int s1 = side(a, b, c), s2 = side(a, b, d), s3 = side(c, d, a), s4 = side(c, d, b);
      if(s1 * s2 <= 0 && s3 * s4 <= 0)
        return false; // they cross, touch, or are too close to tell
    }
  return true;
}

// Triangulates every face of `g` that is not a triangle as described above; the message of the
// refusal (naming the face, counted from 0) is empty when every face was triangulated.
// `number_of_polygons` is set to the number of faces that are not triangles.
template <class PolygonMesh>
std::string triangulate_polygons(PolygonMesh& g, std::size_t& number_of_polygons)
{
  using face_descriptor = typename boost::graph_traits<PolygonMesh>::face_descriptor;
  const auto vpm = get(CGAL::vertex_point, g);
  std::vector<std::pair<face_descriptor, std::size_t>> polygons;
  std::size_t index = 0;
  for(face_descriptor f : faces(g))
  {
    if(CGAL::halfedges_around_face(halfedge(f, g), g).size() != 3)
      polygons.emplace_back(f, index);
    ++index;
  }
  number_of_polygons = polygons.size();
  std::vector<std::array<double, 3>> corners;
  for(const auto& [f, position] : polygons)
  {
    corners.clear();
    double extent = 0;
    for(auto v : CGAL::vertices_around_face(halfedge(f, g), g))
    {
      const auto& p = get(vpm, v);
      corners.push_back({CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())});
      if(corners.size() > 1)
        for(int c = 0; c < 3; ++c)
          extent = (std::max)(extent, std::fabs(corners.back()[c] - corners.front()[c]));
    }
    const std::string which = "face " + std::to_string(position) + " (counted from 0)";
    // two corners at one point fail a precondition of CGAL's constrained triangulation
    std::vector<std::array<double, 3>> sorted = corners;
    std::sort(sorted.begin(), sorted.end());
    if(std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end())
      return which + " has two corners at the same point";
    const std::vector<std::array<double, 2>> q = projected_corners(corners);
    const double margin = 1e-12 * extent * extent;
    if(q.empty())
      return which + " is flat to a segment (no area)";
    if(strictly_convex(q, margin))
    {
      // a fan from the target of h: each split cuts off the triangle after h, whose three
      // halfedges are all that Euler::split_face() walks
      const auto h = halfedge(f, g);
      for(std::size_t left = q.size(); left > 3; --left)
        CGAL::Euler::split_face(h, next(next(h, g), g), g);
      continue;
    }
    if(q.size() > maximum_checked_corners)
      return which + " is not convex and has more than " + std::to_string(maximum_checked_corners) +
             " corners, too many to check that its edges do not cross";
    if(!simple(q, margin))
      return which + " is not a simple polygon seen along its normal (its edges cross or touch)";
    bool done = false;
    try
    {
      done = CGAL::Polygon_mesh_processing::triangulate_face(f, g);
    }
    catch(const std::exception&)
    {
    }
    if(!done)
      return which + " could not be triangulated by CGAL";
  }
  if(!CGAL::is_triangle_mesh(g) || !CGAL::is_valid_polygon_mesh(g))
    return "the triangulation left faces that are not triangles, or halfedges that do not link up";
  return std::string();
}

} // namespace internal
} // namespace Mesh_saliency
} // namespace CGAL

#endif // CGAL_MESH_SALIENCY_IO_INTERNAL_TRIANGULATE_POLYGONS_H
