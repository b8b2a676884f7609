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
// What the reproducers of the PLY, OBJ, STL and GOCAD readers share: the types, the bytes of a
// file written to a temporary file for the readers that take a file name, a polygon soup
// printed with its out-of-range indices, and each reading run in a child process (fork()) with
// a time limit (alarm()), so that one program shows a reader's result, its crash (the
// sanitizer's report) or its hang in turn, and still ends.
//
// Exit status of the programs: 1 when the defect showed (a reader returned true with indices
// out of range, crashed, hung past its time limit, allocated what the file announced, ...),
// 0 when none of their cases showed it (the reader behaves: the defect is fixed).
#ifndef CGAL_READER_REPORTS_READER_REPRODUCER_H
#define CGAL_READER_REPORTS_READER_REPRODUCER_H

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/version_macros.h>

#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

// Under ASan, a failed libstdc++ assertion (-D_GLIBCXX_ASSERTIONS: abort()) prints its stack
// too, so that the reports name the reader's line.
#if defined(__SANITIZE_ADDRESS__)
extern "C" const char* __asan_default_options() { return "handle_abort=1"; }
#endif

typedef CGAL::Simple_cartesian<double> Kernel;
typedef Kernel::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Mesh;
typedef std::vector<Point> Points;
typedef std::vector<std::vector<std::size_t>> Polygons;

// The bytes of a file, printed as text (binary bytes as \xNN).
inline void print_bytes(const std::string& bytes)
{
  for(unsigned char c : bytes)
  {
    if(c == '\n' || (c >= 0x20 && c < 0x7f))
      std::putchar(c);
    else
      std::printf("\\x%02x", c);
  }
  if(!bytes.empty() && bytes.back() != '\n')
    std::putchar('\n');
}

// A temporary file holding the bytes, removed with the object, for the readers that take a
// file name (CGAL::IO::read_polygon_mesh() chooses the reader from the extension).
class Temp_file
{
  std::string m_name;

public:
  Temp_file(const std::string& bytes, const std::string& extension)
  {
    const char* dir = std::getenv("TMPDIR");
    std::string pattern = std::string(dir != nullptr && *dir != '\0' ? dir : "/tmp") + "/cgal_reader_XXXXXX" + extension;
    std::vector<char> name(pattern.begin(), pattern.end());
    name.push_back('\0');
    const int fd = mkstemps(name.data(), int(extension.size()));
    if(fd < 0)
    {
      std::perror("mkstemps");
      std::exit(2);
    }
    close(fd);
    m_name = name.data();
    std::ofstream out(m_name, std::ios::binary);
    out.write(bytes.data(), std::streamsize(bytes.size()));
  }
  Temp_file(const Temp_file&) = delete;
  Temp_file& operator=(const Temp_file&) = delete;
  ~Temp_file() { std::remove(m_name.c_str()); }
  const std::string& name() const { return m_name; }
};

// Prints what a soup reader returned; returns the number of indices that are not those of a
// point of the soup.
inline std::size_t print_soup(const char* reader, bool ok, const Points& points, const Polygons& polygons)
{
  std::printf("%s returned %s (%zu points, %zu polygons)\n", reader, ok ? "true" : "false", points.size(),
              polygons.size());
  std::size_t out_of_range = 0;
  for(const std::vector<std::size_t>& polygon : polygons)
  {
    std::printf("  polygon:");
    bool bad = false;
    for(std::size_t index : polygon)
    {
      std::printf(" %zu", index);
      if(index >= points.size())
      {
        bad = true;
        ++out_of_range;
      }
    }
    std::printf(bad ? "   <- index out of range (%zu points)\n" : "\n", points.size());
  }
  return out_of_range;
}

// How a reading run in a child process ended.
enum class Outcome { clean, defect, threw, crashed, timed_out };

// Runs `reading` in a child process that SIGALRM kills after `seconds`, and says how it ended:
// `reading` returns 0 when the reader behaved, 1 when it showed the defect (`defect`); an
// exception out of it is `threw`, a sanitizer's report (the sanitizers' exit code 1, the
// report on stderr) or a signal is `crashed`, the alarm is `timed_out`. The child leaves with
// _exit(), without LeakSanitizer's check at exit.
inline Outcome run_in_child(const char* what, const std::function<int()>& reading, unsigned seconds = 60)
{
  std::printf("--- %s\n", what);
  std::fflush(stdout);
  std::fflush(stderr);
  const pid_t pid = fork();
  if(pid < 0)
  {
    std::perror("fork");
    std::exit(2);
  }
  if(pid == 0)
  {
    std::signal(SIGALRM, SIG_DFL);
    alarm(seconds);
    int code = 0;
    try
    {
      code = reading() == 0 ? 0 : 3;
    }
    catch(const std::exception& e)
    {
      std::printf("the reader threw %s\n", e.what());
      code = 4;
    }
    std::fflush(stdout);
    std::fflush(stderr);
    _exit(code);
  }
  int status = 0;
  while(waitpid(pid, &status, 0) < 0)
  {
  }
  Outcome outcome = Outcome::crashed;
  if(WIFSIGNALED(status) && WTERMSIG(status) == SIGALRM)
  {
    outcome = Outcome::timed_out;
    std::printf("--> did not return within %u s (killed by SIGALRM)\n", seconds);
  }
  else if(WIFSIGNALED(status))
    std::printf("--> killed by signal %d (%s)\n", WTERMSIG(status), strsignal(WTERMSIG(status)));
  else if(WEXITSTATUS(status) == 0)
  {
    outcome = Outcome::clean;
    std::printf("--> returned, no defect shown\n");
  }
  else if(WEXITSTATUS(status) == 3)
  {
    outcome = Outcome::defect;
    std::printf("--> returned, defect shown\n");
  }
  else if(WEXITSTATUS(status) == 4)
  {
    outcome = Outcome::threw;
    std::printf("--> threw out of the reader\n");
  }
  else
    std::printf("--> exited with status %d: crashed (a sanitizer's report is on stderr)\n", WEXITSTATUS(status));
  std::fflush(stdout);
  return outcome;
}

inline void print_version() { std::printf("CGAL %s\n", CGAL_VERSION_STR); }

#endif
