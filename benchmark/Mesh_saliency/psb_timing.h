// Copyright (c) 2026 The Mesh_saliency authors.
//
// This file is part of CGAL (www.cgal.org).
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : The Mesh_saliency authors

#ifndef CGAL_MESH_SALIENCY_BENCHMARK_PSB_TIMING_H
#define CGAL_MESH_SALIENCY_BENCHMARK_PSB_TIMING_H

#include <chrono>
#include <ctime>
#include <string>
#include <utility>
#include <vector>

namespace psb {

// Which CPU clock to read. With several jobs in parallel the process clock
// would charge each model with its neighbours' work, so jobs > 1 reads the
// calling thread's clock; with one job the process clock also counts the
// worker threads a method may start (TBB).
enum class Cpu_clock { process, thread };

inline Cpu_clock& cpu_clock()
{
  static Cpu_clock clock = Cpu_clock::process;
  return clock;
}

inline double cpu_seconds()
{
  timespec t;
  clock_gettime(cpu_clock() == Cpu_clock::thread ? CLOCK_THREAD_CPUTIME_ID : CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

inline double wall_seconds()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

struct Phase
{
  std::string name;
  double wall = 0, cpu = 0;
};

// Wall and CPU seconds of the named phases of one computation, in call order.
class Phase_timings
{
public:
  template <class F>
  decltype(auto) measure(const std::string& name, F&& f)
  {
    Stopwatch s(*this, name);
    return std::forward<F>(f)();
  }

  void add(const std::string& name, double wall, double cpu)
  {
    for(Phase& p : phases_)
      if(p.name == name)
      {
        p.wall += wall;
        p.cpu += cpu;
        return;
      }
    phases_.push_back(Phase{name, wall, cpu});
  }

  const std::vector<Phase>& phases() const { return phases_; }

private:
  // Records on destruction, so that a phase that throws is still timed.
  struct Stopwatch
  {
    Phase_timings& owner;
    std::string name;
    double wall0 = wall_seconds(), cpu0 = cpu_seconds();
    Stopwatch(Phase_timings& o, const std::string& n) : owner(o), name(n) {}
    ~Stopwatch() { owner.add(name, wall_seconds() - wall0, cpu_seconds() - cpu0); }
  };

  std::vector<Phase> phases_;
};

} // namespace psb

#endif // CGAL_MESH_SALIENCY_BENCHMARK_PSB_TIMING_H
