// Computes the merge hierarchy of the saliency segmentation once, then reads several numbers
// of segments from it without recomputing, and writes one of them as a PLY with a colour per
// segment.
//   segmentation_hierarchy_example [number_of_segments [out.ply]]
// It uses a generated body with a head, arms and legs.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh/IO/PLY.h>

#include <CGAL/saliency_segmentation.h>
#include <CGAL/Mesh_saliency/IO/write_file.h>
#include <CGAL/Mesh_saliency/color.h>
#include <CGAL/Mesh_saliency/shapes.h>

#include <cstdlib>
#include <iostream>
#include <string>

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using face_descriptor = boost::graph_traits<Mesh>::face_descriptor;
namespace ms = CGAL::Mesh_saliency;

int main(int argc, char* argv[])
{
  // The number of segments: a whole number from 1 (more than the finest level gives the finest).
  char* end = nullptr;
  const unsigned long long requested = argc > 1 ? std::strtoull(argv[1], &end, 10) : 0;
  if(argc > 1 && (end == argv[1] || *end != '\0' || requested == 0 || argv[1][0] == '-'))
  {
    std::cerr << "Error: '" << argv[1] << "' is not a number of segments (a whole number from 1)\n";
    return EXIT_FAILURE;
  }
  const std::string ply = argc > 2 ? argv[2] : "hierarchy_level.ply";

  Mesh mesh;
  ms::copy_to_mesh(ms::make_default_shape(), mesh);

  const ms::Segmentation_hierarchy hierarchy = ms::segmentation_hierarchy_via_saliency_values(mesh);
  std::cout << "segments: " << hierarchy.coarsest_number_of_segments() << " to "
            << hierarchy.finest_number_of_segments() << ", automatic "
            << hierarchy.automatic_number_of_segments() << "\n";

  auto segment_ids = mesh.add_property_map<face_descriptor, std::size_t>("f:segment", 0).first;
  for(std::size_t count = hierarchy.finest_number_of_segments(); count >= hierarchy.coarsest_number_of_segments(); --count)
  {
    hierarchy.segments(mesh, segment_ids, count); // O(faces), nothing recomputed
    std::size_t largest = 0;
    std::vector<std::size_t> size(count, 0);
    for(face_descriptor f : faces(mesh))
      largest = (std::max)(largest, ++size[segment_ids[f]]);
    std::cout << "  " << count << " segments, the largest has " << largest << " of " << num_faces(mesh) << " faces\n";
    if(count == 1)
      break;
  }

  const std::size_t wanted = argc > 1 ? std::size_t(requested) : hierarchy.automatic_number_of_segments();
  const std::size_t written = hierarchy.segments(mesh, segment_ids, wanted);
  auto colors = mesh.add_property_map<face_descriptor, CGAL::IO::Color>("f:color").first;
  for(face_descriptor f : faces(mesh))
    colors[f] = ms::segment_color(segment_ids[f]);
  mesh.remove_property_map(segment_ids); // the PLY gets positions, faces and colours only
  try
  {
    ms::write_file_checked(ply, [&mesh](std::ostream& out) { // written whole or not at all
      CGAL::IO::set_binary_mode(out);
      return CGAL::IO::write_PLY(out, mesh);
    });
  }
  catch(const ms::File_write_error& e)
  {
    std::cerr << "Error: " << e.what() << "\n";
    return EXIT_FAILURE;
  }
  std::cout << "written:  " << ply << " with " << written << " segments\n";
  return EXIT_SUCCESS;
}
