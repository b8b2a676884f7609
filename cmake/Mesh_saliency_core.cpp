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
// The pipeline's core, compiled once and linked into every program of this project, which all
// define CGAL_MESH_SALIENCY_COMPILED_CORE (cmake/Mesh_saliency_common.cmake; see
// CGAL/Mesh_saliency/internal/compiled_core.h). Users' programs do not need it: without the
// macro, the headers define the core inline. The precompiled header comes first (it holds the
// declarations); the definitions are those of the _impl.h files, included here.
#ifndef CGAL_MESH_SALIENCY_COMPILED_CORE
#  error "compile this file with CGAL_MESH_SALIENCY_COMPILED_CORE defined, as the programs it is linked into"
#endif

#include <CGAL/Mesh_saliency/internal/segmentation_impl.h>
#include <CGAL/Mesh_saliency/internal/vertex_saliency_impl.h>
