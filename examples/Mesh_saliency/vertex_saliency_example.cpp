// Computes the saliency of every vertex of a mesh and writes it as vertex colours.
//   vertex_saliency_example [mesh.off|.ply|.obj [out.ply]]
// Without arguments it uses a generated body with a head, arms and legs.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Real_timer.h>

#include <CGAL/mesh_saliency.h>
#include <CGAL/Mesh_saliency/IO/read_mesh.h>
#include <CGAL/Mesh_saliency/color.h>
#include <CGAL/Mesh_saliency/shapes.h>

#include <fstream>
#include <iostream>
#include <string>

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using vertex_descriptor = boost::graph_traits<Mesh>::vertex_descriptor;

int main(int argc, char* argv[])
{
  Mesh mesh;
  if(argc > 1)
  {
    // A file that is not a polygon mesh as it is (a polygon soup) is repaired and oriented,
    // polygons are triangulated; a file that cannot be read is refused with the problem named.
    try
    {
      for(const std::string& note : CGAL::Mesh_saliency::read_polygon_mesh_checked(argv[1], mesh, {true, true}))
        std::cout << argv[1] << ": " << note << "\n";
    }
    catch(const CGAL::Mesh_saliency::Mesh_read_error& e)
    {
      std::cerr << "Error: " << e.what() << "\n";
      return EXIT_FAILURE;
    }
  }
  else
    CGAL::Mesh_saliency::copy_to_mesh(CGAL::Mesh_saliency::make_default_shape(), mesh);
  const std::string output = argc > 2 ? argv[2] : "saliency.ply";

  // The saliency is stored in the mesh, so that the PLY file carries it too.
  auto saliency = mesh.add_property_map<vertex_descriptor, double>("v:saliency", 0.0).first;

  CGAL::Real_timer timer;
  timer.start();
  const auto [min_saliency, max_saliency] = CGAL::Mesh_saliency::vertex_saliency_values(mesh, saliency);
  timer.stop();

  auto colors = mesh.add_property_map<vertex_descriptor, CGAL::IO::Color>("v:color").first;
  double mean = 0;
  for(vertex_descriptor v : vertices(mesh))
  {
    put(colors, v, CGAL::Mesh_saliency::saliency_to_color(get(saliency, v)));
    mean += get(saliency, v);
  }
  if(num_vertices(mesh) > 0)
    mean /= double(num_vertices(mesh));

  std::ofstream out(output, std::ios::binary);
  CGAL::IO::set_binary_mode(out);
  if(!CGAL::IO::write_PLY(out, mesh))
  {
    std::cerr << "Error: cannot write " << output << "\n";
    return EXIT_FAILURE;
  }

  std::cout << "vertices:      " << num_vertices(mesh) << "\n"
            << "faces:         " << num_faces(mesh) << "\n"
            << "saliency:      min " << min_saliency << ", max " << max_saliency << ", mean " << mean << "\n"
            << "time:          " << timer.time() << " s\n"
            << "written:       " << output << " (red = most salient, blue = least)\n";
  return EXIT_SUCCESS;
}
