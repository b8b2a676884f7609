// Copyright (c) 2026 The Mesh_saliency authors.
//
// This file is part of CGAL (www.cgal.org).
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : The Mesh_saliency authors

#ifndef CGAL_MESH_SALIENCY_INTERNAL_PARALLEL_BLOCKS_H
#define CGAL_MESH_SALIENCY_INTERNAL_PARALLEL_BLOCKS_H

#include <CGAL/license/Mesh_saliency.h>

#include <CGAL/tags.h>
#include <CGAL/use.h>

#include <cstddef>
#include <type_traits>

#ifdef CGAL_LINKED_WITH_TBB
#  include <functional>
#  include <tbb/blocked_range.h>
#  include <tbb/enumerable_thread_specific.h>
#  include <tbb/parallel_for.h>
#  include <tbb/partitioner.h>
#endif

namespace CGAL {
namespace Mesh_saliency {
namespace internal {

// Whether a public function's ConcurrencyTag asks for TBB's threads; CGAL::Parallel_tag without
// TBB does not compile (CGAL::Parallel_if_available_tag falls back to one thread).
template <class ConcurrencyTag>
constexpr bool runs_in_parallel()
{
#ifndef CGAL_LINKED_WITH_TBB
  static_assert(!std::is_convertible<ConcurrencyTag, CGAL::Parallel_tag>::value,
                "CGAL::Parallel_tag needs TBB; use CGAL::Parallel_if_available_tag to fall back to sequential");
#endif
  return std::is_convertible<ConcurrencyTag, CGAL::Parallel_tag>::value;
}

// Below this many elements a loop stays sequential: starting the threads would cost more.
constexpr std::size_t minimum_parallel_size = 4096;

#ifdef CGAL_LINKED_WITH_TBB
// TBB's loop over blocks of [0, n), for any body: not a template, so that TBB's machinery is
// compiled once per program rather than once per loop body (each of make_mesh_arrays()'s loops
// for each mesh type; in the test program, 2,376 instances and a quarter of its object code).
// The indirect call is once per block.
inline void parallel_for_blocks(std::size_t n, const std::function<void(std::size_t, std::size_t)>& body)
{
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n),
                    [&](const tbb::blocked_range<std::size_t>& r) { body(r.begin(), r.end()); });
}
#endif

// Calls body(first, last) on blocks covering [0, n): from TBB's threads if `parallel` (and
// TBB is linked and n is large enough), else once on the whole range. The body must only
// write to the elements of its block, so that the result does not depend on the blocks.
template <class Body>
void for_each_block(std::size_t n, bool parallel, const Body& body)
{
#ifdef CGAL_LINKED_WITH_TBB
  if(parallel && n >= minimum_parallel_size)
  {
    parallel_for_blocks(n, body);
    return;
  }
#else
  CGAL_USE(parallel);
#endif
  if(n > 0)
    body(std::size_t(0), n);
}

// As for_each_block(), for a body that needs scratch space too costly to set up per block
// (of the mesh's size): body(workspace, first, last), with one workspace per thread, made by
// make_workspace() on the thread that uses it (so that its memory is first touched there).
// The blocks are TBB's adaptive ones, which balance the load between the threads; a few fixed
// blocks per thread cannot, when the vertices of one block cost more than those of another.
template <class MakeWorkspace, class Body>
void for_each_block_with_workspace(std::size_t n, bool parallel, const MakeWorkspace& make_workspace, const Body& body)
{
#ifdef CGAL_LINKED_WITH_TBB
  if(parallel && n >= minimum_parallel_size)
  {
    tbb::enumerable_thread_specific<decltype(make_workspace())> workspaces(make_workspace);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n), [&](const tbb::blocked_range<std::size_t>& r) {
      body(workspaces.local(), r.begin(), r.end());
    });
    return;
  }
#else
  CGAL_USE(parallel);
#endif
  if(n > 0)
  {
    auto workspace = make_workspace();
    body(workspace, std::size_t(0), n);
  }
}

// Calls body(workspace, i) for every i in [0, count) on TBB's threads, one index at a time
// (for tasks of very unequal costs: give the costliest the smallest indices, so that they start
// first), with one workspace per thread made by make_workspace(); then calls
// finish(workspace) on each workspace made, on the calling thread. Returns false, having done
// nothing, when TBB is not linked: the caller then runs its sequential path.
template <class MakeWorkspace, class Body, class Finish>
bool parallel_for_each_index(std::size_t count, const MakeWorkspace& make_workspace, const Body& body,
                             const Finish& finish)
{
#ifdef CGAL_LINKED_WITH_TBB
  tbb::enumerable_thread_specific<decltype(make_workspace())> workspaces(make_workspace);
  tbb::parallel_for(
      tbb::blocked_range<std::size_t>(0, count, 1),
      [&](const tbb::blocked_range<std::size_t>& r) {
        for(std::size_t i = r.begin(); i < r.end(); ++i)
          body(workspaces.local(), i);
      },
      tbb::simple_partitioner());
  for(auto& workspace : workspaces)
    finish(workspace);
  return true;
#else
  CGAL_USE(count);
  CGAL_USE(make_workspace);
  CGAL_USE(body);
  CGAL_USE(finish);
  return false;
#endif
}

} // namespace internal
} // namespace Mesh_saliency
} // namespace CGAL

#endif // CGAL_MESH_SALIENCY_INTERNAL_PARALLEL_BLOCKS_H
