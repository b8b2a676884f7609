// Copyright (c) 2026 The Mesh_saliency authors.
// This file is part of the Mesh_saliency package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): The Mesh_saliency authors

// The entry point of test_mesh_saliency, the one program of the package's test suites: each
// test_*.cpp file holds one Boost.Test suite named after it, which CTest runs on its own
// (test_mesh_saliency --run_test=test_rings); without arguments, every suite runs.
#define BOOST_TEST_MODULE Mesh_saliency
#include <boost/test/unit_test.hpp>
