// Copyright (c) 2026 The Mesh_saliency authors.
//
// This file is part of CGAL (www.cgal.org).
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : The Mesh_saliency authors

#ifndef CGAL_MESH_SALIENCY_BENCHMARK_PSB_DATASET_H
#define CGAL_MESH_SALIENCY_BENCHMARK_PSB_DATASET_H

// The Princeton Segmentation Benchmark's data folder: off/N.off, the human
// segmentations in seg/N/N_k.seg (the development split) or
// seg/Benchmark/N/N_k.seg (the full download), nseg_by_model.txt.

#include <CGAL/Mesh_saliency/IO/write_file.h>

#include <algorithm>
#include <cctype>
#include <cstddef>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace psb {

namespace fs = std::filesystem;

inline const std::vector<std::string>& category_names()
{
  static const std::vector<std::string> names = {
    "Human", "Cup",   "Glasses", "Airplane", "Ant",       "Chair", "Octopus", "Table", "Teddy", "Hand",
    "Plier", "Fish",  "Bird",    "Spring",   "Armadillo", "Bust",  "Mech",    "Bearing", "Vase", "Fourleg"};
  return names;
}

inline std::string category_of(int model)
{
  const int c = (model - 1) / 20;
  return model >= 1 && c < int(category_names().size()) ? category_names()[std::size_t(c)] : "Other";
}

inline bool is_number(const std::string& s)
{
  return !s.empty() && std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isdigit(c) != 0; });
}

class Dataset
{
public:
  explicit Dataset(const fs::path& root) : root_(root)
  {
    if(!fs::is_directory(root / "off"))
      throw std::runtime_error(root.string() + ": no off/ folder (expected the benchmark's data/ layout)");
    seg_root_ = fs::is_directory(root / "seg" / "Benchmark") ? root / "seg" / "Benchmark" : root / "seg";
    read_nseg();
  }

  const fs::path& root() const { return root_; }
  fs::path mesh_path(int model) const { return root_ / "off" / (std::to_string(model) + ".off"); }

  // Models with an off/N.off file, by increasing id.
  std::vector<int> models() const
  {
    std::vector<int> ids;
    for(const fs::directory_entry& e : fs::directory_iterator(root_ / "off"))
      if(e.path().extension() == ".off" && is_number(e.path().stem().string()))
        ids.push_back(std::stoi(e.path().stem().string()));
    std::sort(ids.begin(), ids.end());
    return ids;
  }

  // The human segmentations N_k.seg of a model, by increasing k.
  std::vector<fs::path> human_segmentations(int model) const
  {
    const std::string prefix = std::to_string(model) + "_";
    const fs::path dir = seg_root_ / std::to_string(model);
    std::vector<std::pair<int, fs::path>> found;
    std::error_code ec;
    if(fs::is_directory(dir, ec))
      for(const fs::directory_entry& e : fs::directory_iterator(dir, ec))
      {
        const std::string stem = e.path().stem().string();
        if(e.path().extension() == ".seg" && stem.compare(0, prefix.size(), prefix) == 0 &&
           is_number(stem.substr(prefix.size())))
          found.emplace_back(std::stoi(stem.substr(prefix.size())), e.path());
      }
    std::sort(found.begin(), found.end());
    std::vector<fs::path> paths;
    for(const auto& f : found)
      paths.push_back(f.second);
    return paths;
  }

  // The benchmark's "by model" target count, 0 when unknown.
  std::size_t target_segments(int model) const
  {
    const auto it = nseg_.find(model);
    return it == nseg_.end() ? 0 : it->second;
  }

private:
  void read_nseg()
  {
    std::ifstream in(root_ / "nseg_by_model.txt");
    std::string line;
    for(int model = 1; std::getline(in, line); ++model)
    {
      std::istringstream s(line);
      long value = 0;
      if(s >> value && value > 0)
        nseg_[model] = std::size_t(value);
    }
  }

  fs::path root_, seg_root_;
  std::map<int, std::size_t> nseg_;
};

// "1-5,21,30-32" -> {1,2,3,4,5,21,30,31,32}.
inline std::vector<int> parse_ids(const std::string& text)
{
  std::vector<int> ids;
  std::istringstream in(text);
  std::string item;
  while(std::getline(in, item, ','))
  {
    const std::size_t dash = item.find('-');
    const std::string a = item.substr(0, dash), b = dash == std::string::npos ? a : item.substr(dash + 1);
    if(!is_number(a) || !is_number(b) || a.size() > 6 || b.size() > 6)
      throw std::invalid_argument("--ids: '" + item + "' is not an id or a range a-b");
    const int lo = std::stoi(a), hi = std::stoi(b);
    if(lo > hi)
      throw std::invalid_argument("--ids: empty range '" + item + "'");
    for(int i = lo; i <= hi; ++i)
      ids.push_back(i);
  }
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  return ids;
}

// Writes through a temporary file in the same folder, then renames it (write_file_checked()),
// so an interrupted run never leaves a truncated result behind, and something that is not a
// regular file (a device, a directory) is never replaced. The folder is created if needed.
inline void write_file_atomically(const fs::path& path, const std::function<void(std::ostream&)>& write)
{
  if(path.has_parent_path())
    fs::create_directories(path.parent_path());
  CGAL::Mesh_saliency::write_file_checked(path.string(), [&](std::ostream& out) {
    write(out);
    return true;
  });
}

} // namespace psb

#endif // CGAL_MESH_SALIENCY_BENCHMARK_PSB_DATASET_H
