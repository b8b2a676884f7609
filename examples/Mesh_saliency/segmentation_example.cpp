// Segments a mesh into parts with the saliency-optimised segmentation and writes a PLY with
// one colour per segment, and the segment ids as a .seg file (one id per face, in face order).
//   segmentation_example [mesh.off|.ply|.obj [out.ply [out.seg]]]
// Without arguments it uses a generated body with a head, arms and legs.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Real_timer.h>

#include <CGAL/saliency_segmentation.h>
#include <CGAL/Mesh_saliency/IO/read_mesh.h>
#include <CGAL/Mesh_saliency/color.h>
#include <CGAL/Mesh_saliency/seg_io.h>
#include <CGAL/Mesh_saliency/shapes.h>

#include <fstream>
#include <iostream>
#include <string>
#include <vector>

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using face_descriptor = boost::graph_traits<Mesh>::face_descriptor;
namespace ms = CGAL::Mesh_saliency;

int main(int argc, char* argv[])
{
  Mesh mesh;
  if(argc > 1)
  {
    // A file that is not a polygon mesh as it is (a polygon soup) is repaired and oriented,
    // polygons are triangulated; a file that cannot be read is refused with the problem named.
    try
    {
      for(const std::string& note : ms::read_polygon_mesh_checked(argv[1], mesh, {true, true}))
        std::cout << argv[1] << ": " << note << "\n";
    }
    catch(const ms::Mesh_read_error& e)
    {
      std::cerr << "Error: " << e.what() << "\n";
      return EXIT_FAILURE;
    }
  }
  else
    ms::copy_to_mesh(ms::make_default_shape(), mesh);
  const std::string ply = argc > 2 ? argv[2] : "segmentation.ply";
  const std::string seg = argc > 3 ? argv[3] : "segmentation.seg";

  auto segment_ids = mesh.add_property_map<face_descriptor, std::size_t>("f:segment", 0).first;
  CGAL::Real_timer timer;
  timer.start();
  const std::size_t count = ms::segmentation_via_saliency_values(mesh, segment_ids);
  timer.stop();

  std::vector<double> area(count, 0.0);
  std::vector<std::size_t> faces_in(count, 0), ids;
  auto colors = mesh.add_property_map<face_descriptor, CGAL::IO::Color>("f:color").first;
  for(face_descriptor f : faces(mesh))
  {
    area[segment_ids[f]] += CGAL::Polygon_mesh_processing::face_area(f, mesh);
    ++faces_in[segment_ids[f]];
    colors[f] = ms::segment_color(segment_ids[f]);
    ids.push_back(segment_ids[f]); // in face order, the order of the .seg file
  }
  mesh.remove_property_map(segment_ids); // the PLY gets positions, faces and colours only
  std::ofstream out(ply, std::ios::binary);
  CGAL::IO::set_binary_mode(out);
  if(!CGAL::IO::write_PLY(out, mesh))
  {
    std::cerr << "Error: cannot write " << ply << "\n";
    return EXIT_FAILURE;
  }
  ms::write_seg(seg, ids);

  const double total = CGAL::Polygon_mesh_processing::area(mesh);
  std::cout << "faces:    " << num_faces(mesh) << "\n"
            << "segments: " << count << "\n";
  for(std::size_t s = 0; s < count; ++s)
    std::cout << "  segment " << s << ": " << faces_in[s] << " faces, " << 100.0 * area[s] / total << "% of the area\n";
  std::cout << "time:     " << timer.time() << " s (saliency and segmentation)\n"
            << "written:  " << ply << ", " << seg << "\n";
  return EXIT_SUCCESS;
}
