// Copyright (c) 2026 The Mesh_saliency authors.
//
// This file is part of CGAL (www.cgal.org).
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : The Mesh_saliency authors

#ifndef CGAL_MESH_SALIENCY_INTERNAL_COMPILED_CORE_H
#define CGAL_MESH_SALIENCY_INTERNAL_COMPILED_CORE_H

#include <CGAL/license/Mesh_saliency.h>

// The pipeline's core, the functions on Mesh_arrays that are not templates (the vertex saliency
// and the segmentation), is header-only, as the rest of the package: its entry points are
// inline functions, defined in the _impl.h files that the public headers include.
//
// A program made of several files can compile the core once instead of in every file that
// segments (the package's own programs do: cmake/Mesh_saliency_core.cpp). Every one of its
// files then defines CGAL_MESH_SALIENCY_COMPILED_CORE, and sees the entry points' declarations
// only; one of them includes the _impl.h files, and holds their definitions (not inline). This
// is CGAL's former CGAL_HEADER_ONLY / CGAL_INLINE_FUNCTION pattern.
#ifdef CGAL_MESH_SALIENCY_COMPILED_CORE
#  define CGAL_MESH_SALIENCY_CORE_INLINE
#else
#  define CGAL_MESH_SALIENCY_CORE_INLINE inline
#endif

#endif // CGAL_MESH_SALIENCY_INTERNAL_COMPILED_CORE_H
