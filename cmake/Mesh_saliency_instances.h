// Copyright (c) 2026 The Mesh_saliency authors.
//
// This file is part of the Mesh_saliency package for CGAL (www.cgal.org).
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : The Mesh_saliency authors
//
// For this project's own programs only (not installed; users' programs do not need it): the
// function templates that most of the programs instantiate alike, declared as explicitly
// instantiated elsewhere (Mesh_saliency_instances.cpp, compiled once), so that the programs do
// not each instantiate and optimise them again. Reading a mesh (CGAL's readers of every format,
// PMP's soup repair and orientation, triangulate_faces) took about 25 s of CPU in each program
// that reads files, half of an example's compile time. It is part of the programs' precompiled
// header (cmake/Mesh_saliency_common.cmake); without it, the programs instantiate as usual.
#ifndef MESH_SALIENCY_INSTANCES_H
#define MESH_SALIENCY_INSTANCES_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Mesh_saliency/IO/read_mesh.h>

#include <string>
#include <vector>

namespace CGAL {
namespace Mesh_saliency {

extern template std::vector<std::string>
read_polygon_mesh_checked(const std::string&, Surface_mesh<Epick::Point_3>&, const Mesh_read_options&);
extern template std::vector<std::string>
read_OFF_checked(const std::string&, const std::string&, Surface_mesh<Epick::Point_3>&, const Mesh_read_options&);

} // namespace Mesh_saliency
} // namespace CGAL

#endif // MESH_SALIENCY_INSTANCES_H
