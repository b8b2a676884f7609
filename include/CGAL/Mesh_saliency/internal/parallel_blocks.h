// Copyright (c) 2026 The Mesh_saliency authors.
// This file is part of the Mesh_saliency package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): The Mesh_saliency authors

#ifndef CGAL_MESH_SALIENCY_INTERNAL_PARALLEL_BLOCKS_H
#define CGAL_MESH_SALIENCY_INTERNAL_PARALLEL_BLOCKS_H

#include <CGAL/use.h>

#include <algorithm>
#include <cstddef>

#ifdef CGAL_LINKED_WITH_TBB
#  include <tbb/blocked_range.h>
#  include <tbb/parallel_for.h>
#  include <tbb/task_arena.h>
#endif

namespace CGAL {
namespace Mesh_saliency {
namespace internal {

// Below this many elements a loop stays sequential: starting the threads would cost more.
constexpr std::size_t minimum_parallel_size = 4096;

// Calls body(first, last) on blocks covering [0, n): from TBB's threads if `parallel` (and
// TBB is linked and n is large enough), else once on the whole range. The body must only
// write to the elements of its block, so that the result does not depend on the blocks.
// `blocks_per_thread` > 0 asks for that many equal blocks per thread instead of TBB's own
// partition, for a body with a costly set-up per call (scratch space of the mesh's size).
template <class Body>
void for_each_block(std::size_t n, bool parallel, const Body& body, std::size_t blocks_per_thread = 0)
{
#ifdef CGAL_LINKED_WITH_TBB
  if(parallel && n >= minimum_parallel_size)
  {
    if(blocks_per_thread == 0)
    {
      tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n),
                        [&](const tbb::blocked_range<std::size_t>& r) { body(r.begin(), r.end()); });
      return;
    }
    const std::size_t blocks =
        blocks_per_thread * std::size_t((std::max)(1, tbb::this_task_arena::max_concurrency()));
    const std::size_t block_size = (n + blocks - 1) / blocks;
    tbb::parallel_for(std::size_t(0), blocks, [&](std::size_t b) {
      const std::size_t first = b * block_size, last = (std::min)(n, first + block_size);
      if(first < last)
        body(first, last);
    });
    return;
  }
#else
  CGAL_USE(parallel);
  CGAL_USE(blocks_per_thread);
#endif
  if(n > 0)
    body(std::size_t(0), n);
}

} // namespace internal
} // namespace Mesh_saliency
} // namespace CGAL

#endif // CGAL_MESH_SALIENCY_INTERNAL_PARALLEL_BLOCKS_H
