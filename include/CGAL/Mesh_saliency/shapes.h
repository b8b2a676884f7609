// Copyright (c) 2026 The Mesh_saliency authors.
//
// This file is part of CGAL (www.cgal.org).
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : The Mesh_saliency authors

#ifndef CGAL_MESH_SALIENCY_SHAPES_H
#define CGAL_MESH_SALIENCY_SHAPES_H

#include <CGAL/license/Mesh_saliency.h>

#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <map>
#include <stdexcept>
#include <utility>
#include <vector>

namespace CGAL {
namespace Mesh_saliency {

/*!
  \ingroup PkgMeshSaliencyShapes

  A generated triangle mesh as a polygon soup, with the part each triangle belongs to.
  Used by the examples, the tests and the benchmarks, so that they need no downloaded data.
*/
struct Generated_shape
{
  /// vertex coordinates
  std::vector<std::array<double, 3>> points;
  std::vector<std::array<std::size_t, 3>> triangles; ///< outward oriented
  std::vector<std::size_t> part_of_triangle;         ///< known segmentation: 0 = body, i = limb i
  /// number of parts of the known segmentation: 1 + the number of limbs
  std::size_t number_of_parts = 1;
};

/*!
  \ingroup PkgMeshSaliencyShapes

  A protrusion of `make_limbed_sphere()`: a finger of the unit sphere around a direction.
*/
struct Limb
{
  std::array<double, 3> direction;  ///< axis of the limb (need not be unit length)
  double angular_radius = 0.35;     ///< half-angle of the limb's base, in radians, in (0, pi/2)
  double length = 0.8;              ///< height of the limb above the unit sphere
};

/*!
  \ingroup PkgMeshSaliencyShapes

  builds an icosphere: the icosahedron with each triangle split `subdivisions` times into
  four, projected onto the sphere of the given radius; \f$20 \cdot 4^{s}\f$ triangles. Part 0 only.

  \param subdivisions the number \f$s\f$ of subdivision steps (5 gives 20,480 triangles)
  \param radius the radius of the sphere
*/
inline Generated_shape make_icosphere(unsigned subdivisions, double radius = 1.0)
{
  Generated_shape shape;
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  shape.points = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                  {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  shape.triangles = {{0, 11, 5}, {0, 5, 1}, {0, 1, 7}, {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                     {11, 10, 2}, {10, 7, 6}, {7, 1, 8}, {3, 9, 4}, {3, 4, 2}, {3, 2, 6}, {3, 6, 8},
                     {3, 8, 9}, {4, 9, 5}, {2, 4, 11}, {6, 2, 10}, {8, 6, 7}, {9, 8, 1}};
  auto normalize = [](std::array<double, 3>& p) {
    const double len = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    for(double& x : p) x /= len;
  };
  for(auto& p : shape.points) normalize(p);

  for(unsigned s = 0; s < subdivisions; ++s)
  {
    std::map<std::pair<std::size_t, std::size_t>, std::size_t> midpoint_of;
    auto midpoint = [&](std::size_t a, std::size_t b) {
      const auto key = std::minmax(a, b);
      auto it = midpoint_of.find(key);
      if(it != midpoint_of.end())
        return it->second;
      std::array<double, 3> m;
      for(int i = 0; i < 3; ++i) m[i] = 0.5 * (shape.points[a][i] + shape.points[b][i]);
      normalize(m);
      shape.points.push_back(m);
      midpoint_of.emplace(key, shape.points.size() - 1);
      return shape.points.size() - 1;
    };
    std::vector<std::array<std::size_t, 3>> finer;
    finer.reserve(4 * shape.triangles.size());
    for(const auto& tr : shape.triangles)
    {
      const std::size_t ab = midpoint(tr[0], tr[1]), bc = midpoint(tr[1], tr[2]), ca = midpoint(tr[2], tr[0]);
      finer.push_back({tr[0], ab, ca});
      finer.push_back({tr[1], bc, ab});
      finer.push_back({tr[2], ca, bc});
      finer.push_back({ab, bc, ca});
    }
    shape.triangles.swap(finer);
  }
  for(auto& p : shape.points)
    for(double& x : p) x *= radius;
  shape.part_of_triangle.assign(shape.triangles.size(), 0);
  return shape;
}

/*!
  \ingroup PkgMeshSaliencyShapes

  builds a unit icosphere with fingers: each point of the sphere within `angular_radius` of
  a limb's direction is pushed out radially by \f$L\,(1 - u^2)\f$, \f$u\f$ rising from 0 at 30%
  of the angular radius to 1 at its rim. So every limb has a rounded tip and meets the body
  along a sharp concave crease at its rim, where the known segmentation puts the boundary:
  a triangle belongs to limb \f$i\f$ (part \f$i\f$, from 1) if one of its vertices lies within
  the limb's angular radius (and so was pushed out), to the body (part 0) otherwise. Finally the shape is scaled by
  `scale` along the axes, to make it less regular.

  \param subdivisions the subdivision steps of the icosphere, as in `make_icosphere()`
  \param limbs the protrusions; limb \f$i\f$ (from 0) is part \f$i + 1\f$
  \param scale the factors by which the \f$x\f$, \f$y\f$ and \f$z\f$ coordinates are multiplied at the end

  \pre limbs do not overlap: the angle between two limb directions exceeds the sum of their radii.
  \throws std::invalid_argument if a limb has a zero direction, an angular radius outside (0, pi/2)
          or a negative length.
*/
inline Generated_shape make_limbed_sphere(unsigned subdivisions, const std::vector<Limb>& limbs,
                                          const std::array<double, 3>& scale = {1, 1, 1})
{
  Generated_shape shape = make_icosphere(subdivisions);
  std::vector<std::array<double, 3>> axes;
  for(const Limb& limb : limbs)
  {
    const auto& d = limb.direction;
    const double len = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    if(!(len > 0) || !(limb.angular_radius > 0 && limb.angular_radius < 1.5707963267948966) || !(limb.length >= 0))
      throw std::invalid_argument("CGAL::Mesh_saliency::make_limbed_sphere: invalid limb");
    axes.push_back({d[0] / len, d[1] / len, d[2] / len});
  }
  auto angle_to = [](const std::array<double, 3>& p, const std::array<double, 3>& axis) {
    const double len = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    const double c = (p[0] * axis[0] + p[1] * axis[1] + p[2] * axis[2]) / len;
    return std::acos((std::max)(-1.0, (std::min)(1.0, c)));
  };
  // limb of a direction: the first one whose base contains it, or limbs.size()
  auto limb_of = [&](const std::array<double, 3>& p) {
    for(std::size_t i = 0; i < limbs.size(); ++i)
      if(angle_to(p, axes[i]) < limbs[i].angular_radius)
        return i;
    return limbs.size();
  };

  // A triangle belongs to a limb if one of its vertices is pushed out: then the part
  // boundary runs along the crease, between the pushed triangles and the untouched sphere.
  std::vector<std::size_t> part(shape.triangles.size(), 0);
  for(std::size_t t = 0; t < shape.triangles.size(); ++t)
    for(std::size_t v : shape.triangles[t])
    {
      const std::size_t l = limb_of(shape.points[v]);
      if(l != limbs.size())
      {
        part[t] = l + 1;
        break;
      }
    }

  const double plateau = 0.3;
  for(auto& p : shape.points)
  {
    const std::size_t l = limb_of(p);
    if(l == limbs.size())
      continue;
    const double t = angle_to(p, axes[l]) / limbs[l].angular_radius;
    const double u = (t <= plateau) ? 0.0 : (t - plateau) / (1.0 - plateau);
    const double r = 1.0 + limbs[l].length * (1.0 - u * u);
    for(double& x : p) x *= r;
  }
  for(auto& p : shape.points)
    for(int i = 0; i < 3; ++i) p[i] *= scale[i];
  shape.part_of_triangle = std::move(part);
  shape.number_of_parts = limbs.size() + 1;
  return shape;
}

/*!
  \ingroup PkgMeshSaliencyShapes

  The mesh that the examples use when given no file: a body with a head, two arms and two legs
  of different sizes (`make_limbed_sphere()`, 5 subdivisions: 20,480 triangles, 6 parts).
*/
inline Generated_shape make_default_shape()
{
  const std::vector<Limb> limbs = {{{0, 1, 0}, 0.45, 0.55},     // head
                                   {{1, 0.25, 0}, 0.3, 1.1},    // arms
                                   {{-1, 0.25, 0.1}, 0.3, 1.0},
                                   {{0.45, -1, 0}, 0.35, 1.3},  // legs
                                   {{-0.45, -1, -0.1}, 0.35, 1.2}};
  return make_limbed_sphere(5, limbs, {1.0, 1.3, 0.8});
}

/*!
  \ingroup PkgMeshSaliencyShapes

  copies a generated shape into a mesh (cleared first). The faces of `tm` are created in the
  order of `shape.triangles`, so face `i` of the mesh's face range has part `shape.part_of_triangle[i]`.

  \tparam PolygonMesh a model of `MutableFaceGraph`, with points constructible from three doubles

  \param shape the shape to copy
  \param tm the mesh that receives it
*/
template <class PolygonMesh>
void copy_to_mesh(const Generated_shape& shape, PolygonMesh& tm)
{
  using Point = typename boost::property_traits<
      typename boost::property_map<PolygonMesh, CGAL::vertex_point_t>::type>::value_type;
  std::vector<Point> points;
  points.reserve(shape.points.size());
  for(const auto& p : shape.points)
    points.emplace_back(p[0], p[1], p[2]);
  std::vector<std::vector<std::size_t>> polygons;
  polygons.reserve(shape.triangles.size());
  for(const auto& t : shape.triangles)
    polygons.push_back({t[0], t[1], t[2]});
  clear(tm);
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, polygons, tm);
}

} // namespace Mesh_saliency
} // namespace CGAL

#endif // CGAL_MESH_SALIENCY_SHAPES_H
