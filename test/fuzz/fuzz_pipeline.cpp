// Copyright (c) 2026 The Mesh_saliency authors.
//
// This file is part of the Mesh_saliency package for CGAL (www.cgal.org).
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : The Mesh_saliency authors

// libFuzzer target: OFF, PLY, OBJ or STL bytes -> the checked readers -> vertex saliency -> segmentation ->
// benchmark metrics and .seg round trip, on a Surface_mesh or a Polyhedron_3. Built with
// -fsanitize=fuzzer,address,undefined by build.sh; run by run_fuzzer.sh.
//
// The input is a mesh file read into a Surface_mesh by the shipped programs' reading path
// (read_bytes_checked(), what read_polygon_mesh_checked() does once the bytes are read): PLY
// when it starts with "ply", STL with "solid" or "STLB" (a binary STL's header), OBJ with "v " or
// "#obj", else OFF (any variant: COFF, NOFF, STCOFF, 4OFF, nOFF, binary); it is copied into a
// Polyhedron_3 for half of the inputs; its last byte also
// picks the options (mesh type, repair and triangulation, number of rings, target number of
// segments, removed faces), so that the mutator explores them too.
// A finding is a sanitizer report, a crash, or a broken contract, reported by abort():
// an exception other than std::invalid_argument (or Seg_io_error from the .seg reader), a
// saliency value that is not a finite number in [0, 1], a face without segment or with an id
// out of range, a segment that is not edge-connected, or a metric outside its range.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/boost/graph/helpers.h>

#include <CGAL/Mesh_saliency/IO/read_mesh.h>

#include <CGAL/Mesh_saliency/evaluation.h>
#include <CGAL/Mesh_saliency/seg_io.h>
#include <CGAL/mesh_saliency.h>
#include <CGAL/saliency_segmentation.h>

#include <boost/property_map/property_map.hpp>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

typedef CGAL::Epick Kernel;
typedef CGAL::Surface_mesh<Kernel::Point_3> Surface_mesh;
typedef CGAL::Polyhedron_3<Kernel> Polyhedron;
namespace ms = CGAL::Mesh_saliency;
namespace msp = CGAL::Mesh_saliency::parameters;

[[noreturn]] void broken(const std::string& what)
{
  std::fprintf(stderr, "contract broken: %s\n", what.c_str());
  std::abort();
}

void require(bool ok, const std::string& what)
{
  if(!ok)
    broken(what);
}

template <class Mesh>
std::size_t face_components(const Mesh& m, const std::function<bool(typename boost::graph_traits<Mesh>::face_descriptor)>& member)
{
  using face_descriptor = typename boost::graph_traits<Mesh>::face_descriptor;
  std::set<face_descriptor> seen;
  std::size_t count = 0;
  for(face_descriptor f : faces(m))
  {
    if(!member(f) || !seen.insert(f).second)
      continue;
    ++count;
    std::vector<face_descriptor> stack{f};
    while(!stack.empty())
    {
      const face_descriptor g = stack.back();
      stack.pop_back();
      for(auto h : halfedges_around_face(halfedge(g, m), m))
      {
        const face_descriptor o = face(opposite(h, m), m);
        if(o != boost::graph_traits<Mesh>::null_face() && member(o) && seen.insert(o).second)
          stack.push_back(o);
      }
    }
  }
  return count;
}

bool in_unit(double x) { return std::isfinite(x) && x >= 0 && x <= 1; }

template <class Mesh>
void run(const Mesh& m, std::uint8_t knob, const std::string& bytes)
{
  using vertex_descriptor = typename boost::graph_traits<Mesh>::vertex_descriptor;
  using face_descriptor = typename boost::graph_traits<Mesh>::face_descriptor;
  const int rings = 1 + (knob & 3);
  const long long target = (knob & 8) ? 1 + (knob >> 4) % 6 : 0;
  const auto np = msp::number_of_rings(rings, msp::number_of_segments(target));

  std::map<vertex_descriptor, double> saliency;
  bool have_saliency = false;
  try
  {
    const auto range = ms::vertex_saliency_values(m, boost::make_assoc_property_map(saliency), np);
    for(vertex_descriptor v : vertices(m))
      require(saliency.count(v) && in_unit(saliency[v]), "saliency not a finite number in [0, 1]");
    require(range.first <= range.second && in_unit(range.first) && in_unit(range.second), "saliency range");
    have_saliency = true;
  }
  catch(const std::invalid_argument& e)
  {
    require(std::string(e.what()).find("vertex_saliency_values: ") != std::string::npos, "message without the function name");
    require(saliency.empty(), "saliency written before an exception");
  }

  std::map<face_descriptor, std::size_t> ids;
  std::size_t count = 0;
  try
  {
    count = ms::segmentation_via_saliency_values(m, boost::make_assoc_property_map(ids), np);
    require(have_saliency, "segmentation succeeds where the saliency failed");
    std::set<std::size_t> used;
    for(face_descriptor f : faces(m))
    {
      require(ids.count(f) && ids[f] < count, "face without segment or id out of range");
      used.insert(ids[f]);
    }
    require(used.size() == count, "segment ids not contiguous");
    require(count >= face_components<Mesh>(m, [](face_descriptor) { return true; }), "a segment spans components");
    for(std::size_t s = 0; s < count && s < 64; ++s)
      require(face_components<Mesh>(m, [&](face_descriptor f) { return ids[f] == s; }) == 1, "segment not connected");
  }
  catch(const std::invalid_argument&)
  {
    require(!have_saliency, "segmentation refuses a mesh the saliency accepts");
    require(ids.empty(), "ids written before an exception");
    return;
  }

  // The segmentation against a reference made of the input bytes.
  std::vector<std::size_t> mine, reference;
  std::size_t k = 0;
  for(face_descriptor f : faces(m))
  {
    mine.push_back(ids[f]);
    reference.push_back(static_cast<unsigned char>(bytes[k++ % bytes.size()]) % 5);
  }
  try
  {
    std::map<face_descriptor, std::size_t> ref;
    k = 0;
    for(face_descriptor f : faces(m))
      ref[f] = reference[k++];
    const ms::Segmentation_comparison c =
        ms::compare_segmentations(m, boost::make_assoc_property_map(ids), boost::make_assoc_property_map(ref));
    require(!c.cut_discrepancy || (std::isfinite(*c.cut_discrepancy) && *c.cut_discrepancy >= 0), "cut discrepancy");
    for(double x : {c.hamming.rm, c.hamming.rf, c.hamming.hd, c.rand.error, c.rand.ri, c.consistency.gce,
                    c.consistency.lce, c.consistency.gce_faces, c.consistency.lce_faces})
      require(in_unit(x), "metric outside [0, 1]");
    require(c.consistency.lce <= c.consistency.gce + 1e-12, "LCE above GCE");
  }
  catch(const std::invalid_argument&)
  {
    // no face, zero or infinite area: documented
  }

  // .seg round trip, and the input bytes read as a .seg file
  std::stringstream seg;
  ms::write_seg(seg, mine, "fuzz.seg");
  require(ms::read_seg(seg, "fuzz.seg", mine.size()) == mine, ".seg round trip");
  try
  {
    std::istringstream in(bytes);
    ms::read_seg(in, "input.seg", mine.size());
  }
  catch(const ms::Seg_io_error& e)
  {
    require(std::string(e.what()).find("input.seg:") == 0, "Seg_io_error without the file name");
  }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  if(size == 0 || size > 16384)
    return 0;
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  const std::uint8_t knob = data[size - 1];
  // The programs' own reading path: the strict OFF check, then CGAL's reader, then the
  // optional repair and triangulation. Any exception but the refusal is a finding.
  ms::Mesh_read_options options;
  options.repair = (knob & 0x10) != 0;
  options.triangulate = (knob & 0x20) != 0;
  // The format, as the programs take it from the extension, from the first bytes here, so that
  // a mutation can move an input from one reader to another.
  const std::string extension = bytes.rfind("ply", 0) == 0                                    ? ".ply"
                                : bytes.rfind("solid", 0) == 0 || bytes.rfind("STLB", 0) == 0 ? ".stl"
                                : bytes.rfind("v ", 0) == 0 || bytes.rfind("#obj", 0) == 0    ? ".obj"
                                                                                              : ".off";
  const std::string name = "fuzz" + extension;
  Surface_mesh sm;
  try
  {
    // the knob byte is not the file's, but OFF inputs have always kept it (the corpus relies on it)
    ms::internal::read_bytes_checked(extension == ".off" ? bytes : bytes.substr(0, bytes.size() - 1), extension, name,
                                     sm, options);
  }
  catch(const ms::Mesh_read_error& e)
  {
    require(std::string(e.what()).rfind(name + ": ", 0) == 0, "refusal without the file name");
    require(sm.is_empty(), "mesh not empty after a refusal");
    return 0;
  }
  require(!options.triangulate || CGAL::is_triangle_mesh(sm), "faces left untriangulated");
  if(knob & 4)
  {
    Polyhedron p;
    CGAL::copy_face_graph(sm, p);
    run(p, knob, bytes);
  }
  else
  {
    if((knob & 0xC0) == 0xC0) // removed faces, no collect_garbage(): a clear error expected
    {
      std::vector<Surface_mesh::Face_index> doomed;
      std::size_t k = 0;
      for(auto f : faces(sm))
        if(k++ % 5 == 0)
          doomed.push_back(f);
      for(auto f : doomed)
        CGAL::Euler::remove_face(halfedge(f, sm), sm);
    }
    run(sm, knob, bytes);
  }
  return 0;
}
