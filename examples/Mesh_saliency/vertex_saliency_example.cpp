// Computes the saliency of every vertex of a mesh and writes it as vertex colours.
//   vertex_saliency_example [mesh.off|.ply|.obj|.stl [out.ply]]
// Without arguments it uses a generated body with a head, arms and legs.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Real_timer.h>

#include <CGAL/mesh_saliency.h>
#include <CGAL/Mesh_saliency/IO/read_mesh.h>
#include <CGAL/Mesh_saliency/IO/write_file.h>
#include <CGAL/Mesh_saliency/color.h>
#include <CGAL/Mesh_saliency/shapes.h>

#include <cstdlib>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using vertex_descriptor = boost::graph_traits<Mesh>::vertex_descriptor;

int main(int argc, char* argv[])
{
  namespace ms = CGAL::Mesh_saliency;
  // Every failure (a file that cannot be read or written, an output path that is the input)
  // ends here with its message.
  try
  {
    const std::string output = argc > 2 ? argv[2] : "saliency.ply";
    ms::check_output_paths(argc > 1 ? std::vector<std::string>{argv[1]} : std::vector<std::string>{}, {output});
    Mesh mesh;
    if(argc > 1)
    {
      // A file that is not a polygon mesh as it is (a polygon soup) is repaired and oriented,
      // polygons are triangulated; a file that cannot be read is refused with the problem named.
      for(const std::string& note : ms::read_polygon_mesh_checked(argv[1], mesh, {true, true}))
        std::cout << argv[1] << ": " << note << "\n";
    }
    else
      ms::copy_to_mesh(ms::make_default_shape(), mesh);

    // The saliency is stored in the mesh, so that the PLY file carries it too.
    auto saliency = mesh.add_property_map<vertex_descriptor, double>("v:saliency", 0.0).first;

    CGAL::Real_timer timer;
    timer.start();
    const auto [min_saliency, max_saliency] = ms::vertex_saliency_values(mesh, saliency);
    timer.stop();

    auto colors = mesh.add_property_map<vertex_descriptor, CGAL::IO::Color>("v:color").first;
    double mean = 0;
    for(vertex_descriptor v : vertices(mesh))
    {
      put(colors, v, ms::saliency_to_color(get(saliency, v)));
      mean += get(saliency, v);
    }
    if(num_vertices(mesh) > 0)
      mean /= double(num_vertices(mesh));

    // Written whole or not at all (write_file_checked() checks the stream).
    ms::write_file_checked(output, [&mesh](std::ostream& out) {
      CGAL::IO::set_binary_mode(out);
      return CGAL::IO::write_PLY(out, mesh);
    });

    std::cout << "vertices:      " << num_vertices(mesh) << "\n"
              << "faces:         " << num_faces(mesh) << "\n"
              << "saliency:      min " << min_saliency << ", max " << max_saliency << ", mean " << mean << "\n"
              << "time:          " << timer.time() << " s\n"
              << "written:       " << output << " (red = most salient, blue = least)\n";
    return EXIT_SUCCESS;
  }
  catch(const std::exception& e)
  {
    std::cerr << "Error: " << e.what() << "\n";
    return EXIT_FAILURE;
  }
}
