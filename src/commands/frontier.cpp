#include "commands/frontier.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>

#include "commands/failure.hpp"
#include "core/number_text.hpp"
#include "io/atomic_file.hpp"
#include "io/walker_file.hpp"
#include "render/plot/frontier_figures.hpp"
#include "render/plot/gnuplot_runner.hpp"

namespace pdw::commands {
namespace {

namespace fs = std::filesystem;

std::string slope_text(double slope) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4f", slope);
  return b;
}

std::string gait_text(const search::GaitAtSlope& g) {
  return "period " + std::to_string(g.period) + ", max |λ| " + significant_text(g.max_multiplier, 3);
}

// The seed walkers: gene walker files, their genes clamped into the search's box later.
std::vector<Walker> seed_walkers(const std::vector<WalkerInput>& inputs) {
  std::vector<Walker> seeds;
  for (const auto& in : inputs) {
    try {
      seeds.push_back(io::load_walker_file(in.file, in.allow_out_of_range).walker);
    } catch (const io::WalkerFileError& e) {
      bad_request("pdw frontier: " + field("start_from") + " " + in.file + ": " + e.what());
    }
  }
  return seeds;
}

// settings.json of a new search, or the check that `out` holds this very search under --resume.
void prepare_folder(const FrontierRequest& r, const nlohmann::json& settings) {
  const fs::path file = r.out / "settings.json";
  const bool exists = fs::exists(file) || fs::is_directory(r.out / "starts");
  if (exists && !r.resume)
    bad_request("pdw frontier: " + field("out") + " " + r.out.string() + " already holds a frontier search: pass " + field("resume") +
                " to continue it, or choose another folder");
  if (r.resume && fs::exists(file)) {
    nlohmann::json old;
    try {
      std::ifstream in(file);
      old = nlohmann::json::parse(in);
    } catch (const std::exception& e) {
      bad_request("pdw frontier: " + field("resume") + ": " + file.string() + " is not JSON: " + e.what());
    }
    // Any setting but the number of starts: start i's result depends on the seed and i only, so a
    // search may be resumed with more starts (or fewer: the checkpoints beyond are left alone).  A
    // setting the folder's file predates is its default (e.g. objective.start_perturbation 0).
    const nlohmann::json defaults = search_settings_json(search::SearchSettings{});
    const auto same = [](const nlohmann::json& was, const nlohmann::json& is, const nlohmann::json& fallback) {
      if (!was.is_object() || !is.is_object()) return was == is;
      for (const auto& [k, v] : is.items())
        if (was.contains(k) ? was[k] != v : !(fallback.is_object() && fallback.contains(k) && fallback[k] == v)) return false;
      return true;
    };
    for (const auto& [key, value] : settings.items())
      if (key != "starts" && (old.contains(key) ? !same(old[key], value, defaults.value(key, nlohmann::json())) : defaults.value(key, nlohmann::json()) != value))
        bad_request("pdw frontier: " + field("resume") + ": " + file.string() + " was a search with " + key + " = " +
                    (old.contains(key) ? old[key].dump() : std::string("(none)")) + ", this one has " + value.dump() +
                    ": resume with the same settings, or choose another folder");
  }
  fs::create_directories(r.out);
  io::write_file_atomically(file, settings.dump(1) + "\n");
}

// The best starts (highest score first, then the lower start), only those that reached a slope.
std::vector<const search::StartResult*> best_starts(const std::vector<search::StartResult>& starts, int n) {
  std::vector<const search::StartResult*> best;
  for (const auto& s : starts)
    if (s.value.reached) best.push_back(&s);
  std::stable_sort(best.begin(), best.end(), [](auto a, auto b) { return a->value.score > b->value.score; });
  if (static_cast<int>(best.size()) > n) best.resize(static_cast<std::size_t>(n));
  return best;
}

// The table: at slope_min, + step, ... up to the steepest frontier, and at each best walker's own
// frontier slope, every best walker walked from its start; the row's walker is the one reaching
// the slope with the lowest max |λ|.
std::vector<FrontierRow> frontier_table(const FrontierRequest& r, const std::vector<const search::StartResult*>& best,
                                        std::map<double, Walker>& walkers_at) {
  std::vector<double> slopes;
  if (best.empty()) return {};
  const double top = best.front()->value.top.slope;
  for (int i = 0;; ++i) {
    const double s = r.settings.objective.slope_min + i * r.table_step;
    if (s > top + 1e-12) break;
    slopes.push_back(std::round(s * 1e12) / 1e12);
  }
  for (auto* b : best) slopes.push_back(b->value.top.slope);
  std::sort(slopes.begin(), slopes.end());
  slopes.erase(std::unique(slopes.begin(), slopes.end()), slopes.end());
  std::vector<FrontierRow> rows;
  for (double slope : slopes) {
    FrontierRow row;
    row.slope = slope;
    for (auto* b : best) {
      const Walker w = search::walker_of(b->genome, r.settings);
      const search::GaitAtSlope g = search::gait_at_slope(w, slope, r.settings.objective.gait);
      if (!g.reached) continue;
      ++row.walkers_reaching;
      if (row.start < 0 || g.max_multiplier < row.gait.max_multiplier) {
        row.start = b->start;
        row.gait = g;
        walkers_at[slope] = w;
      }
    }
    rows.push_back(row);
  }
  return rows;
}

nlohmann::json provenance(const FrontierRequest& r, const search::StartResult& start, const search::GaitAtSlope& gait) {
  return {{"made_by", "pdw frontier"},
          {"command", r.command_line},
          {"search", search_settings_json(r.settings)},
          {"seed", r.settings.seed},
          {"start", start.start},
          {"start_seed", start.seed},
          {"frontier_slope", start.value.top.slope},
          {"gait_here", {{"slope", gait.slope}, {"period", gait.period}, {"max_multiplier", gait.max_multiplier},
                         {"cost_of_transport", gait.cost_of_transport}, {"model", "exact (src/kneed)"}}}};
}

const search::StartResult& start_of(const std::vector<search::StartResult>& starts, int i) { return starts[static_cast<std::size_t>(i)]; }

}  // namespace

FrontierResult frontier(const FrontierRequest& r, const Note& note) {
  if (r.out.empty()) bad_request("pdw frontier: " + field("out") + " is required (the search checkpoints every start there)");
  if (r.best < 1 || r.best > 1000) bad_request("pdw frontier: " + field("best") + " " + std::to_string(r.best) + ": expected 1..1000");
  if (!(r.table_step > 0.0 && r.table_step <= 0.1)) bad_request("pdw frontier: " + field("table_step") + " " + significant_text(r.table_step, 6) + ": expected in (0, 0.1] rad");
  FrontierRequest request = r;
  request.settings.seeds = seed_walkers(r.start_from);
  try {
    search::validate(request.settings);
  } catch (const std::invalid_argument& e) {
    bad_request(std::string("pdw frontier: ") + e.what());
  }
  const search::SearchSettings& s = request.settings;
  prepare_folder(request, search_settings_json(s));
  FrontierResult result;
  std::vector<search::StartResult> done;
  if (r.resume) {
    try {
      done = read_start_files(r.out);
    } catch (const std::runtime_error& e) {
      bad_request("pdw frontier: " + field("resume") + ": " + e.what());
    }
    std::erase_if(done, [&](const search::StartResult& d) { return d.start >= s.starts; });
    for (const auto& d : done)
      if (d.seed != search::start_seed(s.seed, d.start))
        bad_request("pdw frontier: " + field("resume") + ": " + start_file(r.out, d.start).string() + " is not start " +
                    std::to_string(d.start) + " of this search (its seed does not fit " + field("seed") + " " + std::to_string(s.seed) + ")");
    result.resumed = static_cast<int>(done.size());
    if (!done.empty()) say(note, "resuming: " + std::to_string(done.size()) + " of " + std::to_string(s.starts) + " starts already done");
  }
  const auto t0 = std::chrono::steady_clock::now();
  int finished = result.resumed;
  const search::StartResult* leader = nullptr;  // the best so far (highest score, then the lower start)
  const auto better = [](const search::StartResult& a, const search::StartResult* b) {
    return !b || a.value.score > b->value.score || (a.value.score == b->value.score && a.start < b->start);
  };
  std::vector<search::StartResult> kept;  // the progress line's leader lives here
  kept.reserve(static_cast<std::size_t>(s.starts));
  for (const auto& d : done) {
    kept.push_back(d);
    if (better(kept.back(), leader)) leader = &kept.back();
  }
  result.starts = search::run_search(s, std::move(done), [&](const search::StartResult& st) {
    write_start_file(r.out, st);
    ++finished;
    kept.push_back(st);
    if (better(kept.back(), leader)) leader = &kept.back();
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    say(note, "start " + std::to_string(st.start) + " done (" + std::to_string(finished) + " of " + std::to_string(s.starts) +
                  ", " + significant_text(seconds, 3) + " s): " +
                  (st.value.reached ? "frontier " + slope_text(st.value.top.slope) + " (" + gait_text(st.value.top) + ")"
                                    : "reaches no slope (" + st.value.top.failure + ")") +
                  ", " + std::to_string(st.evaluations) + " evaluations; best so far " +
                  (leader->value.reached ? slope_text(leader->value.top.slope) + " (start " + std::to_string(leader->start) + ")"
                                         : std::string("none reached")));
  });

  // The table, the walkers, the CSVs and the figures, from every start.
  const auto best = best_starts(result.starts, r.best);
  std::map<double, Walker> walkers_at;
  result.table = frontier_table(request, best, walkers_at);
  const fs::path walkers = r.out / "walkers";
  fs::create_directories(walkers);
  for (const auto& row : result.table) {
    if (row.start < 0) continue;
    Walker w = walkers_at.at(row.slope);
    w.slope = row.slope;
    const fs::path f = walkers / ("slope-" + slope_text(row.slope) + ".json");
    io::save_walker_file(f, w, s.theta_max, provenance(request, start_of(result.starts, row.start), row.gait));
    result.written.push_back(f);
  }
  for (std::size_t i = 0; i < best.size(); ++i) {
    Walker w = search::walker_of(best[i]->genome, s);
    w.slope = best[i]->value.top.slope;
    char name[32];
    std::snprintf(name, sizeof name, "start-%04d.json", best[i]->start);
    const fs::path f = walkers / name;
    io::save_walker_file(f, w, s.theta_max, provenance(request, *best[i], best[i]->value.top));
    result.written.push_back(f);
    if (i == 0) {
      io::save_walker_file(walkers / "best.json", w, s.theta_max, provenance(request, *best[i], best[i]->value.top));
      result.written.push_back(walkers / "best.json");
      result.best_start = best[i]->start;
    }
  }
  const std::pair<const char*, std::string> tables[] = {{"starts.csv", starts_csv(result.starts, s)},
                                                        {"convergence.csv", convergence_csv(result.starts)},
                                                        {"frontier.csv", frontier_csv(result.table)}};
  for (const auto& [name, text] : tables) {
    io::write_file_atomically(r.out / name, text);
    result.written.push_back(r.out / name);
  }
  if (r.plot) {
    std::vector<plot::FrontierPoint> points;
    for (const auto& row : result.table)
      if (row.start >= 0) points.push_back({row.slope, row.gait.max_multiplier});
    std::vector<plot::ConvergenceLine> lines;
    for (const auto& st : result.starts) {
      plot::ConvergenceLine l;
      for (const auto& g : st.convergence) {
        l.evaluations.push_back(static_cast<double>(g.evaluations));
        l.best_score.push_back(g.best_score);
      }
      lines.push_back(std::move(l));
    }
    const plot::FigureOptions options;
    const auto draw = [&](const char* name, auto make) {
      try {
        for (const auto& image : plot::draw_figure(make(), r.out / "figures", {}).images) result.written.push_back(image);
      } catch (const std::exception& e) {  // no point to draw, or gnuplot missing or failing: said, not fatal
        result.skipped_figures.push_back(std::string(name) + ": " + e.what());
      }
    };
    draw("frontier", [&] { return plot::frontier_figure("frontier", points, options); });
    draw("convergence", [&] { return plot::convergence_figure("convergence", lines, options); });
  }

  int reached = 0;
  for (const auto& st : result.starts) reached += st.value.reached ? 1 : 0;
  result.summary = std::to_string(result.starts.size()) + " starts" +
                   (result.resumed > 0 ? " (" + std::to_string(result.resumed) + " resumed)" : std::string()) + ": " +
                   std::to_string(reached) + " reach a slope from their start";
  if (!best.empty())
    result.summary += "; steepest " + slope_text(best.front()->value.top.slope) + " (start " + std::to_string(best.front()->start) +
                      ", " + gait_text(best.front()->value.top) + ")";
  return result;
}

}  // namespace pdw::commands
