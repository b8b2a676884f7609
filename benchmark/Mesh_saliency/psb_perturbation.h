// Copyright (c) 2026 The Mesh_saliency authors.
//
// This file is part of CGAL (www.cgal.org).
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : The Mesh_saliency authors

#ifndef CGAL_MESH_SALIENCY_BENCHMARK_PSB_PERTURBATION_H
#define CGAL_MESH_SALIENCY_BENCHMARK_PSB_PERTURBATION_H

// psb_benchmark's --perturb: each model as a scan or a remesh would give it, reproducibly (a
// seed), with its human segmentations carried to the new faces where the faces change.
//   noise=S       every vertex moved along its normal by a Gaussian of deviation S x the mesh's
//                 mean edge length (faces unchanged)
//   noise_bbox=S  the same, S x the bounding box's diagonal (the same physical noise on fine and
//                 coarse meshes)
//   remesh=F      CGAL's isotropic_remeshing() to F x the mean edge length (3 iterations,
//                 unconstrained)
//   loop=N        N Loop subdivisions
// Steps apply in the order given ("remesh=0.5,noise=0.2"). A human segmentation goes to the new
// faces by the closest point on the original surface of each new face's centroid (an AABB tree).
// The random numbers: std::mt19937_64 (its sequence is fixed by the standard) seeded from the
// seed and the model, and Box-Muller, so that a run is the same on every platform.

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/IO/OFF.h>
#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/bounding_box.h>
#include <CGAL/subdivision_method_3.h>
#include <CGAL/version.h>
#if CGAL_VERSION_NR >= 1060000000
#include <CGAL/AABB_traits_3.h>
#else
#include <CGAL/AABB_traits.h>
#endif

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace psb {

struct Perturbation_step
{
  enum Kind { NOISE_EDGE, NOISE_BBOX, REMESH, LOOP } kind;
  double value;
};

struct Perturbation
{
  std::vector<Perturbation_step> steps;
  std::uint64_t seed = 1;
  std::string text; // as given, for the reports; empty: none
  bool changes_faces() const
  {
    for(const Perturbation_step& s : steps)
      if(s.kind == Perturbation_step::REMESH || s.kind == Perturbation_step::LOOP)
        return true;
    return false;
  }
};

// The run's perturbation, set once from the command line before any model is read.
inline Perturbation& perturbation()
{
  static Perturbation p;
  return p;
}

// Parses "noise=0.2,remesh=0.5,..."; throws std::invalid_argument naming what is wrong.
inline Perturbation parse_perturbation(const std::string& text, std::uint64_t seed)
{
  Perturbation p;
  p.text = text;
  p.seed = seed;
  std::size_t begin = 0;
  while(begin <= text.size() && !text.empty())
  {
    const std::size_t end = std::min(text.find(',', begin), text.size());
    const std::string item = text.substr(begin, end - begin);
    const std::size_t eq = item.find('=');
    if(eq == std::string::npos)
      throw std::invalid_argument("--perturb: '" + item + "' is not NAME=VALUE");
    const std::string name = item.substr(0, eq), value = item.substr(eq + 1);
    char* stop = nullptr;
    const double v = std::strtod(value.c_str(), &stop);
    if(value.empty() || *stop != '\0' || !std::isfinite(v) || v < 0)
      throw std::invalid_argument("--perturb: the value of " + name + " must be a number >= 0, not '" + value + "'");
    if(name == "noise")
      p.steps.push_back({Perturbation_step::NOISE_EDGE, v});
    else if(name == "noise_bbox")
      p.steps.push_back({Perturbation_step::NOISE_BBOX, v});
    else if(name == "remesh")
    {
      if(!(v > 0.05 && v <= 20))
        throw std::invalid_argument("--perturb: remesh takes a factor of the mean edge length in (0.05, 20]");
      p.steps.push_back({Perturbation_step::REMESH, v});
    }
    else if(name == "loop")
    {
      if(v != std::floor(v) || v > 3)
        throw std::invalid_argument("--perturb: loop takes a number of subdivisions from 0 to 3");
      p.steps.push_back({Perturbation_step::LOOP, v});
    }
    else
      throw std::invalid_argument("--perturb: unknown perturbation '" + name + "' (noise, noise_bbox, remesh, loop)");
    begin = end + 1;
  }
  return p;
}

namespace internal {

template <class Mesh>
double mean_edge_length(const Mesh& m)
{
  double sum = 0;
  std::size_t n = 0;
  for(auto e : edges(m))
  {
    sum += std::sqrt(CGAL::squared_distance(m.point(source(e, m)), m.point(target(e, m))));
    ++n;
  }
  return n > 0 ? sum / double(n) : 0.0;
}

// Standard normal deviates from a generator whose sequence the standard fixes.
class Gaussian
{
public:
  explicit Gaussian(std::uint64_t seed) : engine_(seed) {}
  double operator()()
  {
    if(has_spare_)
    {
      has_spare_ = false;
      return spare_;
    }
    double u, v;
    do
      u = uniform();
    while(u <= 0);
    v = uniform();
    const double r = std::sqrt(-2 * std::log(u)), angle = 6.283185307179586 * v;
    spare_ = r * std::sin(angle);
    has_spare_ = true;
    return r * std::cos(angle);
  }

private:
  std::mt19937_64 engine_;
  double spare_ = 0;
  bool has_spare_ = false;
  double uniform() { return double(engine_() >> 11) * (1.0 / 9007199254740992.0); }
};

} // namespace internal

// A perturbed mesh as OUT/perturbed/N.off holds it: every coordinate to the last bit (17
// digits), so that the mesh read back is the mesh that was segmented.
template <class Mesh>
bool write_perturbed_off(std::ostream& out, const Mesh& m)
{
  out.precision(17);
  return bool(CGAL::IO::write_OFF(out, m));
}

// Applies `p` to `m` (a model of the benchmark, `model` its number); `labels[k][f]` is the k-th
// human segmentation's id of the face of index f, carried to the new faces when they change.
template <class Mesh>
void perturb(const Perturbation& p, int model, Mesh& m, std::vector<std::vector<std::size_t>>& labels)
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  using Mesh_kernel = typename CGAL::Kernel_traits<typename Mesh::Point>::Kernel;
  if(p.steps.empty())
    return;
  const Mesh original = m;
  internal::Gaussian gaussian(p.seed * 0x9E3779B97F4A7C15ull + std::uint64_t(model));
  for(const Perturbation_step& step : p.steps)
  {
    if(step.kind == Perturbation_step::NOISE_EDGE || step.kind == Perturbation_step::NOISE_BBOX)
    {
      double scale = 0;
      if(step.kind == Perturbation_step::NOISE_EDGE)
        scale = internal::mean_edge_length(m);
      else
      {
        const auto box = CGAL::bbox_3(m.points().begin(), m.points().end());
        scale = std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                          CGAL::square(box.zmax() - box.zmin()));
      }
      auto normals = m.template add_property_map<typename Mesh::Vertex_index, typename Mesh_kernel::Vector_3>(
                        "v:perturbation_normal", CGAL::NULL_VECTOR).first;
      PMP::compute_vertex_normals(m, normals);
      for(auto v : vertices(m))
        m.point(v) = m.point(v) + (step.value * scale * gaussian()) * normals[v];
      m.remove_property_map(normals);
    }
    else if(step.kind == Perturbation_step::REMESH)
    {
      PMP::isotropic_remeshing(faces(m), step.value * internal::mean_edge_length(m), m,
                               PMP::parameters::number_of_iterations(3));
      m.collect_garbage(); // face index = position in faces(m), as the .seg files need
    }
    else
      CGAL::Subdivision_method_3::Loop_subdivision(m, CGAL::parameters::number_of_iterations(int(step.value)));
  }
  if(!p.changes_faces())
    return;
  // The remeshing and the subdivision leave each face's halfedge wherever their edits did, and the
  // segmentation's tie-breaks follow the order of a face's vertices, which OUT/perturbed/N.off
  // lists from that halfedge. Read the mesh back from its OFF text, so that the methods segment
  // exactly the mesh of that file and `segment OUT/perturbed/N.off` gives the run's .seg (the same
  // faces in the same order, the points to the last bit).
  {
    std::stringstream off;
    Mesh reread;
    if(!write_perturbed_off(off, m) || !CGAL::IO::read_OFF(off, reread) || num_faces(reread) != num_faces(m))
      throw std::runtime_error("the perturbed model " + std::to_string(model) + " does not read back from OFF");
    m = std::move(reread);
  }
  using Primitive = CGAL::AABB_face_graph_triangle_primitive<Mesh>;
#if CGAL_VERSION_NR >= 1060000000
  using Traits = CGAL::AABB_traits_3<Mesh_kernel, Primitive>;
#else
  using Traits = CGAL::AABB_traits<Mesh_kernel, Primitive>;
#endif
  CGAL::AABB_tree<Traits> tree(faces(original).begin(), faces(original).end(), original);
  tree.accelerate_distance_queries();
  std::vector<std::vector<std::size_t>> carried(labels.size(), std::vector<std::size_t>(num_faces(m)));
  std::size_t i = 0;
  for(auto f : faces(m))
  {
    const auto h = halfedge(f, m);
    const auto c = CGAL::centroid(m.point(source(h, m)), m.point(target(h, m)), m.point(target(next(h, m), m)));
    const std::size_t from = std::size_t(tree.closest_point_and_primitive(c).second);
    for(std::size_t k = 0; k < labels.size(); ++k)
      carried[k][i] = labels[k][from];
    ++i;
  }
  labels.swap(carried);
}

} // namespace psb

#endif // CGAL_MESH_SALIENCY_BENCHMARK_PSB_PERTURBATION_H
