// Copyright (c) 2026 The Mesh_saliency authors.
//
// This file is part of CGAL (www.cgal.org).
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : The Mesh_saliency authors

#ifndef CGAL_MESH_SALIENCY_BENCHMARK_PSB_FOLDS_H
#define CGAL_MESH_SALIENCY_BENCHMARK_PSB_FOLDS_H

// Cross-validation of settings for `psb_benchmark folds`: each candidate setting is run on
// every model; for each fold, the candidate with the best mean over the other folds is
// chosen and scored on the fold itself. The out-of-fold mean is the score of a rule or value
// judged on models it was not chosen on.

#include "psb_dataset.h"
#include "psb_report.h"

#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace psb {

constexpr int number_of_folds = 5;

// Fold of a model: fold j holds the ids with (id - 1) % 20 equal to 2j or 2j + 1 (the
// development split's five folds, two models of each category); on a full benchmark download
// the other ten ids of each category (10-19) fall into the same five folds.
inline int fold_of(int model) { return (((model - 1) % 20) / 2) % number_of_folds; }

// scores[c][m][i]: candidate c, method m, model i (no value: the method failed there).
using Candidate_scores = std::vector<std::vector<std::vector<std::optional<Scores>>>>;

struct Fold_selection
{
  std::vector<std::size_t> chosen;           // per fold, the candidate chosen on the other folds
  std::vector<double> chosen_on_others;      // its selection score on the other folds
  std::vector<std::vector<double>> in_fold;  // [fold][method]: mean metric of the chosen candidate on the fold
  std::vector<Score_mean> overall;           // per method, out of fold
  std::vector<std::map<std::string, Score_mean>> by_category; // per method, out of fold
};

// A model counts in the selection if every candidate and method has a score on it, so that
// candidates are compared on the same models.
inline bool scored_by_all(const Candidate_scores& scores, std::size_t i)
{
  for(const auto& candidate : scores)
    for(const auto& method : candidate)
      if(!method[i])
        return false;
  return true;
}

// Chooses, for each fold, the candidate minimising `metric` averaged over the methods and the
// models of the other folds (ties: the earlier candidate), and collects the out-of-fold scores.
inline Fold_selection select_by_folds(const std::vector<int>& models, const Candidate_scores& scores, int metric)
{
  Fold_selection r;
  const std::size_t methods = scores.empty() ? 0 : scores.front().size();
  r.overall.assign(methods, Score_mean());
  r.by_category.assign(methods, {});
  r.in_fold.assign(number_of_folds, std::vector<double>(methods, std::numeric_limits<double>::quiet_NaN()));
  for(int fold = 0; fold < number_of_folds; ++fold)
  {
    std::size_t best = 0;
    double best_score = std::numeric_limits<double>::infinity();
    for(std::size_t c = 0; c < scores.size(); ++c)
    {
      double sum = 0;
      std::size_t count = 0;
      for(std::size_t i = 0; i < models.size(); ++i)
        if(fold_of(models[i]) != fold && scored_by_all(scores, i))
          for(std::size_t m = 0; m < methods; ++m)
          {
            sum += scores[c][m][i]->value[metric];
            ++count;
          }
      const double mean = count > 0 ? sum / double(count) : std::numeric_limits<double>::infinity();
      if(mean < best_score)
      {
        best_score = mean;
        best = c;
      }
    }
    r.chosen.push_back(best);
    r.chosen_on_others.push_back(best_score);
    for(std::size_t m = 0; m < methods; ++m)
    {
      Score_mean in_fold;
      for(std::size_t i = 0; i < models.size(); ++i)
        if(fold_of(models[i]) == fold && scores[best][m][i])
        {
          in_fold.add(*scores[best][m][i]);
          r.overall[m].add(*scores[best][m][i]);
          r.by_category[m][category_of(models[i])].add(*scores[best][m][i]);
        }
      if(in_fold.count() > 0)
        r.in_fold[std::size_t(fold)][m] = in_fold.mean().value[metric];
    }
  }
  return r;
}

// `scores` restricted to the candidates `kept`, in that order.
inline Candidate_scores candidates_among(const Candidate_scores& scores, const std::vector<std::size_t>& kept)
{
  Candidate_scores subset;
  for(std::size_t c : kept) subset.push_back(scores[c]);
  return subset;
}

// The headline metrics of the benchmark, in the order of its tables.
inline std::vector<std::string> headline_header(const std::string& first)
{
  return {first, "models", "CD", "HD", "1-RI", "GCE", "LCE"};
}

inline std::vector<std::string> headline_row(const std::string& first, const Score_mean& mean, int digits = 4)
{
  const Scores s = mean.mean();
  std::vector<std::string> row = {first, std::to_string(mean.count()), format(s.cd, digits)};
  for(int m : {HD, RI, GCE, LCE})
    row.push_back(mean.count() > 0 ? format(s.value[m], digits) : "-");
  return row;
}

} // namespace psb

#endif // CGAL_MESH_SALIENCY_BENCHMARK_PSB_FOLDS_H
