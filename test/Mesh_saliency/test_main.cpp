// Copyright (c) 2026 The Mesh_saliency authors.
//
// This file is part of CGAL (www.cgal.org).
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : The Mesh_saliency authors

// The entry point of test_mesh_saliency, the one program of the package's test suites: each
// test_*.cpp file holds one Boost.Test suite named after it, which CTest runs on its own
// (test_mesh_saliency --run_test=test_rings); without arguments, every suite runs.
#define BOOST_TEST_MODULE Mesh_saliency
// The repository's build links Boost.Test's compiled library (BOOST_TEST_DYN_LINK); CGAL's
// testsuite (test/Mesh_saliency/CMakeLists.txt of the CGAL branch, .ci/upstream_layout.sh)
// needs no compiled library: the framework is then compiled into this file, from Boost.Test's
// header-only form (the other files of the program include <boost/test/unit_test.hpp>).
#ifdef BOOST_TEST_DYN_LINK
#  include <boost/test/unit_test.hpp>
#else
#  include <boost/test/included/unit_test.hpp>
#endif
