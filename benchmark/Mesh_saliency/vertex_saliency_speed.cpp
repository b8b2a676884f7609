// Speed of vertex_saliency_values(), in ns per vertex, on generated meshes of growing size
// (or on a given mesh, Loop-subdivided), with CGAL's compute_vertex_normals() on the same
// mesh in the same run as the baseline ("ratio" = saliency time / normals time), and the
// speed-up of CGAL::Parallel_if_available_tag over the sequential run. --phases adds, per mesh,
// the sequential and parallel times of the call's phases: the mesh copy (make_mesh_arrays),
// the factors (rings and the three factors of every vertex), the rest (normalisation,
// combination, writing the map), each the best of several runs.
//   vertex_saliency_speed [--max-level L] [--rings k] [--warm] [--phases] [mesh.off [subdivisions]]
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/Subdivision_method_3/subdivision_methods_3.h>
#include <CGAL/Real_timer.h>

#include <CGAL/mesh_saliency.h>
#include <CGAL/Mesh_saliency/IO/read_mesh.h>
#include <CGAL/Mesh_saliency/internal/vertex_factors.h>
#include <CGAL/Mesh_saliency/shapes.h>

#include <malloc.h>

#include <chrono>
#include <cstdlib>
#include <functional>
#include <vector>
#include <iomanip>
#include <iostream>
#include <string>

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
namespace ms = CGAL::Mesh_saliency;
namespace msp = CGAL::Mesh_saliency::parameters;

// Best of a few runs, so that a busy machine does not inflate the figure.
template <class F>
double best_seconds(F&& f, int repetitions)
{
  double best = 1e300;
  for(int i = 0; i < repetitions; ++i)
  {
    CGAL::Real_timer t;
    t.start();
    f();
    t.stop();
    best = std::min(best, t.time());
  }
  return best;
}

void measure(const std::string& name, const Mesh& mesh, int rings)
{
  auto saliency = get(CGAL::dynamic_vertex_property_t<double>(), mesh);
  auto normals = get(CGAL::dynamic_vertex_property_t<Kernel::Vector_3>(), mesh);
  const int repetitions = num_vertices(mesh) > 200000 ? 1 : 3;
  const double t_normals = best_seconds([&] { CGAL::Polygon_mesh_processing::compute_vertex_normals(mesh, normals); },
                                        repetitions);
  const double t_saliency =
      best_seconds([&] { ms::vertex_saliency_values(mesh, saliency, msp::number_of_rings(rings)); }, repetitions);
  const double t_parallel = best_seconds(
      [&] { ms::vertex_saliency_values<CGAL::Parallel_if_available_tag>(mesh, saliency, msp::number_of_rings(rings)); },
      repetitions);
  const double nv = double(num_vertices(mesh));
  std::cout << std::left << std::setw(28) << name << std::right << std::setw(10) << num_faces(mesh)
            << std::setw(10) << num_vertices(mesh) << std::setw(6) << rings << std::fixed << std::setprecision(0)
            << std::setw(12) << 1e9 * t_saliency / nv << std::setw(12) << 1e9 * t_normals / nv
            << std::setprecision(2) << std::setw(10) << t_saliency / t_normals << std::setprecision(0) << std::setw(12)
            << 1e9 * t_parallel / nv << std::setprecision(2) << std::setw(10) << t_saliency / t_parallel << "\n";
}

// The phases of vertex_saliency_values(), sequential and parallel: milliseconds and speed-up.
// The sequential and the parallel runs alternate, so that both see the same machine (this
// virtual machine's speed drifts by tens of percent within a minute).
void measure_phases(const Mesh& mesh, int rings)
{
  namespace msi = CGAL::Mesh_saliency::internal;
  const int repetitions = num_vertices(mesh) > 200000 ? 3 : 7;
  auto saliency = get(CGAL::dynamic_vertex_property_t<double>(), mesh);
  const auto np = msp::number_of_rings(rings);
  const msi::Saliency_settings settings = msi::saliency_settings(np, "vertex_saliency_speed");
  const msi::Mesh_arrays arrays = msi::make_mesh_arrays(mesh, np, "vertex_saliency_speed", false);
  const std::function<void(bool)> phases[3] = {
      [&](bool parallel) { msi::make_mesh_arrays(mesh, np, "vertex_saliency_speed", parallel); },
      [&](bool parallel) {
        msi::Vertex_factors factors;
        msi::compute_all_vertex_factors(arrays, settings, factors, parallel);
      },
      [&](bool parallel) {
        if(parallel) ms::vertex_saliency_values<CGAL::Parallel_if_available_tag>(mesh, saliency, np);
        else ms::vertex_saliency_values<CGAL::Sequential_tag>(mesh, saliency, np);
      }};
  const char* names[3] = {"copy", "factors", "whole"};
  std::cout << "    phases (ms, sequential / parallel / speed-up, best of " << repetitions << "):";
  for(int phase = 0; phase < 3; ++phase)
  {
    double best[2] = {1e300, 1e300};
    for(int i = 0; i < repetitions; ++i)
      for(int parallel = 0; parallel < 2; ++parallel)
        best[parallel] = std::min(best[parallel], best_seconds([&] { phases[phase](parallel != 0); }, 1));
    std::cout << "  " << names[phase] << " " << std::fixed << std::setprecision(2) << 1e3 * best[0] << " / "
              << 1e3 * best[1] << " / " << best[0] / best[1];
  }
  std::cout << "\n";
}

// Cost of touching fresh memory on this machine, in ns per byte: on virtual machines a
// page fault can cost microseconds, which then dominates any algorithm that allocates.
double first_touch_ns_per_byte()
{
  const std::size_t bytes = std::size_t(64) << 20;
  const auto start = std::chrono::steady_clock::now();
  std::vector<char> block(bytes, 1);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return block[bytes / 2] * 1e9 * seconds / double(bytes);
}

int main(int argc, char* argv[])
{
  bool warm = false, phases = false;
  int max_level = 8, rings = 3;
  std::string file;
  int subdivisions = 0;
  for(int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if(a == "--max-level" && i + 1 < argc) max_level = std::atoi(argv[++i]);
    else if(a == "--rings" && i + 1 < argc) rings = std::atoi(argv[++i]);
    else if(a == "--warm") warm = true;
    else if(a == "--phases") phases = true;
    else if(file.empty()) file = a;
    else subdivisions = std::atoi(argv[i]);
  }
  std::cout << "first touch of fresh memory: " << std::setprecision(3) << first_touch_ns_per_byte() << " ns/byte\n";
  if(warm)
  {
    // Keep freed memory in the process (as a pipeline over many meshes would), so that
    // the best of the repeated runs measures the algorithm, not the kernel's page faults.
    mallopt(M_MMAP_THRESHOLD, 32 << 20);
    mallopt(M_TRIM_THRESHOLD, 1 << 30);
    std::cout << "warm allocator: freed memory is kept between runs\n";
  }
  std::cout << std::left << std::setw(28) << "mesh" << std::right << std::setw(10) << "faces" << std::setw(10)
            << "vertices" << std::setw(6) << "k" << std::setw(12) << "ns/vertex" << std::setw(12) << "normals"
            << std::setw(10) << "ratio" << std::setw(12) << "parallel" << std::setw(10) << "speed-up" << "\n";
  if(!file.empty())
  {
    Mesh mesh;
    try
    {
      CGAL::Mesh_saliency::read_polygon_mesh_checked(file, mesh);
      if(!CGAL::is_triangle_mesh(mesh))
        throw CGAL::Mesh_saliency::Mesh_read_error(file + ": not a triangle mesh");
    }
    catch(const CGAL::Mesh_saliency::Mesh_read_error& e)
    {
      std::cerr << "Error: " << e.what() << "\n";
      return EXIT_FAILURE;
    }
    for(int s = 0; s <= subdivisions; ++s)
    {
      if(s > 0) CGAL::Subdivision_method_3::Loop_subdivision(mesh);
      measure(file + " loop^" + std::to_string(s), mesh, rings);
      if(phases) measure_phases(mesh, rings);
    }
    return EXIT_SUCCESS;
  }
  const std::vector<ms::Limb> limbs = {{{0, 1, 0}, 0.45, 0.55}, {{1, 0.25, 0}, 0.3, 1.1}, {{-1, 0.25, 0.1}, 0.3, 1.0},
                                       {{0.45, -1, 0}, 0.35, 1.3}, {{-0.45, -1, -0.1}, 0.35, 1.2}};
  for(int level = 4; level <= max_level; ++level)
  {
    Mesh mesh;
    ms::copy_to_mesh(ms::make_limbed_sphere(unsigned(level), limbs), mesh);
    measure("limbed sphere level " + std::to_string(level), mesh, rings);
    if(phases) measure_phases(mesh, rings);
  }
  return EXIT_SUCCESS;
}
