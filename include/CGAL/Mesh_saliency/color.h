// Copyright (c) 2026 The Mesh_saliency authors.
//
// This file is part of CGAL (www.cgal.org).
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : The Mesh_saliency authors

#ifndef CGAL_MESH_SALIENCY_COLOR_H
#define CGAL_MESH_SALIENCY_COLOR_H

#include <CGAL/license/Mesh_saliency.h>

#include <CGAL/IO/Color.h>

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace CGAL {
namespace Mesh_saliency {

/*!
  \ingroup PkgMeshSaliencyRef

  maps a saliency value to a colour with the quadratic Bézier ramp of the paper (Eq. 16),
  \f$(1-t)^2 R + 2t(1-t) G + t^2 B\f$, taken with \f$t = 1 - s\f$ so that, as in the paper's
  figures, the most salient vertices (\f$s = 1\f$) are **red**, middle values green and the
  least salient (\f$s = 0\f$) blue. Values outside [0, 1] are clamped; NaN maps to black.

  \param s a saliency value, as written by `vertex_saliency_values()`
  \returns the colour of `s`, opaque
*/
inline CGAL::IO::Color saliency_to_color(double s)
{
  if(std::isnan(s))
    return CGAL::IO::Color(0, 0, 0);
  const double t = 1.0 - std::clamp(s, 0.0, 1.0);
  auto channel = [](double x) { return static_cast<unsigned char>(std::lround(255.0 * x)); };
  return CGAL::IO::Color(channel((1 - t) * (1 - t)), channel(2 * t * (1 - t)), channel(t * t));
}

/*!
  \ingroup PkgMeshSaliencyRef

  a colour for segment `id`: distinct, saturated hues for neighbouring ids
  (golden-angle steps around the hue circle), the same colour for the same id in every run.

  \param id a segment id, as written by `segmentation_via_saliency_values()`
  \returns the colour of segment `id`, opaque
*/
inline CGAL::IO::Color segment_color(std::size_t id)
{
  const double hue = std::fmod(double(id) * 137.50776405003785, 360.0) / 60.0;
  const double saturation = (id % 2 == 0) ? 0.75 : 0.55, value = (id % 3 == 1) ? 0.8 : 0.95;
  const double c = value * saturation, x = c * (1 - std::fabs(std::fmod(hue, 2.0) - 1)), m = value - c;
  double r = 0, g = 0, b = 0;
  switch(int(hue))
  {
    case 0: r = c; g = x; break;
    case 1: r = x; g = c; break;
    case 2: g = c; b = x; break;
    case 3: g = x; b = c; break;
    case 4: r = x; b = c; break;
    default: r = c; b = x; break;
  }
  auto channel = [m](double y) { return static_cast<unsigned char>(std::lround(255.0 * (y + m))); };
  return CGAL::IO::Color(channel(r), channel(g), channel(b));
}

} // namespace Mesh_saliency
} // namespace CGAL

#endif // CGAL_MESH_SALIENCY_COLOR_H
