#include "evolve/winner.hpp"

#include <algorithm>

namespace pdw::evolve {

CertifySettings certify_settings(const SimSettings& evaluations) {
  CertifySettings s;
  const double dt = s.sim.dt;
  s.sim = evaluations;
  s.sim.dt = dt;
  return s;
}

RobustChoice choose_robust(const WalkerProblem& problem, const ga::GaState& state, const ExperimentConfig& config,
                           RobustnessCache* cache) {
  std::vector<const ga::Individual*> ranked;
  ranked.push_back(&ga::current_best(state).individual);
  for (const auto& ind : state.population) ranked.push_back(&ind);
  std::stable_sort(ranked.begin() + 1, ranked.end(),
                   [](const auto* a, const auto* b) { return a->evaluation.fitness > b->evaluation.fitness; });
  RobustChoice c;
  std::vector<std::vector<double>> seen;
  for (const auto* ind : ranked) {
    if (seen.size() >= config.robustness_candidates) break;  // at least 1 (its config field's range)
    if (std::find(seen.begin(), seen.end(), ind->genes) != seen.end()) continue;
    seen.push_back(ind->genes);
    const auto check = [&] {
      const Walker walker = problem.walker(ind->genes);
      CandidateCheck k{check_robustness(walker, problem.settings().sim, config.robustness, config.threads), {}};
      if (k.robustness.passed && config.certify.required)
        k.certificate = certify_walker(walker, certify_settings(problem.settings().sim));
      return k;
    };
    RobustnessCache::iterator hit;
    if (cache && (hit = cache->find(ind->genes)) == cache->end()) hit = cache->emplace(ind->genes, check()).first;
    const CandidateCheck report = cache ? hit->second : check();
    if (seen.size() == 1) c = {ind->genes, ind->evaluation.fitness, report.robustness, false, report.certificate, 0, 0};
    if (report.robustness.passed && (!report.certificate || report.certificate->certified)) {
      c.genes = ind->genes;
      c.fitness = ind->evaluation.fitness;
      c.report = report.robustness;
      c.certificate = report.certificate;
      c.robust = true;
      break;
    }
    ++c.rejected;
  }
  c.checked = seen.size();
  return c;
}

}  // namespace pdw::evolve
