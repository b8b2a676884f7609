// Scaling of the whole pipeline (mesh copy, vertex saliency, the segmentation phases and the
// benchmark metrics) on a series of growing meshes, for CGAL::Surface_mesh and
// CGAL::Polyhedron_3: per phase the time per face (wall and CPU, one thread) and the peak
// heap per face, the process's peak RSS per face, and the scaling exponent of each phase
// (least-squares slope of log time against log faces), with CGAL's compute_vertex_normals()
// on the same mesh in the same run as the baseline ("ratio" = total time / normals time).
//   pipeline_scaling [--levels A-B] [--mesh-types surface_mesh,polyhedron[,polyhedron_with_ids]]
//                    [--mesh FILE.off --subdivisions S|A-B] [--parallel]
// Default: the limbed sphere of vertex_saliency_speed at levels 6-9 (81,920 to 5,242,880
// faces), both mesh types; the known part of each triangle is the reference of the metrics.
// With --mesh: FILE Loop-subdivided A..B times (S alone: 0..S); the reference is then the two
// halves of the mesh either side of the middle of its bounding box in x. A Princeton benchmark
// model of about 12.5k faces, e.g. `--mesh psb/off/44.off --subdivisions 1-4`, gives the 4x
// series of issue 6: 50,288 / 201,152 / 804,608 / 3,218,432 faces.
// The heap figures count every operator new and delete of the program (replaced below),
// not blocks from malloc() itself. polyhedron_with_ids (not in the default) is the
// Polyhedron_3 whose items carry ids, so that no dynamic index maps are needed.
// Each (mesh type, size) runs in a child process of its own (this program again, with the
// hidden option --one TYPE SIZE), so that its peak RSS is its own. With --parallel, each size
// runs a second time with the pipeline's parallel steps on TBB's threads (what a parallel
// ConcurrencyTag does: the copy, the saliency, the features, the noise step and the sub-parts),
// and a table gives its wall time per phase, the speed-up, and whether the segment ids are the
// sequential run's (the program fails if not).
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Polyhedron_items_with_id_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/Subdivision_method_3/subdivision_methods_3.h>

#include <CGAL/Mesh_saliency/IO/read_mesh.h>
#include <CGAL/Mesh_saliency/evaluation.h>
#include <CGAL/Mesh_saliency/shapes.h>

#include "psb_saliency_method.h"
#include "psb_timing.h"

#include <malloc.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <new>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <type_traits>
#include <vector>

// ---------------------------------------------------------------------------------------
// Heap accounting: every operator new and delete of the program goes through here and
// counts the usable size of its block (malloc_usable_size, the same at allocation and at
// release). Allocations made with malloc directly (C libraries) are not counted.
namespace heap {

std::atomic<std::size_t> in_use{0};
std::atomic<std::size_t> peak{0};

void count_in(void* p)
{
  const std::size_t n = malloc_usable_size(p);
  const std::size_t now = in_use.fetch_add(n, std::memory_order_relaxed) + n;
  std::size_t seen = peak.load(std::memory_order_relaxed);
  while(now > seen && !peak.compare_exchange_weak(seen, now, std::memory_order_relaxed))
  {
  }
}

void count_out(void* p) { in_use.fetch_sub(malloc_usable_size(p), std::memory_order_relaxed); }

// nullptr once the new handler gives up (none installed: at the first failure)
void* allocate(std::size_t size, std::size_t alignment)
{
  if(size == 0)
    size = 1;
  while(true)
  {
    void* p = nullptr;
    if(alignment <= alignof(std::max_align_t))
      p = std::malloc(size);
    else if(posix_memalign(&p, alignment, size) != 0)
      p = nullptr;
    if(p != nullptr)
    {
      count_in(p);
      return p;
    }
    const std::new_handler handler = std::get_new_handler();
    if(handler == nullptr)
      return nullptr;
    handler();
  }
}

void* allocate_or_throw(std::size_t size, std::size_t alignment)
{
  void* p = allocate(size, alignment);
  if(p == nullptr)
    throw std::bad_alloc();
  return p;
}

void* allocate_or_null(std::size_t size, std::size_t alignment) noexcept
{
  try
  {
    return allocate(size, alignment);
  }
  catch(...) // a new handler may throw
  {
    return nullptr;
  }
}

void release(void* p) noexcept
{
  if(p == nullptr)
    return;
  count_out(p);
  std::free(p);
}

} // namespace heap

constexpr std::size_t plain = alignof(std::max_align_t);
void* operator new(std::size_t n) { return heap::allocate_or_throw(n, plain); }
void* operator new[](std::size_t n) { return heap::allocate_or_throw(n, plain); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept { return heap::allocate_or_null(n, plain); }
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept { return heap::allocate_or_null(n, plain); }
void* operator new(std::size_t n, std::align_val_t a) { return heap::allocate_or_throw(n, std::size_t(a)); }
void* operator new[](std::size_t n, std::align_val_t a) { return heap::allocate_or_throw(n, std::size_t(a)); }
void* operator new(std::size_t n, std::align_val_t a, const std::nothrow_t&) noexcept
{
  return heap::allocate_or_null(n, std::size_t(a));
}
void* operator new[](std::size_t n, std::align_val_t a, const std::nothrow_t&) noexcept
{
  return heap::allocate_or_null(n, std::size_t(a));
}
void operator delete(void* p) noexcept { heap::release(p); }
void operator delete[](void* p) noexcept { heap::release(p); }
void operator delete(void* p, std::size_t) noexcept { heap::release(p); }
void operator delete[](void* p, std::size_t) noexcept { heap::release(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { heap::release(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { heap::release(p); }
void operator delete(void* p, std::align_val_t) noexcept { heap::release(p); }
void operator delete[](void* p, std::align_val_t) noexcept { heap::release(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { heap::release(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { heap::release(p); }
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept { heap::release(p); }
void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept { heap::release(p); }

// ---------------------------------------------------------------------------------------

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Surface_mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using Polyhedron = CGAL::Polyhedron_3<Kernel>;
using Polyhedron_with_ids = CGAL::Polyhedron_3<Kernel, CGAL::Polyhedron_items_with_id_3>;
namespace ms = CGAL::Mesh_saliency;
namespace msi = CGAL::Mesh_saliency::internal;

namespace {

// Peak resident set size of this process so far, in bytes.
double peak_rss_bytes()
{
  rusage usage;
  getrusage(RUSAGE_SELF, &usage);
  return 1024.0 * double(usage.ru_maxrss);
}

// Resets the kernel's peak RSS of this process to its current RSS (Linux >= 4.0), so that
// the peak measured from here on is that of what follows. False where not allowed.
bool reset_peak_rss()
{
  std::ofstream out("/proc/self/clear_refs");
  out << "5" << std::flush;
  return bool(out);
}

// Wall and CPU seconds and peak heap of the phases of one run, in call order.
struct Phase_result
{
  std::string name;
  double wall = 0, cpu = 0;
  double heap_at_start = 0, heap_peak_above_start = 0; // bytes
};

class Phase_recorder
{
public:
  template <class F>
  void measure(const std::string& name, F&& f)
  {
    Phase_result r;
    r.name = name;
    const std::size_t start = heap::in_use.load();
    heap::peak.store(start);
    const double wall0 = psb::wall_seconds(), cpu0 = psb::cpu_seconds();
    f();
    r.wall = psb::wall_seconds() - wall0;
    r.cpu = psb::cpu_seconds() - cpu0;
    r.heap_at_start = double(start);
    r.heap_peak_above_start = double(heap::peak.load() - start);
    phases_.push_back(r);
  }
  const std::vector<Phase_result>& phases() const { return phases_; }

private:
  std::vector<Phase_result> phases_;
};

const std::vector<ms::Limb>& limbs()
{
  // the limbs of vertex_saliency_speed
  static const std::vector<ms::Limb> l = {{{0, 1, 0}, 0.45, 0.55}, {{1, 0.25, 0}, 0.3, 1.1},
                                          {{-1, 0.25, 0.1}, 0.3, 1.0}, {{0.45, -1, 0}, 0.35, 1.3},
                                          {{-0.45, -1, -0.1}, 0.35, 1.2}};
  return l;
}

template <class Mesh>
void set_ids(Mesh&)
{
}
void set_ids(Polyhedron_with_ids& p) { CGAL::set_halfedgeds_items_id(p); }

// Throws unless face i of faces(mesh), which is face index i, has the corners of triangle i.
template <class Mesh>
void check_face_order(const Mesh& mesh, const ms::Generated_shape& shape)
{
  const auto fim = CGAL::get_initialized_face_index_map(mesh);
  const auto vpm = get(CGAL::vertex_point, mesh);
  std::size_t i = 0;
  for(auto f : faces(mesh))
  {
    std::vector<std::array<double, 3>> a, b;
    for(auto v : vertices_around_face(halfedge(f, mesh), mesh))
      a.push_back({get(vpm, v).x(), get(vpm, v).y(), get(vpm, v).z()});
    for(std::size_t v : shape.triangles.at(i))
      b.push_back(shape.points[v]);
    std::sort(a.begin(), a.end());
    std::sort(b.begin(), b.end());
    if(std::size_t(get(fim, f)) != i || a != b)
      throw std::runtime_error("face " + std::to_string(i) + " of the mesh is not triangle " + std::to_string(i) +
                               " of the generated shape: the reference would not match");
    ++i;
  }
}

// The reference of a mesh without a known segmentation: the faces whose centroid lies left of
// the middle of the bounding box in x, and the others.
template <class Mesh>
std::vector<std::size_t> x_halves(const Mesh& mesh)
{
  const auto fim = CGAL::get_initialized_face_index_map(mesh);
  const auto vpm = get(CGAL::vertex_point, mesh);
  double lo = 1e300, hi = -1e300;
  for(auto v : vertices(mesh))
  {
    lo = (std::min)(lo, get(vpm, v).x());
    hi = (std::max)(hi, get(vpm, v).x());
  }
  std::vector<std::size_t> reference(num_faces(mesh));
  for(auto f : faces(mesh))
  {
    double x = 0;
    for(auto v : vertices_around_face(halfedge(f, mesh), mesh))
      x += get(vpm, v).x() / 3;
    reference[get(fim, f)] = x < 0.5 * (lo + hi) ? 0 : 1;
  }
  return reference;
}

struct Source
{
  std::string file; // empty: the limbed sphere
  int first = 6, last = 9; // levels, or numbers of subdivisions
  bool parallel = false;   // the child: the pipeline's parallel steps on TBB's threads
};

// Reads into a Surface_mesh, then copies into the other mesh types: the Surface_mesh reader is
// compiled once for all the project's programs (cmake/Mesh_saliency_instances.h), and CGAL's
// repairing reader for each other mesh type took a third of this program's compile time.
template <class Mesh>
void read_mesh_file(const std::string& file, Mesh& mesh)
{
  if constexpr(std::is_same_v<Mesh, Surface_mesh>)
    ms::read_polygon_mesh_checked(file, mesh);
  else
  {
    Surface_mesh read;
    ms::read_polygon_mesh_checked(file, read);
    CGAL::copy_face_graph(read, mesh);
  }
}

// One child run: builds the mesh, times the baseline, runs the pipeline; prints one line
// "RESULT key value key value ...".
template <class Mesh>
int run_one(const Source& source, int size)
{
  std::map<std::string, double> out;
  out["rss_start"] = peak_rss_bytes();
  Mesh mesh;
  std::vector<std::size_t> reference;
  const double heap_before_mesh = double(heap::in_use.load());
  {
    const double wall0 = psb::wall_seconds();
    if(source.file.empty())
    {
      ms::Generated_shape shape = ms::make_limbed_sphere(unsigned(size), limbs());
      reference = std::move(shape.part_of_triangle);
      const double heap_before_copy = double(heap::in_use.load());
      ms::copy_to_mesh(shape, mesh);
      set_ids(mesh);
      out["mesh_heap"] = double(heap::in_use.load()) - heap_before_copy;
      check_face_order(mesh, shape);
    }
    else
    {
      read_mesh_file(source.file, mesh);
      if(!CGAL::is_triangle_mesh(mesh))
        throw std::runtime_error(source.file + ": not a triangle mesh");
      for(int s = 0; s < size; ++s)
        CGAL::Subdivision_method_3::Loop_subdivision(mesh);
      set_ids(mesh);
      out["mesh_heap"] = double(heap::in_use.load()) - heap_before_mesh;
      reference = x_halves(mesh);
    }
    out["build_wall"] = psb::wall_seconds() - wall0;
  }
  const double faces = double(num_faces(mesh));
  out["faces"] = faces;
  out["vertices"] = double(num_vertices(mesh));

  {
    auto normals = get(CGAL::dynamic_vertex_property_t<Kernel::Vector_3>(), mesh);
    const double wall0 = psb::wall_seconds(), cpu0 = psb::cpu_seconds();
    CGAL::Polygon_mesh_processing::compute_vertex_normals(mesh, normals);
    out["normals_wall"] = psb::wall_seconds() - wall0;
    out["normals_cpu"] = psb::cpu_seconds() - cpu0;
  }
  out["rss_build"] = peak_rss_bytes();
  out["rss_reset"] = reset_peak_rss() ? 1 : 0;

  // The pipeline of segmentation_via_saliency_values(), phase by phase, then the metrics.
  Phase_recorder phases;
  msi::Segmentation_settings settings = psb::saliency_method_settings(0);
  settings.parallel = source.parallel; // as a parallel ConcurrencyTag sets it
  msi::Mesh_arrays arrays;
  std::vector<double> saliency;
  std::vector<std::size_t> ids;
  psb::Phase_timings segmentation_phases;
  std::size_t segments = 0;
  ms::Segmentation_comparison quality;
  phases.measure("copy", [&] {
    arrays = msi::make_mesh_arrays(mesh, CGAL::parameters::default_values(), "copy", source.parallel);
  });
  phases.measure("saliency", [&] {
    msi::Vertex_factors factors;
    saliency = msi::compute_vertex_saliency(arrays, settings.saliency, factors, source.parallel);
  });
  phases.measure("segmentation", [&] {
    segments = psb::segment_saliency_values(arrays, saliency, settings, ids, segmentation_phases);
  });
  arrays = msi::Mesh_arrays(); // as segmentation_via_saliency_values() does when it returns
  saliency = std::vector<double>();
  phases.measure("evaluation", [&] { quality = ms::compare_segmentations(mesh, ids, reference); });
  out["rss_pipeline"] = peak_rss_bytes();

  double peak_heap = 0;
  for(const Phase_result& p : phases.phases())
  {
    out[p.name + "_wall"] = p.wall;
    out[p.name + "_cpu"] = p.cpu;
    out[p.name + "_heap"] = p.heap_peak_above_start;
    peak_heap = (std::max)(peak_heap, p.heap_at_start + p.heap_peak_above_start);
  }
  out["peak_heap"] = peak_heap - heap_before_mesh;
  double inner_wall = 0, inner_cpu = 0;
  for(const psb::Phase& p : segmentation_phases.phases())
  {
    out[p.name + "_wall"] = p.wall;
    out[p.name + "_cpu"] = p.cpu;
    inner_wall += p.wall;
    inner_cpu += p.cpu;
  }
  // the part of segment_mesh() outside its four phase clocks (dual graph, workspaces,
  // centroids, the choice of the seeds)
  out["seg_other_wall"] = (std::max)(0.0, out["segmentation_wall"] - inner_wall);
  out["seg_other_cpu"] = (std::max)(0.0, out["segmentation_cpu"] - inner_cpu);
  out["segments"] = double(segments);
  std::uint32_t ids_hash = 2166136261u; // FNV-1a of the ids, to compare the sequential and parallel runs
  for(std::size_t id : ids)
    ids_hash = (ids_hash ^ std::uint32_t(id)) * 16777619u;
  out["ids_hash"] = double(ids_hash);
  out["cd"] = quality.cut_discrepancy ? *quality.cut_discrepancy : -1;
  out["hd"] = quality.hamming.hd;
  out["ri_error"] = quality.rand.error;
  out["gce"] = quality.consistency.gce;
  out["lce"] = quality.consistency.lce;

  std::cout << "RESULT" << std::setprecision(10);
  for(const auto& [key, value] : out)
    std::cout << ' ' << key << ' ' << value;
  std::cout << std::endl;
  return EXIT_SUCCESS;
}

using Result = std::map<std::string, double>;

std::string shell_quote(const std::string& s)
{
  std::string q = "'";
  for(char c : s)
    q += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// Runs this program again on one (mesh type, size) and reads its RESULT line.
Result run_child(const std::string& type, int size, const Source& source)
{
  // /proc/self/exe in the shell that popen() starts would be the shell itself
  char self[4096];
  const ssize_t length = readlink("/proc/self/exe", self, sizeof self - 1);
  if(length <= 0)
    throw std::runtime_error("cannot find this program's file (/proc/self/exe)");
  self[length] = 0;
  std::string command = shell_quote(self) + " --one " + type + " " + std::to_string(size);
  if(!source.file.empty())
    command += " --mesh " + shell_quote(source.file);
  if(source.parallel)
    command += " --parallel";
  FILE* pipe = popen(command.c_str(), "r");
  if(pipe == nullptr)
    throw std::runtime_error("cannot run " + command);
  std::string output;
  char buffer[4096];
  while(std::fgets(buffer, sizeof buffer, pipe) != nullptr)
    output += buffer;
  const int status = pclose(pipe);
  const std::size_t at = output.find("RESULT ");
  if(status != 0 || at == std::string::npos)
    throw std::runtime_error("the run of " + type + " at size " + std::to_string(size) + " failed (" + command + ")");
  Result r;
  std::istringstream in(output.substr(at + 7));
  std::string key;
  double value;
  while(in >> key >> value)
    r[key] = value;
  return r;
}

// Least-squares slope of log y against log x; NaN if fewer than two points or y <= 0.
double log_log_slope(const std::vector<double>& x, const std::vector<double>& y)
{
  const std::size_t n = x.size();
  if(n < 2)
    return std::nan("");
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for(std::size_t i = 0; i < n; ++i)
  {
    if(!(y[i] > 0))
      return std::nan("");
    const double lx = std::log(x[i]), ly = std::log(y[i]);
    sx += lx;
    sy += ly;
    sxx += lx * lx;
    sxy += lx * ly;
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

std::string with_commas(double value)
{
  std::string digits = std::to_string((long long)(std::llround(value)));
  for(int i = int(digits.size()) - 3; i > 0; i -= 3)
    digits.insert(std::size_t(i), ",");
  return digits;
}

// The time columns: phase names as the children report them, and their headers.
const std::vector<std::pair<std::string, std::string>>& time_columns()
{
  static const std::vector<std::pair<std::string, std::string>> c = {
      {"copy", "copy"},           {"saliency", "saliency"},
      {"features", "features"},   {"region_growing", "growing"},
      {"boundary_smoothing", "smoothing"}, {"seg_other", "seg_other"},
      {"finishing", "finishing"}, {"pipeline", "pipeline"},
      {"evaluation", "evaluation"}, {"total", "total"}};
  return c;
}

const char* type_description(const std::string& type)
{
  if(type == "surface_mesh")
    return "CGAL::Surface_mesh<Epick::Point_3>";
  if(type == "polyhedron")
    return "CGAL::Polyhedron_3<Epick> (no ids: the index maps are dynamic maps)";
  return "CGAL::Polyhedron_3<Epick, Polyhedron_items_with_id_3>";
}

void print_results(const std::string& type, const std::vector<Result>& results)
{
  const int w = 11;
  std::cout << "\n== " << type << ": " << type_description(type) << "; process RSS at start "
            << std::size_t(results.front().at("rss_start") / 1024) << " kB ==\n";
  for(const std::string clock : {"wall", "cpu"})
  {
    std::cout << clock << " ns/face (pipeline = copy .. finishing, what segmentation_via_saliency_values() costs;"
              << " total = pipeline + evaluation; ratio = total / normals)\n";
    std::cout << std::setw(10) << "faces";
    for(const auto& column : time_columns())
      std::cout << std::setw(w) << column.second;
    std::cout << std::setw(w) << "normals" << std::setw(8) << "ratio" << "\n";
    for(const Result& r : results)
    {
      const double faces = r.at("faces");
      std::cout << std::setw(10) << std::size_t(faces) << std::fixed << std::setprecision(0);
      for(const auto& column : time_columns())
        std::cout << std::setw(w) << 1e9 * r.at(column.first + "_" + clock) / faces;
      std::cout << std::setw(w) << 1e9 * r.at("normals_" + clock) / faces << std::setprecision(1) << std::setw(8)
                << r.at("total_" + clock) / r.at("normals_" + clock) << "\n";
      std::cout.unsetf(std::ios::fixed);
    }
  }
  std::cout << "memory B/face (mesh: the mesh's heap; copy .. evaluation: peak heap of the phase above its start;"
            << " peak heap: mesh and pipeline; RSS: process peak, while building the mesh and during the pipeline)\n";
  std::cout << std::setw(10) << "faces";
  for(const char* h : {"mesh", "copy", "saliency", "segment", "evaluation", "peak heap", "RSS build", "RSS pipe"})
    std::cout << std::setw(w) << h;
  std::cout << "\n";
  for(const Result& r : results)
  {
    const double faces = r.at("faces");
    std::cout << std::setw(10) << std::size_t(faces) << std::fixed << std::setprecision(0);
    for(const char* key : {"mesh_heap", "copy_heap", "saliency_heap", "segmentation_heap", "evaluation_heap",
                           "peak_heap", "rss_build"})
      std::cout << std::setw(w) << r.at(key) / faces;
    if(r.at("rss_reset") != 0)
      std::cout << std::setw(w) << r.at("rss_pipeline") / faces;
    else
      std::cout << std::setw(w) << "-";
    std::cout << "\n";
    std::cout.unsetf(std::ios::fixed);
  }
  std::cout << "segmentation against the reference\n"
            << std::setw(10) << "faces" << std::setw(w) << "segments" << std::setw(w) << "CD" << std::setw(w) << "HD"
            << std::setw(w) << "1-RI" << std::setw(w) << "GCE" << std::setw(w) << "LCE" << "\n";
  for(const Result& r : results)
  {
    std::cout << std::setw(10) << std::size_t(r.at("faces")) << std::setw(w) << std::size_t(r.at("segments"))
              << std::fixed << std::setprecision(3);
    if(r.at("cd") < 0)
      std::cout << std::setw(w) << "-";
    else
      std::cout << std::setw(w) << r.at("cd");
    for(const char* key : {"hd", "ri_error", "gce", "lce"})
      std::cout << std::setw(w) << r.at(key);
    std::cout << "\n";
    std::cout.unsetf(std::ios::fixed);
  }

  std::vector<double> faces, n_log_n;
  for(const Result& r : results)
  {
    faces.push_back(r.at("faces"));
    n_log_n.push_back(r.at("faces") * std::log(r.at("faces")));
  }
  std::cout << "scaling exponents, " << type << " (least-squares slope of log time against log faces over "
            << results.size() << " sizes, " << with_commas(faces.front()) << " to " << with_commas(faces.back())
            << " faces; 1.00 = linear, n log n over this range = " << std::fixed << std::setprecision(2)
            << log_log_slope(faces, n_log_n) << "):\n";
  std::cout << "  " << std::left << std::setw(12) << "phase" << std::right << std::setw(8) << "wall" << std::setw(8)
            << "cpu" << "\n";
  std::vector<std::pair<std::string, std::string>> rows = time_columns();
  rows.push_back({"normals", "normals"});
  for(const auto& row : rows)
  {
    std::cout << "  " << std::left << std::setw(12) << row.second << std::right;
    for(const std::string clock : {"wall", "cpu"})
    {
      std::vector<double> t;
      for(const Result& r : results)
        t.push_back(r.at(row.first + "_" + clock));
      const double slope = log_log_slope(faces, t);
      if(std::isnan(slope))
        std::cout << std::setw(8) << "-";
      else
        std::cout << std::setw(8) << slope;
    }
    std::cout << "\n";
  }
  // the whole process's peak: while building the mesh, or during the pipeline (the peak is
  // reset in between where the kernel allows it; otherwise the second is the whole run's)
  double worst_rss = 0, worst_heap = 0;
  for(const Result& r : results)
  {
    worst_rss = (std::max)({worst_rss, r.at("rss_build") / r.at("faces"), r.at("rss_pipeline") / r.at("faces")});
    worst_heap = (std::max)(worst_heap, r.at("peak_heap") / r.at("faces"));
  }
  std::cout << std::fixed << std::setprecision(0) << "peak memory, " << type << ": at most " << worst_rss
            << " B/face of process peak RSS, " << worst_heap << " B/face of peak heap: target < 1 KB (1024 B)"
            << " per face " << (worst_rss < 1024 ? "holds" : "does not hold") << "\n";
  std::cout.unsetf(std::ios::fixed);
}

// The parallel run against the sequential one, per phase: wall times and their ratio; whether
// the segment ids are the same (a hash of them). Returns whether they are, at every size.
bool print_speed_up(const std::string& type, const std::vector<Result>& sequential, const std::vector<Result>& parallel)
{
  const int w = 11;
  std::cout << "parallel, " << type << ": wall ns/face on TBB's threads (" << std::thread::hardware_concurrency()
            << " hardware threads), the speed-up (sequential wall / parallel wall), peak heap B/face\n";
  std::cout << std::setw(10) << "faces";
  for(const auto& column : time_columns())
    std::cout << std::setw(w) << column.second;
  std::cout << std::setw(w) << "peak heap" << std::setw(w) << "ids" << "\n";
  bool same = true;
  for(std::size_t i = 0; i < sequential.size(); ++i)
  {
    const Result& s = sequential[i];
    const Result& p = parallel[i];
    const double faces = p.at("faces");
    const bool same_ids = s.at("ids_hash") == p.at("ids_hash") && s.at("segments") == p.at("segments");
    same = same && same_ids;
    std::cout << std::setw(10) << std::size_t(faces) << std::fixed << std::setprecision(0);
    for(const auto& column : time_columns())
      std::cout << std::setw(w) << 1e9 * p.at(column.first + "_wall") / faces;
    std::cout << std::setw(w) << p.at("peak_heap") / faces << std::setw(w) << (same_ids ? "same" : "DIFFER") << "\n"
              << std::setw(10) << "speed-up"
              << std::setprecision(2);
    for(const auto& column : time_columns())
    {
      const double t = p.at(column.first + "_wall");
      if(t > 0)
        std::cout << std::setw(w) << s.at(column.first + "_wall") / t;
      else
        std::cout << std::setw(w) << "-";
    }
    std::cout << "\n";
    std::cout.unsetf(std::ios::fixed);
  }
  return same;
}

std::pair<int, int> parse_range(const std::string& text)
{
  const std::size_t dash = text.find('-');
  if(dash == std::string::npos)
    return {std::stoi(text), std::stoi(text)};
  return {std::stoi(text.substr(0, dash)), std::stoi(text.substr(dash + 1))};
}

std::vector<std::string> split(const std::string& text)
{
  std::vector<std::string> items;
  std::stringstream in(text);
  std::string item;
  while(std::getline(in, item, ','))
    if(!item.empty())
      items.push_back(item);
  return items;
}

int run_one_of_type(const std::string& type, const Source& source, int size)
{
  if(type == "surface_mesh")
    return run_one<Surface_mesh>(source, size);
  if(type == "polyhedron")
    return run_one<Polyhedron>(source, size);
  if(type == "polyhedron_with_ids")
    return run_one<Polyhedron_with_ids>(source, size);
  throw std::invalid_argument("unknown mesh type " + type);
}

} // namespace

int main(int argc, char* argv[])
{
  try
  {
    Source source;
    bool levels_given = false, subdivisions_given = false;
    std::vector<std::string> types = {"surface_mesh", "polyhedron"};
    std::string one_type;
    int one_size = -1;
    bool parallel = false;
    for(int i = 1; i < argc; ++i)
    {
      const std::string a = argv[i];
      if(a == "--levels" && i + 1 < argc)
      {
        std::tie(source.first, source.last) = parse_range(argv[++i]);
        levels_given = true;
      }
      else if(a == "--mesh-types" && i + 1 < argc) types = split(argv[++i]);
      else if(a == "--mesh" && i + 1 < argc) source.file = argv[++i];
      else if(a == "--subdivisions" && i + 1 < argc)
      {
        const std::string s = argv[++i];
        std::tie(source.first, source.last) = parse_range(s);
        if(s.find('-') == std::string::npos)
          source.first = 0;
        subdivisions_given = true;
      }
      else if(a == "--parallel") parallel = true;
      else if(a == "--one" && i + 2 < argc)
      {
        one_type = argv[++i];
        one_size = std::stoi(argv[++i]);
      }
      else
      {
        std::cerr << "usage: " << argv[0] << " [--levels A-B] [--mesh-types surface_mesh,polyhedron[,polyhedron_with_ids]]"
                  << " [--mesh FILE.off --subdivisions S|A-B] [--parallel]\n";
        return 2;
      }
    }
    if(!one_type.empty())
    {
      source.parallel = parallel;
      return run_one_of_type(one_type, source, one_size);
    }
    if((source.file.empty() && subdivisions_given) || (!source.file.empty() && levels_given) || types.empty() ||
       source.first < 0 || source.last < source.first || (source.file.empty() && source.last > 10))
    {
      std::cerr << "Error: --levels goes with the generated sphere (at most 10), --subdivisions with --mesh\n";
      return 2;
    }
    for(const std::string& type : types)
      if(type != "surface_mesh" && type != "polyhedron" && type != "polyhedron_with_ids")
      {
        std::cerr << "Error: unknown mesh type " << type << "\n";
        return 2;
      }
    std::cout << "pipeline_scaling: "
              << (source.file.empty() ? "limbed sphere (shapes.h, the 5 limbs of vertex_saliency_speed), levels "
                                      : source.file + ", Loop subdivisions ")
              << source.first << "-" << source.last << "; reference: "
              << (source.file.empty() ? "the generated parts" : "the x halves of the bounding box")
              << (parallel ? "; one thread, then TBB's threads" : "; one thread") << "; each size in a child process\n";
    bool same_ids = true;
    for(const std::string& type : types)
    {
      std::vector<Result> results[2]; // one thread, TBB's threads
      for(int size = source.first; size <= source.last; ++size)
        for(int threads = 0; threads < (parallel ? 2 : 1); ++threads)
        {
          source.parallel = threads == 1;
          std::cerr << "pipeline_scaling: " << type << " size " << size << (source.parallel ? " parallel" : "")
                    << " ..." << std::flush;
          const double wall0 = psb::wall_seconds();
          Result r = run_child(type, size, source);
          for(const char* clock : {"_wall", "_cpu"})
          {
            const std::string c = clock;
            r["pipeline" + c] = r.at("copy" + c) + r.at("saliency" + c) + r.at("segmentation" + c);
            r["total" + c] = r.at("pipeline" + c) + r.at("evaluation" + c);
          }
          std::cerr << " " << std::size_t(r.at("faces")) << " faces, " << std::fixed << std::setprecision(1)
                    << psb::wall_seconds() - wall0 << " s (mesh built in " << r.at("build_wall") << " s)\n";
          std::cerr.unsetf(std::ios::fixed);
          results[threads].push_back(r);
        }
      print_results(type, results[0]);
      if(parallel)
        same_ids = print_speed_up(type, results[0], results[1]) && same_ids;
    }
    if(!same_ids)
    {
      std::cerr << "Error: the parallel run's segment ids differ from the sequential run's\n";
      return EXIT_FAILURE;
    }
    return EXIT_SUCCESS;
  }
  catch(const std::exception& e)
  {
    std::cerr << "Error: " << e.what() << "\n";
    return EXIT_FAILURE;
  }
}
