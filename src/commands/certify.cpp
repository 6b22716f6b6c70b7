#include "commands/certify.hpp"

#include <nlohmann/json.hpp>

#include "commands/failure.hpp"
#include "io/certificate_json.hpp"
#include "io/walker_json.hpp"
#include "io/output_schema.hpp"
#include "commands/walker_input.hpp"

namespace pdw::commands {

namespace {

// The mechanism file as the exact model reads it (the registry's `model` field left out).
io::KneedWalkerFile mechanism_file(const WalkerInput& in) {
  nlohmann::json doc = io::walker_json::parse_document(io::walker_json::read_text(in.file), in.file);
  doc.erase("model");
  return io::parse_kneed_walker(doc.dump(), in.file, in.allow_out_of_range);
}

// The file's own model says which certificate: a gene walker has two implementations (the ODE
// walker and the exact model), a mechanism file one (the exact model).
evolve::Certificate certificate_of(const CertifyRequest& r, const Note& note) {
  const std::string model = open_model(r.walker, {}, note)->name();  // its warnings said once, here
  if (model == "ode_walker")
    return evolve::certify_walker(io::load_walker_file(r.walker.file, r.walker.allow_out_of_range).walker, r.settings);
  if (model == "mechanism") return evolve::certify_exact_walker(io::kneed_walker(mechanism_file(r.walker)), r.settings);
  bad_request("pdw certify: " + r.walker.file + " is a " + model +
              " walker: certify takes a gene walker (the ODE walker and the exact model) or a mechanism file (the exact model)");
}

}  // namespace

CertifyResult certify(const CertifyRequest& r, const Note& note) {
  CertifyResult result{certificate_of(r, note), {}};
  if (!r.out.empty()) {
    io::write_certificate(r.out, result.certificate);
    result.written = {r.out / io::schema::file::certificate_json};
  }
  return result;
}

}  // namespace pdw::commands
