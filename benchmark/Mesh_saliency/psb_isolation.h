// Copyright (c) 2026 The Mesh_saliency authors.
//
// This file is part of CGAL (www.cgal.org).
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : The Mesh_saliency authors

#ifndef CGAL_MESH_SALIENCY_BENCHMARK_PSB_ISOLATION_H
#define CGAL_MESH_SALIENCY_BENCHMARK_PSB_ISOLATION_H

// One computation in a child process of its own (POSIX fork, no exec: the child has the
// parent's data), with a time limit and optionally an address-space limit, so that a crash,
// a hang or an exhausted memory ends the child and not the whole run. The child's result
// comes back through a pipe as bytes; Record_writer/Record_reader give it a simple,
// exact form (length-prefixed strings, doubles in hexadecimal).

#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <iostream>
#include <stdexcept>
#include <string>

namespace psb {

struct Child_outcome
{
  enum Status
  {
    finished,
    crashed,
    timeout
  } status = finished;
  std::string output;  // what the child wrote, complete when finished
  std::string message; // the signal, exit status or limit, when not finished
};

// Runs work() in a child; its return value is the outcome's output. timeout_seconds = 0 and
// memory_mb = 0 mean no limit. The child leaves with _exit(): no destructor or atexit handler
// of the parent's state runs twice.
inline Child_outcome run_in_child(double timeout_seconds, std::size_t memory_mb, const std::function<std::string()>& work)
{
  int fds[2];
  if(::pipe(fds) != 0)
    throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
  const pid_t pid = ::fork();
  if(pid < 0)
  {
    ::close(fds[0]);
    ::close(fds[1]);
    throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
  }
  if(pid == 0)
  {
    // Only this child's write end stays open: a pipe end of another job, inherited because
    // that job's thread forked at the same time, would keep that job from seeing its end of file.
    int out = fds[1];
    if(out != 3)
    {
      ::dup2(out, 3);
      out = 3;
    }
    if(::close_range(4, ~0u, 0) != 0)
      for(int fd = 4; fd < 4096; ++fd)
        ::close(fd);
    if(memory_mb > 0)
    {
      const rlim_t bytes = rlim_t(memory_mb) << 20;
      const rlimit limit{bytes, bytes};
      ::setrlimit(RLIMIT_AS, &limit);
    }
    int status = 0;
    try
    {
      const std::string result = work();
      for(std::size_t done = 0; done < result.size();)
      {
        const ssize_t n = ::write(out, result.data() + done, result.size() - done);
        if(n <= 0 && errno != EINTR)
        {
          status = 3;
          break;
        }
        done += n > 0 ? std::size_t(n) : 0;
      }
    }
    catch(const std::exception& e)
    {
      std::cerr << "psb_benchmark child: " << e.what() << "\n";
      status = 4;
    }
    catch(...)
    {
      status = 4;
    }
    std::cout.flush();
    std::cerr.flush();
    ::_exit(status);
  }
  ::close(fds[1]);
  Child_outcome outcome;
  using clock = std::chrono::steady_clock;
  const auto deadline = clock::now() + std::chrono::duration<double>(timeout_seconds);
  char buffer[65536];
  bool timed_out = false;
  for(;;)
  {
    int wait_ms = -1;
    if(timeout_seconds > 0)
    {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - clock::now()).count();
      if(left <= 0)
      {
        timed_out = true;
        break;
      }
      wait_ms = int(std::min<long long>(left, 1 << 30));
    }
    pollfd p{fds[0], POLLIN, 0};
    const int ready = ::poll(&p, 1, wait_ms);
    if(ready < 0 && errno == EINTR)
      continue;
    if(ready == 0)
      continue; // the deadline is checked above
    const ssize_t n = ::read(fds[0], buffer, sizeof buffer);
    if(n < 0 && errno == EINTR)
      continue;
    if(n <= 0)
      break; // end of file: the child exited or closed the pipe
    outcome.output.append(buffer, std::size_t(n));
  }
  if(timed_out)
    ::kill(pid, SIGKILL);
  ::close(fds[0]);
  int status = 0;
  while(::waitpid(pid, &status, 0) < 0 && errno == EINTR)
  {
  }
  if(timed_out)
  {
    outcome.status = Child_outcome::timeout;
    outcome.message = "time limit of " + std::to_string(int(timeout_seconds)) + " s exceeded, killed (--timeout)";
  }
  else if(WIFSIGNALED(status))
  {
    outcome.status = Child_outcome::crashed;
    const int s = WTERMSIG(status);
    outcome.message = "killed by signal " + std::to_string(s) + " (" + ::strsignal(s) + ")" +
                      (memory_mb > 0 ? ", memory limit " + std::to_string(memory_mb) + " MB (--memory)" : "");
  }
  else if(!WIFEXITED(status) || WEXITSTATUS(status) != 0)
  {
    outcome.status = Child_outcome::crashed;
    outcome.message = "exited with status " + std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1);
  }
  return outcome;
}

class Record_writer
{
public:
  Record_writer& text(const std::string& s)
  {
    out_ += std::to_string(s.size()) + ":" + s;
    return *this;
  }
  Record_writer& number(double d)
  {
    char b[64];
    std::snprintf(b, sizeof b, "%a", d);
    return text(b);
  }
  Record_writer& count(std::size_t n) { return text(std::to_string(n)); }
  const std::string& str() const { return out_; }

private:
  std::string out_;
};

class Record_reader
{
public:
  explicit Record_reader(const std::string& in) : in_(in) {}
  std::string text()
  {
    const std::size_t colon = in_.find(':', at_);
    if(colon == std::string::npos)
      throw std::runtime_error("incomplete result from the child process");
    const std::size_t n = std::strtoull(in_.c_str() + at_, nullptr, 10);
    if(colon + 1 + n > in_.size())
      throw std::runtime_error("incomplete result from the child process");
    at_ = colon + 1 + n;
    return in_.substr(colon + 1, n);
  }
  double number() { return std::strtod(text().c_str(), nullptr); }
  std::size_t count() { return std::strtoull(text().c_str(), nullptr, 10); }

private:
  const std::string& in_;
  std::size_t at_ = 0;
};

} // namespace psb

#endif // CGAL_MESH_SALIENCY_BENCHMARK_PSB_ISOLATION_H
