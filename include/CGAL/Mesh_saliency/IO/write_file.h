// Copyright (c) 2026 The Mesh_saliency authors.
//
// This file is part of CGAL (www.cgal.org).
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : The Mesh_saliency authors

#ifndef CGAL_MESH_SALIENCY_IO_WRITE_FILE_H
#define CGAL_MESH_SALIENCY_IO_WRITE_FILE_H

#include <CGAL/license/Mesh_saliency.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <ostream>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

namespace CGAL {
namespace Mesh_saliency {

/*!
  \ingroup PkgMeshSaliencyRef

  An output file that `write_file_checked()` or `check_output_paths()` refuses or cannot write.
  `what()` is of the form `FILE: problem`.
*/
class File_write_error : public std::runtime_error
{
public:
  /// \cond SKIP_IN_MANUAL
  using std::runtime_error::runtime_error;
  /// \endcond
};

namespace internal {

// The file that writing `path` replaces: `path`, or the target of the symbolic link `path`; the
// reason to refuse it when it is not a regular file or its folder does not exist.
inline std::filesystem::path output_target(const std::string& path)
{
  namespace fs = std::filesystem;
  std::error_code error;
  fs::path target = path;
  if(fs::is_symlink(fs::symlink_status(target, error)))
  {
    target = fs::canonical(target, error);
    if(error)
      throw File_write_error(path + ": a symbolic link to nothing, refused");
  }
  const fs::file_status status = fs::status(target, error);
  if(fs::exists(status) && !fs::is_regular_file(status))
    throw File_write_error(path + ": not a regular file (a directory, a device, a FIFO or a socket), refused");
  const fs::path folder = target.has_parent_path() ? target.parent_path() : fs::path(".");
  if(!fs::is_directory(folder, error))
    throw File_write_error(path + ": no folder " + folder.string());
  return target;
}

} // namespace internal

/*!
  \ingroup PkgMeshSaliencyRef

  checks that no output path names an input file or the same file as another output path
  (through `.`, `..`, symbolic links or hard links), and that `write_file_checked()` would not
  refuse an output (not a regular file, a missing folder), so that a program given such paths
  stops before it computes or writes anything.

  \throws File_write_error naming the path and the problem
*/
inline void check_output_paths(const std::vector<std::string>& inputs, const std::vector<std::string>& outputs)
{
  namespace fs = std::filesystem;
  auto same = [](const std::string& a, const std::string& b) {
    std::error_code e1, e2, e3;
    // absolute first: a relative path with no existing part would stay relative
    if(fs::weakly_canonical(fs::absolute(a, e1), e1) == fs::weakly_canonical(fs::absolute(b, e2), e2) && !e1 && !e2)
      return true;
    return fs::equivalent(a, b, e3) && !e3;
  };
  for(std::size_t i = 0; i < outputs.size(); ++i)
  {
    internal::output_target(outputs[i]);
    for(const std::string& input : inputs)
      if(same(outputs[i], input))
        throw File_write_error(outputs[i] + ": is the input file " + input + ", refused (it would be overwritten)");
    for(std::size_t j = 0; j < i; ++j)
      if(same(outputs[i], outputs[j]))
        throw File_write_error(outputs[i] + ": is also the output " + outputs[j] + ", refused");
  }
}

/*!
  \ingroup PkgMeshSaliencyRef

  writes the file `path` with `write`, so that it is either written whole or left as it was: the
  content goes to a temporary file in the same folder, which is checked (every write, the flush
  and the close) and then renamed to `path` (to the target of `path` when it is a symbolic link,
  which stays). An existing file keeps its permissions. Something at `path` that is not a
  regular file (a directory, a device, a FIFO, a socket, a dangling symbolic link) is refused,
  never replaced.

  \param path the file to write
  \param write writes the content into the stream it is given; returns `false` on failure (or
         throws)

  \throws File_write_error naming `path` and the problem, when `path` is refused, the file
          cannot be created or written (a missing folder, no permission, a full disk), or
          `write` returns `false`; the temporary file is then removed and `path` unchanged.
          An exception thrown by `write` is passed on, after the same clean-up.
*/
inline void write_file_checked(const std::string& path, const std::function<bool(std::ostream&)>& write)
{
  namespace fs = std::filesystem;
  std::error_code error;
  const fs::path target = internal::output_target(path);
  const bool existed = fs::exists(target, error);
  const fs::path folder = target.has_parent_path() ? target.parent_path() : fs::path(".");
  // unique enough between programs writing the same file at once: the clock's ticks and a count
  static unsigned counter = 0;
  const fs::path temporary =
    folder / ("." + target.filename().string() + ".tmp" +
              std::to_string(std::chrono::steady_clock::now().time_since_epoch().count()) + "-" + std::to_string(++counter));
  auto fail = [&](const std::string& why) {
    std::error_code ignored;
    fs::remove(temporary, ignored);
    throw File_write_error(path + ": " + why);
  };
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if(!out)
      fail(std::string("cannot create a file in ") + folder.string() + " (" + std::strerror(errno) + ")");
    bool written = false;
    try
    {
      written = write(out);
    }
    catch(...)
    {
      out.close();
      std::error_code ignored;
      fs::remove(temporary, ignored);
      throw;
    }
    if(!written)
      fail("the writer failed");
    out.flush();
    out.close();
    if(!out)
      fail("write error (a full disk?), nothing written");
  }
  if(existed)
    fs::permissions(temporary, fs::status(target, error).permissions(), error);
  fs::rename(temporary, target, error);
  if(error)
    fail("cannot replace the file (" + error.message() + ")");
}

} // namespace Mesh_saliency
} // namespace CGAL

#endif // CGAL_MESH_SALIENCY_IO_WRITE_FILE_H
