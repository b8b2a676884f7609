// Measures how well vertex saliency separates the parts people cut off (limbs, heads,
// handles: every human segment but the largest) from the body (the largest segment), as
// the area under the ROC curve (AUC, 0.5 = chance, 1 = perfect), on a Princeton
// benchmark folder, for several numbers of rings, weights and protrusion signs.
// This is how the defaults of vertex_saliency_values() were chosen (benchmark/README.md).
//   saliency_tuning --data DIR [--ids 1-5,21-25] [--rings 2,3,4,6]
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/IO/OFF.h>

#include <CGAL/mesh_saliency.h>
#include <CGAL/Mesh_saliency/IO/read_mesh.h>
#include <CGAL/Mesh_saliency/seg_io.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <map>
#include <numeric>
#include <sstream>
#include <string>
#include <vector>

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using vertex_descriptor = Mesh::Vertex_index;
namespace ms = CGAL::Mesh_saliency;
namespace msp = CGAL::Mesh_saliency::parameters;
namespace fs = std::filesystem;

std::vector<int> parse_list(const std::string& text)
{
  std::vector<int> out;
  std::stringstream ss(text);
  std::string item;
  while(std::getline(ss, item, ','))
  {
    const auto dash = item.find('-');
    if(dash == std::string::npos)
      out.push_back(std::stoi(item));
    else
      for(int i = std::stoi(item.substr(0, dash)); i <= std::stoi(item.substr(dash + 1)); ++i) out.push_back(i);
  }
  return out;
}

// Soft-label AUC: probability that a random part vertex scores above a random body vertex,
// each vertex weighted by how often people put it in a part (p) or in the body (1 - p).
double soft_auc(const std::vector<double>& score, const std::vector<double>& p, const std::vector<char>& used)
{
  std::vector<std::size_t> order;
  for(std::size_t i = 0; i < score.size(); ++i)
    if(used[i]) order.push_back(i);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return score[a] < score[b]; });
  double body_below = 0, pairs_won = 0, total_part = 0, total_body = 0;
  for(std::size_t i = 0; i < order.size();)
  {
    std::size_t j = i;
    double part_tie = 0, body_tie = 0;
    while(j < order.size() && score[order[j]] == score[order[i]])
    {
      part_tie += p[order[j]];
      body_tie += 1 - p[order[j]];
      ++j;
    }
    pairs_won += part_tie * (body_below + 0.5 * body_tie);
    body_below += body_tie;
    total_part += part_tie;
    total_body += body_tie;
    i = j;
  }
  return (total_part > 0 && total_body > 0) ? pairs_won / (total_part * total_body) : 0.5;
}

int main(int argc, char* argv[])
{
  std::string data;
  std::vector<int> ids, rings = {2, 3, 4, 6};
  for(int i = 1; i + 1 < argc; i += 2)
  {
    const std::string a = argv[i];
    if(a == "--data") data = argv[i + 1];
    else if(a == "--ids") ids = parse_list(argv[i + 1]);
    else if(a == "--rings") rings = parse_list(argv[i + 1]);
  }
  if(data.empty())
  {
    std::cerr << "usage: saliency_tuning --data DIR [--ids 1-5,21-25] [--rings 2,3,4,6]\n";
    return EXIT_FAILURE;
  }
  if(ids.empty())
    for(int id = 1; id <= 400; ++id)
      if(fs::exists(fs::path(data) / "off" / (std::to_string(id) + ".off"))) ids.push_back(id);

  // weights on the simplex, step 0.1
  std::vector<std::array<double, 3>> weights;
  for(int a = 0; a <= 10; ++a)
    for(int b = 0; a + b <= 10; ++b)
      weights.push_back({a / 10.0, b / 10.0, (10 - a - b) / 10.0});

  // auc[setting][weights] summed over models; settings = rings x {convex only, unsigned}
  std::vector<std::vector<double>> auc_sum(rings.size() * 2, std::vector<double>(weights.size(), 0.0));
  std::size_t models = 0;
  for(int id : ids)
  {
    Mesh mesh;
    const fs::path off = fs::path(data) / "off" / (std::to_string(id) + ".off");
    try
    {
      CGAL::Mesh_saliency::read_polygon_mesh_checked(off.string(), mesh);
      if(!CGAL::is_triangle_mesh(mesh))
        throw CGAL::Mesh_saliency::Mesh_read_error(off.string() + ": not a triangle mesh");
    }
    catch(const CGAL::Mesh_saliency::Mesh_read_error& e)
    {
      std::cerr << "model " << id << ": " << e.what() << ", skipped\n";
      continue;
    }
    std::vector<Mesh::Face_index> face_of(mesh.faces().begin(), mesh.faces().end());
    // p[v]: fraction of the human segmentations that put all faces around v in a part other than the largest
    std::vector<double> p(num_vertices(mesh), 0.0), seen(num_vertices(mesh), 0.0);
    fs::path seg_dir = fs::path(data) / "seg" / std::to_string(id);
    if(!fs::exists(seg_dir)) seg_dir = fs::path(data) / "seg" / "Benchmark" / std::to_string(id);
    std::size_t segmentations = 0;
    for(int k = 0; k < 100; ++k)
    {
      const fs::path file = seg_dir / (std::to_string(id) + "_" + std::to_string(k) + ".seg");
      if(!fs::exists(file)) continue;
      std::vector<std::size_t> seg;
      try { seg = ms::read_seg(file.string(), num_faces(mesh)); }
      catch(const std::exception& e) { std::cerr << e.what() << "\n"; continue; }
      std::map<std::size_t, double> area;
      for(std::size_t f = 0; f < seg.size(); ++f) area[seg[f]] += CGAL::Polygon_mesh_processing::face_area(face_of[f], mesh);
      const std::size_t largest = std::max_element(area.begin(), area.end(), [](auto& a, auto& b) { return a.second < b.second; })->first;
      for(auto v : vertices(mesh))
      {
        int in_part = 0, in_body = 0;
        for(auto f : faces_around_target(halfedge(v, mesh), mesh))
          if(f != Mesh::null_face()) (seg[f.idx()] == largest ? in_body : in_part)++;
        if(in_part > 0 && in_body > 0) continue; // on a cut
        seen[v.idx()] += 1;
        p[v.idx()] += in_part > 0 ? 1 : 0;
      }
      ++segmentations;
    }
    if(segmentations == 0) { std::cerr << "model " << id << ": no segmentation, skipped\n"; continue; }
    std::vector<char> used(num_vertices(mesh), 0);
    for(std::size_t v = 0; v < p.size(); ++v)
      if(seen[v] > 0) { p[v] /= seen[v]; used[v] = 1; }

    for(std::size_t r = 0; r < rings.size(); ++r)
      for(int sign = 0; sign < 2; ++sign)
      {
        auto s = get(CGAL::dynamic_vertex_property_t<double>(), mesh);
        auto pd = mesh.add_property_map<vertex_descriptor, double>("v:pd").first;
        auto bs = mesh.add_property_map<vertex_descriptor, double>("v:bs").first;
        auto rs = mesh.add_property_map<vertex_descriptor, double>("v:rs").first;
        ms::vertex_saliency_values(mesh, s, msp::number_of_rings(rings[r], msp::convex_protrusion_only(sign == 0,
                                   msp::vertex_protrusion_map(pd, msp::vertex_boundary_strength_map(bs,
                                   msp::vertex_relative_size_map(rs))))));
        std::vector<double> score(num_vertices(mesh));
        for(std::size_t w = 0; w < weights.size(); ++w)
        {
          for(auto v : vertices(mesh))
            score[v.idx()] = weights[w][0] * pd[v] + weights[w][1] * bs[v] + weights[w][2] * rs[v];
          auc_sum[2 * r + sign][w] += soft_auc(score, p, used);
        }
        mesh.remove_property_map(pd);
        mesh.remove_property_map(bs);
        mesh.remove_property_map(rs);
      }
    ++models;
    std::cerr << "\r" << models << "/" << ids.size() << " models" << std::flush;
  }
  std::cerr << "\n";
  if(models == 0) return EXIT_FAILURE;

  std::cout << "Mean AUC over " << models << " models (part vertices vs body vertices; 0.5 = chance)\n\n"
            << "| k | protrusion | PD alone | BS alone | RS alone | best (alpha, beta, gamma) | best AUC | AUC at (0.5, 0.3, 0.2) |\n"
            << "|---|---|---|---|---|---|---|---|\n";
  auto index_of = [&](double a, double b) {
    for(std::size_t w = 0; w < weights.size(); ++w)
      if(std::abs(weights[w][0] - a) < 1e-9 && std::abs(weights[w][1] - b) < 1e-9) return w;
    return std::size_t(0);
  };
  for(std::size_t r = 0; r < rings.size(); ++r)
    for(int sign = 0; sign < 2; ++sign)
    {
      const auto& a = auc_sum[2 * r + sign];
      const std::size_t best = std::max_element(a.begin(), a.end()) - a.begin();
      std::cout << std::fixed << std::setprecision(3) << "| " << rings[r] << " | " << (sign == 0 ? "convex only" : "unsigned")
                << " | " << a[index_of(1, 0)] / models << " | " << a[index_of(0, 1)] / models << " | "
                << a[index_of(0, 0)] / models << " | (" << std::setprecision(1) << weights[best][0] << ", "
                << weights[best][1] << ", " << weights[best][2] << ") | " << std::setprecision(3) << a[best] / models
                << " | " << a[index_of(0.5, 0.3)] / models << " |\n";
    }
  return EXIT_SUCCESS;
}
