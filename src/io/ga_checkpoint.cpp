#include "io/ga_checkpoint.hpp"

#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>

#include "io/atomic_file.hpp"
#include "io/input_file.hpp"

namespace pdw::io {

using nlohmann::json;

namespace {

// ---- writing -------------------------------------------------------------------------------

json number(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return v;
}

json numbers(const std::vector<double>& v) {
  json a = json::array();
  for (double x : v) a.push_back(number(x));
  return a;
}

std::string hex64(std::uint64_t v) {
  char buf[24];
  std::snprintf(buf, sizeof buf, "0x%016" PRIx64, v);
  return buf;
}

json individual_json(const ga::Individual& ind) {
  return {{"genes", numbers(ind.genes)},
          {"fitness", number(ind.evaluation.fitness)},
          {"metrics", numbers(ind.evaluation.metrics)},
          {"outcome", ind.evaluation.outcome},
          {"failed", ind.evaluation.failed}};
}

json stats_json(const ga::GenerationStats& s) {
  return {{"generation", s.generation},
          {"stage", s.stage},
          {"stage_name", s.stage_name},
          {"best", number(s.best)},
          {"mean", number(s.mean)},
          {"std", number(s.std)},
          {"best_metrics", numbers(s.best_metrics)},
          {"outcome_counts", s.outcome_counts},
          {"failures", s.failures},
          {"evaluations", s.evaluations},
          {"total_evaluations", s.total_evaluations},
          {"advanced", s.advanced}};
}

// ---- reading: every accessor names the JSON path of what it reads ---------------------------

struct CheckpointReader {
  const json& j;
  std::string path;

  [[noreturn]] void fail(const std::string& expected) const {
    throw std::runtime_error("GA checkpoint: " + path + " = " + j.dump().substr(0, 80) + ", expected " + expected);
  }
  CheckpointReader at(const std::string& key) const {
    if (!j.is_object()) fail("an object");
    const auto it = j.find(key);
    if (it == j.end()) throw std::runtime_error("GA checkpoint: " + path + " has no key '" + key + "'");
    return {*it, path + "." + key};
  }
  CheckpointReader at(std::size_t i) const { return {j[i], path + "[" + std::to_string(i) + "]"}; }
  std::size_t size() const {
    if (!j.is_array()) fail("an array");
    return j.size();
  }
  double real() const {
    if (j.is_number()) return j.get<double>();
    if (j.is_string()) {
      const auto& s = j.get_ref<const std::string&>();
      if (s == "nan") return std::numeric_limits<double>::quiet_NaN();
      if (s == "inf") return std::numeric_limits<double>::infinity();
      if (s == "-inf") return -std::numeric_limits<double>::infinity();
    }
    fail("a number or \"inf\", \"-inf\", \"nan\"");
  }
  std::uint64_t count() const {
    if (!j.is_number_unsigned()) fail("an unsigned integer");
    return j.get<std::uint64_t>();
  }
  std::size_t index() const { return static_cast<std::size_t>(count()); }
  int integer() const {
    if (!j.is_number_integer()) fail("an integer");
    return j.get<int>();
  }
  bool boolean() const {
    if (!j.is_boolean()) fail("true or false");
    return j.get<bool>();
  }
  std::string text() const {
    if (!j.is_string()) fail("a string");
    return j.get<std::string>();
  }
  std::uint64_t hex() const {
    const std::string s = text();
    std::uint64_t v = 0;
    if (s.size() != 18 || s.compare(0, 2, "0x") != 0 || std::sscanf(s.c_str() + 2, "%" SCNx64, &v) != 1)
      fail("a hex string 0x followed by 16 digits");
    return v;
  }
  std::vector<double> reals() const {
    std::vector<double> v(size());
    for (std::size_t i = 0; i < v.size(); ++i) v[i] = at(i).real();
    return v;
  }
  std::vector<std::uint64_t> counts() const {
    std::vector<std::uint64_t> v(size());
    for (std::size_t i = 0; i < v.size(); ++i) v[i] = at(i).count();
    return v;
  }
  std::vector<std::string> texts() const {
    std::vector<std::string> v(size());
    for (std::size_t i = 0; i < v.size(); ++i) v[i] = at(i).text();
    return v;
  }
};

ga::Individual read_individual(const CheckpointReader& r) {
  ga::Individual ind;
  ind.genes = r.at("genes").reals();
  ind.evaluation.fitness = r.at("fitness").real();
  ind.evaluation.metrics = r.at("metrics").reals();
  ind.evaluation.outcome = r.at("outcome").integer();
  ind.evaluation.failed = r.at("failed").boolean();
  return ind;
}

ga::GenerationStats read_stats(const CheckpointReader& r) {
  ga::GenerationStats s;
  s.generation = r.at("generation").index();
  s.stage = r.at("stage").index();
  s.stage_name = r.at("stage_name").text();
  s.best = r.at("best").real();
  s.mean = r.at("mean").real();
  s.std = r.at("std").real();
  s.best_metrics = r.at("best_metrics").reals();
  s.outcome_counts = r.at("outcome_counts").counts();
  s.failures = r.at("failures").count();
  s.evaluations = r.at("evaluations").count();
  s.total_evaluations = r.at("total_evaluations").count();
  s.advanced = r.at("advanced").boolean();
  return s;
}

// Structural checks so a damaged checkpoint fails here, not inside next_generation().
void check_consistent(const ga::GaState& s) {
  auto bad = [](const std::string& what) { throw std::runtime_error("GA checkpoint: " + what); };
  if (s.population.empty()) bad("population is empty");
  // The gene count most individuals have: a damaged one is blamed, not the first one's neighbours.
  std::map<std::size_t, std::size_t> lengths;
  for (const auto& ind : s.population) ++lengths[ind.genes.size()];
  const std::size_t d = std::max_element(lengths.begin(), lengths.end(), [](const auto& a, const auto& b) {
                          return a.second < b.second;
                        })->first;
  const std::string as_most = " (as " + std::to_string(lengths[d]) + " of the " + std::to_string(s.population.size()) +
                              " individuals have)";
  const std::size_t outcomes = s.outcome_names.size();
  auto check_individual = [&](const ga::Individual& ind, const std::string& where) {
    if (ind.genes.size() != d)
      bad(where + " has " + std::to_string(ind.genes.size()) + " genes, expected " + std::to_string(d) + as_most);
    if (ind.evaluation.metrics.size() != s.metric_names.size())
      bad(where + " has " + std::to_string(ind.evaluation.metrics.size()) + " metrics, expected " +
          std::to_string(s.metric_names.size()));
    if (ind.evaluation.outcome < 0 || static_cast<std::size_t>(ind.evaluation.outcome) >= outcomes)
      bad(where + " has outcome " + std::to_string(ind.evaluation.outcome) + ", expected 0.." + std::to_string(outcomes - 1));
  };
  for (std::size_t i = 0; i < s.population.size(); ++i) check_individual(s.population[i], "population[" + std::to_string(i) + "]");
  if (s.best_per_stage.size() != s.stage + 1)
    bad("best_per_stage has " + std::to_string(s.best_per_stage.size()) + " entries, expected stage + 1 = " +
        std::to_string(s.stage + 1));
  for (std::size_t i = 0; i < s.best_per_stage.size(); ++i)
    check_individual(s.best_per_stage[i].individual, "best_per_stage[" + std::to_string(i) + "]");
  if (s.outcome_totals.size() != outcomes) bad("outcome_totals and outcome_names differ in length");
  if (s.history.size() != s.generation + 1)
    bad("history has " + std::to_string(s.history.size()) + " rows, expected generation + 1 = " +
        std::to_string(s.generation + 1));
}

}  // namespace

json ga_state_to_json(const ga::GaState& s) {
  json rng = json::array();
  for (auto w : s.rng) rng.push_back(hex64(w));
  json population = json::array();
  for (const auto& ind : s.population) population.push_back(individual_json(ind));
  json best = json::array();
  for (const auto& b : s.best_per_stage)
    best.push_back({{"stage", b.stage}, {"generation", b.generation}, {"individual", individual_json(b.individual)}});
  json history = json::array();
  for (const auto& h : s.history) history.push_back(stats_json(h));
  return {{"format", ga_state_format},
          {"version", ga_state_version},
          {"seed", hex64(s.seed)},
          {"rng", rng},
          {"generation", s.generation},
          {"stage", s.stage},
          {"generations_in_stage", s.generations_in_stage},
          {"evaluations", s.evaluations},
          {"failures", s.failures},
          {"outcome_totals", s.outcome_totals},
          {"metric_names", s.metric_names},
          {"outcome_names", s.outcome_names},
          {"population", population},
          {"best_per_stage", best},
          {"history", history}};
}

ga::GaState ga_state_from_json(const json& j) {
  const CheckpointReader r{j, "$"};
  if (r.at("format").text() != ga_state_format) r.at("format").fail(std::string("\"") + ga_state_format + "\"");
  if (r.at("version").integer() != ga_state_version) r.at("version").fail(std::to_string(ga_state_version));
  ga::GaState s;
  s.seed = r.at("seed").hex();
  const CheckpointReader rng = r.at("rng");
  if (rng.size() != 4) rng.fail("4 words");
  for (std::size_t i = 0; i < 4; ++i) s.rng[i] = rng.at(i).hex();
  s.generation = r.at("generation").index();
  s.stage = r.at("stage").index();
  s.generations_in_stage = r.at("generations_in_stage").index();
  s.evaluations = r.at("evaluations").count();
  s.failures = r.at("failures").count();
  s.outcome_totals = r.at("outcome_totals").counts();
  s.metric_names = r.at("metric_names").texts();
  s.outcome_names = r.at("outcome_names").texts();
  const CheckpointReader pop = r.at("population");
  for (std::size_t i = 0; i < pop.size(); ++i) s.population.push_back(read_individual(pop.at(i)));
  const CheckpointReader best = r.at("best_per_stage");
  for (std::size_t i = 0; i < best.size(); ++i) {
    const CheckpointReader b = best.at(i);
    s.best_per_stage.push_back({b.at("stage").index(), b.at("generation").index(), read_individual(b.at("individual"))});
  }
  const CheckpointReader history = r.at("history");
  for (std::size_t i = 0; i < history.size(); ++i) s.history.push_back(read_stats(history.at(i)));
  check_consistent(s);
  return s;
}

void write_ga_checkpoint(const std::filesystem::path& path, const ga::GaState& state, const json& extra) {
  json j = ga_state_to_json(state);
  if (!extra.is_null()) j["extra"] = extra;
  write_file_atomically(path, j.dump(1) + "\n");
}

GaCheckpoint parse_ga_checkpoint(std::string_view text, const std::string& source) {
  json j;
  try {
    j = parse_json_input(text);
  } catch (const InputError& e) {
    throw std::runtime_error("GA checkpoint '" + source + "': " + e.what());
  }
  try {
    GaCheckpoint c{ga_state_from_json(j), nullptr};
    if (j.contains("extra")) c.extra = j["extra"];
    return c;
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(std::string(e.what()) + " (in '" + source + "')");
  }
}

GaCheckpoint read_ga_checkpoint_with_extra(const std::filesystem::path& path) {
  try {
    return parse_ga_checkpoint(read_input_file(path, kMaxCheckpointBytes, "GA checkpoint"), path.string());
  } catch (const InputError& e) {
    throw std::runtime_error("GA checkpoint '" + path.string() + "': " + e.what());
  }
}

ga::GaState read_ga_checkpoint(const std::filesystem::path& path) { return read_ga_checkpoint_with_extra(path).state; }

}  // namespace pdw::io
