#pragma once
// `pdw certify` as a function: is a walker's gait a fact (evolve::certify_walker: periodic in the
// ODE walker, its orbit found, stable, the same in the exact model and at other settings; for a
// walker of one model (a mechanism file, which only the exact model simulates, a rimless wheel,
// the simplest walker) the checks of evolve::certify_one_model, through the model interface), and
// certificate.json when a folder is given.

#include <filesystem>
#include <vector>

#include "commands/request.hpp"
#include "evolve/certify.hpp"

namespace pdw::commands {

struct CertifyRequest {
  WalkerInput walker;
  evolve::CertifySettings settings;
  std::filesystem::path out;  // folder for certificate.json; empty: none
};

struct CertifyResult {
  evolve::Certificate certificate;  // its checks, verdict_line() and whether certified
  std::vector<std::filesystem::path> written;
};

// A walker that is not certified is a result, not a failure: the caller reads `certified`.
// Notes: the walker file's warnings.
CertifyResult certify(const CertifyRequest& request, const Note& note = {});

}  // namespace pdw::commands
