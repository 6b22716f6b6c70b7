#include "commands/certify.hpp"

#include "io/certificate_json.hpp"
#include "io/output_schema.hpp"
#include "commands/walker_input.hpp"

namespace pdw::commands {

namespace {

// A mechanism file has one implementation, the exact model; a gene file has two.
evolve::Certificate certificate_of(const CertifyRequest& r, const Note& note) {
  if (io::describes_mechanism(r.walker.file))
    return evolve::certify_exact_walker(io::kneed_walker(read_kneed_walker(r.walker, note)), r.settings);
  return evolve::certify_walker(read_walker(r.walker, note).walker, r.settings);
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
