// Segments a mesh into parts with the saliency-optimised segmentation and writes a PLY with
// one colour per segment, the segment ids as a .seg file (one id per face, in face order), and
// the vertex saliency the segmentation was made from as a PLY with vertex colours
// (CGAL::Mesh_saliency::saliency_to_color: red = most salient, blue = least).
//   segmentation_example [mesh.off|.ply|.obj|.stl [out.ply [out.seg [saliency.ply]]]]
// Without arguments it uses a generated body with a head, arms and legs.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Real_timer.h>

#include <CGAL/mesh_saliency.h>
#include <CGAL/saliency_segmentation.h>
#include <CGAL/Mesh_saliency/IO/read_mesh.h>
#include <CGAL/Mesh_saliency/IO/write_file.h>
#include <CGAL/Mesh_saliency/color.h>
#include <CGAL/Mesh_saliency/seg_io.h>
#include <CGAL/Mesh_saliency/shapes.h>

#include <cmath>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using face_descriptor = boost::graph_traits<Mesh>::face_descriptor;
using vertex_descriptor = boost::graph_traits<Mesh>::vertex_descriptor;
namespace ms = CGAL::Mesh_saliency;

int main(int argc, char* argv[])
{
  // Every failure (a file that cannot be read or written, an output path that is the input)
  // ends here with its message.
  try
  {
    const std::string ply = argc > 2 ? argv[2] : "segmentation.ply";
    const std::string seg = argc > 3 ? argv[3] : "segmentation.seg";
    const std::string saliency_ply = argc > 4 ? argv[4] : "segmentation_saliency.ply";
    ms::check_output_paths(argc > 1 ? std::vector<std::string>{argv[1]} : std::vector<std::string>{},
                           {ply, seg, saliency_ply});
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

    // In two steps, as CGAL's SDF segmentation: the vertex saliency, then the segmentation from
    // it (segmentation_via_saliency_values() does both in one call, with the same result).
    auto saliency = mesh.add_property_map<vertex_descriptor, double>("v:saliency", 0.0).first;
    auto segment_ids = mesh.add_property_map<face_descriptor, std::size_t>("f:segment", 0).first;
    CGAL::Real_timer timer;
    timer.start();
    ms::vertex_saliency_values(mesh, saliency);
    const std::size_t count = ms::segmentation_from_saliency_values(mesh, saliency, segment_ids);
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
    mesh.remove_property_map(segment_ids); // the PLYs get positions, faces, colours, saliency

    // Each file is written whole or not at all (write_file_checked() checks the stream).
    auto write_ply = [&mesh](const std::string& file) {
      ms::write_file_checked(file, [&mesh](std::ostream& out) {
        CGAL::IO::set_binary_mode(out);
        return CGAL::IO::write_PLY(out, mesh);
      });
    };
    write_ply(ply);
    ms::write_seg(seg, ids);

    // The saliency: one colour per vertex instead of one per segment.
    mesh.remove_property_map(colors);
    auto vertex_colors = mesh.add_property_map<vertex_descriptor, CGAL::IO::Color>("v:color").first;
    for(vertex_descriptor v : vertices(mesh))
      put(vertex_colors, v, ms::saliency_to_color(get(saliency, v)));
    write_ply(saliency_ply);

    // The areas overflow (or underflow) where coordinates pass about 1e154 (or 1e-162); the
    // segmentation does not, it rescales. Then the share of the faces is given instead.
    const double total = CGAL::Polygon_mesh_processing::area(mesh);
    const bool by_area = std::isfinite(total) && total > 0;
    std::cout << "faces:    " << num_faces(mesh) << "\n"
              << "segments: " << count << "\n";
    for(std::size_t s = 0; s < count; ++s)
      std::cout << "  segment " << s << ": " << faces_in[s] << " faces, "
                << (by_area ? 100.0 * area[s] / total : 100.0 * double(faces_in[s]) / double(num_faces(mesh)))
                << (by_area ? "% of the area\n" : "% of the faces\n");
    std::cout << "time:     " << timer.time() << " s (saliency and segmentation)\n"
              << "written:  " << ply << " (one colour per segment), " << seg << ", "
              << saliency_ply << " (saliency: red = most salient, blue = least)\n";
    return EXIT_SUCCESS;
  }
  catch(const std::exception& e)
  {
    std::cerr << "Error: " << e.what() << "\n";
    return EXIT_FAILURE;
  }
}
