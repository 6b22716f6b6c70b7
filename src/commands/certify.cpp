#include "commands/certify.hpp"

#include "io/certificate_json.hpp"
#include "io/output_schema.hpp"
#include "commands/walker_input.hpp"

namespace pdw::commands {

CertifyResult certify(const CertifyRequest& r, const Note& note) {
  const io::WalkerFile file = read_walker(r.walker, note);
  CertifyResult result{evolve::certify_walker(file.walker, r.settings), {}};
  if (!r.out.empty()) {
    io::write_certificate(r.out, result.certificate);
    result.written = {r.out / io::schema::file::certificate_json};
  }
  return result;
}

}  // namespace pdw::commands
