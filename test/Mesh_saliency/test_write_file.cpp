// Copyright (c) 2026 The Mesh_saliency authors.
//
// This file is part of CGAL (www.cgal.org).
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : The Mesh_saliency authors

// The shipped programs' outputs (CGAL/Mesh_saliency/IO/write_file.h): a file is written whole
// or left as it was, something that is not a regular file is never replaced, and an output
// that is an input (or another output) is refused before anything is written.

#include <boost/test/unit_test.hpp>

#include <CGAL/Mesh_saliency/IO/write_file.h>
#include <CGAL/Mesh_saliency/seg_io.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

#if defined(__unix__)
#include <csignal>
#include <sys/resource.h>
#endif

BOOST_AUTO_TEST_SUITE(test_write_file)

namespace {

namespace fs = std::filesystem;
namespace ms = CGAL::Mesh_saliency;

struct Folder
{
  fs::path dir;
  Folder() : dir(fs::temp_directory_path() / "mesh_saliency_test_write_file")
  {
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  ~Folder() { fs::remove_all(dir); }
  std::string path(const std::string& name) const { return (dir / name).string(); }
  std::size_t entries() const { return std::size_t(std::distance(fs::directory_iterator(dir), fs::directory_iterator())); }
};

std::string content(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

void put_file(const std::string& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

auto writes(const std::string& text)
{
  return [text](std::ostream& out) {
    out << text;
    return true;
  };
}

bool message_starts(const ms::File_write_error& e, const std::string& start)
{
  BOOST_TEST_INFO("message: " << e.what());
  return std::string(e.what()).find(start) == 0;
}

} // namespace

BOOST_AUTO_TEST_CASE(writes_and_replaces_regular_files)
{
  const Folder folder;
  const std::string file = folder.path("out.txt");
  ms::write_file_checked(file, writes("first"));
  BOOST_CHECK_EQUAL(content(file), "first");
  fs::permissions(file, fs::perms::owner_read | fs::perms::owner_write);
  ms::write_file_checked(file, writes("second"));
  BOOST_CHECK_EQUAL(content(file), "second");
  BOOST_CHECK(fs::status(file).permissions() == (fs::perms::owner_read | fs::perms::owner_write));
  BOOST_CHECK_EQUAL(folder.entries(), 1u); // no temporary file left
}

BOOST_AUTO_TEST_CASE(symbolic_links_stay_and_their_target_is_written)
{
  const Folder folder;
  const std::string target = folder.path("target.txt"), link = folder.path("link.txt");
  put_file(target, "old");
  fs::create_symlink(target, link);
  ms::write_file_checked(link, writes("new"));
  BOOST_CHECK(fs::is_symlink(fs::symlink_status(link)));
  BOOST_CHECK_EQUAL(content(target), "new");
  const std::string dangling = folder.path("dangling.txt");
  fs::create_symlink(folder.path("nothing"), dangling);
  BOOST_CHECK_EXCEPTION(ms::write_file_checked(dangling, writes("x")), ms::File_write_error,
                        [&](const ms::File_write_error& e) { return message_starts(e, dangling + ": a symbolic link to nothing"); });
  BOOST_CHECK(!fs::exists(folder.path("nothing")));
}

BOOST_AUTO_TEST_CASE(what_is_not_a_regular_file_is_refused)
{
  const Folder folder;
  const std::string sub = folder.path("folder.seg");
  fs::create_directories(sub);
  for(const std::string& path : {sub, std::string("/dev/null")})
  {
    BOOST_CHECK_EXCEPTION(ms::write_file_checked(path, writes("x")), ms::File_write_error,
                          [&](const ms::File_write_error& e) { return message_starts(e, path + ": not a regular file"); });
  }
  BOOST_CHECK(fs::is_directory(sub));
  BOOST_CHECK(fs::is_character_file("/dev/null"));
  const std::string missing = folder.path("no/such/folder.seg");
  BOOST_CHECK_EXCEPTION(ms::write_file_checked(missing, writes("x")), ms::File_write_error,
                        [&](const ms::File_write_error& e) { return message_starts(e, missing + ": no folder "); });
}

BOOST_AUTO_TEST_CASE(a_failed_writer_leaves_the_file_as_it_was)
{
  const Folder folder;
  const std::string file = folder.path("kept.txt");
  put_file(file, "kept");
  BOOST_CHECK_EXCEPTION(ms::write_file_checked(file, [](std::ostream& out) { out << "partial"; return false; }),
                        ms::File_write_error,
                        [&](const ms::File_write_error& e) { return message_starts(e, file + ": the writer failed"); });
  BOOST_CHECK_THROW(ms::write_file_checked(file, [](std::ostream& out) -> bool { out << "partial"; throw std::runtime_error("x"); }),
                    std::runtime_error);
  BOOST_CHECK_EQUAL(content(file), "kept");
  BOOST_CHECK_EQUAL(folder.entries(), 1u);
  // a .seg with a negative id: the error names the line, the old file stays
  BOOST_CHECK_THROW(ms::write_seg(file, std::vector<int>{1, -2}), ms::Seg_io_error);
  BOOST_CHECK_EQUAL(content(file), "kept");
}

#if defined(__unix__)
// A full disk, as the file size limit makes it: the stream's failure is an error, the old
// content stays and nothing is left behind (CGAL's write_PLY() returns true there).
BOOST_AUTO_TEST_CASE(a_full_disk_is_an_error)
{
  const Folder folder;
  const std::string file = folder.path("full.txt");
  put_file(file, "kept");
  rlimit old_limit;
  getrlimit(RLIMIT_FSIZE, &old_limit);
  rlimit small = old_limit;
  small.rlim_cur = 4096;
  const auto old_handler = std::signal(SIGXFSZ, SIG_IGN);
  setrlimit(RLIMIT_FSIZE, &small);
  bool refused = false;
  try
  {
    ms::write_file_checked(file, writes(std::string(100000, 'x')));
  }
  catch(const ms::File_write_error& e)
  {
    refused = message_starts(e, file + ": write error");
  }
  setrlimit(RLIMIT_FSIZE, &old_limit);
  std::signal(SIGXFSZ, old_handler);
  BOOST_CHECK(refused);
  BOOST_CHECK_EQUAL(content(file), "kept");
  BOOST_CHECK_EQUAL(folder.entries(), 1u);
}
#endif

BOOST_AUTO_TEST_CASE(outputs_that_are_inputs_are_refused)
{
  const Folder folder;
  const std::string input = folder.path("in.ply");
  put_file(input, "mesh");
  fs::create_hard_link(input, folder.path("hard.ply"));
  fs::create_symlink(input, folder.path("soft.ply"));
  const std::string dotted = (folder.dir / "." / ".." / folder.dir.filename() / "in.ply").string();
  for(const std::string& same : {input, dotted, folder.path("hard.ply"), folder.path("soft.ply")})
    BOOST_CHECK_EXCEPTION(ms::check_output_paths({input}, {folder.path("a.seg"), same}), ms::File_write_error,
                          [&](const ms::File_write_error& e) { return message_starts(e, same + ": is the input file " + input); });
  BOOST_CHECK_EXCEPTION(ms::check_output_paths({input}, {folder.path("a.seg"), folder.path("b.ply"), folder.path("./a.seg")}),
                        ms::File_write_error, [&](const ms::File_write_error& e) {
                          return message_starts(e, folder.path("./a.seg") + ": is also the output " + folder.path("a.seg"));
                        });
  // relative paths of files that do not exist yet (weakly_canonical() alone leaves "a" relative)
  BOOST_CHECK_THROW(ms::check_output_paths({}, {"mesh_saliency_no_such_file.seg", "./mesh_saliency_no_such_file.seg"}),
                    ms::File_write_error);
  // what write_file_checked() would refuse is refused before anything is computed
  BOOST_CHECK_EXCEPTION(ms::check_output_paths({input}, {folder.path("a.seg"), folder.path("none/b.seg")}),
                        ms::File_write_error, [&](const ms::File_write_error& e) {
                          return message_starts(e, folder.path("none/b.seg") + ": no folder ");
                        });
  BOOST_CHECK_EXCEPTION(ms::check_output_paths({input}, {"/dev/null"}), ms::File_write_error,
                        [&](const ms::File_write_error& e) { return message_starts(e, "/dev/null: not a regular file"); });
  BOOST_CHECK_NO_THROW(ms::check_output_paths({input}, {folder.path("a.seg"), folder.path("b.ply")}));
  BOOST_CHECK_EQUAL(content(input), "mesh");
}

BOOST_AUTO_TEST_SUITE_END()
