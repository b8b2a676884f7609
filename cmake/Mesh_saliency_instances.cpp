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
// The one instantiation of what Mesh_saliency_instances.h declares, linked into every program
// of this project (cmake/Mesh_saliency_common.cmake).
#include "Mesh_saliency_instances.h"

namespace CGAL {
namespace Mesh_saliency {

template std::vector<std::string>
read_polygon_mesh_checked(const std::string&, Surface_mesh<Epick::Point_3>&, const Mesh_read_options&);
template std::vector<std::string>
read_OFF_checked(const std::string&, const std::string&, Surface_mesh<Epick::Point_3>&, const Mesh_read_options&);

} // namespace Mesh_saliency
} // namespace CGAL
