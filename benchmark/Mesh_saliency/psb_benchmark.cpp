// Copyright (c) 2026 The Mesh_saliency authors.
//
// This file is part of CGAL (www.cgal.org).
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : The Mesh_saliency authors

// psb_benchmark: the Princeton Segmentation Benchmark driver. See
// benchmark/README.md for the sub-commands and the measured tables.

#include "psb_dataset.h"
#include "psb_folds.h"
#include "psb_isolation.h"
#include "psb_methods.h"
#include "psb_perturbation.h"
#include "psb_report.h"
#include "psb_timing.h"

#include <CGAL/Mesh_saliency/IO/read_mesh.h>
#include <CGAL/Mesh_saliency/evaluation.h>
#include <CGAL/Mesh_saliency/seg_io.h>

#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/boost/graph/helpers.h>

#include <atomic>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <unistd.h>
#include <vector>

namespace MS = CGAL::Mesh_saliency;
using psb::Mesh;

namespace {

const char* const usage_text =
  "usage:\n"
  "  psb_benchmark evaluate MESH.off SEG.seg REF.seg\n"
  "  psb_benchmark segment MESH.off OUT.seg [--method saliency|sdf|none] [--segments K]\n"
  "                        [--set NAME=VALUE,...]\n"
  "  psb_benchmark run --data DIR [--ids 1-5,21,...] [--methods saliency,sdf,sdf-k,none]\n"
  "                    [--jobs N] [--out DIR] [--set NAME=VALUE,...] [--timeout SECONDS]\n"
  "                    [--memory MB] [--perturb STEP,...] [--seed N]\n"
  "  psb_benchmark human --data DIR [--ids ...] [--jobs N] [--out DIR] [--perturb STEP,...]\n"
  "                      [--seed N]\n"
  "  psb_benchmark folds --data DIR [--ids ...] [--methods saliency,saliency-k]\n"
  "                      [--candidates 'SET;SET;...'] [--metric ri] [--jobs N] [--out DIR]\n"
  "                      [--set NAME=VALUE,...] [--timeout SECONDS] [--memory MB]\n"
  "                      [--perturb STEP,...] [--seed N|1-3,...]\n"
  "\n"
  "DIR is the benchmark's data/ folder: off/N.off, seg/N/N_k.seg or seg/Benchmark/N/N_k.seg,\n"
  "nseg_by_model.txt. A method name with -k (run only) gets the number of segments of\n"
  "nseg_by_model.txt. --set changes settings of the saliency method (names as the named\n"
  "parameters, e.g. saliency_threshold=0.4,number_of_rings=4; paper_variant=1 for the paper's\n"
  "pipeline). run computes each model and method in a child process of its own, stopped\n"
  "after --timeout seconds (default 600, 0 = no limit), its address space limited to\n"
  "--memory MB (default 0 = no limit); a child that crashes or is stopped is a row of\n"
  "results.csv with status crashed or timeout (human and folds: people's agreement in a child\n"
  "per model too, without limits). folds runs every candidate (a --set list;\n"
  "'defaults' for none) and, for each of the five folds, scores on the fold the candidate best\n"
  "on the other four. --perturb (run, folds, human) changes every model before it is segmented,\n"
  "reproducibly from --seed (default 1), in the order given: noise=S moves each vertex along\n"
  "its normal by a Gaussian of deviation S x the mean edge length, noise_bbox=S the same with\n"
  "S x the bounding box's diagonal, remesh=F remeshes isotropically to F x the mean edge\n"
  "length, loop=N subdivides N times; the human segmentations are carried to new faces by\n"
  "the closest point on the original surface, and the perturbed meshes are written to\n"
  "OUT/perturbed/N.off (the .seg files are in their face order, and segment on such a file\n"
  "gives the run's .seg). folds takes a list of seeds too: every model is perturbed with each,\n"
  "and its scores with all of them count in its fold. Exit status: 0 done, 1 error, 2 bad\n"
  "command line.\n";

struct Usage_error : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

// --name value options after the positional arguments.
class Arguments
{
public:
  Arguments(int argc, char** argv, int first, const std::vector<std::string>& known)
  {
    for(int i = first; i < argc; ++i)
    {
      const std::string a = argv[i];
      if(a.compare(0, 2, "--") != 0)
      {
        positional_.push_back(a);
        continue;
      }
      if(std::find(known.begin(), known.end(), a) == known.end())
        throw Usage_error("unknown option " + a);
      if(i + 1 >= argc)
        throw Usage_error(a + " needs a value");
      options_[a] = argv[++i];
    }
  }
  const std::vector<std::string>& positional() const { return positional_; }
  std::string get(const std::string& name, const std::string& fallback) const
  {
    const auto it = options_.find(name);
    return it == options_.end() ? fallback : it->second;
  }
  bool has(const std::string& name) const { return options_.count(name) > 0; }
  std::size_t get_count(const std::string& name, std::size_t fallback, std::size_t minimum) const
  {
    if(!has(name))
      return fallback;
    const std::string v = get(name, "");
    if(!psb::is_number(v) || v.size() > 9 || std::stoul(v) < minimum)
      throw Usage_error(name + " needs an integer >= " + std::to_string(minimum) + ", not '" + v + "'");
    return std::stoul(v);
  }

private:
  std::vector<std::string> positional_;
  std::map<std::string, std::string> options_;
};

// Reads a closed or open triangle mesh; the message says what is wrong.
Mesh read_mesh(const std::string& path)
{
  Mesh m;
  if(!std::filesystem::exists(path))
    throw std::runtime_error(path + ": no such file");
  try
  {
    MS::read_polygon_mesh_checked(path, m);
  }
  catch(const MS::Mesh_read_error& e)
  {
    std::string why = e.what();
    if(why.compare(0, path.size() + 2, path + ": ") == 0)
      why.erase(0, path.size() + 2);
    throw std::runtime_error(path + ": cannot read the mesh: " + why);
  }
  if(faces(m).empty())
    throw std::runtime_error(path + ": the mesh has no face");
  if(!CGAL::is_triangle_mesh(m))
    throw std::runtime_error(path + ": not a triangle mesh");
  return m;
}

std::vector<std::size_t> ids_by_face_index(const Mesh& m, const std::vector<std::size_t>& ids_in_face_order)
{
  // Surface_mesh read from a file has no removed faces: face index = order of faces(m).
  std::vector<std::size_t> ids(num_faces(m));
  std::size_t k = 0;
  for(auto f : faces(m))
    ids[std::size_t(f)] = ids_in_face_order[k++];
  return ids;
}

void write_segmentation(const std::filesystem::path& path, const Mesh& m, const std::vector<std::size_t>& ids)
{
  std::vector<std::size_t> in_order;
  in_order.reserve(ids.size());
  for(auto f : faces(m))
    in_order.push_back(ids[std::size_t(f)]);
  psb::write_file_atomically(path, [&](std::ostream& out) { MS::write_seg(out, in_order, path.string()); });
}

std::string timings_json(const psb::Phase_timings& t)
{
  std::string s = "{";
  bool first = true;
  for(const psb::Phase& p : t.phases())
  {
    s += std::string(first ? "" : ", ") + psb::json_string(p.name) + ": {\"wall\": " +
         psb::json_number(p.wall) + ", \"cpu\": " + psb::json_number(p.cpu) + "}";
    first = false;
  }
  return s + "}";
}

// ---------------------------------------------------------------- evaluate

int evaluate(const Arguments& args)
{
  if(args.positional().size() != 3)
    throw Usage_error("evaluate takes MESH.off SEG.seg REF.seg");
  const Mesh m = read_mesh(args.positional()[0]);
  const MS::Segmentation_evaluator evaluator(m);
  const auto segmentation =
    evaluator.segmentation(ids_by_face_index(m, MS::read_seg(args.positional()[1], num_faces(m))));
  const auto reference =
    evaluator.segmentation(ids_by_face_index(m, MS::read_seg(args.positional()[2], num_faces(m))));
  const psb::Scores s = psb::scores_of(evaluator.compare(segmentation, reference));
  std::cout << "{\"cd\": " << psb::json_number(s.cd);
  for(int metric : {psb::HD, psb::RM, psb::RF, psb::RI, psb::GCE, psb::LCE, psb::GCE_FACES, psb::LCE_FACES})
    std::cout << ", \"" << psb::metric_key(metric) << "\": " << psb::json_number(s.value[metric]);
  std::cout << "}\n";
  return 0;
}

// ---------------------------------------------------------------- segment

const psb::Segmentation_method& available_method(const std::string& name)
{
  const psb::Segmentation_method* method = psb::find_method(name);
  if(method == nullptr)
  {
    std::string names;
    for(const auto& m : psb::segmentation_methods())
      names += (names.empty() ? "" : ", ") + m.name;
    throw Usage_error("unknown method '" + name + "' (known: " + names + ")");
  }
  if(!method->segment)
    throw std::runtime_error("method '" + name + "' is not available yet in this build");
  return *method;
}

std::string default_method()
{
  for(const auto& m : psb::segmentation_methods())
    if(m.segment)
      return m.name;
  return "none";
}

// Runs a method and adds the "total" phase.
std::size_t run_method(const psb::Segmentation_method& method, const Mesh& m, std::vector<std::size_t>& ids,
                       std::size_t target, psb::Phase_timings& timings)
{
  const double wall0 = psb::wall_seconds(), cpu0 = psb::cpu_seconds();
  const std::size_t n = method.segment(m, ids, target, timings);
  timings.add("total", psb::wall_seconds() - wall0, psb::cpu_seconds() - cpu0);
  if(ids.size() != num_faces(m))
    throw std::runtime_error("method '" + method.name + "' returned " + std::to_string(ids.size()) +
                             " ids for " + std::to_string(num_faces(m)) + " faces");
  return n;
}

int segment(const Arguments& args)
{
  if(args.positional().size() != 2)
    throw Usage_error("segment takes MESH.off OUT.seg");
  const psb::Segmentation_method& method = available_method(args.get("--method", default_method()));
  const std::size_t target = args.get_count("--segments", 0, 1);
  if(args.has("--set"))
    psb::parse_saliency_overrides(args.get("--set", ""));
  if(target > 0 && !method.takes_target)
    throw Usage_error("method '" + method.name + "' does not take --segments");
  const std::filesystem::path out_folder = std::filesystem::path(args.positional()[1]).parent_path();
  if(!out_folder.empty())
    std::filesystem::create_directories(out_folder); // as before: the .seg's folder is made
  MS::check_output_paths({args.positional()[0]}, {args.positional()[1]});
  const Mesh m = read_mesh(args.positional()[0]);
  std::vector<std::size_t> ids;
  psb::Phase_timings timings;
  const std::size_t n = run_method(method, m, ids, target, timings);
  write_segmentation(args.positional()[1], m, ids);
  std::cout << "{\"method\": " << psb::json_string(method.name) << ", \"faces\": " << num_faces(m)
            << ", \"segments\": " << n << ", \"phases\": " << timings_json(timings) << "}\n";
  return 0;
}

// ---------------------------------------------------------------- run, human

// One method of `run`: a registered method, with the target count from
// nseg_by_model.txt when its name ends in -k.
struct Run_method
{
  std::string name;
  const psb::Segmentation_method* method;
  bool by_model;
};

std::vector<Run_method> parse_methods(const std::string& list)
{
  std::vector<Run_method> result;
  std::istringstream in(list);
  std::string name;
  while(std::getline(in, name, ','))
  {
    Run_method r{name, nullptr, false};
    std::string base = name;
    if(name.size() > 2 && name.compare(name.size() - 2, 2, "-k") == 0)
    {
      base = name.substr(0, name.size() - 2);
      r.by_model = true;
    }
    r.method = &available_method(base);
    if(r.by_model && !r.method->takes_target)
      throw Usage_error("method '" + base + "' takes no number of segments, so '" + name + "' means nothing");
    for(const Run_method& other : result)
      if(other.name == name)
        throw Usage_error("method '" + name + "' listed twice");
    result.push_back(r);
  }
  if(result.empty())
    throw Usage_error("--methods is empty");
  return result;
}

struct Method_result
{
  bool ok = false;
  std::string status; // when not ok: "crashed" or "timeout" if the child process was lost, else "error"
  std::string message; // why not ok
  std::size_t segments = 0, target = 0;
  psb::Scores scores; // mean over the human segmentations
  psb::Phase_timings timings;
};

struct Model_result
{
  int model = 0;
  std::size_t faces = 0, humans = 0;
  std::vector<std::string> problems; // files skipped, methods failed
  std::size_t load_problems = 0;      // the first ones, found while loading the model
  std::vector<Method_result> methods;
  psb::Score_mean human; // `human` sub-command
  bool ok = false;
  bool child_lost = false; // human_model_isolated(): its child process crashed or timed out
};

// What both `run` and `human` need of one model: the mesh, its evaluator and
// its valid human segmentations; bad files are recorded, not fatal.
struct Loaded_model
{
  std::unique_ptr<Mesh> mesh;
  std::unique_ptr<MS::Segmentation_evaluator> evaluator;
  std::vector<MS::Segmentation_evaluator::Segmentation> humans;
};

Loaded_model load_model(const psb::Dataset& data, int model, Model_result& r)
{
  Loaded_model l;
  l.mesh = std::make_unique<Mesh>(read_mesh(data.mesh_path(model).string()));
  const auto paths = data.human_segmentations(model);
  if(paths.empty())
    throw std::runtime_error("no human segmentation found for model " + std::to_string(model));
  std::vector<std::vector<std::size_t>> human_ids; // by face index
  for(const auto& p : paths)
    try
    {
      human_ids.push_back(ids_by_face_index(*l.mesh, MS::read_seg(p.string(), num_faces(*l.mesh))));
    }
    catch(const std::exception& e)
    {
      r.problems.push_back(std::string("skipped ") + e.what());
    }
  // --perturb: the model as a scan or a remesh would give it, its human segmentations carried along
  psb::perturb(psb::perturbation(), model, *l.mesh, human_ids);
  r.faces = num_faces(*l.mesh);
  l.evaluator = std::make_unique<MS::Segmentation_evaluator>(*l.mesh);
  for(const auto& ids : human_ids)
    l.humans.push_back(l.evaluator->segmentation(ids));
  r.humans = l.humans.size();
  if(l.humans.empty())
    throw std::runtime_error("no valid human segmentation for model " + std::to_string(model));
  return l;
}

void run_model(const psb::Dataset& data, int model, const std::vector<Run_method>& methods,
               const std::filesystem::path& out, Model_result& r)
{
  r.model = model;
  r.methods.assign(methods.size(), Method_result());
  Loaded_model l;
  try
  {
    l = load_model(data, model, r);
  }
  catch(const std::exception& e)
  {
    r.problems.push_back(e.what());
    r.load_problems = r.problems.size();
    for(Method_result& m : r.methods)
      m.message = std::string("model not loaded: ") + e.what();
    return;
  }
  r.load_problems = r.problems.size();
  if(!psb::perturbation().steps.empty())
    psb::write_file_atomically(out / "perturbed" / (std::to_string(model) + ".off"),
                               [&](std::ostream& o) { psb::write_perturbed_off(o, *l.mesh); });
  r.ok = true;
  for(std::size_t i = 0; i < methods.size(); ++i)
  {
    Method_result& m = r.methods[i];
    try
    {
      m.target = methods[i].by_model ? data.target_segments(model) : 0;
      if(methods[i].by_model && m.target == 0)
        throw std::runtime_error("no count for model " + std::to_string(model) + " in nseg_by_model.txt");
      std::vector<std::size_t> ids;
      m.segments = run_method(*methods[i].method, *l.mesh, ids, m.target, m.timings);
      write_segmentation(out / "seg" / methods[i].name / (std::to_string(model) + ".seg"), *l.mesh, ids);
      const auto s = l.evaluator->segmentation(ids);
      psb::Score_mean mean;
      for(const auto& h : l.humans)
        mean.add(psb::scores_of(l.evaluator->compare(s, h)));
      m.scores = mean.mean();
      m.ok = true;
    }
    catch(const std::exception& e)
    {
      m.message = e.what();
      r.problems.push_back(methods[i].name + ": " + e.what());
    }
    catch(...)
    {
      m.message = "an exception that is not a std::exception";
      r.problems.push_back(methods[i].name + ": " + m.message);
    }
  }
}

// Scores through the pipe of psb_isolation.h, exactly (hexadecimal floats).
void write_scores(psb::Record_writer& w, const psb::Scores& scores)
{
  w.count(scores.cd.has_value()).number(scores.cd.value_or(0));
  for(double v : scores.value)
    w.number(v);
}

psb::Scores read_scores(psb::Record_reader& in)
{
  psb::Scores scores;
  const bool has_cd = in.count() != 0;
  const double cd = in.number();
  if(has_cd)
    scores.cd = cd;
  for(double& v : scores.value)
    v = in.number();
  return scores;
}

// What a Model_result says of the model itself (its files, not a method's result), through the pipe.
void write_model_header(psb::Record_writer& w, const Model_result& r)
{
  w.count(r.faces).count(r.humans).count(r.ok).count(r.load_problems).count(r.problems.size());
  for(const std::string& p : r.problems)
    w.text(p);
}

void read_model_header(psb::Record_reader& in, Model_result& r)
{
  r.faces = in.count();
  r.humans = in.count();
  r.ok = in.count() != 0;
  r.load_problems = in.count();
  r.problems.resize(in.count());
  for(std::string& p : r.problems)
    p = in.text();
}

// A Model_result of one method through the pipe of psb_isolation.h, exactly.
std::string encode(const Model_result& r)
{
  psb::Record_writer w;
  write_model_header(w, r);
  const Method_result& m = r.methods.at(0);
  w.count(m.ok).text(m.message).count(m.segments).count(m.target);
  write_scores(w, m.scores);
  w.count(m.timings.phases().size());
  for(const psb::Phase& p : m.timings.phases())
    w.text(p.name).number(p.wall).number(p.cpu);
  return w.str();
}

Model_result decode(const std::string& bytes)
{
  psb::Record_reader in(bytes);
  Model_result r;
  read_model_header(in, r);
  Method_result m;
  m.ok = in.count() != 0;
  m.message = in.text();
  m.segments = in.count();
  m.target = in.count();
  m.scores = read_scores(in);
  for(std::size_t k = in.count(); k > 0; --k)
  {
    const std::string name = in.text();
    const double wall = in.number();
    m.timings.add(name, wall, in.number());
  }
  r.methods.push_back(m);
  return r;
}

// run_model() with each method in a child process of its own: what a child that crashes or
// times out computed is lost, and the method gets status crashed or timeout, the signal or
// the limit as message. Loading is repeated in each child; its problems are taken once.
void run_model_isolated(const psb::Dataset& data, int model, const std::vector<Run_method>& methods,
                        const std::filesystem::path& out, double timeout, std::size_t memory_mb, Model_result& r)
{
  r.model = model;
  r.methods.assign(methods.size(), Method_result());
  std::vector<std::string> load_problems;
  std::vector<std::vector<std::string>> method_problems(methods.size());
  bool loaded = false;
  for(std::size_t i = 0; i < methods.size(); ++i)
  {
    const psb::Child_outcome child = psb::run_in_child(timeout, memory_mb, [&] {
      // The child is a process of its own: its process clock counts the method alone,
      // with the threads it starts, whatever --jobs is.
      psb::cpu_clock() = psb::Cpu_clock::process;
      Model_result one;
      run_model(data, model, {methods[i]}, out, one);
      return encode(one);
    });
    if(child.status != psb::Child_outcome::finished)
    {
      Method_result& m = r.methods[i];
      m.status = child.status == psb::Child_outcome::timeout ? "timeout" : "crashed";
      m.message = child.message;
      method_problems[i].push_back(methods[i].name + ": " + m.status + ": " + child.message);
      continue;
    }
    const Model_result one = decode(child.output);
    r.methods[i] = one.methods.at(0);
    if(!loaded)
    {
      loaded = true;
      r.faces = one.faces;
      r.humans = one.humans;
      r.ok = one.ok;
      load_problems.assign(one.problems.begin(), one.problems.begin() + std::ptrdiff_t(one.load_problems));
    }
    method_problems[i].assign(one.problems.begin() + std::ptrdiff_t(one.load_problems), one.problems.end());
    Method_result& m = r.methods[i];
    if(memory_mb > 0 && !m.ok && m.message.find("bad_alloc") != std::string::npos)
    {
      // The limit was reached: as much a lost child as a signal, whoever caught the exception.
      m.status = "crashed";
      m.message = "out of memory under --memory " + std::to_string(memory_mb) + " MB (" + m.message + ")";
      method_problems[i] = {methods[i].name + ": crashed: " + m.message};
    }
  }
  r.problems = load_problems;
  r.load_problems = load_problems.size();
  for(const std::vector<std::string>& p : method_problems)
    r.problems.insert(r.problems.end(), p.begin(), p.end());
}

void human_model(const psb::Dataset& data, int model, Model_result& r)
{
  r.model = model;
  try
  {
    const Loaded_model l = load_model(data, model, r);
    if(l.humans.size() < 2)
      throw std::runtime_error("fewer than two valid human segmentations for model " + std::to_string(model));
    // Each human against each other one, both ways; the symmetric metrics are
    // computed once per pair, Rm and Rf swap.
    for(std::size_t i = 0; i < l.humans.size(); ++i)
      for(std::size_t j = i + 1; j < l.humans.size(); ++j)
      {
        psb::Scores s = psb::scores_of(l.evaluator->compare(l.humans[i], l.humans[j]));
        r.human.add(s);
        std::swap(s.value[psb::RM], s.value[psb::RF]);
        r.human.add(s);
      }
    r.ok = true;
  }
  catch(const std::exception& e)
  {
    r.problems.push_back(e.what());
  }
}

// Runs `work` on every model, `jobs` at a time, with a progress line on stderr, then
// `done(i, results)` under the progress lock (results[j] is complete for every j done so far).
// An exception escaping `work` is a problem of that model: it would end the whole run.
template <class Work, class Done>
std::vector<Model_result> for_each_model(const std::vector<int>& models, std::size_t jobs, Work work, Done done_hook)
{
  std::vector<Model_result> results(models.size());
  std::atomic<std::size_t> next(0);
  std::mutex progress_mutex;
  std::size_t done = 0, failed = 0;
  const double start = psb::wall_seconds();
  const bool tty = ::isatty(2) != 0;
  auto worker = [&] {
    for(std::size_t i; (i = next++) < models.size();)
    {
      try
      {
        work(models[i], results[i]);
      }
      catch(const std::exception& e)
      {
        results[i].model = models[i];
        results[i].problems.push_back(std::string("failed: ") + e.what());
      }
      catch(...)
      {
        results[i].model = models[i];
        results[i].problems.push_back("failed: an exception that is not a std::exception");
      }
      const std::lock_guard<std::mutex> lock(progress_mutex);
      done_hook(i, results);
      ++done;
      if(!results[i].problems.empty())
        ++failed;
      std::cerr << (tty ? "\r" : "") << "[" << done << "/" << models.size() << "] model " << models[i] << " ("
                << psb::category_of(models[i]) << "), " << failed << " with problems, "
                << psb::format(psb::wall_seconds() - start, 1) << " s" << (tty ? "   " : "\n") << std::flush;
    }
  };
  std::vector<std::thread> threads;
  for(std::size_t t = 1; t < jobs && t < models.size(); ++t)
    threads.emplace_back(worker);
  worker();
  for(std::thread& t : threads)
    t.join();
  if(tty)
    std::cerr << "\n";
  return results;
}

std::vector<int> selected_models(const psb::Dataset& data, const Arguments& args)
{
  std::vector<int> models = data.models();
  if(args.has("--ids"))
  {
    const std::vector<int> wanted = psb::parse_ids(args.get("--ids", ""));
    // Requested ids without a mesh stay in the list so that they are reported.
    models = wanted;
  }
  if(models.empty())
    throw std::runtime_error(data.root().string() + ": no model selected");
  return models;
}

std::string command_line(int argc, char** argv)
{
  std::string s = "psb_benchmark";
  for(int i = 1; i < argc; ++i)
    s += std::string(" ") + argv[i];
  return s;
}

void print_problems(std::ostream& out, const std::vector<Model_result>& results)
{
  std::size_t models_with_problems = 0, problems = 0;
  for(const Model_result& r : results)
  {
    if(!r.problems.empty())
      ++models_with_problems;
    problems += r.problems.size();
  }
  out << "\nProblems: " << problems << " in " << models_with_problems << " of " << results.size() << " models.\n";
  for(const Model_result& r : results)
    for(const std::string& p : r.problems)
      out << "- model " << r.model << ": " << p << "\n";
}

// results.csv: a row per method for each model with done[i]; the rows of a method that failed
// say "error" and why.
void write_results_csv(const std::filesystem::path& path, const std::vector<Run_method>& methods,
                       const std::vector<Model_result>& results, const std::vector<char>& done)
{
  psb::write_file_atomically(path, [&](std::ostream& o) {
    o << "model,category,method,status,faces,humans,target,segments,cd";
    for(int m = 0; m < psb::NUMBER_OF_METRICS; ++m)
      o << "," << psb::metric_key(m);
    o << ",wall_total,cpu_total,message\n";
    for(std::size_t j = 0; j < results.size(); ++j)
      for(std::size_t i = 0; i < methods.size() && done[j]; ++i)
      {
        const Model_result& r = results[j];
        const Method_result m = i < r.methods.size() ? r.methods[i] : Method_result();
        o << r.model << "," << psb::category_of(r.model) << "," << methods[i].name << ","
          << (m.ok ? "ok" : m.status.empty() ? "error" : m.status) << "," << r.faces << "," << r.humans << "," << m.target << ","
          << m.segments << "," << (m.ok ? psb::csv_number(m.scores.cd) : "");
        for(int k = 0; k < psb::NUMBER_OF_METRICS; ++k)
          o << "," << (m.ok ? psb::csv_number(m.scores.value[k]) : "");
        double w = 0, c = 0;
        for(const psb::Phase& p : m.timings.phases())
          if(p.name == "total")
          {
            w = p.wall;
            c = p.cpu;
          }
        std::string message = m.message;
        if(message.empty() && !m.ok)
          for(const std::string& p : r.problems)
            message += (message.empty() ? "" : "; ") + p;
        o << "," << psb::csv_number(w) << "," << psb::csv_number(c) << "," << psb::csv_field(message) << "\n";
      }
  });
}

// --perturb and --seed, for the models run next. With `seed_list` (folds), --seed may list
// several seeds ("1-3", "1,4"); they are returned in increasing order without repeats, the
// first one set. Without --perturb: no seed.
std::vector<std::uint64_t> set_perturbation(const Arguments& args, bool seed_list = false)
{
  if(!args.has("--perturb"))
  {
    if(args.has("--seed"))
      throw Usage_error("--seed goes with --perturb");
    return {};
  }
  std::vector<std::uint64_t> seeds;
  if(seed_list && args.get("--seed", "").find_first_of(",-") != std::string::npos)
  {
    try
    {
      for(int seed : psb::parse_ids(args.get("--seed", "")))
        seeds.push_back(std::uint64_t(seed));
    }
    catch(const std::invalid_argument&)
    {
      throw Usage_error("--seed needs a seed or a list of seeds (1-3,7), not '" + args.get("--seed", "") + "'");
    }
  }
  else
    seeds.push_back(args.get_count("--seed", 1, 0));
  try
  {
    psb::perturbation() = psb::parse_perturbation(args.get("--perturb", ""), seeds.front());
    return seeds;
  }
  catch(const std::invalid_argument& e)
  {
    throw Usage_error(e.what());
  }
}

int run(const Arguments& args, const std::string& command)
{
  if(!args.positional().empty())
    throw Usage_error("run takes no positional argument");
  if(!args.has("--data"))
    throw Usage_error("run needs --data DIR");
  const psb::Dataset data(args.get("--data", ""));
  const std::vector<Run_method> methods = parse_methods(args.get("--methods", "sdf,sdf-k,none"));
  const std::size_t jobs = args.get_count("--jobs", 1, 1);
  const std::filesystem::path out = args.get("--out", "psb_results");
  if(args.has("--set"))
    psb::parse_saliency_overrides(args.get("--set", ""));
  const double timeout = double(args.get_count("--timeout", 600, 0));
  const std::size_t memory_mb = args.get_count("--memory", 0, 0);
  set_perturbation(args);
  const std::vector<int> models = selected_models(data, args);

  const double wall0 = psb::wall_seconds();
  // results.csv is rewritten (atomically) after each model: a run that is killed keeps the
  // rows of the models done.
  std::vector<char> done(models.size(), 0);
  const std::vector<Model_result> results = for_each_model(
    models, jobs,
    [&](int model, Model_result& r) { run_model_isolated(data, model, methods, out, timeout, memory_mb, r); },
    [&](std::size_t i, const std::vector<Model_result>& so_far) {
      done[i] = 1;
      try
      {
        write_results_csv(out / "results.csv", methods, so_far, done);
      }
      catch(const std::exception& e)
      {
        std::cerr << "psb_benchmark: " << e.what() << "\n";
      }
    });
  const double wall = psb::wall_seconds() - wall0;

  // Mean over models, overall and per category, per method.
  // Categories of the models that loaded; a method failing on all of them shows "-".
  std::vector<std::string> categories;
  for(const Model_result& r : results)
    if(r.ok && std::find(categories.begin(), categories.end(), psb::category_of(r.model)) == categories.end())
      categories.push_back(psb::category_of(r.model));
  std::vector<psb::Score_mean> overall(methods.size());
  std::vector<std::map<std::string, psb::Score_mean>> by_category(methods.size());
  for(const Model_result& r : results)
    for(std::size_t i = 0; i < methods.size(); ++i)
      if(r.methods[i].ok)
      {
        overall[i].add(r.methods[i].scores);
        by_category[i][psb::category_of(r.model)].add(r.methods[i].scores);
      }

  std::ostringstream report;
  report << "# Princeton Segmentation Benchmark\n\nCommand: `" << command << "`\n\n"
         << models.size() << " models, " << jobs << " job(s), " << psb::format(wall, 1)
         << " s wall. Each number is the mean over models of the mean over the model's human\n"
         << "segmentations (CD over the defined values); lower is better. 1-RI is exact,\n"
         << "1-RI (bench) divides by n*floor((n-1)/2) as the benchmark's program does.\n\n## Overall\n\n";
  psb::Table summary(psb::score_header("method"));
  for(std::size_t i = 0; i < methods.size(); ++i)
    summary.add_row(psb::score_row(methods[i].name, overall[i]));
  summary.print(report);
  report << "\n## Per category\n\n";
  psb::Table per_category(psb::score_header("category / method"));
  for(const std::string& c : categories)
    for(std::size_t i = 0; i < methods.size(); ++i)
      per_category.add_row(psb::score_row(c + " / " + methods[i].name, by_category[i][c]));
  per_category.print(report);

  report << "\n## Per model: segments, wall and CPU seconds (total)\n\n";
  std::vector<std::string> header = {"model", "category", "faces"};
  for(const Run_method& m : methods)
    for(const char* column : {" segs", " wall", " cpu"})
      header.push_back(m.name + column);
  psb::Table timing(header);
  std::vector<double> wall_sum(methods.size(), 0.), cpu_sum(methods.size(), 0.);
  for(const Model_result& r : results)
  {
    std::vector<std::string> row = {std::to_string(r.model), psb::category_of(r.model), std::to_string(r.faces)};
    for(std::size_t i = 0; i < methods.size(); ++i)
    {
      const Method_result& m = r.methods[i];
      double w = 0, c = 0;
      for(const psb::Phase& p : m.timings.phases())
        if(p.name == "total")
        {
          w = p.wall;
          c = p.cpu;
        }
      wall_sum[i] += w;
      cpu_sum[i] += c;
      row.push_back(m.ok ? std::to_string(m.segments) : "fail");
      row.push_back(m.ok ? psb::format(w, 2) : "-");
      row.push_back(m.ok ? psb::format(c, 2) : "-");
    }
    timing.add_row(row);
  }
  std::vector<std::string> total_row = {"total", "", ""};
  for(std::size_t i = 0; i < methods.size(); ++i)
  {
    total_row.push_back("");
    total_row.push_back(psb::format(wall_sum[i], 1));
    total_row.push_back(psb::format(cpu_sum[i], 1));
  }
  timing.add_row(total_row);
  timing.print(report);
  print_problems(report, results);
  std::cout << report.str();

  psb::write_file_atomically(out / "results.md", [&](std::ostream& o) { o << report.str(); });
  write_results_csv(out / "results.csv", methods, results, std::vector<char>(results.size(), 1));
  psb::write_file_atomically(out / "timings.csv", [&](std::ostream& o) {
    o << "model,method,phase,wall,cpu\n";
    for(const Model_result& r : results)
      for(std::size_t i = 0; i < methods.size(); ++i)
        for(const psb::Phase& p : r.methods[i].timings.phases())
          o << r.model << "," << methods[i].name << "," << psb::csv_field(p.name) << "," << psb::csv_number(p.wall)
            << "," << psb::csv_number(p.cpu) << "\n";
  });
  psb::write_file_atomically(out / "summary.csv", [&](std::ostream& o) {
    o << "method,category,models,cd_models,cd";
    for(int m = 0; m < psb::NUMBER_OF_METRICS; ++m)
      o << "," << psb::metric_key(m);
    o << "\n";
    for(std::size_t i = 0; i < methods.size(); ++i)
    {
      auto line = [&](const std::string& category, const psb::Score_mean& mean) {
        const psb::Scores s = mean.mean();
        o << methods[i].name << "," << category << "," << mean.count() << "," << mean.cd_count() << ","
          << psb::csv_number(s.cd);
        for(int m = 0; m < psb::NUMBER_OF_METRICS; ++m)
          o << "," << (mean.count() ? psb::csv_number(s.value[m]) : "");
        o << "\n";
      };
      line("all", overall[i]);
      for(const std::string& c : categories)
        line(c, by_category[i][c]);
    }
  });
  std::cerr << "results in " << out.string() << "/ (results.md, results.csv, summary.csv, timings.csv, seg/)\n";
  return 0;
}

// human_model() in a child process of its own, as run_model_isolated() runs the methods: a crash
// while the model is loaded or perturbed (CGAL 5.5.1's isotropic_remeshing() on models 284 and
// 302 at 0.5 mean edge lengths) is a problem of that model, not the end of `human` or `folds`.
void human_model_isolated(const psb::Dataset& data, int model, Model_result& r)
{
  r.model = model;
  const psb::Child_outcome child = psb::run_in_child(0, 0, [&] {
    Model_result one;
    human_model(data, model, one);
    psb::Record_writer w;
    write_model_header(w, one);
    write_scores(w, one.human.mean());
    return w.str();
  });
  if(child.status != psb::Child_outcome::finished)
  {
    r.child_lost = true;
    r.problems.push_back(std::string("human segmentations: ") +
                         (child.status == psb::Child_outcome::timeout ? "timeout: " : "crashed: ") + child.message);
    return;
  }
  psb::Record_reader in(child.output);
  read_model_header(in, r);
  const psb::Scores mean = read_scores(in);
  if(r.ok)
    r.human.add(mean); // one term: its mean is the child's, bit for bit
}

// The human-vs-human scores of every model (the `human` sub-command's per-model row).
std::vector<Model_result> human_results(const psb::Dataset& data, const std::vector<int>& models, std::size_t jobs)
{
  return for_each_model(models, jobs, [&](int model, Model_result& r) { human_model_isolated(data, model, r); },
                        [](std::size_t, const std::vector<Model_result>&) {});
}

int human(const Arguments& args, const std::string& command)
{
  if(!args.positional().empty())
    throw Usage_error("human takes no positional argument");
  if(!args.has("--data"))
    throw Usage_error("human needs --data DIR");
  const psb::Dataset data(args.get("--data", ""));
  const std::size_t jobs = args.get_count("--jobs", 1, 1);
  set_perturbation(args); // people's agreement on the perturbed faces
  const std::vector<int> models = selected_models(data, args);

  const double wall0 = psb::wall_seconds();
  const std::vector<Model_result> results = human_results(data, models, jobs);
  const double wall = psb::wall_seconds() - wall0;

  std::vector<std::string> categories;
  psb::Score_mean overall;
  std::map<std::string, psb::Score_mean> by_category;
  for(const Model_result& r : results)
    if(r.ok)
    {
      const std::string c = psb::category_of(r.model);
      if(std::find(categories.begin(), categories.end(), c) == categories.end())
        categories.push_back(c);
      overall.add(r.human.mean());
      by_category[c].add(r.human.mean());
    }

  std::ostringstream report;
  report << "# Human segmentations against each other\n\nCommand: `" << command << "`\n\n"
         << models.size() << " models, " << psb::format(wall, 1)
         << " s wall. Per model: mean over the ordered pairs of distinct human segmentations;\n"
         << "then mean over models.\n\n";
  psb::Table table(psb::score_header("category"));
  table.add_row(psb::score_row("Overall", overall));
  for(const std::string& c : categories)
    table.add_row(psb::score_row(c, by_category[c]));
  table.print(report);
  print_problems(report, results);
  std::cout << report.str();
  if(args.has("--out"))
  {
    const std::filesystem::path out = args.get("--out", "");
    psb::write_file_atomically(out / "human.md", [&](std::ostream& o) { o << report.str(); });
    psb::write_file_atomically(out / "human.csv", [&](std::ostream& o) {
      o << "model,category,status,humans,cd";
      for(int m = 0; m < psb::NUMBER_OF_METRICS; ++m)
        o << "," << psb::metric_key(m);
      o << ",message\n";
      for(const Model_result& r : results)
      {
        const psb::Scores s = r.human.mean();
        o << r.model << "," << psb::category_of(r.model) << "," << (r.ok ? "ok" : "error") << "," << r.humans
          << "," << (r.ok ? psb::csv_number(s.cd) : "");
        for(int m = 0; m < psb::NUMBER_OF_METRICS; ++m)
          o << "," << (r.ok ? psb::csv_number(s.value[m]) : "");
        std::string message;
        for(const std::string& p : r.problems)
          message += (message.empty() ? "" : "; ") + p;
        o << "," << psb::csv_field(message) << "\n";
      }
    });
  }
  return 0;
}

// ---------------------------------------------------------------- folds

std::vector<std::string> split_candidates(const std::string& text)
{
  std::vector<std::string> result;
  std::size_t start = 0;
  while(start <= text.size())
  {
    const std::size_t end = std::min(text.find(';', start), text.size());
    const std::string item = text.substr(start, end - start);
    result.push_back(item == "defaults" ? std::string() : item);
    start = end + 1;
  }
  return result;
}

int metric_by_key(const std::string& key)
{
  for(int m = 0; m < psb::NUMBER_OF_METRICS; ++m)
    if(key == psb::metric_key(m))
      return m;
  throw Usage_error("unknown metric '" + key + "' (known: hd, rm, rf, ri, ri_benchmark, gce, lce, gce_faces, lce_faces)");
}

int folds(const Arguments& args, const std::string& command)
{
  if(!args.positional().empty())
    throw Usage_error("folds takes no positional argument");
  if(!args.has("--data"))
    throw Usage_error("folds needs --data DIR");
  const psb::Dataset data(args.get("--data", ""));
  const std::vector<Run_method> methods = parse_methods(args.get("--methods", "saliency,saliency-k"));
  const std::vector<std::string> candidates = split_candidates(args.get("--candidates", "defaults"));
  const int metric = metric_by_key(args.get("--metric", "ri"));
  const std::size_t jobs = args.get_count("--jobs", 1, 1);
  const std::filesystem::path out = args.get("--out", "psb_folds");
  const std::string base = args.get("--set", "");
  const double timeout = double(args.get_count("--timeout", 600, 0));
  const std::size_t memory_mb = args.get_count("--memory", 0, 0);
  // Each seed perturbs every model anew: the rows are the models once per seed, and a model's
  // rows stay in its fold.
  std::vector<std::uint64_t> seeds = set_perturbation(args, true);
  const bool several_seeds = seeds.size() > 1;
  if(seeds.empty())
    seeds.push_back(0); // no perturbation: one pass
  const std::vector<int> models = selected_models(data, args);
  std::vector<int> rows;
  for(std::size_t k = 0; k < seeds.size(); ++k)
    rows.insert(rows.end(), models.begin(), models.end());
  auto set_seed = [&](std::size_t k) {
    if(several_seeds)
      psb::perturbation().seed = seeds[k];
  };
  for(const std::string& c : candidates) // reject a bad candidate before any work
  {
    psb::saliency_overrides().clear();
    psb::parse_saliency_overrides(base);
    psb::parse_saliency_overrides(c);
  }
  auto label = [&](std::size_t c) { return candidates[c].empty() ? std::string("defaults") : candidates[c]; };

  const double wall0 = psb::wall_seconds();
  psb::Candidate_scores scores(candidates.size());
  std::vector<std::string> problems;
  // "WHO[, seedS], model N: TEXT", for a candidate's results and for people's alike
  const auto add_problem = [&](const std::string& who, std::size_t k, int model, const std::string& text) {
    problems.push_back(who + (several_seeds ? ", seed" + std::to_string(seeds[k]) : std::string()) + ", model " +
                       std::to_string(model) + ": " + text);
  };
  for(std::size_t c = 0; c < candidates.size(); ++c)
  {
    psb::saliency_overrides().clear();
    psb::parse_saliency_overrides(base);
    psb::parse_saliency_overrides(candidates[c]);
    scores[c].assign(methods.size(), std::vector<std::optional<psb::Scores>>(rows.size()));
    for(std::size_t k = 0; k < seeds.size(); ++k)
    {
      set_seed(k);
      const std::string seed_name = several_seeds ? "seed" + std::to_string(seeds[k]) : std::string();
      std::cerr << "candidate " << c + 1 << "/" << candidates.size() << ": " << label(c)
                << (several_seeds ? ", " + seed_name : std::string()) << "\n";
      std::filesystem::path dir = out / ("candidate" + std::to_string(c + 1));
      if(several_seeds)
        dir /= seed_name;
      const std::vector<Model_result> results = for_each_model(
        models, jobs,
        [&](int model, Model_result& r) { run_model_isolated(data, model, methods, dir, timeout, memory_mb, r); },
        [](std::size_t, const std::vector<Model_result>&) {});
      write_results_csv(dir / "results.csv", methods, results, std::vector<char>(results.size(), 1));
      for(std::size_t i = 0; i < models.size(); ++i)
      {
        for(std::size_t m = 0; m < methods.size(); ++m)
          if(i < results.size() && m < results[i].methods.size() && results[i].methods[m].ok)
            scores[c][m][k * models.size() + i] = results[i].methods[m].scores;
        for(const std::string& p : results[i].problems)
          add_problem(label(c), k, models[i], p);
      }
    }
  }
  std::cerr << "human segmentations against each other\n";
  std::vector<Model_result> humans;
  for(std::size_t k = 0; k < seeds.size(); ++k)
  {
    set_seed(k);
    const std::vector<Model_result> h = human_results(data, models, jobs);
    // the models whose child was lost (the other problems of people's files are the methods' too)
    for(std::size_t i = 0; i < h.size(); ++i)
      if(h[i].child_lost)
        add_problem("people", k, models[i], h[i].problems.back());
    humans.insert(humans.end(), h.begin(), h.end());
  }
  const psb::Fold_selection selection = psb::select_by_folds(rows, scores, metric);
  const double wall = psb::wall_seconds() - wall0;

  psb::Score_mean human_overall;
  std::map<std::string, psb::Score_mean> human_by_category;
  std::vector<std::string> categories;
  for(std::size_t i = 0; i < rows.size(); ++i)
  {
    const std::string c = psb::category_of(rows[i]);
    if(std::find(categories.begin(), categories.end(), c) == categories.end())
      categories.push_back(c);
    if(humans[i].ok)
    {
      human_overall.add(humans[i].human.mean());
      human_by_category[c].add(humans[i].human.mean());
    }
  }

  std::ostringstream report;
  report << "# Cross-validation over five folds\n\nCommand: `" << command << "`\n\n" << models.size()
         << " models, " << (several_seeds ? "each perturbed with " + std::to_string(seeds.size()) + " seeds (a row per model and seed), " : std::string())
         << candidates.size() << " candidate(s), " << jobs << " job(s), " << psb::format(wall, 1)
         << " s wall. Fold j: (id - 1) % 20 is 2j or 2j + 1 (mod 5 on a full download). For each fold, the\n"
         << "candidate with the least mean " << psb::metric_header(metric)
         << " over the listed methods on the other four folds is scored on the fold.\n\n"
         << "## Candidates on all models (in sample)\n\n";
  psb::Table in_sample(psb::headline_header("candidate / method"));
  for(std::size_t c = 0; c < candidates.size(); ++c)
    for(std::size_t m = 0; m < methods.size(); ++m)
    {
      psb::Score_mean mean;
      for(const auto& s : scores[c][m])
        if(s) mean.add(*s);
      in_sample.add_row(psb::headline_row(label(c) + " / " + methods[m].name, mean));
    }
  in_sample.print(report);

  report << "\n## Choice per fold\n\n";
  std::vector<std::string> fold_header = {"fold", "chosen on the other folds", "their mean"};
  for(const Run_method& m : methods)
    fold_header.push_back(m.name + " in fold");
  psb::Table fold_table(fold_header);
  for(int j = 0; j < psb::number_of_folds; ++j)
  {
    std::vector<std::string> row = {std::to_string(j), label(selection.chosen[j]),
                                    psb::format(selection.chosen_on_others[j], 4)};
    for(std::size_t m = 0; m < methods.size(); ++m)
      row.push_back(psb::format(selection.in_fold[j][m], 4));
    fold_table.add_row(row);
  }
  fold_table.print(report);

  if(candidates.size() > 2)
  {
    // Each change judged alone: chosen per fold between the first candidate and it.
    report << "\n## Each candidate against the first, out of fold\n\n"
           << "Per fold, the better of `" << label(0) << "` and the candidate on the other four folds. Folds: how\n"
           << "many of the five chose the candidate; categories: in how many its out-of-fold "
           << psb::metric_header(metric) << " (mean over the methods)\nis lower / higher than the first's.\n\n";
    std::vector<std::string> header = {"candidate", "folds"};
    for(const Run_method& m : methods)
      for(const char* metric_name : {" CD", " HD", " 1-RI", " GCE", " LCE"})
        header.push_back(m.name + metric_name);
    header.push_back("categories better / worse");
    psb::Table pairs(header);
    const psb::Fold_selection first = psb::select_by_folds(rows, psb::candidates_among(scores, {0}), metric);
    for(std::size_t c = 1; c < candidates.size(); ++c)
    {
      const psb::Fold_selection pair = psb::select_by_folds(rows, psb::candidates_among(scores, {0, c}), metric);
      std::vector<std::string> row = {label(c), std::to_string(std::count(pair.chosen.begin(), pair.chosen.end(), 1u))};
      for(std::size_t m = 0; m < methods.size(); ++m)
      {
        const psb::Scores v = pair.overall[m].mean();
        row.push_back(psb::format(v.cd, 4));
        for(int k : {psb::HD, psb::RI, psb::GCE, psb::LCE})
          row.push_back(psb::format(v.value[k], 4));
      }
      int better = 0, worse = 0;
      for(const std::string& category : categories)
      {
        double d = 0;
        for(std::size_t m = 0; m < methods.size(); ++m)
          d += pair.by_category[m].at(category).mean().value[metric] - first.by_category[m].at(category).mean().value[metric];
        better += d < -1e-12;
        worse += d > 1e-12;
      }
      row.push_back(std::to_string(better) + " / " + std::to_string(worse));
      pairs.add_row(row);
    }
    pairs.print(report);
  }

  report << "\n## Out of fold\n\n";
  psb::Table oof(psb::headline_header("method"));
  for(std::size_t m = 0; m < methods.size(); ++m)
    oof.add_row(psb::headline_row(methods[m].name, selection.overall[m]));
  oof.add_row(psb::headline_row("people (human)", human_overall));
  oof.print(report);

  report << "\n## Per category, out of fold, against people (" << psb::metric_header(metric) << ")\n\n";
  std::vector<std::string> category_header = {"category", "models", "people"};
  for(const Run_method& m : methods)
  {
    category_header.push_back(m.name);
    category_header.push_back("gap");
  }
  psb::Table per_category(category_header);
  auto category_row = [&](const std::string& name, const psb::Score_mean& people,
                          const std::vector<const psb::Score_mean*>& method_means) {
    const double h = people.count() > 0 ? people.mean().value[metric] : std::numeric_limits<double>::quiet_NaN();
    std::vector<std::string> row = {name, std::to_string(method_means.empty() ? 0 : method_means[0]->count()),
                                    psb::format(h, 3)};
    for(const psb::Score_mean* mean : method_means)
    {
      const double v = mean->count() > 0 ? mean->mean().value[metric] : std::numeric_limits<double>::quiet_NaN();
      row.push_back(psb::format(v, 3));
      row.push_back((v - h >= 0 ? "+" : "") + psb::format(v - h, 3));
    }
    return row;
  };
  {
    std::vector<const psb::Score_mean*> means;
    for(const auto& mean : selection.overall) means.push_back(&mean);
    per_category.add_row(category_row("Overall", human_overall, means));
  }
  for(const std::string& c : categories)
  {
    std::vector<const psb::Score_mean*> means;
    for(auto& by : selection.by_category) means.push_back(&by.at(c));
    per_category.add_row(category_row(c, human_by_category[c], means));
  }
  per_category.print(report);
  report << "\nProblems: " << problems.size() << ".\n";
  for(const std::string& p : problems)
    report << "- " << p << "\n";
  std::cout << report.str();

  psb::write_file_atomically(out / "folds.md", [&](std::ostream& o) { o << report.str(); });
  psb::write_file_atomically(out / "folds.csv", [&](std::ostream& o) {
    o << "fold,candidate,settings,mean_other_folds";
    for(const Run_method& m : methods)
      o << "," << m.name << "_in_fold";
    o << "\n";
    for(int j = 0; j < psb::number_of_folds; ++j)
    {
      o << j << "," << selection.chosen[j] + 1 << "," << psb::csv_field(label(selection.chosen[j])) << ","
        << psb::csv_number(selection.chosen_on_others[j]);
      for(std::size_t m = 0; m < methods.size(); ++m)
        o << "," << psb::csv_number(selection.in_fold[j][m]);
      o << "\n";
    }
  });
  psb::write_file_atomically(out / "out_of_fold.csv", [&](std::ostream& o) {
    o << "method,category,models,cd";
    for(int m = 0; m < psb::NUMBER_OF_METRICS; ++m)
      o << "," << psb::metric_key(m);
    o << ",human_cd";
    for(int m = 0; m < psb::NUMBER_OF_METRICS; ++m)
      o << ",human_" << psb::metric_key(m);
    o << "\n";
    auto line = [&](const std::string& method, const std::string& category, const psb::Score_mean& mean,
                    const psb::Score_mean& people) {
      const psb::Scores s = mean.mean(), h = people.mean();
      o << method << "," << category << "," << mean.count() << "," << psb::csv_number(s.cd);
      for(int m = 0; m < psb::NUMBER_OF_METRICS; ++m)
        o << "," << psb::csv_number(s.value[m]);
      o << "," << psb::csv_number(h.cd);
      for(int m = 0; m < psb::NUMBER_OF_METRICS; ++m)
        o << "," << psb::csv_number(h.value[m]);
      o << "\n";
    };
    for(std::size_t m = 0; m < methods.size(); ++m)
    {
      line(methods[m].name, "all", selection.overall[m], human_overall);
      for(const std::string& c : categories)
        line(methods[m].name, c, selection.by_category[m].at(c), human_by_category[c]);
    }
  });
  std::cerr << "results in " << out.string() << "/ (folds.md, folds.csv, out_of_fold.csv, candidate*/results.csv and seg/)\n";
  return 0;
}

} // namespace

int main(int argc, char** argv)
{
  try
  {
    if(argc < 2)
      throw Usage_error("no sub-command");
    const std::string command = argv[1];
    if(command == "evaluate")
      return evaluate(Arguments(argc, argv, 2, {}));
    if(command == "segment")
      return segment(Arguments(argc, argv, 2, {"--method", "--segments", "--set"}));
    if(command == "run")
      return run(Arguments(argc, argv, 2, {"--data", "--ids", "--methods", "--jobs", "--out", "--set", "--timeout", "--memory",
                                           "--perturb", "--seed"}),
                 command_line(argc, argv));
    if(command == "human")
      return human(Arguments(argc, argv, 2, {"--data", "--ids", "--jobs", "--out", "--perturb", "--seed"}),
                   command_line(argc, argv));
    if(command == "folds")
      return folds(Arguments(argc, argv, 2, {"--data", "--ids", "--methods", "--candidates", "--metric", "--jobs",
                                             "--out", "--set", "--timeout", "--memory", "--perturb", "--seed"}),
                   command_line(argc, argv));
    if(command == "--help" || command == "-h" || command == "help")
    {
      std::cout << usage_text;
      return 0;
    }
    throw Usage_error("unknown sub-command '" + command + "'");
  }
  catch(const Usage_error& e)
  {
    std::cerr << "psb_benchmark: " << e.what() << "\n\n" << usage_text;
    return 2;
  }
  catch(const std::exception& e)
  {
    std::cerr << "psb_benchmark: " << e.what() << "\n";
    return 1;
  }
}
