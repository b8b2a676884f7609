// Copyright (c) 2026 The Mesh_saliency authors.
//
// This file is part of CGAL (www.cgal.org).
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : The Mesh_saliency authors

#ifndef CGAL_MESH_SALIENCY_BENCHMARK_PSB_REPORT_H
#define CGAL_MESH_SALIENCY_BENCHMARK_PSB_REPORT_H

// Scores averaged the benchmark's way, and the tables they are printed in.

#include <CGAL/Mesh_saliency/evaluation.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace psb {

// The reported metrics, in table order; CD apart since it may be undefined.
enum Metric { HD, RM, RF, RI, RI_BENCHMARK, GCE, LCE, GCE_FACES, LCE_FACES, NUMBER_OF_METRICS };

inline const char* metric_header(int m)
{
  static const char* names[] = {"HD", "Rm", "Rf", "1-RI", "1-RI (bench)", "GCE", "LCE", "GCE_f", "LCE_f"};
  return names[m];
}

inline const char* metric_key(int m)
{
  static const char* names[] = {"hd", "rm", "rf", "ri", "ri_benchmark", "gce", "lce", "gce_faces", "lce_faces"};
  return names[m];
}

struct Scores
{
  std::optional<double> cd;
  double value[NUMBER_OF_METRICS] = {};
};

inline Scores scores_of(const CGAL::Mesh_saliency::Segmentation_comparison& c)
{
  Scores s;
  s.cd = c.cut_discrepancy;
  s.value[HD] = c.hamming.hd;
  s.value[RM] = c.hamming.rm;
  s.value[RF] = c.hamming.rf;
  s.value[RI] = c.rand.error;
  s.value[RI_BENCHMARK] = c.rand.benchmark_error;
  s.value[GCE] = c.consistency.gce;
  s.value[LCE] = c.consistency.lce;
  s.value[GCE_FACES] = c.consistency.gce_faces;
  s.value[LCE_FACES] = c.consistency.lce_faces;
  return s;
}

// Mean of scores; CD over the defined values only (the benchmark skips them).
class Score_mean
{
public:
  void add(const Scores& s)
  {
    ++count_;
    for(int m = 0; m < NUMBER_OF_METRICS; ++m)
      sum_[m] += s.value[m];
    if(s.cd)
    {
      cd_sum_ += *s.cd;
      ++cd_count_;
    }
  }
  std::size_t count() const { return count_; }
  std::size_t cd_count() const { return cd_count_; }
  Scores mean() const
  {
    Scores s;
    if(count_ == 0)
      return s;
    for(int m = 0; m < NUMBER_OF_METRICS; ++m)
      s.value[m] = sum_[m] / double(count_);
    if(cd_count_ > 0)
      s.cd = cd_sum_ / double(cd_count_);
    return s;
  }

private:
  double sum_[NUMBER_OF_METRICS] = {};
  double cd_sum_ = 0;
  std::size_t count_ = 0, cd_count_ = 0;
};

inline std::string format(double x, int precision = 3)
{
  if(!std::isfinite(x))
    return "-";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", precision, x);
  return buffer;
}

inline std::string format(const std::optional<double>& x, int precision = 3)
{
  return x ? format(*x, precision) : "-";
}

// Full precision for machine-read outputs; "null" / empty when undefined.
inline std::string json_number(const std::optional<double>& x)
{
  if(!x || !std::isfinite(*x))
    return "null";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.9g", *x);
  return buffer;
}

inline std::string csv_number(const std::optional<double>& x)
{
  return x && std::isfinite(*x) ? json_number(x) : std::string();
}

inline std::string json_string(const std::string& s)
{
  std::string out = "\"";
  for(char c : s)
  {
    if(c == '"' || c == '\\')
      out += '\\';
    if(static_cast<unsigned char>(c) < 0x20)
    {
      char buffer[8];
      std::snprintf(buffer, sizeof buffer, "\\u%04x", c);
      out += buffer;
      continue;
    }
    out += c;
  }
  return out + "\"";
}

inline std::string csv_field(const std::string& s)
{
  if(s.find_first_of(",\"\n") == std::string::npos)
    return s;
  std::string out = "\"";
  for(char c : s)
    out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

// A Markdown table with padded columns, readable as plain text too.
class Table
{
public:
  explicit Table(std::vector<std::string> header) : header_(std::move(header)) {}
  void add_row(std::vector<std::string> row) { rows_.push_back(std::move(row)); }
  bool empty() const { return rows_.empty(); }

  void print(std::ostream& out) const
  {
    std::vector<std::size_t> width(header_.size(), 3);
    for(std::size_t i = 0; i < header_.size(); ++i)
      width[i] = std::max(width[i], header_[i].size());
    for(const auto& r : rows_)
      for(std::size_t i = 0; i < r.size() && i < width.size(); ++i)
        width[i] = std::max(width[i], r[i].size());
    print_row(out, header_, width);
    out << "|";
    for(std::size_t i = 0; i < width.size(); ++i)
      out << (i == 0 ? std::string(width[i] + 2, '-') : std::string(width[i] + 1, '-') + ":") << "|";
    out << "\n";
    for(const auto& r : rows_)
      print_row(out, r, width);
  }

private:
  static void print_row(std::ostream& out, const std::vector<std::string>& r,
                        const std::vector<std::size_t>& width)
  {
    out << "|";
    for(std::size_t i = 0; i < width.size(); ++i)
    {
      const std::string cell = i < r.size() ? r[i] : std::string();
      const std::string pad(width[i] - std::min(width[i], cell.size()), ' ');
      out << " " << (i == 0 ? cell + pad : pad + cell) << " |";
    }
    out << "\n";
  }

  std::vector<std::string> header_;
  std::vector<std::vector<std::string>> rows_;
};

inline std::vector<std::string> score_header(const std::string& first)
{
  std::vector<std::string> h = {first, "models", "CD"};
  for(int m = 0; m < NUMBER_OF_METRICS; ++m)
    h.push_back(metric_header(m));
  return h;
}

inline std::vector<std::string> score_row(const std::string& first, const Score_mean& mean)
{
  const Scores s = mean.mean();
  std::vector<std::string> row = {first, std::to_string(mean.count()), format(s.cd)};
  for(int m = 0; m < NUMBER_OF_METRICS; ++m)
    row.push_back(mean.count() > 0 ? format(s.value[m]) : "-");
  return row;
}

} // namespace psb

#endif // CGAL_MESH_SALIENCY_BENCHMARK_PSB_REPORT_H
