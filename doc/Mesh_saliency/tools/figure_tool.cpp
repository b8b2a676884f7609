// Helper of doc/Mesh_saliency/make_figures.sh (not an example; not installed).
//   figure_tool shape NAME OUT.off           writes a generated shape (see `figure_tool shapes`)
//   figure_tool shapes                       lists the shape names
//   figure_tool color-seg MESH SEG OUT.ply   colours the faces of MESH by the ids of the .seg
//                                            file SEG (segment_color()), as segmentation_example does
//   figure_tool factors MESH PREFIX          writes PREFIX-{protrusion,boundary,size}.ply: the three
//                                            normalised factors of the vertex saliency as vertex colours
//   figure_tool info MESH                    prints vertices, faces, components
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>

#include <CGAL/mesh_saliency.h>
#include <CGAL/Mesh_saliency/IO/read_mesh.h>
#include <CGAL/Mesh_saliency/color.h>
#include <CGAL/Mesh_saliency/seg_io.h>
#include <CGAL/Mesh_saliency/shapes.h>

#include <cmath>
#include <exception>
#include <fstream>
#include <iostream>
#include <map>
#include <string>
#include <vector>

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using face_descriptor = boost::graph_traits<Mesh>::face_descriptor;
using vertex_descriptor = boost::graph_traits<Mesh>::vertex_descriptor;
namespace ms = CGAL::Mesh_saliency;

namespace {

std::map<std::string, ms::Generated_shape (*)()> shapes()
{
  return {
    {"default", [] { return ms::make_default_shape(); }},
    // a sphere: no protrusion, no crease (the method's known limitation)
    {"sphere", [] { return ms::make_icosphere(5); }},
    // an ellipsoid: smooth, no part boundary
    {"ellipsoid", [] {
       return ms::make_limbed_sphere(5, {}, {1.6, 1.0, 0.7});
     }},
    // five thin fingers of different lengths around a flattened palm
    {"starfish", [] {
       std::vector<ms::Limb> limbs;
       const double pi = 3.14159265358979323846;
       for(int i = 0; i < 5; ++i)
       {
         const double a = 2 * pi * i / 5;
         limbs.push_back({{std::cos(a), std::sin(a), 0}, 0.28, 0.9 + 0.25 * i});
       }
       return ms::make_limbed_sphere(5, limbs, {1, 1, 0.6});
     }},
    // a sphere with short, wide bumps: weak protrusions
    {"bumps", [] {
       return ms::make_limbed_sphere(5, {{{0, 0, 1}, 0.5, 0.25}, {{1, 0, 0}, 0.5, 0.2}, {{0, 1, 0}, 0.5, 0.3},
                                         {{-1, 0, -0.2}, 0.5, 0.15}}, {1, 1, 1});
     }},
  };
}

int usage()
{
  std::cerr << "usage: figure_tool shape NAME OUT.off | shapes | color-seg MESH SEG OUT.ply | factors MESH PREFIX"
               " | info MESH\n";
  return 2;
}

bool read_mesh(const std::string& file, Mesh& mesh)
{
  try
  {
    CGAL::Mesh_saliency::read_polygon_mesh_checked(file, mesh, {false, true});
  }
  catch(const CGAL::Mesh_saliency::Mesh_read_error& e)
  {
    std::cerr << "Error: " << e.what() << "\n";
    return false;
  }
  return true;
}

} // namespace

int main(int argc, char* argv[])
{
  try
  {
    const std::string command = argc > 1 ? argv[1] : "";
    if(command == "shapes")
    {
      for(const auto& [name, make] : shapes())
        std::cout << name << "\n";
      return EXIT_SUCCESS;
    }
    if(command == "shape" && argc == 4)
    {
      const auto all = shapes();
      const auto it = all.find(argv[2]);
      if(it == all.end())
      {
        std::cerr << "Error: no shape named " << argv[2] << "\n";
        return EXIT_FAILURE;
      }
      Mesh mesh;
      ms::copy_to_mesh(it->second(), mesh);
      if(!CGAL::IO::write_polygon_mesh(argv[3], mesh, CGAL::parameters::stream_precision(17)))
        return EXIT_FAILURE;
      std::cout << argv[2] << ": " << num_vertices(mesh) << " vertices, " << num_faces(mesh) << " faces\n";
      return EXIT_SUCCESS;
    }
    if(command == "color-seg" && argc == 5)
    {
      Mesh mesh;
      if(!read_mesh(argv[2], mesh))
        return EXIT_FAILURE;
      auto ids = mesh.add_property_map<face_descriptor, std::size_t>("f:segment", 0).first;
      const std::size_t count = ms::read_seg(argv[3], mesh, ids);
      auto colors = mesh.add_property_map<face_descriptor, CGAL::IO::Color>("f:color").first;
      for(face_descriptor f : faces(mesh))
        colors[f] = ms::segment_color(ids[f]);
      mesh.remove_property_map(ids);
      std::ofstream out(argv[4], std::ios::binary);
      CGAL::IO::set_binary_mode(out);
      if(!CGAL::IO::write_PLY(out, mesh))
        return EXIT_FAILURE;
      std::cout << argv[3] << ": " << count << " segment ids\n";
      return EXIT_SUCCESS;
    }
    if(command == "factors" && argc == 4)
    {
      Mesh mesh;
      if(!read_mesh(argv[2], mesh))
        return EXIT_FAILURE;
      namespace msp = CGAL::Mesh_saliency::parameters;
      Mesh plain = mesh; // same vertex indices, no property but the colours below
      auto saliency = mesh.add_property_map<vertex_descriptor, double>("v:saliency", 0).first;
      auto pd = mesh.add_property_map<vertex_descriptor, double>("v:pd", 0).first;
      auto bs = mesh.add_property_map<vertex_descriptor, double>("v:bs", 0).first;
      auto rs = mesh.add_property_map<vertex_descriptor, double>("v:rs", 0).first;
      ms::vertex_saliency_values(mesh, saliency, msp::vertex_protrusion_map(pd, msp::vertex_boundary_strength_map(
                                                     bs, msp::vertex_relative_size_map(rs))));
      auto colors = plain.add_property_map<vertex_descriptor, CGAL::IO::Color>("v:color").first;
      const std::pair<const char*, Mesh::Property_map<vertex_descriptor, double>> factors[] = {
          {"protrusion", pd}, {"boundary", bs}, {"size", rs}};
      for(const auto& [name, map] : factors)
      {
        for(vertex_descriptor v : vertices(mesh))
          colors[v] = ms::saliency_to_color(map[v]);
        const std::string file = std::string(argv[3]) + "-" + name + ".ply";
        std::ofstream out(file, std::ios::binary);
        CGAL::IO::set_binary_mode(out);
        if(!CGAL::IO::write_PLY(out, plain))
          return EXIT_FAILURE;
      }
      return EXIT_SUCCESS;
    }
    if(command == "info" && argc == 3)
    {
      Mesh mesh;
      if(!read_mesh(argv[2], mesh))
        return EXIT_FAILURE;
      auto component = mesh.add_property_map<face_descriptor, std::size_t>("f:cc", 0).first;
      const std::size_t components = CGAL::Polygon_mesh_processing::connected_components(mesh, component);
      std::cout << num_vertices(mesh) << " vertices, " << num_faces(mesh) << " faces, " << components
                << " components\n";
      return EXIT_SUCCESS;
    }
    return usage();
  }
  catch(const std::exception& e)
  {
    std::cerr << "Error: " << e.what() << "\n";
    return EXIT_FAILURE;
  }
}
