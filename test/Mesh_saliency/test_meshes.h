// Generated meshes with known geometry for the tests (no downloaded data).
#ifndef MESH_SALIENCY_TEST_MESHES_H
#define MESH_SALIENCY_TEST_MESHES_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Polyhedron_items_with_id_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <CGAL/Mesh_saliency/shapes.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numeric>
#include <random>
#include <vector>

namespace test_meshes {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Surface_mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using Polyhedron = CGAL::Polyhedron_3<Kernel>;
using Polyhedron_with_ids = CGAL::Polyhedron_3<Kernel, CGAL::Polyhedron_items_with_id_3>;
using Shape = CGAL::Mesh_saliency::Generated_shape;

constexpr double pi = 3.14159265358979323846;

// The height (z) of the centroid of triangle f.
inline double centroid_height(const Shape& s, std::size_t f)
{
  const auto& t = s.triangles[f];
  return (s.points[t[0]][2] + s.points[t[1]][2] + s.points[t[2]][2]) / 3;
}

// An open (nx x ny)-cell grid over [0, nx*h] x [0, ny*h] with height z(x, y), triangulated.
inline Shape grid(int nx, int ny, double h, const std::function<double(double, double)>& z)
{
  Shape s;
  for(int j = 0; j <= ny; ++j)
    for(int i = 0; i <= nx; ++i)
      s.points.push_back({i * h, j * h, z(i * h, j * h)});
  auto id = [nx](int i, int j) { return std::size_t(j * (nx + 1) + i); };
  for(int j = 0; j < ny; ++j)
    for(int i = 0; i < nx; ++i)
    {
      s.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      s.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  s.part_of_triangle.assign(s.triangles.size(), 0);
  return s;
}

// A closed surface of revolution around the z axis: profile (z_i, r_i) with r = 0 at both ends.
inline Shape revolution(const std::vector<std::array<double, 2>>& profile, int n_theta)
{
  Shape s;
  const std::size_t rows = profile.size() - 2; // interior rings
  s.points.push_back({0, 0, profile.front()[0]});
  for(std::size_t r = 1; r + 1 < profile.size(); ++r)
    for(int t = 0; t < n_theta; ++t)
    {
      const double a = 2 * pi * t / n_theta + (r % 2) * pi / n_theta;
      s.points.push_back({profile[r][1] * std::cos(a), profile[r][1] * std::sin(a), profile[r][0]});
    }
  s.points.push_back({0, 0, profile.back()[0]});
  const std::size_t bottom = 0, top = s.points.size() - 1;
  auto id = [n_theta](std::size_t r, int t) { return 1 + r * n_theta + std::size_t((t + n_theta) % n_theta); };
  for(int t = 0; t < n_theta; ++t)
    s.triangles.push_back({bottom, id(0, t + 1), id(0, t)});
  for(std::size_t r = 0; r + 1 < rows; ++r)
    for(int t = 0; t < n_theta; ++t)
    {
      // rings are staggered by half a step: odd rings lead
      if(r % 2 == 0)
      {
        s.triangles.push_back({id(r, t), id(r, t + 1), id(r + 1, t)});
        s.triangles.push_back({id(r, t + 1), id(r + 1, t + 1), id(r + 1, t)});
      }
      else
      {
        s.triangles.push_back({id(r, t), id(r + 1, t + 1), id(r + 1, t)});
        s.triangles.push_back({id(r, t), id(r, t + 1), id(r + 1, t + 1)});
      }
    }
  for(int t = 0; t < n_theta; ++t)
    s.triangles.push_back({id(rows - 1, t), id(rows - 1, t + 1), top});
  s.part_of_triangle.assign(s.triangles.size(), 0);
  return s;
}

// The profile (z, r) of a cylinder of radius r from z = 0 to L with a hemispherical cap below,
// open at its top ring (z = L); revolution() needs a last point with r = 0 to close it.
inline std::vector<std::array<double, 2>> capped_tube_profile(double r, double L, int cap_rows, int body_rows)
{
  std::vector<std::array<double, 2>> profile;
  for(int i = 0; i <= cap_rows; ++i)
  {
    const double a = -pi / 2 + (pi / 2) * i / cap_rows;
    profile.push_back({r * std::sin(a), r * std::cos(a)});
  }
  profile.front()[1] = 0;
  for(int i = 1; i <= body_rows; ++i)
    profile.push_back({L * i / body_rows, r});
  return profile;
}

// A capsule: a cylinder of radius r and length L along z with hemispherical caps.
inline Shape capsule(double r, double L, int n_theta, int cap_rows, int body_rows)
{
  std::vector<std::array<double, 2>> profile = capped_tube_profile(r, L, cap_rows, body_rows);
  for(int i = 1; i <= cap_rows; ++i)
  {
    const double a = (pi / 2) * i / cap_rows;
    profile.push_back({L + r * std::sin(a), r * std::cos(a)});
  }
  profile.back()[1] = 0;
  return revolution(profile, n_theta);
}

// The same shape with its vertices and triangles listed in a random order;
// old_to_new[i] is the new index of vertex i.
inline Shape shuffled(const Shape& s, unsigned seed, std::vector<std::size_t>& old_to_new)
{
  std::mt19937 rng(seed);
  std::vector<std::size_t> order(s.points.size());
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(order.begin(), order.end(), rng);
  old_to_new.assign(s.points.size(), 0);
  Shape out;
  for(std::size_t i = 0; i < order.size(); ++i)
  {
    old_to_new[order[i]] = i;
    out.points.push_back(s.points[order[i]]);
  }
  std::vector<std::size_t> torder(s.triangles.size());
  std::iota(torder.begin(), torder.end(), 0);
  std::shuffle(torder.begin(), torder.end(), rng);
  for(std::size_t t : torder)
  {
    auto tr = s.triangles[t];
    std::rotate(tr.begin(), tr.begin() + (t % 3), tr.end());
    out.triangles.push_back({old_to_new[tr[0]], old_to_new[tr[1]], old_to_new[tr[2]]});
    out.part_of_triangle.push_back(s.part_of_triangle[t]);
  }
  out.number_of_parts = s.number_of_parts;
  return out;
}

template <class Mesh>
Mesh to_mesh(const Shape& s)
{
  Mesh m;
  CGAL::Mesh_saliency::copy_to_mesh(s, m);
  return m;
}

// Assigns ids to the vertices and faces of a Polyhedron_with_ids in creation order.
inline void init_ids(Polyhedron_with_ids& p) { CGAL::set_halfedgeds_items_id(p); }

} // namespace test_meshes

#endif
