#pragma once
// Which walker a GA phase yields: the fittest distinct genomes, fittest first, are put through the
// robustness check (and, with config.certify.required, the certificate, evolve/certify.hpp) and
// the first that passes wins; if none passes, the fittest is kept, marked not robust.  A genome is
// checked once per cache, however often it is asked about.

#include <cstddef>
#include <map>
#include <optional>
#include <vector>

#include "evolve/certify.hpp"
#include "evolve/experiment_config.hpp"
#include "evolve/robustness.hpp"
#include "evolve/walker_problem.hpp"
#include "ga/state.hpp"

namespace pdw::evolve {

struct RobustChoice {
  std::vector<double> genes;
  double fitness = 0.0;
  RobustnessCheck report;
  bool robust = false;  // passed the robustness check, and certified when the config requires it
  std::optional<Certificate> certificate;  // when the config requires it and the walker is robust
  std::size_t checked = 0;  // distinct genomes looked at
  int rejected = 0;         // of those, failed the check
};

struct CandidateCheck {
  RobustnessCheck robustness;
  std::optional<Certificate> certificate;  // only for robust candidates, when required
};
using RobustnessCache = std::map<std::vector<double>, CandidateCheck>;

// The certificate's settings for a run's walkers: the evaluations' simulation at the analyser's dt.
CertifySettings certify_settings(const SimSettings& evaluations);

// The stage's best ever leads, then the population by fitness; at most
// config.robustness_candidates (at least 1) distinct genomes are checked.  `cache` may be null.
RobustChoice choose_robust(const WalkerProblem& problem, const ga::GaState& state, const ExperimentConfig& config,
                           RobustnessCache* cache = nullptr);

}  // namespace pdw::evolve
